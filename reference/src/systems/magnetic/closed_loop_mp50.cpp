// System B's closed loop in the reference path, instantiated for mp50 (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template RunResult<mp50> simulate<mp50>(const Scenario&, const mp50&, const LoopSettings&);
// The heavy pieces that other translation units declare extern (rcac/reference/instantiation.hpp).
RCAC_REFERENCE_MAGNETIC_RCAC_TEMPLATES(, mp50)
}  // namespace rcac::reference::magnetic
