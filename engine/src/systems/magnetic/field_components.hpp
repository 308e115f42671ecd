// System B's `rcac eval` components that need no scenario: `igrf` (the IGRF-14 field at a point),
// `orbit` (the Table 1 orbit and the Earth rotation at a time), `dipole_allocation`, and the two
// halves of its RCAC step, `magnetic_retrospective_control` (B.21–B.26) and `magnetic_rls_step`
// (B.32–B.33), docs/CLI.md.
//
// The request is read here once, in T, for both paths; the evaluation is the path's own code: the
// reference templates (reference/.../systems/magnetic/{igrf,orbit,earth_rotation}.hpp) at T in
// eval_reference, GeographicLib and ERFA (fast/.../systems/magnetic/) at double in eval_fast
// (field_components_fast.cpp).
#pragma once

#include "../../run_support.hpp"
#include "unit.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
#include "rcac/reference/systems/magnetic/orbit.hpp"
#include "rcac/reference/systems/magnetic/rcac.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace rcac::engine::magnetic_field {

namespace refm = rcac::reference::magnetic;

/// The components served here: the unit's components that need no scenario (unit.cpp).
inline bool is_component(const std::string& name) {
  for (const Component& c : Unit<rcac::magnetic::Parameters>::components())
    if (c.name == name) return !c.needs_scenario;
  return false;
}

/// Only these keys in the sub-object `name` (InputError("name.key", "unknown key ...")).
inline void check_object_keys(const nlohmann::json& j, const std::string& name, const std::vector<std::string>& allowed) {
  const std::string list = comma_list(allowed);
  if (!j.is_object()) throw InputError(name, "expected a JSON object with " + list + ", got " + std::string(j.type_name()));
  if (const auto key = first_unknown_key(j, allowed))
    throw InputError(name + "." + *key, "unknown key (expected " + list + ")");
}

/// An `igrf` request, in degrees and km as given.
template <class T> struct IgrfRequest {
  T decimal_year;
  bool geodetic = false;
  T colatitude_deg{}, latitude_deg{}, longitude_deg{}, radius_km{}, height_km{};
};

template <class T> IgrfRequest<T> parse_igrf(const nlohmann::json& rq) {
  const std::string c = "igrf";
  check_request_keys(rq, {"decimal_year", "geocentric", "geodetic"}, c);
  IgrfRequest<T> r;
  r.decimal_year = parse_number<T>(require_key(rq, "decimal_year", c), "decimal_year");
  const bool has_gc = rq.contains("geocentric"), has_gd = rq.contains("geodetic");
  if (has_gc == has_gd)
    throw InputError("geocentric", std::string("give exactly one of geocentric and geodetic, got ") +
                                       (has_gc ? "both" : "neither"));
  r.geodetic = has_gd;
  if (has_gc) {
    const nlohmann::json& p = rq["geocentric"];
    check_object_keys(p, "geocentric", {"colatitude_deg", "longitude_deg", "radius_km"});
    r.colatitude_deg = parse_number<T>(require_key(p, "colatitude_deg", c, "geocentric."), "geocentric.colatitude_deg");
    r.longitude_deg = parse_number<T>(require_key(p, "longitude_deg", c, "geocentric."), "geocentric.longitude_deg");
    r.radius_km = parse_number<T>(require_key(p, "radius_km", c, "geocentric."), "geocentric.radius_km");
    if (!(r.colatitude_deg >= T(0) && r.colatitude_deg <= T(180)))
      throw InputError("geocentric.colatitude_deg", "must be in [0, 180], got " + to_decimal(r.colatitude_deg));
    if (!(r.radius_km > T(0))) throw InputError("geocentric.radius_km", "must be > 0, got " + to_decimal(r.radius_km));
  } else {
    const nlohmann::json& p = rq["geodetic"];
    check_object_keys(p, "geodetic", {"latitude_deg", "longitude_deg", "height_km"});
    r.latitude_deg = parse_number<T>(require_key(p, "latitude_deg", c, "geodetic."), "geodetic.latitude_deg");
    r.longitude_deg = parse_number<T>(require_key(p, "longitude_deg", c, "geodetic."), "geodetic.longitude_deg");
    r.height_km = parse_number<T>(require_key(p, "height_km", c, "geodetic."), "geodetic.height_km");
    if (!(r.latitude_deg >= T(-90) && r.latitude_deg <= T(90)))
      throw InputError("geodetic.latitude_deg", "must be in [-90, 90], got " + to_decimal(r.latitude_deg));
  }
  return r;
}

