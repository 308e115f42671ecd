// Every mp50 template the CLI needs, in one translation unit: multiprecision Eigen code takes minutes
// to compile. simulate<mp50> itself is instantiated once in reference/src (extern template).
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

namespace rcac::engine::precision_units {
RunOutcome run_reference_mp50(const Scenario& s, const RunRequest& r) { return run_reference<mp50>(s, r); }
nlohmann::json eval_reference_mp50(const nlohmann::json& rq, const Scenario& s) { return eval_reference<mp50>(rq, s); }
}  // namespace rcac::engine::precision_units
