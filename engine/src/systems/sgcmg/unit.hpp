// System A's engine unit (the contract: ../system_unit.hpp): four single-gimbal CMGs or three
// thrusters, RCAC with the paper's filter (docs/MODEL.md).
//   components  plant, performance, rcac_step (unit.cpp)
//   sweeps      angle-sweep, misalignment, rotated-inertia, inertia-grid, passthrough (sweeps.cpp)
//   runs, eval  reference path at T (unit_impl.hpp), fast path (fast.cpp)
#pragma once

#include "../system_unit.hpp"

namespace rcac::engine {

template <> struct Unit<rcac::sgcmg::Parameters> {
  static constexpr const char* label = "System A";
  static constexpr const char* example_scenario = "nominal";
  static constexpr const char* description =
      "four single-gimbal CMGs or three thrusters, RCAC with the paper's filter (Zhao, Cruz, Bernstein, JGCD 2019)";
  static constexpr const char* summary_help = "the minimum singular value of B_CMG over the run (N m s/rad) and its time";
  static const std::vector<Component>& components();
  static const std::vector<Sweep>& sweeps();
  static std::vector<std::string> trace_columns(const rcac::sgcmg::Parameters& p);
  template <class T> static RunOutcome run_reference(const Scenario& sc, const RunRequest& rq);
  static RunOutcome run_fast(const Scenario& sc, const RunRequest& rq);
  template <class T>
  static nlohmann::json eval_reference(const std::string& component, const nlohmann::json& rq, const Scenario& sc);
  static nlohmann::json eval_fast(const std::string& component, const nlohmann::json& rq, const Scenario& sc);
  static std::string summary_lines(const Scenario& sc, const nlohmann::json& summary);
  static std::string summary_report(const nlohmann::json& summary);
};
static_assert(is_registered_system<rcac::sgcmg::Parameters>);

}  // namespace rcac::engine
