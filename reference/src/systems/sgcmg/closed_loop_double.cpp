// Explicit instantiation of System A's reference closed loop in double (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<double> simulate<double>(const Scenario&, const RunSettings<double>&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_SGCMG_PLANT_TEMPLATES(, double)
RCAC_REFERENCE_SGCMG_RCAC_TEMPLATES(, double)
RCAC_REFERENCE_SGCMG_SYSTEM_TEMPLATES(, double)
}  // namespace rcac::reference::sgcmg
namespace rcac::reference {
RCAC_REFERENCE_RLS_TEMPLATES(, double)
}  // namespace rcac::reference
