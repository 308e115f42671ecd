// The scenario-file schema machinery: one table of fields per scenario part, from which the reader,
// the writer and the documented key list (docs/SCENARIO_FORMAT.md, checked by a test) all come.
//
// Reading is strict: anything unknown, mistyped, non-finite or out of range is an InputError naming
// the dotted path of the offending key (e.g. "wheels[2].alpha_kgm2").
#pragma once

#include "rcac/common/errors.hpp"
#include "rcac/common/json.hpp"  // first_unknown_key
#include "rcac/scenario/inputs.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

namespace rcac::schema {

using json = nlohmann::json;

/// One key of a scenario part P.
template <class P> struct Field {
  std::string key;
  std::function<void(const json& value, const std::string& path, P& part)> read;
  std::function<json(const P& part)> write;
};

std::string member_path(const std::string& path, const std::string& key);
std::string index_path(const std::string& path, size_t i);
[[noreturn]] void fail(const std::string& path, const std::string& reason);

// ---- checks of values already read (validate()); each names `field` in its error ----
inline void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) fail(field, reason);
}
/// A rotation input: finite angle, finite non-zero axis.
void check_axis_angle(const AxisAngle& r, const std::string& field);
/// A rigid body's inertia (kg·m²): finite, symmetric, positive definite, and its principal moments
/// satisfy the triangle inequality.
void check_inertia(const Eigen::Matrix3d& J, const std::string& field);

// ---- typed readers; each names `path` in its error ----
double number(const json& v, const std::string& path);
Eigen::Vector3d vec3(const json& v, const std::string& path);
Eigen::Matrix3d mat3(const json& v, const std::string& path);
std::vector<double> number_list(const json& v, const std::string& path);
int int_value(const json& v, const std::string& path);
std::uint64_t uint64_value(const json& v, const std::string& path);
bool bool_value(const json& v, const std::string& path);
std::string string_value(const json& v, const std::string& path);
/// A matrix of any shape (rows of equal length); `what` is the error's reason.
Eigen::MatrixXd matrix(const json& v, const std::string& path,
                       const std::string& what = "expected a matrix: an array of rows, each an array of numbers, all the same length");
void read_axis_angle(const json& v, const std::string& path, AxisAngle& r);
void read_segment(const json& v, const std::string& path, RateSegment& seg);

// ---- writers (doubles in shortest round-trip form, so reading back reproduces them bit for bit) ----
json vec_json(const Eigen::Vector3d& v);
json matrix_json(const Eigen::MatrixXd& m);
json axis_angle_json(const AxisAngle& r);
json segment_json(const RateSegment& seg);

/// An enumeration given by its name (to_string of each value).
template <class E> E enum_value(const json& v, const std::string& path, std::initializer_list<E> values) {
  std::string allowed;
  for (E e : values) allowed += (allowed.empty() ? "" : ", ") + to_string(e);
  if (v.is_string())
    for (E e : values)
      if (v.get<std::string>() == to_string(e)) return e;
  fail(path, "expected one of: " + allowed);
}

/// An array of objects replaces the base's list; element i starts from the base's element i (if
/// any) so that a file may give only the keys it changes.
template <class T, class Read>
std::vector<T> read_list(const json& v, const std::string& path, const std::vector<T>& base, Read read) {
  if (!v.is_array()) fail(path, "expected an array of objects");
  std::vector<T> out;
  for (size_t i = 0; i < v.size(); ++i) {
    T item = i < base.size() ? base[i] : T{};
    read(v[i], index_path(path, i), item);
    out.push_back(item);
  }
  return out;
}

/// "unknown key" with the nearest known key named (most unknown keys are typos).
[[noreturn]] void unknown_key(const std::string& key_path, const std::string& key, const std::vector<std::string>& known);

/// The keys of a table, in its order (the known keys of an object; the documentation test).
template <class P> std::vector<std::string> keys(const std::vector<Field<P>>& fields) {
  std::vector<std::string> k;
  for (const Field<P>& f : fields) k.push_back(f.key);
  return k;
}

/// The field of a table with this key (the key known).
template <class P> const Field<P>& field_of(const std::vector<Field<P>>& fields, const std::string& key) {
  return *std::find_if(fields.begin(), fields.end(), [&](const Field<P>& f) { return f.key == key; });
}

/// Applies every key of object j with the matching field; a key without one is an error.
template <class P> void read_object(const json& j, const std::string& path, const std::vector<Field<P>>& fields, P& part) {
  if (!j.is_object()) fail(path.empty() ? "scenario" : path, "expected a JSON object");
  const std::vector<std::string> known = keys(fields);
  if (const auto key = first_unknown_key(j, known)) unknown_key(member_path(path, *key), *key, known);
  for (auto it = j.begin(); it != j.end(); ++it) field_of(fields, it.key()).read(it.value(), member_path(path, it.key()), part);
}

/// Every field of part, in the table's order.
template <class P> json write_object(const std::vector<Field<P>>& fields, const P& part) {
  json j = json::object();
  for (const Field<P>& f : fields) j[f.key] = f.write(part);
  return j;
}

}  // namespace rcac::schema
