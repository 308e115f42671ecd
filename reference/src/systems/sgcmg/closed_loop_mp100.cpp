// Explicit instantiation of System A's reference closed loop in mp100 (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<mp100> simulate<mp100>(const Scenario&, const RunSettings<mp100>&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_SGCMG_PLANT_TEMPLATES(, mp100)
RCAC_REFERENCE_SGCMG_RCAC_TEMPLATES(, mp100)
RCAC_REFERENCE_SGCMG_SYSTEM_TEMPLATES(, mp100)
}  // namespace rcac::reference::sgcmg
namespace rcac::reference {
RCAC_REFERENCE_RLS_TEMPLATES(, mp100)
}  // namespace rcac::reference
