// Explicit instantiation of the reference closed loop in mp50.
#include "rcac/reference/closed_loop.hpp"

namespace rcac::reference {
template RunResult<mp50> simulate<mp50>(const Scenario&, const RunSettings<mp50>&);
}  // namespace rcac::reference
