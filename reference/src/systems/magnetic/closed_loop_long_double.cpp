// System B's closed loop in the reference path, instantiated for long double (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template RunResult<long double> simulate<long double>(const Scenario&, const long double&, const LoopSettings&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_MAGNETIC_RCAC_TEMPLATES(, long double)
}  // namespace rcac::reference::magnetic
