// What the fast path adds to the closed-loop run of every system (reference/sampled_data_loop.hpp):
// Dormand–Prince's settings, with the tolerance precedence of every path, and what a run reports
// of its integrator.
#pragma once

#include "rcac/fast/dopri5.hpp"
#include "rcac/reference/sampled_data_loop.hpp"

#include <string>

namespace rcac::fast {

/// Integrator defaults of the fast path.
constexpr double kDefaultRtol = 1e-10, kDefaultAtol = 1e-12;

struct FastLoopSettings : LoopSettings {
  double rtol = 0;  ///< 0: the scenario's integrator_tolerance if set, else kDefaultRtol
  double atol = 0;  ///< 0: the scenario's integrator_tolerance if set, else kDefaultAtol
  long max_steps_per_interval = 100000;

  /// Dormand–Prince's options for a scenario whose integrator_tolerance is given (0: not set).
  Dopri5Options integrator_options(double scenario_tolerance) const {
    Dopri5Options o;
    o.rtol = run_tolerance(rtol, scenario_tolerance, kDefaultRtol);
    o.atol = run_tolerance(atol, scenario_tolerance, kDefaultAtol);
    o.max_steps_per_interval = max_steps_per_interval;
    return o;
  }
};

/// What a fast run reports of its integrator: the method, the options it ran with, its work.
struct Dopri5Record {
  std::string method;
  Dopri5Options options;
  Dopri5Stats stats;
};

template <int N> Dopri5Record record_of(const Dopri5<N>& integrator) {
  return {Dopri5<N>::method(), integrator.options(), integrator.stats()};
}

}  // namespace rcac::fast
