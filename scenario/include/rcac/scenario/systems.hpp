// The registration of the systems: the one list a new system is added to (docs/ARCHITECTURE.md).
#pragma once

#include "rcac/common/errors.hpp"
#include "rcac/scenario/systems/magnetic.hpp"
#include "rcac/scenario/systems/sgcmg.hpp"

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace rcac {

/// Every system's scenario part. Its index is the system; system_name gives its scenario-file name.
using SystemParameters = std::variant<sgcmg::Parameters, magnetic::Parameters>;

/// The name of a system in scenario files and manifests (key "system").
inline std::string system_name(const SystemParameters& p) {
  return std::visit([](const auto& part) { return std::string(system_name_of(part)); }, p);
}

/// Calls f(P{}) for every registered system's parameter type P, in registration order.
template <class F, std::size_t... I> void for_each_system_impl(F& f, std::index_sequence<I...>) {
  (f(std::variant_alternative_t<I, SystemParameters>{}), ...);
}
template <class F> void for_each_system(F&& f) {
  for_each_system_impl(f, std::make_index_sequence<std::variant_size_v<SystemParameters>>{});
}

/// The scenario of a command that names none, and the base of a scenario file that names no
/// system: the first built-in scenario of the first registered system.
inline const std::string& default_scenario_name() {
  static const std::string name = builtin_names(std::variant_alternative_t<0, SystemParameters>{}).front();
  return name;
}

/// A system whose scenario part P declares orbit_period_of(const P&) flies an orbit.
template <class P, class = void> struct HasOrbit : std::false_type {};
template <class P>
struct HasOrbit<P, std::void_t<decltype(orbit_period_of(std::declval<const P&>()))>> : std::true_type {};

/// The period of the scenario's orbit, s, if its system has one (`--orbits N`).
inline std::optional<double> orbit_period_s(const SystemParameters& p) {
  return std::visit(
      [](const auto& part) -> std::optional<double> {
        if constexpr (HasOrbit<std::decay_t<decltype(part)>>::value) return orbit_period_of(part);
        else return std::nullopt;
      },
      p);
}

template <class P> const P& part_of(const SystemParameters& s, const std::string& scenario_name) {
  if (const P* p = std::get_if<P>(&s)) return *p;
  throw InputError("system", "scenario \"" + scenario_name + "\" is of system \"" + system_name(s) +
                                 "\", not \"" + system_name_of(P{}) + "\"");
}

}  // namespace rcac
