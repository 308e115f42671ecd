// System B in the fast path (double): the one loop of reference/.../systems/magnetic/system.hpp
// with the fast path's own environment (environment.hpp: the field by Cunningham's recursion,
// field.hpp, the Earth rotation angle by ERFA), the reference RCAC block with the fast kernels
// (rcac_block.hpp) and Dormand–Prince 5(4) on a fixed-size state.
#pragma once

#include "rcac/fast/closed_loop.hpp"
#include "rcac/fast/systems/magnetic/environment.hpp"
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::fast::magnetic {

using State = Eigen::Matrix<double, reference::magnetic::kStateDim, 1>;
using Record = reference::magnetic::Sample<double>;

using FastSettings = FastLoopSettings;
using FastRunResult = reference::magnetic::Run<double, Dopri5Record>;

FastRunResult simulate(const Scenario& sc, const FastSettings& settings = {});

}  // namespace rcac::fast::magnetic
