// The engine's dispatch to the systems' units (system_unit.hpp), in the reference path at any
// precision T and in the fast path. It names no system: it visits the scenario's system, or, for
// `rcac eval`, the system that serves the request's component (component_of_request, registry.cpp).
// Included only by the one translation unit per precision (engine/src/precisions/*.cpp), with every
// unit's templates (the generated system_unit_impls.hpp).
#pragma once

#include "system_unit.hpp"
#include "system_unit_impls.hpp"

#include <type_traits>
#include <variant>

namespace rcac::engine {

template <class T> RunOutcome run_reference(const Scenario& sc, const RunRequest& rq) {
  return std::visit([&](const auto& part) { return Unit<std::decay_t<decltype(part)>>::template run_reference<T>(sc, rq); },
                    sc.system);
}
inline RunOutcome run_fast(const Scenario& sc, const RunRequest& rq) {
  return std::visit([&](const auto& part) { return Unit<std::decay_t<decltype(part)>>::run_fast(sc, rq); }, sc.system);
}

template <class T> nlohmann::json eval_reference(const nlohmann::json& rq, const Scenario& sc) {
  const ComponentOfRequest c = component_of_request(rq, sc);
  return with_system(c.system, [&](auto system) {
    return Unit<typename decltype(system)::type>::template eval_reference<T>(c.name, rq, sc);
  });
}
inline nlohmann::json eval_fast(const nlohmann::json& rq, const Scenario& sc) {
  const ComponentOfRequest c = component_of_request(rq, sc);
  return with_system(c.system, [&](auto system) { return Unit<typename decltype(system)::type>::eval_fast(c.name, rq, sc); });
}

}  // namespace rcac::engine
