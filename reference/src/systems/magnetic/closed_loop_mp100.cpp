// System B's closed loop in the reference path, instantiated for mp100 (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template ReferenceRun<mp100> simulate<mp100>(const Scenario&, const mp100&, const RunSettings&);
}  // namespace rcac::reference::magnetic
