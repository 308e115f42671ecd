// What an absurd size would need, for the messages that refuse it before any work.
// Private to scenario/src.
#pragma once

#include "rcac/common/bytes_text.hpp"

#include <string>

namespace rcac::scenario_limits {

/// The refusal of an n_c outside [1, max]: the dimension of φ and the memory P would take in
/// double, for a controller of l_u inputs and l_z performance channels and `blocks` covariances of
/// size (dim φ)·p_scale each (p_scale = l_u for System A, whose Θ stacks l_u rows: l_Θ = l_u dim φ).
std::string n_c_refusal(int n_c, int max, int l_u, int l_z, int blocks, int p_scale);

}  // namespace rcac::scenario_limits
