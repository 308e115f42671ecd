// Which CLI unit serves which system: the CLI's half of the one registration of a system
// (the other half is rcac/scenario/systems.hpp). A new system adds one case to each function.
// The eval components that need no scenario (System B's igrf and orbit, magnetic_field.hpp) are
// served before the scenario's system, whatever that system is.
#pragma once

#include "magnetic_field.hpp"
#include "sgcmg.hpp"

#include <variant>

namespace rcac::cli {

template <class T> RunOutcome run_reference(const Scenario& sc, const RunRequest& rq) {
  return std::visit([&](const rcac::sgcmg::Parameters&) { return sgcmg::run_reference<T>(sc, rq); }, sc.system);
}
template <class T> nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc) {
  if (magnetic_field::is_component(rq)) return magnetic_field::eval_reference<T>(rq);
  return std::visit([&](const rcac::sgcmg::Parameters&) { return sgcmg::eval_reference<T>(rq, sc); }, sc.system);
}
inline RunOutcome run_fast(const Scenario& sc, const RunRequest& rq) {
  return std::visit([&](const rcac::sgcmg::Parameters&) { return sgcmg::run_fast(sc, rq); }, sc.system);
}
inline nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc) {
  if (magnetic_field::is_component(rq)) return magnetic_field::eval_fast(rq);
  return std::visit([&](const rcac::sgcmg::Parameters&) { return sgcmg::eval_fast(rq, sc); }, sc.system);
}

/// The trace columns of the scenario's system.
inline std::vector<std::string> system_trace_columns(const Scenario& sc) {
  return std::visit([&](const rcac::sgcmg::Parameters& p) { return reference::sgcmg::trace_column_names(p); }, sc.system);
}

}  // namespace rcac::cli
