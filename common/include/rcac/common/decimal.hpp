// Decimal numbers as the project writes and reads them: the one grammar of a decimal literal, the
// spelling of non-finite values, and exact decimal arithmetic for comparing traces whose values
// carry more digits (up to ~100) than long double resolves (~19).
#pragma once

#include <optional>
#include <string>

namespace rcac {

/// True for [+-]? (D+ [. D*] | . D+) ([eE] [+-]? D+)?: plain decimal, no hex, no nan/inf, no spaces.
bool is_decimal_literal(const std::string& s);

/// "nan", "inf" or "-inf": how traces (docs/TRACE_FORMAT.md) and JSON outputs (json.hpp) write a
/// value that is not finite.
std::string non_finite_text(bool is_nan, bool negative);

/// A decimal literal held exactly: value = ±digits · 10^exponent.
struct ExactDecimal {
  bool negative = false;
  std::string digits;  ///< without leading zeros; empty = zero
  long exponent = 0;
};

/// s read exactly; nullopt unless is_decimal_literal(s), or if its exponent has more than 9 digits
/// (such values are left to strtold).
std::optional<ExactDecimal> parse_exact_decimal(const std::string& s);

/// |a − b| formed exactly in decimal and rounded once to long double; nullopt if the exponents are
/// too far apart (> 2000) to align cheaply.
std::optional<long double> exact_abs_difference(const ExactDecimal& a, const ExactDecimal& b);

}  // namespace rcac
