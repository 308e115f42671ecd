// System B's engine unit (the contract: ../system_unit.hpp): magnetic torquers in a circular low
// Earth orbit in the IGRF-14 field, RCAC of the System B paper (docs/MODEL.md).
//   components  igrf, orbit, dipole_allocation, magnetic_retrospective_control, magnetic_rls_step
//               (no scenario needed: field_components.hpp), magnetic_plant (unit_impl.hpp); unit.cpp
//   sweeps      none
//   runs, eval  reference path at T (unit_impl.hpp), fast path (fast.cpp, field_components_fast.cpp)
#pragma once

#include "../system_unit.hpp"

namespace rcac::engine {

template <> struct Unit<rcac::magnetic::Parameters> {
  static constexpr const char* label = "System B";
  static constexpr const char* example_scenario = "orbit-uncontrolled";
  static constexpr const char* description =
      "magnetic torque coils in a circular low Earth orbit in the IGRF-14 field (Cruz, Bernstein, AIAA GNC 2013)";
  static constexpr const char* summary_help =
      "per orbit, phi_eig at its end and its largest (deg), the largest |omega~| (rad/s) and |d_i| (A m^2); the "
      "settling in orbits";
  static const std::vector<Component>& components();
  static const std::vector<Sweep>& sweeps();
  static std::vector<std::string> trace_columns(const rcac::magnetic::Parameters& p);
  template <class T> static RunOutcome run_reference(const Scenario& sc, const RunRequest& rq);
  static RunOutcome run_fast(const Scenario& sc, const RunRequest& rq);
  template <class T>
  static nlohmann::json eval_reference(const std::string& component, const nlohmann::json& rq, const Scenario& sc);
  static nlohmann::json eval_fast(const std::string& component, const nlohmann::json& rq, const Scenario& sc);
  static std::string summary_lines(const Scenario& sc, const nlohmann::json& summary);
  static std::string summary_report(const nlohmann::json& summary);
};
static_assert(is_registered_system<rcac::magnetic::Parameters>);

}  // namespace rcac::engine
