#include "rcac/common/bytes_text.hpp"

#include <cstdio>

namespace rcac {

std::string bytes_text(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  double v = bytes;
  int u = 0;
  while (v >= 1000 && u < 6) v /= 1000, ++u;
  char buf[64];
  if (u == 0) std::snprintf(buf, sizeof buf, "%.0f bytes", bytes);
  else std::snprintf(buf, sizeof buf, "%.3g bytes (%.3g %s)", bytes, v, units[u]);
  return buf;
}

}  // namespace rcac
