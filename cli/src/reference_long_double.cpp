// The reference path of the CLI in long double (simulate<long double> is instantiated in
// reference/src; this file instantiates only the CLI's own templates).
#include "reference_engine.hpp"

namespace rcac::cli {
RunOutcome run_reference_long_double(const Scenario& s, const RunRequest& r) { return run_reference<long double>(s, r); }
nlohmann::json eval_reference_long_double(const nlohmann::json& rq, const Scenario& s) {
  return eval_reference<long double>(rq, s);
}
}  // namespace rcac::cli
