// A trace column named in parts, so that a system's trace_channels() can give both the column
// names (once per run) and the values (once per sample) without building a name per value.
#pragma once

#include <string>

namespace rcac::reference {

struct TraceColumn {
  const char* prefix;      ///< "R_B_", "omega_", "t_s", …
  int i = 0, j = 0;        ///< indices written after the prefix when > 0 (R_B_12: i = 1, j = 2)
  const char* suffix = "";  ///< unit, e.g. "_rad_s"
  bool is_step = false;    ///< the integer sample index k (written as an integer)

  std::string name() const {
    std::string n = prefix;
    if (i > 0) n += std::to_string(i);
    if (j > 0) n += std::to_string(j);
    return n + suffix;
  }
};

}  // namespace rcac::reference
