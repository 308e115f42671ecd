// The contract between the engine and a system: what a system's engine unit
// (engine/src/systems/<system>/unit.hpp) declares, so that the engine's dispatch names no system.
//
// A system is registered once, as an alternative of rcac::SystemParameters (rcac/scenario/systems.hpp).
// Its unit is the specialization Unit<P> for its scenario part P, found by folder: the build lists
// every engine/src/systems/*/unit.hpp (engine/CMakeLists.txt) in the generated headers
// system_units.hpp (the light declarations) and system_unit_impls.hpp (each unit_impl.hpp, the
// templates; included only by the one translation unit per precision). A registered system without a
// unit fails to compile (Unit<P> is incomplete); a unit whose P is not registered fails its
// static_assert(is_registered_system<P>).
//
// Unit<P> has, as static members:
//   label, example_scenario       "System A", and a built-in scenario of the system, for messages
//   description                   what the system is, in one line of `rcac --help`
//   summary_help                  what its own figures of the run summary are, with their units (`rcac run --help`)
//   components()                  its `rcac eval` components (Component below)
//   sweeps()                      its `rcac sweep` grids (Sweep below; may be empty)
//   trace_columns(p)              the columns of its trace.csv (docs/TRACE_FORMAT.md)
//   run_reference<T>(sc, rq)      one closed-loop run in the reference path at precision T (unit_impl.hpp)
//   run_fast(sc, rq)              the same in the fast path (double)
//   eval_reference<T>(c, rq, sc)  component c of `rcac eval` in the reference path at T (unit_impl.hpp)
//   eval_fast(c, rq, sc)          the same in the fast path
//   summary_lines(sc, summary)    its lines of the run summary's text, after "final error" (summary_line)
//   summary_report(summary)       its block of text at the end of the run summary (may be empty)
#pragma once

#include "rcac/engine/engine.hpp"
#include "rcac/scenario/systems.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace rcac::engine {

/// One `rcac eval` component.
struct Component {
  std::string name;
  /// true: the request's scenario must be of the component's system (say which otherwise); false:
  /// the component reads everything from the request (e.g. igrf).
  bool needs_scenario = true;
  std::string help;  ///< its lines of `rcac eval --help`: the request, then "     -> " and the response
};

/// One grid point of a sweep: the values that define it (table columns) and the --set overrides that make it.
struct GridPoint {
  std::vector<std::pair<std::string, std::string>> params;  ///< column name → value text
  std::vector<std::string> sets;
};

/// A sweep's grid at one step.
struct SweepDefinition {
  std::string name, base_scenario, step_meaning;
  double step = 0;
  std::vector<std::string> param_columns;
  std::vector<GridPoint> points;
  /// The system's own metric columns: run-summary keys after the generic settling_time_s and
  /// final_error_deg. The first is watched: the summary names the point of its smallest value.
  std::vector<std::string> own_metrics;
  std::string watched_label, watched_unit;  ///< how the report prints the watched metric
  /// > 0: the summary lists the runs whose watched metric is below it (with the second own metric
  /// as their time_s).
  double report_below = 0;
};

/// The largest grid a sweep defines (a larger one needs its own grid file).
inline constexpr long kMaxSweepPoints = 1000000;

/// One `rcac sweep NAME` of a system: its default step and its grid at a step (InputError("step") if
/// the step is not finite and > 0, or gives more than kMaxSweepPoints points).
struct Sweep {
  std::string name;
  double default_step = 1;
  SweepDefinition (*define)(double step) = nullptr;
  std::string help;       ///< its line of `rcac sweep --help`: the grid
  std::string step_unit;  ///< of the step: "deg", "kg m^2"
};

template <class P> struct Unit;  // specialized in engine/src/systems/<system>/unit.hpp

template <class P, class V> struct is_alternative_of;
template <class P, class... S>
struct is_alternative_of<P, std::variant<S...>> : std::bool_constant<(std::is_same_v<P, S> || ...)> {};
/// P is the scenario part of a registered system.
template <class P> inline constexpr bool is_registered_system = is_alternative_of<P, SystemParameters>::value;

/// A registered system as a value: f(SystemTag<P>{}) calls can name Unit<P>.
template <class P> struct SystemTag {
  using type = P;
};
/// The number of registered systems.
inline constexpr std::size_t kSystemCount = std::variant_size_v<SystemParameters>;

/// f(SystemTag<P>{}, index) for every registered system, in registration order.
template <class F, std::size_t... I> void for_each_system_tag_impl(F& f, std::index_sequence<I...>) {
  (f(SystemTag<std::variant_alternative_t<I, SystemParameters>>{}, I), ...);
}
template <class F> void for_each_system_tag(F&& f) { for_each_system_tag_impl(f, std::make_index_sequence<kSystemCount>{}); }

/// f(SystemTag<P>{}) for the registered system with this index (< kSystemCount).
template <class F, std::size_t... I> auto with_system_impl(std::size_t index, F& f, std::index_sequence<I...>) {
  using R = decltype(f(SystemTag<std::variant_alternative_t<0, SystemParameters>>{}));
  R r{};
  ((index == I ? (r = f(SystemTag<std::variant_alternative_t<I, SystemParameters>>{}), true) : false) || ...);
  return r;
}
template <class F> auto with_system(std::size_t index, F&& f) {
  return with_system_impl(index, f, std::make_index_sequence<kSystemCount>{});
}

/// The component of an `rcac eval` request (its "component" key), with the system that serves it,
/// checked against the request's scenario: InputError("component") for a missing or unknown
/// component, InputError("scenario") for one that needs a scenario of another system.
struct ComponentOfRequest {
  std::string name;
  std::size_t system = 0;  ///< index in SystemParameters
};
ComponentOfRequest component_of_request(const nlohmann::json& request, const Scenario& sc);
/// The request's "component", a string (InputError("component") naming every component otherwise).
std::string component_name_of(const nlohmann::json& request);

/// The sweep of that name, of whichever system (InputError("sweep") listing them otherwise).
const Sweep& find_sweep(const std::string& name);

}  // namespace rcac::engine