/// The physics' own field names (radius_km, height_km, …) as the request's (geodetic.height_km, …).
template <class F> auto with_request_fields(bool geodetic, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    if (e.field() == "decimal_year") throw;
    const std::string frame = geodetic ? "geodetic." : "geocentric.";
    std::string field = e.field();
    if (field.size() > 4 && field.compare(field.size() - 4, 4, "_rad") == 0) field.replace(field.size() - 4, 4, "_deg");
    throw InputError(frame + field, e.reason());
  }
}

/// The local frame of the point in Earth-fixed axes: north, east, up (geocentric spherical for
/// geocentric input, i.e. −θ̂, φ̂, r̂; geodetic WGS84 for geodetic input). The Earth-fixed field is
/// B = X north + Y east − Z up: the same vector as (X, Y, Z), not a second evaluation.
template <class T> Vec3<T> earth_fixed_from_xyz(const Vec3<T>& xyz, const T& cos_lat, const T& sin_lat, const T& lon_rad) {
  using std::cos;
  using std::sin;
  const T cl = cos(lon_rad), sl = sin(lon_rad);
  const Vec3<T> north(-sin_lat * cl, -sin_lat * sl, cos_lat), east(-sl, cl, T(0)), up(cos_lat * cl, cos_lat * sl, sin_lat);
  return xyz(0) * north + xyz(1) * east - xyz(2) * up;
}

/// The `igrf` response from (X, Y, Z) in the frame of the request.
template <class T>
nlohmann::json igrf_response(const Vec3<T>& xyz, const T& cos_lat, const T& sin_lat, const T& lon_rad, bool geodetic) {
  using std::sqrt;
  nlohmann::json out;
  out["X_nT"] = number_json(xyz(0));
  out["Y_nT"] = number_json(xyz(1));
  out["Z_nT"] = number_json(xyz(2));
  out["F_nT"] = number_json(T(sqrt(xyz.squaredNorm())));
  out["earth_fixed_nT"] = vector_json(earth_fixed_from_xyz<T>(xyz, cos_lat, sin_lat, lon_rad));
  out["frame"] = geodetic ? "geodetic" : "geocentric";
  return out;
}

/// An `orbit` request: t (s) and the epoch of t = 0 (Julian date, UT1 = UTC).
template <class T> struct OrbitRequest {
  T t_s;
  refm::Epoch<T> epoch;
};

template <class T> OrbitRequest<T> parse_orbit(const nlohmann::json& rq) {
  check_request_keys(rq, {"t_s", "epoch_jd"}, "orbit");
  OrbitRequest<T> r{parse_number<T>(require_key(rq, "t_s", "orbit"), "t_s"), refm::default_epoch<T>()};
  if (rq.contains("epoch_jd")) {
    const T jd = parse_number<T>(rq["epoch_jd"], "epoch_jd");
    if (!(jd >= T(0))) throw InputError("epoch_jd", "must be a Julian date >= 0, got " + to_decimal(jd));
    r.epoch = refm::Epoch<T>{jd, T(0)};  // as the default epoch: the whole date, then t/86400 in the second part
  }
  return r;
}

