// Explicit instantiation of System A's reference closed loop in long double (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<long double> simulate<long double>(const Scenario&, const RunSettings<long double>&);
}  // namespace rcac::reference::sgcmg
