// Earth rotation for System B (docs/MODEL.md §8): the field is evaluated Earth-fixed and rotated to
// inertial by the Earth rotation angle.
//
// Frames. "Inertial" is the celestial intermediate frame (z = the Earth's rotation axis, x = the
// celestial intermediate origin); "Earth-fixed" is the terrestrial one that rotates with the
// Earth by ERA about z. Precession–nutation (arcminutes over decades) and polar motion (< 1″) are
// left out: the paper's orbit is given in an Earth-equatorial frame without an epoch, and the
// field model's own error (~100 nT) is far larger than what those rotations change.
//
// Time. The epoch of t = 0 is a Julian date in UT1, taken equal to UTC: |UT1 − UTC| < 0.9 s by
// definition of UTC, i.e. an ERA error below 6.6e-5 rad (0.45 km along the ground track), and an
// option to change, not a physical choice of the paper.
#pragma once

#include "rcac/common/calendar.hpp"
#include "rcac/reference/scalar.hpp"
#include "rcac/reference/decimal.hpp"

#include <cmath>

namespace rcac::reference::magnetic {

/// Earth rotation angle (IERS Conventions 2003, Capitaine et al. 2000), radians in [0, 2π):
///   ERA = 2π (0.7790572732640 + 1.00273781191135448 D_U),  D_U = JD_UT1 − 2451545.0.
/// The Julian date comes in two parts (any split, as in ERFA's eraEra00) and is evaluated as ERFA
/// does, 2π (f + 0.7790572732640 + 0.00273781191135448 D_U) with f the sum of the fractional days
/// of the two parts: the whole days of 1.0 × D_U are multiples of 2π and are dropped before they
/// can cost precision.
template <class T> T earth_rotation_angle_rad(const T& jd_ut1_a, const T& jd_ut1_b) {
  using std::fmod;
  const T& d1 = jd_ut1_a < jd_ut1_b ? jd_ut1_a : jd_ut1_b;
  const T& d2 = jd_ut1_a < jd_ut1_b ? jd_ut1_b : jd_ut1_a;
  const T D_U = d1 + (d2 - T(2451545));
  const T f = fmod(d1, T(1)) + fmod(d2, T(1));
  const T two_pi = T(2) * pi<T>();
  T era = two_pi * (f + from_decimal<T>("0.7790572732640") + from_decimal<T>("0.00273781191135448") * D_U);
  era = fmod(era, two_pi);
  if (era < T(0)) era += two_pi;
  return era;
}

/// The Earth's rotation rate, dERA/dt = 2π × 1.00273781191135448 / 86400 s (rad/s).
template <class T> T earth_rotation_rate_rad_s() {
  return T(2) * pi<T>() * from_decimal<T>("1.00273781191135448") / T(86400);
}

/// Components in the Earth-fixed frame from inertial ones: r_E = R₃(ERA) r_I,
/// R₃(θ) = [[cos θ, sin θ, 0], [−sin θ, cos θ, 0], [0, 0, 1]]. Its transpose maps back.
template <class T> Mat3<T> inertial_to_earth_fixed(const T& era_rad) {
  using std::cos;
  using std::sin;
  const T c = cos(era_rad), s = sin(era_rad);
  Mat3<T> R;
  R << c, s, T(0),
      -s, c, T(0),
      T(0), T(0), T(1);
  return R;
}

/// Decimal year of a (two-part) Julian date: Y + (days since 1 January 0h of Y) / (days in Y),
/// the calendar reading the IGRF software uses for its time argument. 2010-01-01T00:00 → 2010.0.
template <class T> T decimal_year(const T& jd_a, const T& jd_b) {
  using std::floor;
  const T whole_a = floor(jd_a), whole_b = floor(jd_b);
  T frac = (jd_a - whole_a) + (jd_b - whole_b) + T(0.5);  // day count from noon → from midnight
  const T carry = floor(frac);
  frac -= carry;
  // The Julian day number whose civil day (midnight to midnight) contains the instant.
  const long long J = static_cast<long long>(whole_a) + static_cast<long long>(whole_b) + static_cast<long long>(carry);
  const long long Y = calendar::gregorian_year_of_jdn(J);
  const long long j0 = calendar::jdn_of_january_1(Y);
  const long long length = calendar::days_in_year(Y);
  return T(Y) + (T(J - j0) + frac) / T(length);
}

/// The epoch of t = 0: a Julian date (UT1 = UTC, see above) in two parts, the second for the
/// fraction of the day, so that t/86400 is added where it keeps its digits.
template <class T> struct Epoch {
  T jd_a;
  T jd_b;

  T earth_rotation_angle_rad(const T& t_s) const {
    return magnetic::earth_rotation_angle_rad(jd_a, T(jd_b + t_s / T(86400)));
  }
  T decimal_year(const T& t_s) const { return magnetic::decimal_year(jd_a, T(jd_b + t_s / T(86400))); }
};

/// Default epoch: 2010-01-01T00:00 UTC (JD 2455197.5, decimal year 2010.0). The paper (2013) used
/// IGRF-11 and gives no date. 2010.0 is IGRF-11's main-field epoch, so there IGRF-11 needs no
/// secular-variation extrapolation and IGRF-14's DGRF 2010 is the definitive revision of the same
/// model: the field closest to what the paper could have used. It is also a CHECK_VALUES date.
template <class T> Epoch<T> default_epoch() { return Epoch<T>{T(2455197.5), T(0)}; }

}  // namespace rcac::reference::magnetic
