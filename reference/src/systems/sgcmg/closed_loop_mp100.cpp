// Explicit instantiation of System A's reference closed loop in mp100 (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<mp100> simulate<mp100>(const Scenario&, const RunSettings<mp100>&);
}  // namespace rcac::reference::sgcmg
