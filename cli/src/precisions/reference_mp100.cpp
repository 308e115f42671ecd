// The reference closed loop in mp100 (100 digits), used by `rcac golden generate
// --certify-precision mp100` to certify the digits of an mp50 golden trace and by `rcac run
// --precision mp100`. One translation unit, compiled once: it takes several minutes.
#include "../systems/registry.hpp"
#include "precision_units.hpp"

namespace rcac::reference::sgcmg {
template RunResult<mp100> simulate<mp100>(const Scenario&, const RunSettings<mp100>&);
}  // namespace rcac::reference::sgcmg

namespace rcac::cli::precision_units {
RunOutcome run_reference_mp100(const Scenario& s, const RunRequest& r) { return run_reference<mp100>(s, r); }
}  // namespace rcac::cli::precision_units
