// System B's closed loop in the reference path, instantiated for double (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template ReferenceRun<double> simulate<double>(const Scenario&, const double&, const RunSettings&);
}  // namespace rcac::reference::magnetic
