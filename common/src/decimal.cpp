#include "rcac/common/decimal.hpp"

#include <algorithm>
#include <cstdlib>

namespace rcac {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The grammar, once: scans s and, when out is given, keeps what parse_exact_decimal needs.
// exponent_too_long reports an exponent of more than 9 digits (it would overflow a long).
bool scan_decimal(const std::string& s, ExactDecimal* out, bool* exponent_too_long) {
  size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string mantissa;
  long fraction_digits = 0;
  bool any = false, point = false;
  for (; i < s.size(); ++i) {
    if (is_digit(s[i])) {
      mantissa += s[i];
      any = true;
      if (point) ++fraction_digits;
    } else if (s[i] == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (!any) return false;
  long exponent = 0;
  *exponent_too_long = false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    const size_t first = i;
    for (; i < s.size() && is_digit(s[i]); ++i) {
      if (i - first >= 9) *exponent_too_long = true;
      else exponent = exponent * 10 + (s[i] - '0');
    }
    if (i == first) return false;
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) return false;
  if (out) {
    const size_t nz = mantissa.find_first_not_of('0');
    out->negative = negative;
    out->digits = nz == std::string::npos ? "" : mantissa.substr(nz);
    out->exponent = exponent - fraction_digits;
  }
  return true;
}

// |a − b| of non-negative integers given as digit strings of equal length.
std::string subtract_magnitudes(const std::string& a, const std::string& b) {
  const bool a_larger = a >= b;  // equal length: lexicographic = numeric
  const std::string& x = a_larger ? a : b;
  const std::string& y = a_larger ? b : a;
  std::string out(x.size(), '0');
  int borrow = 0;
  for (size_t i = x.size(); i-- > 0;) {
    int d = (x[i] - '0') - (y[i] - '0') - borrow;
    borrow = d < 0;
    if (d < 0) d += 10;
    out[i] = static_cast<char>('0' + d);
  }
  return out;
}

std::string add_magnitudes(const std::string& a, const std::string& b) {
  std::string out(a.size() + 1, '0');
  int carry = 0;
  for (size_t i = a.size(); i-- > 0;) {
    const int d = (a[i] - '0') + (b[i] - '0') + carry;
    carry = d / 10;
    out[i + 1] = static_cast<char>('0' + d % 10);
  }
  out[0] = static_cast<char>('0' + carry);
  return out;
}

}  // namespace

bool is_decimal_literal(const std::string& s) {
  bool exponent_too_long = false;
  return scan_decimal(s, nullptr, &exponent_too_long);
}

std::string non_finite_text(bool is_nan, bool negative) {
  if (is_nan) return "nan";
  return negative ? "-inf" : "inf";
}

std::optional<ExactDecimal> parse_exact_decimal(const std::string& s) {
  ExactDecimal d;
  bool exponent_too_long = false;
  if (!scan_decimal(s, &d, &exponent_too_long) || exponent_too_long) return std::nullopt;
  return d;
}

std::optional<long double> exact_abs_difference(const ExactDecimal& a, const ExactDecimal& b) {
  if (a.digits.empty() && b.digits.empty()) return 0.0L;
  const long e = std::min(a.digits.empty() ? b.exponent : a.exponent, b.digits.empty() ? a.exponent : b.exponent);
  const long shift_a = a.digits.empty() ? 0 : a.exponent - e;
  const long shift_b = b.digits.empty() ? 0 : b.exponent - e;
  if (shift_a > 2000 || shift_b > 2000) return std::nullopt;
  std::string x = a.digits + std::string(static_cast<size_t>(shift_a), '0');
  std::string y = b.digits + std::string(static_cast<size_t>(shift_b), '0');
  const size_t n = std::max(x.size(), y.size());
  x.insert(0, n - x.size(), '0');
  y.insert(0, n - y.size(), '0');
  // Same sign: |X − Y|; opposite signs: X + Y. A zero's sign does not matter (both give the other).
  std::string r = a.negative == b.negative ? subtract_magnitudes(x, y) : add_magnitudes(x, y);
  const size_t nz = r.find_first_not_of('0');
  if (nz == std::string::npos) return 0.0L;
  r = r.substr(nz);
  // 40 significant digits are far more than long double holds; the rest only shifts the exponent.
  long exponent = e;
  if (r.size() > 40) {
    exponent += static_cast<long>(r.size() - 40);
    r.resize(40);
  }
  const std::string text = r + "e" + std::to_string(exponent);
  return std::strtold(text.c_str(), nullptr);
}

}  // namespace rcac
