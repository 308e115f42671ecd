// A byte count for a human, for messages that say what an input would need.
#pragma once

#include <string>

namespace rcac {

/// "1.55e+16 bytes (15.5 PB)"; below 1000, "512 bytes".
std::string bytes_text(double bytes);

}  // namespace rcac
