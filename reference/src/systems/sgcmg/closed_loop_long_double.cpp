// Explicit instantiation of System A's reference closed loop in long double (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<long double> simulate<long double>(const Scenario&, const RunSettings<long double>&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_SGCMG_PLANT_TEMPLATES(, long double)
RCAC_REFERENCE_SGCMG_RCAC_TEMPLATES(, long double)
RCAC_REFERENCE_SGCMG_SYSTEM_TEMPLATES(, long double)
}  // namespace rcac::reference::sgcmg
namespace rcac::reference {
RCAC_REFERENCE_RLS_TEMPLATES(, long double)
}  // namespace rcac::reference
