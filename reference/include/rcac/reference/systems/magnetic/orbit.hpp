// The circular Keplerian orbit of System B (Cruz & Bernstein, Table 1; docs/MODEL.md §8):
// inclination 87°, RAAN 0, argument of perigee 0, mean anomaly 0 at t = 0, period 5615 s.
// The semi-major axis follows from μ_Earth and the period (Kepler's third law); the resulting
// altitude above the WGS84 equator is ≈ 449.8 km (a ≈ 6827.98 km), the paper's "450 km".
//
// Frame: the inertial frame of earth_rotation.hpp (z along the Earth's rotation axis, x towards
// the origin of the Earth rotation angle), so that the orbit elements are referred to the equator.
#pragma once

#include "rcac/reference/scalar.hpp"
#include "rcac/reference/decimal.hpp"

#include <cmath>

namespace rcac::reference::magnetic {

/// μ_Earth = 3.986004418e14 m³/s² (IERS 2010 / WGS84 GM, including the atmosphere), from its decimal text.
template <class T> T mu_earth_m3_s2() { return from_decimal<T>("3.986004418e14"); }

template <class T> struct CircularOrbit {
  T inclination_rad;
  T raan_rad;                    ///< right ascension of the ascending node Ω
  T argument_of_perigee_rad;     ///< ω (for a circular orbit only ω + M₀ matters)
  T mean_anomaly_at_t0_rad;      ///< M₀
  T period_s;
  T mu_m3_s2;

  /// n = 2π / T_orbit.
  T mean_motion_rad_s() const { return T(2) * pi<T>() / period_s; }

  /// a = (μ / n²)^{1/3}: pow gives it to a few ulps (1/3 is not exact in T), one Newton step on
  /// a³ = μ/n² then makes it correct to about one ulp.
  T semi_major_axis_m() const {
    using std::pow;
    const T n = mean_motion_rad_s();
    const T a3 = mu_m3_s2 / (n * n);
    T a = pow(a3, T(1) / T(3));
    a -= (a * a * a - a3) / (T(3) * a * a);
    return a;
  }

  /// Argument of latitude u = ω + M₀ + n t (on a circular orbit the true anomaly is the mean anomaly).
  T argument_of_latitude_rad(const T& t_s) const {
    return argument_of_perigee_rad + mean_anomaly_at_t0_rad + mean_motion_rad_s() * t_s;
  }

  /// r = a [cΩ cu − sΩ su ci,  sΩ cu + cΩ su ci,  su si]  (R₃(−Ω) R₁(−i) [a cos u, a sin u, 0]).
  Vec3<T> position_m(const T& t_s) const {
    using std::cos;
    using std::sin;
    const T u = argument_of_latitude_rad(t_s);
    const T cu = cos(u), su = sin(u), ci = cos(inclination_rad), si = sin(inclination_rad);
    const T cO = cos(raan_rad), sO = sin(raan_rad);
    return semi_major_axis_m() * Vec3<T>(cO * cu - sO * su * ci, sO * cu + cO * su * ci, su * si);
  }

  /// v = dr/dt = a n [−cΩ su − sΩ cu ci,  −sΩ su + cΩ cu ci,  cu si].
  Vec3<T> velocity_m_s(const T& t_s) const {
    using std::cos;
    using std::sin;
    const T u = argument_of_latitude_rad(t_s);
    const T cu = cos(u), su = sin(u), ci = cos(inclination_rad), si = sin(inclination_rad);
    const T cO = cos(raan_rad), sO = sin(raan_rad);
    return semi_major_axis_m() * mean_motion_rad_s() *
           Vec3<T>(-cO * su - sO * cu * ci, -sO * su + cO * cu * ci, cu * si);
  }
};

/// Table 1 of the paper.
template <class T> CircularOrbit<T> table1_orbit() {
  return CircularOrbit<T>{deg_to_rad(T(87)), T(0), T(0), T(0), T(5615), mu_earth_m3_s2<T>()};
}

}  // namespace rcac::reference::magnetic