/// The `orbit` response. Earth-fixed: r_EF = R₃(ERA) r_I and v_EF = R₃(ERA) (v_I − ω_E ẑ × r_I), the
/// velocity relative to the rotating Earth, with ω_E = dERA/dt = 2π · 1.00273781191135448 / 86400 rad/s.
template <class T>
nlohmann::json orbit_response(const Vec3<T>& r_I, const Vec3<T>& v_I, const T& era, const Mat3<T>& R_EF, const T& omega_E) {
  const Vec3<T> w(T(0), T(0), omega_E);
  nlohmann::json out;
  out["position_inertial_m"] = vector_json(r_I);
  out["velocity_inertial_m_s"] = vector_json(v_I);
  out["position_earth_fixed_m"] = vector_json(Vec3<T>(R_EF * r_I));
  out["velocity_earth_fixed_m_s"] = vector_json(Vec3<T>(R_EF * (v_I - w.cross(r_I))));
  out["era_rad"] = number_json(era);
  out["earth_rotation_rate_rad_s"] = number_json(omega_E);
  return out;
}

/// `dipole_allocation` (B.51–B.55): u (desired torque, N·m) and b (body-frame field, T) → the
/// dipole d = b^× u / (bᵀb) (A·m²), B_SC = −b^×b^×/(bᵀb) and the applied torque −b^× d = B_SC u.
/// The same reference template in both paths (it is a handful of flops).
template <class T> nlohmann::json eval_dipole_allocation(const nlohmann::json& rq) {
  check_request_keys(rq, {"u", "b"}, "dipole_allocation");
  const Vec3<T> u = parse_vector<T>(require_key(rq, "u", "dipole_allocation"), "u", 3);
  const Vec3<T> b = parse_vector<T>(require_key(rq, "b", "dipole_allocation"), "b", 3);
  const Vec3<T> d = refm::dipole_for_torque(u, b, "b");
  nlohmann::json out;
  out["d_Am2"] = vector_json(d);
  out["B_SC"] = matrix_json(refm::torque_projector(b, "b"));
  out["torque_Nm"] = vector_json(refm::magnetic_torque(d, b));
  return out;
}

/// The rows and columns of a matrix given as a list of rows (at least 1 × 1, at most 2000 × 2000);
/// parse_matrix checks that every row has as many entries.
inline std::pair<Eigen::Index, Eigen::Index> matrix_shape(const nlohmann::json& j, const std::string& field) {
  if (!j.is_array() || j.empty() || !j[0].is_array() || j[0].empty())
    throw InputError(field, "expected a matrix as a non-empty list of non-empty rows of numbers");
  if (j.size() > 2000 || j[0].size() > 2000) throw InputError(field, "at most 2000 x 2000 entries");
  return {static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j[0].size())};
}

/// A vector of weights, each finite and > 0.
template <class T> VecX<T> parse_weights(const nlohmann::json& j, const std::string& field, Eigen::Index n) {
  const VecX<T> w = parse_vector<T>(j, field, n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(w(i) > T(0))) throw InputError(field + "[" + std::to_string(i) + "]", "a weight must be > 0");
  return w;
}

/// `magnetic_retrospective_control` (B.21–B.26, per step): H (l_z × l_u), z (l_z), u_prev (l_u) and
/// the diagonals of R_Z and R_U → û = argmin (z − H u_prev + H û)ᵀ R_Z (…) + ûᵀ R_U û, and the cost.
template <class T> nlohmann::json eval_retrospective_control(const nlohmann::json& rq) {
  const std::string c = "magnetic_retrospective_control";
  check_request_keys(rq, {"H", "z", "u_prev", "R_Z", "R_U"}, c);
  const auto [l_z, l_u] = matrix_shape(require_key(rq, "H", c), "H");
  const MatX<T> H = parse_matrix<T>(rq["H"], "H", l_z, l_u);
  const VecX<T> z = parse_vector<T>(require_key(rq, "z", c), "z", l_z);
  const VecX<T> u_prev = parse_vector<T>(require_key(rq, "u_prev", c), "u_prev", l_u);
  const VecX<T> R_Z = parse_weights<T>(require_key(rq, "R_Z", c), "R_Z", l_z);
  const VecX<T> R_U = parse_weights<T>(require_key(rq, "R_U", c), "R_U", l_u);
  const VecX<T> u_hat = refm::retrospective_control<T>(H, z, u_prev, R_Z, R_U);
  const VecX<T> z_hat = z - H * u_prev + H * u_hat;
  nlohmann::json out;
  out["u_hat"] = vector_json(u_hat);
  out["z_hat"] = vector_json(z_hat);
  out["cost"] = number_json(T(z_hat.dot(R_Z.asDiagonal() * z_hat) + u_hat.dot(R_U.asDiagonal() * u_hat)));
  return out;
}

