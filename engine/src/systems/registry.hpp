// Which CLI unit serves which system: the CLI's half of the one registration of a system
// (the other half is rcac/scenario/systems.hpp). A new system adds one overload to Units.
// The eval components that need no scenario (System B's igrf, orbit and dipole_allocation,
// magnetic_field.hpp) are served before the scenario's system, whatever that system is.
#pragma once

#include "magnetic.hpp"
#include "magnetic_field.hpp"
#include "sgcmg.hpp"

#include <variant>

namespace rcac::engine {

/// The CLI unit of each system's scenario part.
template <class T> struct Units {
  RunOutcome run_reference(const Scenario& sc, const RunRequest& rq, const rcac::sgcmg::Parameters&) const {
    return sgcmg::run_reference<T>(sc, rq);
  }
  RunOutcome run_reference(const Scenario& sc, const RunRequest& rq, const rcac::magnetic::Parameters&) const {
    return magnetic::run_reference<T>(sc, rq);
  }
  nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc, const rcac::sgcmg::Parameters&) const {
    return sgcmg::eval_reference<T>(rq, sc);
  }
  nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc, const rcac::magnetic::Parameters&) const {
    return magnetic::eval_reference<T>(rq, sc);
  }
};
struct FastUnits {
  RunOutcome run(const Scenario& sc, const RunRequest& rq, const rcac::sgcmg::Parameters&) const { return sgcmg::run_fast(sc, rq); }
  RunOutcome run(const Scenario& sc, const RunRequest& rq, const rcac::magnetic::Parameters&) const {
    return magnetic::run_fast(sc, rq);
  }
  nlohmann::json eval(const nlohmann::json& rq, const Scenario& sc, const rcac::sgcmg::Parameters&) const {
    return sgcmg::eval_fast(rq, sc);
  }
  nlohmann::json eval(const nlohmann::json& rq, const Scenario& sc, const rcac::magnetic::Parameters&) const {
    return magnetic::eval_fast(rq, sc);
  }
};

/// A component of one system asked of a scenario of another: say which scenario it needs.
inline void check_component_system(const nlohmann::json& rq, const Scenario& sc) {
  const auto c = rq.find("component");
  if (c != rq.end() && c->is_string() && *c == "magnetic_plant" && !std::holds_alternative<rcac::magnetic::Parameters>(sc.system))
    throw InputError("scenario", "component magnetic_plant needs a scenario of system \"magnetic\" (e.g. \"scenario\": "
                                 "\"orbit-uncontrolled\"), got \"" + sc.name + "\" of system \"" + system_name(sc.system) + "\"");
}

template <class T> RunOutcome run_reference(const Scenario& sc, const RunRequest& rq) {
  return std::visit([&](const auto& part) { return Units<T>{}.run_reference(sc, rq, part); }, sc.system);
}
template <class T> nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc) {
  if (magnetic_field::is_component(rq)) return magnetic_field::eval_reference<T>(rq);
  check_component_system(rq, sc);
  return std::visit([&](const auto& part) { return Units<T>{}.eval_reference(rq, sc, part); }, sc.system);
}
inline RunOutcome run_fast(const Scenario& sc, const RunRequest& rq) {
  return std::visit([&](const auto& part) { return FastUnits{}.run(sc, rq, part); }, sc.system);
}
inline nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc) {
  if (magnetic_field::is_component(rq)) return magnetic_field::eval_fast(rq);
  check_component_system(rq, sc);
  return std::visit([&](const auto& part) { return FastUnits{}.eval(rq, sc, part); }, sc.system);
}

inline std::vector<std::string> trace_column_names_of(const rcac::sgcmg::Parameters& p) {
  return reference::sgcmg::trace_column_names(p);
}
inline std::vector<std::string> trace_column_names_of(const rcac::magnetic::Parameters& p) {
  return reference::magnetic::trace_column_names(p);
}

/// The trace columns of the scenario's system.
inline std::vector<std::string> system_trace_columns(const Scenario& sc) {
  return std::visit([&](const auto& part) { return trace_column_names_of(part); }, sc.system);
}
}  // namespace rcac::engine
