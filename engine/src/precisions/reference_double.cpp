// Every double template of the reference path the CLI needs, in one translation unit. Double is
// useful to reproduce the A-1 finding (literal covariance update in double) with the reference code
// itself; the closed loops themselves are instantiated in reference/src (extern template).
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

namespace rcac::engine::precision_units {
RunOutcome run_reference_double(const Scenario& s, const RunRequest& r) { return run_reference<double>(s, r); }
nlohmann::json eval_reference_double(const nlohmann::json& rq, const Scenario& s) { return eval_reference<double>(rq, s); }
}  // namespace rcac::engine::precision_units
