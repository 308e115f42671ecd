// The shortest decimal that reads back to the same double (std::to_chars: deterministic,
// locale-free); non-finite values spelled as in traces. For tables and figure data, where a value
// must round-trip but need not carry max_digits10 digits (numeric_io.hpp's to_decimal does that).
#pragma once

#include "rcac/common/decimal.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace rcac::engine {

inline std::string shortest_decimal(double x) {
  if (!std::isfinite(x)) return non_finite_text(std::isnan(x), x < 0);
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace rcac::engine
