// The reference path in double. reference/src instantiates only long double and mp50; double is
// useful to reproduce the A-1 finding (literal covariance update in double diverges) with the
// reference code itself, and it compiles quickly, so the CLI instantiates it here.
#include "reference_engine.hpp"

namespace rcac::reference {
template RunResult<double> simulate<double>(const Scenario&, const RunSettings<double>&);
}  // namespace rcac::reference

namespace rcac::cli {
RunOutcome run_reference_double(const Scenario& s, const RunRequest& r) { return run_reference<double>(s, r); }
nlohmann::json eval_reference_double(const nlohmann::json& rq, const Scenario& s) { return eval_reference<double>(rq, s); }
}  // namespace rcac::cli
