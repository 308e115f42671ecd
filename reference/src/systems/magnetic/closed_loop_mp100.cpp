// System B's closed loop in the reference path, instantiated for mp100 (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template RunResult<mp100> simulate<mp100>(const Scenario&, const mp100&, const LoopSettings&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_MAGNETIC_RCAC_TEMPLATES(, mp100)
}  // namespace rcac::reference::magnetic
