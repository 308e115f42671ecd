// The reference closed loop in mp100 (100 digits), used by `rcac golden generate
// --certify-precision mp100` to certify the digits of an mp50 golden trace and by `rcac run
// --precision mp100` and `rcac eval --precision mp100` (the point values the interval enclosures are
// tested against). The closed loops themselves are instantiated in reference/src (extern template).
#include "../systems/dispatch.hpp"
#include "precision_units.hpp"

namespace rcac::engine::precision_units {
RunOutcome run_reference_mp100(const Scenario& s, const RunRequest& r) { return run_reference<mp100>(s, r); }
nlohmann::json eval_reference_mp100(const nlohmann::json& rq, const Scenario& s) { return eval_reference<mp100>(rq, s); }
}  // namespace rcac::engine::precision_units
