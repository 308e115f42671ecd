// System B's closed loop in the reference path, instantiated for mp50 (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template ReferenceRun<mp50> simulate<mp50>(const Scenario&, const mp50&, const RunSettings&);
}  // namespace rcac::reference::magnetic
