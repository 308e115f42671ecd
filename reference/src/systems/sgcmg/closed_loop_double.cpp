// Explicit instantiation of System A's reference closed loop in double (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<double> simulate<double>(const Scenario&, const RunSettings<double>&);
}  // namespace rcac::reference::sgcmg