/// `magnetic_rls_step` (B.32–B.33 with B-1): Θ (l_u × n), P (n × n), φ (n), û (l_u) and
/// `normalization` ("unit_term", default, or "printed") → Θ and P after the step (unchanged while
/// φᵀPφ is not positive).
template <class T> nlohmann::json eval_rls_step(const nlohmann::json& rq) {
  const std::string c = "magnetic_rls_step";
  check_request_keys(rq, {"Theta", "P", "phi", "u_hat", "normalization"}, c);
  const auto [l_u, n] = matrix_shape(require_key(rq, "Theta", c), "Theta");
  MatX<T> Theta = parse_matrix<T>(rq["Theta"], "Theta", l_u, n);
  MatX<T> P = parse_matrix<T>(require_key(rq, "P", c), "P", n, n);
  const VecX<T> phi = parse_vector<T>(require_key(rq, "phi", c), "phi", n);
  const VecX<T> u_hat = parse_vector<T>(require_key(rq, "u_hat", c), "u_hat", l_u);
  rcac::magnetic::RlsNormalization norm = rcac::magnetic::RlsNormalization::UnitTerm;
  if (rq.contains("normalization")) {
    const nlohmann::json& v = rq["normalization"];
    if (v == "printed") norm = rcac::magnetic::RlsNormalization::Printed;
    else if (v != "unit_term") throw InputError("normalization", "expected \"unit_term\" or \"printed\" (B-1)");
  }
  refm::rls_step<T>(Theta, P, phi, u_hat, norm);
  nlohmann::json out;
  out["Theta_next"] = matrix_json(Theta);
  out["P_next"] = matrix_json(P);
  return out;
}

/// The reference path: the reference templates at T.
template <class T> nlohmann::json eval_reference(const nlohmann::json& rq) {
  using std::cos;
  using std::sin;
  const std::string component = rq.at("component").get<std::string>();
  if (component == "dipole_allocation") return eval_dipole_allocation<T>(rq);
  if (component == "magnetic_retrospective_control") return eval_retrospective_control<T>(rq);
  if (component == "magnetic_rls_step") return eval_rls_step<T>(rq);
  if (component == "igrf") {
    const IgrfRequest<T> r = parse_igrf<T>(rq);
    const refm::GaussCoefficients<T> k = refm::igrf14_at<T>(r.decimal_year);
    const T lon = deg_to_rad(r.longitude_deg);
    return with_request_fields(r.geodetic, [&] {
      if (r.geodetic) {
        const T lat = deg_to_rad(r.latitude_deg);
        const Vec3<T> xyz = refm::field_xyz_geodetic_nT(k, lat, lon, r.height_km);
        return igrf_response<T>(xyz, cos(lat), sin(lat), lon, true);
      }
      const T colat = deg_to_rad(r.colatitude_deg);
      const Vec3<T> xyz = refm::field_xyz_geocentric_nT(k, r.radius_km, colat, lon);
      return igrf_response<T>(xyz, sin(colat), cos(colat), lon, false);  // latitude = π/2 − colatitude
    });
  }
  // orbit
  const OrbitRequest<T> r = parse_orbit<T>(rq);
  const refm::CircularOrbit<T> orbit = refm::table1_orbit<T>();
  const T era = r.epoch.earth_rotation_angle_rad(r.t_s);
  return orbit_response<T>(orbit.position_m(r.t_s), orbit.velocity_m_s(r.t_s), era, refm::inertial_to_earth_fixed(era),
                           refm::earth_rotation_rate_rad_s<T>());
}

/// The fast path: GeographicLib (field) and ERFA (Earth rotation angle) at double.
nlohmann::json eval_fast(const nlohmann::json& rq);

}  // namespace rcac::engine::magnetic_field
