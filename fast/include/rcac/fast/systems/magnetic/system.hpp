// System B in the fast path (double): the one loop of reference/.../systems/magnetic/system.hpp
// with the fast path's own environment (the field by GeographicLib, the Earth rotation angle by
// ERFA; environment.hpp), its own RCAC block (rcac_block.hpp) and Dormand–Prince 5(4) on a
// fixed-size state.
#pragma once

#include "rcac/fast/dopri5.hpp"
#include "rcac/fast/systems/magnetic/environment.hpp"
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::fast::magnetic {

using State = Eigen::Matrix<double, reference::magnetic::kStateDim, 1>;
using Record = reference::magnetic::Sample<double>;

struct FastSettings {
  double rtol = 0;  ///< 0: the scenario's integrator_tolerance if set, else kDefaultRtol
  double atol = 0;  ///< 0: the scenario's integrator_tolerance if set, else kDefaultAtol
  long max_steps_per_interval = 100000;
  reference::magnetic::RunSettings run;
};

struct FastRunResult {
  reference::magnetic::RunResult<double> result;
  Dopri5Stats integrator;
  double rtol = 0, atol = 0;
  long max_steps_per_interval = 0;
  std::string integrator_method;
};

/// Integrator defaults of the fast path (as System A's).
constexpr double kDefaultRtol = 1e-10, kDefaultAtol = 1e-12;

FastRunResult simulate(const Scenario& sc, const FastSettings& settings = {});

}  // namespace rcac::fast::magnetic
