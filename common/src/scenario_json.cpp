#include "rcac/common/scenario_json.hpp"

#include "rcac/common/csv.hpp"   // trim
#include "rcac/common/io.hpp"
#include "rcac/common/json.hpp"  // parse_json_strict, matrix_json

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <utility>

namespace rcac {
namespace {

using json = nlohmann::json;

// ---------------------------------------------------------------- writing

json vec_json(const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); }

json axis_angle_json(const AxisAngle& r) {
  json j = json::object();
  j["axis"] = vec_json(r.axis);
  j["angle_deg"] = r.angle_deg;
  return j;
}

// ---------------------------------------------------------------- reading

std::string member_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index_path(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

[[noreturn]] void fail(const std::string& path, const std::string& reason) { throw InputError(path, reason); }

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

std::vector<double> number_list(const json& v, const std::string& path) {
  if (!v.is_array()) fail(path, "expected an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], index_path(path, i)));
  return out;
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

template <class E> E enum_value(const json& v, const std::string& path, std::initializer_list<E> values) {
  std::string allowed;
  for (E e : values) allowed += (allowed.empty() ? "" : ", ") + to_string(e);
  if (v.is_string()) {
    for (E e : values)
      if (v.get<std::string>() == to_string(e)) return e;
  }
  fail(path, "expected one of: " + allowed);
}

using Handler = std::function<void(const json&, const std::string&)>;
using Fields = std::vector<std::pair<std::string, Handler>>;

// Applies each key of the object j with its handler; a key without one is an error.
void read_object(const json& j, const std::string& path, const Fields& fields) {
  if (!j.is_object()) fail(path.empty() ? "scenario" : path, "expected a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key_path = member_path(path, it.key());
    auto f = std::find_if(fields.begin(), fields.end(), [&](const auto& p) { return p.first == it.key(); });
    if (f == fields.end()) {
      // Name the nearest known key: most unknown keys are typos.
      std::string best;
      size_t best_distance = SIZE_MAX;
      for (const auto& p : fields) {
        const size_t d = edit_distance(it.key(), p.first);
        if (d < best_distance) best_distance = d, best = p.first;
      }
      if (best_distance <= 3) fail(key_path, "unknown key (did you mean \"" + best + "\"?)");
      std::string known;
      for (const auto& p : fields) known += (known.empty() ? "" : ", ") + p.first;
      fail(key_path, "unknown key (known keys here: " + known + ")");
    }
    f->second(it.value(), key_path);
  }
}

void read_axis_angle(const json& j, const std::string& path, AxisAngle& r) {
  read_object(j, path, {{"axis", [&](const json& v, const std::string& p) { r.axis = vec3(v, p); }},
                        {"angle_deg", [&](const json& v, const std::string& p) { r.angle_deg = number(v, p); }}});
}

void read_wheel(const json& j, const std::string& path, Wheel& w) {
  read_object(j, path,
              {{"alpha_kgm2", [&](const json& v, const std::string& p) { w.alpha_kgm2 = number(v, p); }},
               {"beta_kgm2", [&](const json& v, const std::string& p) { w.beta_kgm2 = number(v, p); }},
               {"mass_kg", [&](const json& v, const std::string& p) { w.mass_kg = number(v, p); }},
               {"spin_rad_s", [&](const json& v, const std::string& p) { w.spin_rad_s = number(v, p); }},
               {"position_m", [&](const json& v, const std::string& p) { w.position_m = vec3(v, p); }}});
}

void read_segment(const json& j, const std::string& path, RateSegment& seg) {
  read_object(j, path,
              {{"t_start_s", [&](const json& v, const std::string& p) { seg.t_start_s = number(v, p); }},
               {"t_end_s", [&](const json& v, const std::string& p) { seg.t_end_s = number(v, p); }},
               {"omega_rad_s", [&](const json& v, const std::string& p) { seg.omega_rad_s = vec3(v, p); }}});
}

// An array of objects replaces the base's list; element i starts from the base's element i (if
// any) so that a file may give only the keys it changes.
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

std::optional<Eigen::MatrixXd> read_H(const json& v, const std::string& path) {
  if (v.is_null()) return std::nullopt;
  const char* what = "expected null or a matrix: an array of rows, each an array of numbers, all the same length";
  if (!v.is_array() || v.empty() || !v[0].is_array() || v[0].empty()) fail(path, what);
  const size_t cols = v[0].size();
  Eigen::MatrixXd H(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(cols));
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_array() || v[i].size() != cols) fail(path, what);
    for (size_t k = 0; k < cols; ++k)
      H(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          number(v[i][k], index_path(index_path(path, i), k));
  }
  return H;
}

void read_options(const json& j, const std::string& path, ErrataOptions& o) {
  read_object(
      j, path,
      {{"covariance_update",
        [&](const json& v, const std::string& p) {
          o.covariance_update = enum_value(
              v, p, {CovarianceUpdate::Literal, CovarianceUpdate::Symmetric, CovarianceUpdate::Joseph});
        }},
       {"control_term",
        [&](const json& v, const std::string& p) {
          o.control_term = enum_value(v, p, {ControlTerm::Filtered, ControlTerm::Unfiltered});
        }},
       {"theta_for_control",
        [&](const json& v, const std::string& p) {
          o.theta_for_control = enum_value(v, p, {ThetaForControl::Printed, ThetaForControl::Updated});
        }},
       {"adapt_during_wait", [&](const json& v, const std::string& p) { o.adapt_during_wait = bool_value(v, p); }},
       {"thruster_h_sign", [&](const json& v, const std::string& p) {
          o.thruster_h_sign = enum_value(v, p, {ThrusterHSign::Corrected, ThrusterHSign::Printed});
        }}});
}

// The keys of j applied to a starting scenario: builtin_scenario(j["base"]) if given, else
// *start if given (for --set, so that partial objects merge with the current values), else nominal.
Scenario read_scenario(const json& j, const Scenario* start) {
  if (!j.is_object()) fail("scenario", "expected a JSON object");
  Scenario s;
  if (start && !j.contains("base")) {
    s = *start;
  } else {
    const std::string base = j.contains("base") ? string_value(j["base"], "base") : "nominal";
    try {
      s = builtin_scenario(base);
    } catch (const InputError& e) {
      fail("base", e.reason());
    }
  }
  using P = const std::string&;
  using V = const json&;
  read_object(
      j, "",
      {{"base", [](V, P) {}},  // applied above
       {"name", [&](V v, P p) { s.name = string_value(v, p); }},
       {"description", [&](V v, P p) { s.description = string_value(v, p); }},
       {"plant", [&](V v, P p) { s.plant = enum_value(v, p, {PlantKind::Cmg, PlantKind::Thrusters}); }},
       {"J_B_kgm2", [&](V v, P p) { s.J_B_kgm2 = mat3(v, p); }},
       {"inertia_rotation", [&](V v, P p) { read_axis_angle(v, p, s.inertia_rotation); }},
       {"wheels", [&](V v, P p) { s.wheels = read_list(v, p, s.wheels, read_wheel); }},
       {"face_angle_deg", [&](V v, P p) { s.face_angle_deg = number(v, p); }},
       {"misalignment", [&](V v, P p) { read_axis_angle(v, p, s.misalignment); }},
       {"disturbance_torque_Nm", [&](V v, P p) { s.disturbance_torque_Nm = vec3(v, p); }},
       {"initial_attitude", [&](V v, P p) { read_axis_angle(v, p, s.initial_attitude); }},
       {"initial_omega_rad_s", [&](V v, P p) { s.initial_omega_rad_s = vec3(v, p); }},
       {"initial_gimbal_deg", [&](V v, P p) { s.initial_gimbal_deg = number_list(v, p); }},
       {"command_attitude", [&](V v, P p) { read_axis_angle(v, p, s.command_attitude); }},
       {"command_rate", [&](V v, P p) { s.command_rate = read_list(v, p, s.command_rate, read_segment); }},
       {"omega_noise_std_rad_s", [&](V v, P p) { s.omega_noise_std_rad_s = number(v, p); }},
       {"noise_seed", [&](V v, P p) { s.noise_seed = uint64_value(v, p); }},
       {"sample_time_s", [&](V v, P p) { s.sample_time_s = number(v, p); }},
       {"n_c", [&](V v, P p) { s.n_c = int_value(v, p); }},
       {"eta_z", [&](V v, P p) { s.eta_z = number(v, p); }},
       {"eta_u", [&](V v, P p) { s.eta_u = number(v, p); }},
       {"eta_theta", [&](V v, P p) { s.eta_theta = number(v, p); }},
       {"k_w", [&](V v, P p) { s.k_w = int_value(v, p); }},
       {"a", [&](V v, P p) { s.a = vec3(v, p); }},
       {"H", [&](V v, P p) { s.H_override = read_H(v, p); }},
       {"duration_s", [&](V v, P p) { s.duration_s = number(v, p); }},
       {"omega_divergence_bound_rad_s", [&](V v, P p) { s.omega_divergence_bound_rad_s = number(v, p); }},
       {"integrator_tolerance", [&](V v, P p) { s.integrator_tolerance = number(v, p); }},
       {"options", [&](V v, P p) { read_options(v, p, s.options); }}});

  validate(s);
  // The thruster variant has no CMGs; wheels given with it would be silently ignored by the plant.
  if (s.plant == PlantKind::Thrusters) {
    if (!s.wheels.empty()) fail("wheels", "must be empty for plant \"thrusters\" (it has no CMGs)");
    if (!s.initial_gimbal_deg.empty())
      fail("initial_gimbal_deg", "must be empty for plant \"thrusters\" (it has no CMGs)");
  }
  return s;
}

// Sets the value at a dotted path ("wheels[0].spin_rad_s", "J_B_kgm2[0][1]") of a complete scenario
// JSON. Only existing keys may be set; an array index may be one past the end (append).
void set_path(json& root, const std::string& key, json value) {
  json* cur = &root;
  std::string walked;
  size_t i = 0;
  if (key.empty()) fail("--set", "empty KEY");
  while (i < key.size()) {
    if (key[i] == '[') {
      const size_t close = key.find(']', i);
      const std::string digits = close == std::string::npos ? "" : key.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
        fail(key, "malformed index in KEY (expected [N])");
      const size_t index = std::stoul(digits);
      if (!cur->is_array()) fail(walked, "is not an array");
      if (index > cur->size())
        fail(index_path(walked, index), "index out of range (the array has " + std::to_string(cur->size()) +
                                            " elements; one past the end appends)");
      walked = index_path(walked, index);
      if (index == cur->size()) cur->push_back(json::object());
      cur = &(*cur)[index];
      i = close + 1;
    } else {
      if (key[i] == '.') {
        if (walked.empty()) fail(key, "malformed KEY");
        ++i;
      }
      const size_t end = key.find_first_of(".[", i);
      const std::string name = key.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (name.empty() || name.find(']') != std::string::npos) fail(key, "malformed KEY");
      walked = member_path(walked, name);
      if (!cur->is_object() || !cur->contains(name)) fail(walked, "unknown key");
      cur = &(*cur)[name];
      i = end == std::string::npos ? key.size() : end;
    }
  }
  *cur = std::move(value);
}

}  // namespace

nlohmann::json scenario_to_json(const Scenario& s) {
  json j = json::object();
  j["name"] = s.name;
  j["description"] = s.description;
  j["plant"] = to_string(s.plant);
  j["J_B_kgm2"] = matrix_json(s.J_B_kgm2);
  j["inertia_rotation"] = axis_angle_json(s.inertia_rotation);
  json wheels = json::array();
  for (const Wheel& w : s.wheels) {
    json o = json::object();
    o["alpha_kgm2"] = w.alpha_kgm2;
    o["beta_kgm2"] = w.beta_kgm2;
    o["mass_kg"] = w.mass_kg;
    o["spin_rad_s"] = w.spin_rad_s;
    o["position_m"] = vec_json(w.position_m);
    wheels.push_back(std::move(o));
  }
  j["wheels"] = std::move(wheels);
  j["face_angle_deg"] = s.face_angle_deg;
  j["misalignment"] = axis_angle_json(s.misalignment);
  j["disturbance_torque_Nm"] = vec_json(s.disturbance_torque_Nm);
  j["initial_attitude"] = axis_angle_json(s.initial_attitude);
  j["initial_omega_rad_s"] = vec_json(s.initial_omega_rad_s);
  j["initial_gimbal_deg"] = s.initial_gimbal_deg;
  j["command_attitude"] = axis_angle_json(s.command_attitude);
  json segments = json::array();
  for (const RateSegment& seg : s.command_rate) {
    json o = json::object();
    o["t_start_s"] = seg.t_start_s;
    o["t_end_s"] = seg.t_end_s;
    o["omega_rad_s"] = vec_json(seg.omega_rad_s);
    segments.push_back(std::move(o));
  }
  j["command_rate"] = std::move(segments);
  j["omega_noise_std_rad_s"] = s.omega_noise_std_rad_s;
  j["noise_seed"] = s.noise_seed;
  j["sample_time_s"] = s.sample_time_s;
  j["n_c"] = s.n_c;
  j["eta_z"] = s.eta_z;
  j["eta_u"] = s.eta_u;
  j["eta_theta"] = s.eta_theta;
  j["k_w"] = s.k_w;
  j["a"] = vec_json(s.a);
  j["H"] = s.H_override ? matrix_json(*s.H_override) : json(nullptr);
  j["duration_s"] = s.duration_s;
  j["omega_divergence_bound_rad_s"] = s.omega_divergence_bound_rad_s;
  j["integrator_tolerance"] = s.integrator_tolerance;
  json o = json::object();
  o["covariance_update"] = to_string(s.options.covariance_update);
  o["control_term"] = to_string(s.options.control_term);
  o["theta_for_control"] = to_string(s.options.theta_for_control);
  o["adapt_during_wait"] = s.options.adapt_during_wait;
  o["thruster_h_sign"] = to_string(s.options.thruster_h_sign);
  j["options"] = std::move(o);
  return j;
}

Scenario scenario_from_json(const nlohmann::json& j) { return scenario_from_json_onto(j, nullptr); }

Scenario scenario_from_json_onto(const nlohmann::json& j, const Scenario* start) {
  try {
    return read_scenario(j, start);
  } catch (const InputError&) {
    throw;
  } catch (const json::exception& e) {
    // Every access above is type-checked first; this is a guarantee, not an expected path.
    throw InputError("scenario", e.what());
  }
}

Scenario scenario_from_json_text(const std::string& text) {
  return scenario_from_json(parse_json_strict(text, "scenario"));
}

Scenario load_scenario(const std::string& name_or_path) {
  const auto names = builtin_scenario_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) return builtin_scenario(name_or_path);
  std::string text;
  try {
    text = read_text_file(name_or_path, "scenario");
  } catch (const InputError& e) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("scenario", e.reason() + " (and it is not a built-in scenario: " + known + ")");
  }
  return scenario_from_json_text(text);
}

void apply_overrides(Scenario& s, const std::vector<std::string>& key_eq_values) {
  json j = scenario_to_json(s);
  for (const std::string& kv : key_eq_values) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) fail("--set", "expected KEY=VALUE, got \"" + kv + "\"");
    const std::string key = trim(kv.substr(0, eq));
    const std::string text = kv.substr(eq + 1);
    json value;
    try {
      value = parse_json_strict(text, key);
    } catch (const JsonSyntaxError& e) {
      // Not JSON: a bare word such as literal is the string "literal". Text that was meant as an
      // array, object or quoted string gets the syntax error instead.
      const std::string t = trim(text);
      if (!t.empty() && (t[0] == '[' || t[0] == '{' || t[0] == '"')) fail(key, e.reason());
      value = text;
    } catch (const InputError& e) {
      // Inside the value (e.g. "a=[1,2,1e999]"): prefix the key's path.
      const std::string& f = e.field();
      fail(f == key ? key : key + (f[0] == '[' ? "" : ".") + f, e.reason());
    }
    set_path(j, key, std::move(value));
  }
  s = scenario_from_json_onto(j, &s);
}

void apply_override(Scenario& s, const std::string& key_eq_value) { apply_overrides(s, {key_eq_value}); }

}  // namespace rcac
