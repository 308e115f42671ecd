// System B's closed loop in the reference path, instantiated for double (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template RunResult<double> simulate<double>(const Scenario&, const double&, const LoopSettings&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_MAGNETIC_RCAC_TEMPLATES(, double)
}  // namespace rcac::reference::magnetic
