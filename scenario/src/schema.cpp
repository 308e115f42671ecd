#include "rcac/scenario/schema.hpp"

#include "rcac/common/json.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace rcac::schema {

std::string member_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index_path(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

void fail(const std::string& path, const std::string& reason) { throw InputError(path, reason); }

void check_axis_angle(const AxisAngle& r, const std::string& field) {
  require(std::isfinite(r.angle_deg), field + ".angle_deg", "must be finite");
  require(r.axis.allFinite(), field + ".axis", "must be finite");
  require(r.axis.norm() > 0, field + ".axis", "must be non-zero");
}

void check_inertia(const Eigen::Matrix3d& J, const std::string& field) {
  require(J.allFinite(), field, "must be finite");
  const double scale = J.cwiseAbs().maxCoeff();
  require(scale > 0, field, "is zero");
  require((J - J.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale, field, "is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J);
  const Eigen::Vector3d lam = es.eigenvalues();  // ascending
  require(lam(0) > 0, field, "is not positive definite");
  require(lam(0) + lam(1) >= lam(2) * (1 - 1e-12), field,
          "is not a physical inertia (principal moments violate the triangle inequality)");
}

namespace {
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t k = 0; k <= b.size(); ++k) row[k] = k;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t k = 1; k <= b.size(); ++k) {
      const size_t up = row[k];
      row[k] = std::min({row[k] + 1, row[k - 1] + 1, diag + (a[i - 1] == b[k - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// An integer given as a JSON integer, or as a float with an integral value (e.g. 2.0).
long double integral_value(const json& v, const std::string& path, const std::string& range) {
  if (v.is_number_unsigned()) return static_cast<long double>(v.get<std::uint64_t>());
  if (v.is_number_integer()) return static_cast<long double>(v.get<std::int64_t>());
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (std::isfinite(x) && x == std::floor(x)) return x;
  }
  fail(path, "expected an integer in " + range);
}
}  // namespace

void unknown_key(const std::string& key_path, const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  size_t best_distance = SIZE_MAX;
  for (const std::string& k : known) {
    const size_t d = edit_distance(key, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  if (best_distance <= 3) fail(key_path, "unknown key (did you mean \"" + best + "\"?)");
  fail(key_path, "unknown key (known keys here: " + comma_list(known) + ")");
}

double number(const json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "expected a number");
  const double x = v.get<double>();
  // JSON text cannot hold inf/NaN, but a json value built in code can; 1e999 is caught by the parser.
  if (!std::isfinite(x)) fail(path, "expected a finite number");
  return x;
}

Eigen::Vector3d vec3(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers");
  Eigen::Vector3d out;
  for (size_t i = 0; i < 3; ++i) out(static_cast<Eigen::Index>(i)) = number(v[i], index_path(path, i));
  return out;
}

Eigen::Matrix3d mat3(const json& v, const std::string& path) {
  const char* what = "expected a 3x3 matrix: an array of 3 rows, each an array of 3 numbers";
  if (!v.is_array() || v.size() != 3) fail(path, what);
  Eigen::Matrix3d out;
  for (size_t i = 0; i < 3; ++i) {
    if (!v[i].is_array() || v[i].size() != 3) fail(path, what);
    for (size_t k = 0; k < 3; ++k)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          number(v[i][k], index_path(index_path(path, i), k));
  }
  return out;
}

Eigen::MatrixXd matrix(const json& v, const std::string& path, const std::string& what) {
  if (!v.is_array() || v.empty() || !v[0].is_array() || v[0].empty()) fail(path, what);
  const size_t cols = v[0].size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(cols));
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_array() || v[i].size() != cols) fail(path, what);
    for (size_t k = 0; k < cols; ++k)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = number(v[i][k], index_path(index_path(path, i), k));
  }
  return M;
}

std::vector<double> number_list(const json& v, const std::string& path) {
  if (!v.is_array()) fail(path, "expected an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], index_path(path, i)));
  return out;
}

int int_value(const json& v, const std::string& path) {
  const std::string range = "[" + std::to_string(INT_MIN) + ", " + std::to_string(INT_MAX) + "]";
  const long double x = integral_value(v, path, range);
  if (x < INT_MIN || x > INT_MAX) fail(path, "expected an integer in " + range);
  return static_cast<int>(x);
}

std::uint64_t uint64_value(const json& v, const std::string& path) {
  const std::string range = "[0, 18446744073709551615]";
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  const long double x = integral_value(v, path, range);
  // 2^64 itself is representable as a float but not as a uint64.
  if (x < 0 || x >= 18446744073709551616.0L) fail(path, "expected an integer in " + range);
  return static_cast<std::uint64_t>(x);
}

bool bool_value(const json& v, const std::string& path) {
  if (!v.is_boolean()) fail(path, "expected true or false");
  return v.get<bool>();
}

std::string string_value(const json& v, const std::string& path) {
  if (!v.is_string()) fail(path, "expected a string");
  // A --set value is taken verbatim and may not be UTF-8; dump() would throw on it later.
  try {
    (void)v.dump();
  } catch (const json::exception&) {
    fail(path, "is not valid UTF-8");
  }
  return v.get<std::string>();
}

namespace {
const std::vector<Field<AxisAngle>>& axis_angle_fields() {
  static const std::vector<Field<AxisAngle>> f = {
      {"axis", [](const json& v, const std::string& p, AxisAngle& r) { r.axis = vec3(v, p); },
       [](const AxisAngle& r) { return vec_json(r.axis); }},
      {"angle_deg", [](const json& v, const std::string& p, AxisAngle& r) { r.angle_deg = number(v, p); },
       [](const AxisAngle& r) { return json(r.angle_deg); }},
  };
  return f;
}
const std::vector<Field<RateSegment>>& segment_fields() {
  static const std::vector<Field<RateSegment>> f = {
      {"t_start_s", [](const json& v, const std::string& p, RateSegment& s) { s.t_start_s = number(v, p); },
       [](const RateSegment& s) { return json(s.t_start_s); }},
      {"t_end_s", [](const json& v, const std::string& p, RateSegment& s) { s.t_end_s = number(v, p); },
       [](const RateSegment& s) { return json(s.t_end_s); }},
      {"omega_rad_s", [](const json& v, const std::string& p, RateSegment& s) { s.omega_rad_s = vec3(v, p); },
       [](const RateSegment& s) { return vec_json(s.omega_rad_s); }},
  };
  return f;
}
}  // namespace

void read_axis_angle(const json& v, const std::string& path, AxisAngle& r) { read_object(v, path, axis_angle_fields(), r); }
void read_segment(const json& v, const std::string& path, RateSegment& seg) { read_object(v, path, segment_fields(), seg); }

json vec_json(const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); }

// Scenario values are finite (validated), so each is a plain JSON number.
json matrix_json(const Eigen::MatrixXd& m) { return rcac::matrix_json(m, [](double x) { return json(x); }); }

json axis_angle_json(const AxisAngle& r) { return write_object(axis_angle_fields(), r); }
json segment_json(const RateSegment& seg) { return write_object(segment_fields(), seg); }

}  // namespace rcac::schema
