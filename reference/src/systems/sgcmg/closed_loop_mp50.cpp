// Explicit instantiation of System A's reference closed loop in mp50 (one translation unit per
// precision: the multiprecision instantiations take minutes to compile).
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac::reference::sgcmg {
template RunResult<mp50> simulate<mp50>(const Scenario&, const RunSettings<mp50>&);
}  // namespace rcac::reference::sgcmg
