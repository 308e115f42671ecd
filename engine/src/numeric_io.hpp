// Reading and writing numbers in the working precision (internal to rcac_engine).
//
// Output: max_digits10 significant digits, enough to read back the same value in that precision;
// non-finite values as nan, inf, -inf (TRACE_FORMAT.md). Input: JSON numbers (IEEE doubles, converted
// exactly) or decimal strings, which are parsed directly in the working precision so a 50-digit input
// keeps its 50 digits.
#pragma once

#include "rcac/common/decimal.hpp"
#include "rcac/common/json.hpp"
#include "rcac/scenario/scenario.hpp"
#include "rcac/reference/decimal.hpp"
#include "rcac/reference/scalar.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

namespace rcac::engine {

template <class T> bool is_finite(const T& x) {
  using boost::multiprecision::isfinite;
  using std::isfinite;
  return isfinite(x);
}

/// Decimal text with max_digits10 significant digits.
template <class T> std::string to_decimal(const T& x) {
  using boost::multiprecision::isnan;
  using std::isnan;
  if (!is_finite(x)) return non_finite_text(isnan(x), x < T(0));
  if constexpr (std::is_floating_point_v<T>) {
    // As printf's %.{max_digits10}g (and as a stream with that precision), without a stream per value.
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, std::numeric_limits<T>::max_digits10);
    return std::string(buf, r.ptr);
  }
  // Boost.Multiprecision: str(significant digits, general format), correctly rounded; reads back
  // to the same value (checked by tests/cli/eval.sh at 50 digits).
  else return x.str(std::numeric_limits<T>::max_digits10, std::ios_base::fmtflags(0));
}

/// The one decimal grammar (rcac/common/decimal.hpp), also as engine::is_decimal_literal.
using rcac::is_decimal_literal;

/// A decimal string in the working precision; InputError(field, …) unless it is a finite decimal.
template <class T> T parse_decimal(const std::string& s, const std::string& field) {
  if (!is_decimal_literal(s))
    throw InputError(field, "expected a finite decimal number, got \"" + s.substr(0, 60) + "\"");
  T x;
  try {
    x = reference::from_decimal<T>(s);  // the one text → T conversion of the reference path
  } catch (const std::exception&) {
    throw InputError(field, "expected a finite decimal number, got \"" + s.substr(0, 60) + "\"");
  }
  if (!is_finite(x)) throw InputError(field, "is not finite in " + precision_name<T>() + " (overflow): " + s.substr(0, 60));
  return x;
}

/// The name of a value for an error: a string, or a callable that returns one (so that the names
/// of a vector's elements, "u[2]", are built only for an error, not for every element read).
template <class Field> std::string field_name(const Field& field) {
  if constexpr (std::is_invocable_v<const Field&>) return field();
  else return std::string(field);
}

/// A JSON number (exact double) or a decimal string; `field` (field_name) names it in an error.
template <class T, class Field> T parse_number(const nlohmann::json& j, const Field& field) {
  if (j.is_string()) return parse_decimal<T>(j.get_ref<const std::string&>(), field_name(field));
  if (!j.is_number())
    throw InputError(field_name(field), "expected a number or a decimal string, got " + std::string(j.type_name()));
  if (j.is_number_integer() && !j.is_number_unsigned()) {
    const auto v = j.get<long long>();
    if (static_cast<long long>(static_cast<double>(v)) != v)
      throw InputError(field_name(field), "integer " + std::to_string(v) + " is not exactly a double; give it as a decimal string");
  }
  if (j.is_number_unsigned()) {
    const auto v = j.get<unsigned long long>();
    if (static_cast<unsigned long long>(static_cast<double>(v)) != v)
      throw InputError(field_name(field), "integer " + std::to_string(v) + " is not exactly a double; give it as a decimal string");
  }
  const double d = j.get<double>();
  if (!std::isfinite(d)) throw InputError(field_name(field), "expected a finite number");
  return T(d);
}

template <class T> VecX<T> parse_vector(const nlohmann::json& j, const std::string& field, Eigen::Index n) {
  if (!j.is_array())
    throw InputError(field, "expected an array of " + std::to_string(n) + " numbers, got " + std::string(j.type_name()));
  if (static_cast<Eigen::Index>(j.size()) != n)
    throw InputError(field, "expected " + std::to_string(n) + " numbers, got " + std::to_string(j.size()));
  VecX<T> v(n);
  for (Eigen::Index i = 0; i < n; ++i)
    v(i) = parse_number<T>(j[static_cast<size_t>(i)], [&] { return field + "[" + std::to_string(i) + "]"; });
  return v;
}

/// A matrix as a list of rows.
template <class T>
MatX<T> parse_matrix(const nlohmann::json& j, const std::string& field, Eigen::Index rows, Eigen::Index cols) {
  auto shape = [&] { return std::to_string(rows) + "x" + std::to_string(cols); };
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows)
    throw InputError(field, "expected a " + shape() + " matrix as " + std::to_string(rows) + " rows of " +
                                std::to_string(cols) + " numbers, got " +
                                (j.is_array() ? std::to_string(j.size()) + " rows" : std::string(j.type_name())));
  MatX<T> m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    auto row_name = [&] { return field + "[" + std::to_string(r) + "]"; };
    const nlohmann::json& row = j[static_cast<size_t>(r)];
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
      throw InputError(row_name(), "expected a row of " + std::to_string(cols) + " numbers (" + shape() + " matrix), got " +
                                       (row.is_array() ? std::to_string(row.size()) + " entries" : std::string(row.type_name())));
    for (Eigen::Index c = 0; c < cols; ++c)
      m(r, c) = parse_number<T>(row[static_cast<size_t>(c)], [&] { return row_name() + "[" + std::to_string(c) + "]"; });
  }
  return m;
}

/// double → JSON number (shortest round trip); interval → ["lo", "hi"]; other precisions → decimal
/// string. Non-finite →
/// the strings "nan", "inf", "-inf", the JSON output policy of rcac/common/json.hpp.
template <class T> nlohmann::json number_json(const T& x) {
  if constexpr (std::is_same_v<T, double>) return rcac::json_number(x);
  else if constexpr (is_interval_v<T>) {
    const auto [lo, hi] = IntervalTraits<T>::endpoints_text(x);  // an enclosure: ["lo", "hi"], rounded outward
    return nlohmann::json::array({lo, hi});
  } else return to_decimal(x);
}

template <class D> nlohmann::json vector_json(const Eigen::MatrixBase<D>& v) {
  nlohmann::json a = rcac::json_array(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.get_ref<nlohmann::json::array_t&>().push_back(number_json(v(i)));
  return a;
}

/// A matrix as a list of rows of number_json (rcac::matrix_json with this precision's numbers).
template <class D> nlohmann::json matrix_json(const Eigen::MatrixBase<D>& m) {
  return rcac::matrix_json(m, [](const auto& x) { return number_json(x); });
}

/// The keys a request may have; anything else is InputError(key, "unknown key ...").
void check_request_keys(const nlohmann::json& request, const std::vector<std::string>& allowed,
                        const std::string& component);
/// request[key], or InputError(prefix + key, "missing").
const nlohmann::json& require_key(const nlohmann::json& request, const std::string& key, const std::string& component,
                                  const std::string& prefix = "");
/// A non-negative integer (JSON integer or integral number).
int parse_step_index(const nlohmann::json& j, const std::string& field);

}  // namespace rcac::engine
