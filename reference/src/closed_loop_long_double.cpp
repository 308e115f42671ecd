// Explicit instantiation of the reference closed loop in long double.
#include "rcac/reference/closed_loop.hpp"

namespace rcac::reference {
template RunResult<long double> simulate<long double>(const Scenario&, const RunSettings<long double>&);
}  // namespace rcac::reference
