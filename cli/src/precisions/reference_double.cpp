// The reference path in double. reference/src instantiates only long double and mp50; double is
// useful to reproduce the A-1 finding (literal covariance update in double) with the reference code
// itself, and it compiles quickly, so the CLI instantiates it here.
#include "../systems/registry.hpp"
#include "precision_units.hpp"

namespace rcac::reference::sgcmg {
template RunResult<double> simulate<double>(const Scenario&, const RunSettings<double>&);
}  // namespace rcac::reference::sgcmg

namespace rcac::cli::precision_units {
RunOutcome run_reference_double(const Scenario& s, const RunRequest& r) { return run_reference<double>(s, r); }
nlohmann::json eval_reference_double(const nlohmann::json& rq, const Scenario& s) { return eval_reference<double>(rq, s); }
}  // namespace rcac::cli::precision_units
