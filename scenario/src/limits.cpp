#include "limits.hpp"

#include "rcac/common/bytes_text.hpp"

#include <cstdio>

namespace rcac::scenario_limits {

std::string n_c_refusal(int n_c, int max, int l_u, int l_z, int blocks, int p_scale) {
  const std::string range = "must be an integer in [1, " + std::to_string(max) + "], got " + std::to_string(n_c);
  if (n_c < 1) return range;
  const double phi = static_cast<double>(n_c) * (l_u + l_z);
  const double p = phi * p_scale;
  char buf[256];
  std::snprintf(buf, sizeof buf, ": dim phi would be %.4g and P %s%.4g x %.4g, which takes ", phi,
                blocks > 1 ? (std::to_string(blocks) + " blocks of ").c_str() : "", p, p);
  return range + buf + bytes_text(static_cast<double>(blocks) * p * p * 8) + " in double";
}

}  // namespace rcac::scenario_limits
