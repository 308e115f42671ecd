// Every long double template the CLI needs, in one translation unit. simulate<long double> itself is
// instantiated once in reference/src (extern template).
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

namespace rcac::engine::precision_units {
RunOutcome run_reference_long_double(const Scenario& s, const RunRequest& r) { return run_reference<long double>(s, r); }
nlohmann::json eval_reference_long_double(const nlohmann::json& rq, const Scenario& s) {
  return eval_reference<long double>(rq, s);
}
}  // namespace rcac::engine::precision_units
