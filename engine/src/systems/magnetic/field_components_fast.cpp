// System B's `igrf` and `orbit` eval components in the fast path (double): the field by the fast
// path's Cunningham recursion (rcac::fast::magnetic::IgrfField), the Earth rotation angle by ERFA
// (eraEra00), the orbit by rcac::fast::magnetic::CircularOrbit. The requests are read as in the
// reference path.
#include "field_components.hpp"

#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/magnetic/orbit.hpp"

#include <cmath>

namespace rcac::engine::magnetic_field {

namespace {
/// dERA/dt in rad/s, the derivative of eraEra00's formula: 2π · 1.00273781191135448 / 86400.
constexpr double kEarthRotationRate_rad_s = 2.0 * M_PI * 1.00273781191135448 / 86400.0;
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

nlohmann::json eval_fast(const nlohmann::json& rq) {
  namespace f = rcac::fast::magnetic;
  const std::string component = rq.at("component").get<std::string>();
  // The reference templates at double: a handful of flops (allocation) or the same QR and RLS step
  // the fast path's closed loop runs.
  if (component == "dipole_allocation") return eval_dipole_allocation<double>(rq);
  if (component == "magnetic_retrospective_control") return eval_retrospective_control<double>(rq);
  if (component == "magnetic_rls_step") return eval_rls_step<double>(rq);
  if (component == "igrf") {
    const IgrfRequest<double> r = parse_igrf<double>(rq);
    const f::IgrfField field(r.decimal_year);
    const double lon = r.longitude_deg * kDegToRad;
    return with_request_fields(r.geodetic, [&] {
      if (r.geodetic) {
        const double lat = r.latitude_deg * kDegToRad;
        const Eigen::Vector3d xyz = field.xyz_geodetic_nT(lat, lon, r.height_km);
        return igrf_response<double>(xyz, std::cos(lat), std::sin(lat), lon, true);
      }
      const double colat = r.colatitude_deg * kDegToRad;
      const Eigen::Vector3d xyz = field.xyz_geocentric_nT(r.radius_km, colat, lon);
      return igrf_response<double>(xyz, std::sin(colat), std::cos(colat), lon, false);
    });
  }
  // orbit: the same epoch split as the reference (Epoch::earth_rotation_angle_rad).
  const OrbitRequest<double> r = parse_orbit<double>(rq);
  const f::CircularOrbit orbit;
  const double era = f::earth_rotation_angle_rad(r.epoch.jd_a, r.epoch.jd_b + r.t_s / 86400.0);
  return orbit_response<double>(orbit.position_m(r.t_s), orbit.velocity_m_s(r.t_s), era, f::inertial_to_earth_fixed(era),
                                kEarthRotationRate_rad_s);
}

}  // namespace rcac::engine::magnetic_field
