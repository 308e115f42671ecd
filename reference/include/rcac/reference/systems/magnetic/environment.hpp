// What System B's spacecraft sees along its orbit, reference path (docs/MODEL.md §8): the orbit
// position (Table 1), the Earth rotation angle from the epoch, and the IGRF-14 field rotated into
// the inertial frame, each computed by this project's own code in T.
//
// The fast path has an environment of the same shape (fast/.../systems/magnetic/environment.hpp)
// built on GeographicLib and ERFA; the plant and the loop (plant.hpp, system.hpp) take either.
#pragma once

#include "rcac/reference/decimal.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
#include "rcac/reference/systems/magnetic/orbit.hpp"
#include "rcac/scenario/systems/magnetic.hpp"

namespace rcac::reference::magnetic {

/// Where the spacecraft is at time t and the field there.
template <class T> struct OrbitPoint {
  Vec3<T> r_I_m;     ///< position, inertial components
  Vec3<T> v_I_m_s;   ///< velocity, inertial components
  Vec3<T> r_E_m;     ///< position, Earth-fixed components: r_E = R₃(ERA) r_I
  T era_rad;         ///< Earth rotation angle
  Vec3<T> B_I_nT;    ///< IGRF field, inertial components: B_I = R₃(ERA)ᵀ B_E(r_E)
};

/// The orbit of a scenario's System B part, in T (angles converted in T from the given degrees).
template <class T> CircularOrbit<T> orbit_of(const rcac::magnetic::Parameters& p) {
  return CircularOrbit<T>{deg_to_rad(T(p.inclination_deg)), deg_to_rad(T(p.raan_deg)),
                          deg_to_rad(T(p.argument_of_perigee_deg)), deg_to_rad(T(p.mean_anomaly_at_epoch_deg)),
                          T(p.orbit_period_s), mu_earth_m3_s2<T>()};
}

/// The epoch of t = 0 as a two-part Julian date: JD at 0h of the day, and the time of day (in days)
/// from its decimal text, so that every precision starts from the same decimals.
template <class T> Epoch<T> epoch_of(const rcac::magnetic::Parameters& p) {
  const rcac::magnetic::Epoch e = rcac::magnetic::epoch_of(p);
  return Epoch<T>{T(T(e.julian_day_number) - T(0.5)), T(from_decimal<T>(e.seconds_of_day) / T(86400))};
}

template <class T> class Environment {
 public:
  /// The field's coefficients are interpolated once, at the epoch's decimal year, and held for
  /// the run (the secular variation over a run of hours is below 0.2 nT; docs/ERRATA.md).
  explicit Environment(const rcac::magnetic::Parameters& p)
      : orbit_(orbit_of<T>(p)), epoch_(epoch_of<T>(p)), field_(igrf14_at(epoch_.decimal_year(T(0)))) {}

  OrbitPoint<T> at(const T& t_s) const {
    OrbitPoint<T> o;
    o.r_I_m = orbit_.position_m(t_s);
    o.v_I_m_s = orbit_.velocity_m_s(t_s);
    o.era_rad = epoch_.earth_rotation_angle_rad(t_s);
    const Mat3<T> to_E = inertial_to_earth_fixed(o.era_rad);
    o.r_E_m = to_E * o.r_I_m;
    o.B_I_nT = to_E.transpose() * field_earth_fixed_nT(field_, o.r_E_m);
    return o;
  }
  /// The inertial field alone (the plant's right-hand side needs nothing else).
  Vec3<T> field_inertial_nT(const T& t_s) const { return at(t_s).B_I_nT; }

  const CircularOrbit<T>& orbit() const { return orbit_; }
  const Epoch<T>& epoch() const { return epoch_; }
  static const char* method() { return "reference: own IGRF-14 Legendre recursion, own ERA, Keplerian circular orbit"; }

 private:
  CircularOrbit<T> orbit_;
  Epoch<T> epoch_;
  GaussCoefficients<T> field_;
};

}  // namespace rcac::reference::magnetic
