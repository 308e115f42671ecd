// What the registered systems' units declare, composed: the `rcac eval` components (their names,
// help and the system that serves each), the sweeps, the trace columns. Every list a command prints
// or checks against comes from here, so none is written twice.
#include "system_unit.hpp"
#include "system_units.hpp"

#include "rcac/engine/engine.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace rcac::engine {
namespace {

/// A component with the system that serves it.
struct RegisteredComponent {
  const Component* component;
  std::size_t system;
  std::string label, system_name, example_scenario;
};

const std::vector<RegisteredComponent>& registered_components() {
  static const std::vector<RegisteredComponent> list = [] {
    std::vector<RegisteredComponent> l;
    for_each_system_tag([&](auto system, std::size_t index) {
      using U = Unit<typename decltype(system)::type>;
      for (const Component& c : U::components())
        l.push_back({&c, index, U::label, system_name_of(typename decltype(system)::type{}), U::example_scenario});
    });
    return l;
  }();
  return list;
}

}  // namespace

std::string eval_component_names() {
  std::vector<std::string> names;
  for (const RegisteredComponent& r : registered_components()) names.push_back(r.component->name);
  return comma_list(names);
}

std::string eval_components_help() {
  std::string t, heading;
  for (const RegisteredComponent& r : registered_components()) {
    const std::string h = r.component->needs_scenario
                              ? r.label + " (needs a " + r.label + " scenario, e.g. \"scenario\":\"" + r.example_scenario + "\"):\n"
                              : r.label + " (no scenario needed):\n";
    if (h != heading) t += heading = h;
    t += r.component->help;
  }
  return t;
}

std::string component_name_of(const nlohmann::json& rq) {
  const auto c = rq.find("component");
  if (c == rq.end()) throw InputError("component", "missing (one of " + eval_component_names() + ")");
  if (!c->is_string()) throw InputError("component", "expected a string (one of " + eval_component_names() + ")");
  return c->get<std::string>();
}

ComponentOfRequest component_of_request(const nlohmann::json& rq, const Scenario& sc) {
  const std::string name = component_name_of(rq);
  for (const RegisteredComponent& r : registered_components()) {
    if (r.component->name != name) continue;
    if (r.component->needs_scenario && sc.system.index() != r.system)
      throw InputError("scenario", "component " + name + " needs a scenario of system \"" + r.system_name +
                                       "\" (e.g. \"scenario\": \"" + r.example_scenario + "\"), got \"" + sc.name +
                                       "\" of system \"" + system_name(sc.system) + "\"");
    return {name, r.system};
  }
  throw InputError("component", "unknown component \"" + name + "\" (known: " + eval_component_names() + ")");
}

std::vector<std::string> trace_columns(const Scenario& s) {
  return std::visit([](const auto& part) { return Unit<std::decay_t<decltype(part)>>::trace_columns(part); }, s.system);
}

std::string sweep_names() {
  std::vector<std::string> names;
  for_each_system_tag([&](auto system, std::size_t) {
    for (const Sweep& s : Unit<typename decltype(system)::type>::sweeps()) names.push_back(s.name);
  });
  return comma_list(names);
}

std::string sweeps_help() {
  std::string t;
  for_each_system_tag([&](auto system, std::size_t) {
    for (const Sweep& s : Unit<typename decltype(system)::type>::sweeps()) {
      char step[32];
      std::snprintf(step, sizeof step, "%g", s.default_step);
      t += "  " + s.name + std::string(s.name.size() < 18 ? 18 - s.name.size() : 1, ' ') + s.help + "; --step in " +
           s.step_unit + ", default " + step + " (" + std::to_string(s.define(s.default_step).points.size()) + " points)\n";
    }
  });
  return t;
}

std::string systems_help() {
  std::string t;
  for_each_system_tag([&](auto system, std::size_t) {
    using U = Unit<typename decltype(system)::type>;
    t += std::string("  ") + U::label + "  " + U::description + "\n";
  });
  return t;
}

std::string summary_figures_help() {
  std::string t;
  for_each_system_tag([&](auto system, std::size_t) {
    using U = Unit<typename decltype(system)::type>;
    t += std::string(t.empty() ? "" : "; ") + U::label + ": " + U::summary_help;
  });
  return t;
}

const Sweep& find_sweep(const std::string& name) {
  const Sweep* found = nullptr;
  for_each_system_tag([&](auto system, std::size_t) {
    for (const Sweep& s : Unit<typename decltype(system)::type>::sweeps())
      if (s.name == name) found = &s;
  });
  if (found == nullptr) throw InputError("sweep", "unknown sweep \"" + name + "\"; one of " + sweep_names());
  return *found;
}

}  // namespace rcac::engine
