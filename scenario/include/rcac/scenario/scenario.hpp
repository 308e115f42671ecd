// A scenario: every input of one closed-loop run, as a part common to all systems plus the part of
// one system (scenario/include/rcac/scenario/systems/<system>.hpp). The systems are registered in
// rcac/scenario/systems.hpp.
#pragma once

#include "rcac/scenario/inputs.hpp"
#include "rcac/scenario/systems.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rcac {

struct Scenario {
  std::string name = default_scenario_name();
  std::string description;

  // ---- Initial state (docs/MODEL.md §7) ----
  AxisAngle initial_attitude;  ///< R_B(0)
  Eigen::Vector3d initial_omega_rad_s = Eigen::Vector3d::Zero();

  // ---- Command (A.16) ----
  AxisAngle command_attitude;  ///< R_C(0)
  std::vector<RateSegment> command_rate;

  // ---- Performance variable (A.21–A.22, B.39) ----
  Eigen::Vector3d a = Eigen::Vector3d(1, 2, 3);  ///< a_1, a_2, a_3: distinct and positive

  // ---- Sampling and run ----
  double sample_time_s = 0.1;
  double duration_s = 50;
  std::uint64_t noise_seed = 1;              ///< seed of the portable noise generator (common/noise.hpp)
  double omega_divergence_bound_rad_s = 10;  ///< |ω| above this stops the run as diverged
  /// Integrator tolerance (relative and absolute, per component); 0 = the path's default.
  double integrator_tolerance = 0;

  /// The system and its own inputs (plant, controller tuning, errata options).
  SystemParameters system = sgcmg::Parameters{};

  /// The part of system P; InputError("system", …) if the scenario is of another system.
  template <class P> const P& part() const { return part_of<P>(system, name); }
  template <class P> P& part() { return const_cast<P&>(part_of<P>(system, name)); }
  /// Shorthands, one per registered system.
  const sgcmg::Parameters& sgcmg() const { return part<sgcmg::Parameters>(); }
  sgcmg::Parameters& sgcmg() { return part<sgcmg::Parameters>(); }
  const magnetic::Parameters& magnetic() const { return part<magnetic::Parameters>(); }
  magnetic::Parameters& magnetic() { return part<magnetic::Parameters>(); }
};

/// Number of sample intervals N = duration / T_s (validated to be whole). Samples are k = 0..N.
int sample_intervals(const Scenario& s);
/// Index of the sample at t (validated to be a whole number of samples).
int sample_index(const Scenario& s, double t_s, const std::string& field);

/// Checks the common part, then the system's part; throws InputError naming the first invalid field.
void validate(const Scenario& s);

/// Built-in scenarios of every registered system.
std::vector<std::string> builtin_scenario_names();
Scenario builtin_scenario(const std::string& name);  // throws InputError("scenario", ...)

}  // namespace rcac
