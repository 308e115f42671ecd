// JSON in and out: the one strict reader of JSON text (scenario files, --set values, eval
// requests) and the one policy for numbers that are not finite in JSON output.
//
// Output policy (docs/CLI.md, "JSON output"): a finite double is a JSON number; a value that was
// computed but is not finite is the string "nan", "inf" or "-inf" (JSON has no such numbers, and
// the strings are spelled as in traces); null means only that a value is absent (a settling time
// that never happened, a min singular value of a plant without CMGs, no such row).
#pragma once

#include "rcac/common/errors.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rcac {

/// Text that is not JSON at all. An InputError (field as given to parse_json_strict, reason
/// "invalid JSON at byte N: ..."), distinct so that a caller can fall back (--set takes such text
/// as a bare string).
class JsonSyntaxError : public InputError {
 public:
  JsonSyntaxError(std::string field, std::string reason, std::size_t byte)
      : InputError(std::move(field), std::move(reason)), byte_(byte) {}
  std::size_t byte() const { return byte_; }  ///< offset of the error in the text

 private:
  std::size_t byte_;
};

/// Parses text strictly. Plain readers silently keep the last of duplicate keys and fail on a
/// number that overflows a double without saying where; here both are InputErrors naming the
/// dotted path of the value ("wheels[1].mass_kg", "u[1]"): reason "duplicate key", or "expected a
/// finite number (number overflow ...)". An overflow outside any object or array is named
/// field_if_unknown. Malformed text is a JsonSyntaxError(field_if_unknown, ...).
nlohmann::json parse_json_strict(const std::string& text, const std::string& field_if_unknown);

/// The first key of the object j, in j's order, that is in neither allowed nor also_allowed: the
/// one test behind every "unknown key" error (scenario files, --set, eval requests); each caller
/// words its own message.
inline std::optional<std::string> first_unknown_key(const nlohmann::json& j, const std::vector<std::string>& allowed,
                                                    const std::vector<std::string>& also_allowed = {}) {
  auto in = [](const std::vector<std::string>& keys, const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!in(also_allowed, it.key()) && !in(allowed, it.key())) return it.key();
  return std::nullopt;
}

/// x as a JSON number if finite, else "nan", "inf" or "-inf" (the output policy above).
nlohmann::json json_number(double x);

/// An empty JSON array with room for n elements (an eval response is thousands of small arrays a second).
inline nlohmann::json json_array(Eigen::Index n) {
  nlohmann::json a = nlohmann::json::array();
  a.get_ref<nlohmann::json::array_t&>().reserve(static_cast<std::size_t>(n));
  return a;
}

/// A matrix as a list of rows, each element written by element (a functor of one scalar).
template <class D, class F> nlohmann::json matrix_json(const Eigen::MatrixBase<D>& m, F&& element) {
  nlohmann::json rows = json_array(m.rows());
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = json_array(m.cols());
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.get_ref<nlohmann::json::array_t&>().push_back(element(m(r, c)));
    rows.get_ref<nlohmann::json::array_t&>().push_back(std::move(row));
  }
  return rows;
}

/// A double matrix, each element as json_number.
template <class D> nlohmann::json matrix_json(const Eigen::MatrixBase<D>& m) {
  return matrix_json(m, [](double x) { return json_number(x); });
}

}  // namespace rcac
