// System B's closed loop in the reference path, instantiated for long double (see system.hpp).
#include "rcac/reference/systems/magnetic/system.hpp"

namespace rcac::reference::magnetic {
template ReferenceRun<long double> simulate<long double>(const Scenario&, const long double&, const RunSettings&);
}  // namespace rcac::reference::magnetic
