// The fast path (double) behind the engines.
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

namespace rcac::engine::precision_units {
RunOutcome run_fast_double(const Scenario& s, const RunRequest& r) { return run_fast(s, r); }
nlohmann::json eval_fast_double(const nlohmann::json& rq, const Scenario& s) { return eval_fast(rq, s); }
}  // namespace rcac::engine::precision_units
