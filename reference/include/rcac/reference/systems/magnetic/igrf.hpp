// IGRF main field in the reference path (System B, docs/MODEL.md §8), templated over the scalar T.
//
// The field is B = −∇V with the scalar potential (geocentric spherical r, θ = colatitude, λ = east
// longitude; reference radius a = 6371.2 km)
//   V(r, θ, λ) = a Σ_{n=1}^{13} (a/r)^{n+1} Σ_{m=0}^{n} (g_n^m cos mλ + h_n^m sin mλ) P_n^m(cos θ),
// where g, h are the Gauss coefficients of the table data/magnetic/igrf/igrf14coeffs.txt (nT) and P_n^m the
// Schmidt semi-normalized associated Legendre functions. Components are returned as the IGRF
// software does: X = north = −B_θ, Y = east = B_φ, Z = down = −B_r, in nT.
//
// Time: the coefficients are linear in time between the 5-year epochs (1900.0 … 2025.0); after the
// last epoch the secular-variation column (nT/yr) extrapolates, for the 5 years of validity of the
// last model (to 2030.0). Other dates are refused.
#pragma once

#include "rcac/reference/systems/magnetic/igrf_table.hpp"
#include "rcac/common/errors.hpp"  // rcac::InputError
#include "rcac/reference/scalar.hpp"
#include "rcac/reference/decimal.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcac::reference::magnetic {

/// Largest degree and order of IGRF-14 (of every generation since 2000.0; earlier ones stop at 10).
inline constexpr int kIgrfDegree = 13;

/// IGRF reference radius a = 6371.2 km (the sphere of the expansion, not an ellipsoid).
template <class T> T igrf_reference_radius_km() { return from_decimal<T>("6371.2"); }
/// WGS84, as the IGRF reference software uses it for geodetic input: a = 6378.137 km, f = 1/298.257223563.
template <class T> T wgs84_equatorial_radius_km() { return from_decimal<T>("6378.137"); }
template <class T> T wgs84_flattening() { return T(1) / from_decimal<T>("298.257223563"); }

/// [n][m] for 0 ≤ m ≤ n ≤ 13; entries with m > n stay zero.
template <class T> using DegreeOrderArray = std::array<std::array<T, kIgrfDegree + 1>, kIgrfDegree + 1>;

/// Gauss coefficients (nT) of one model at one date.
template <class T> struct GaussCoefficients {
  DegreeOrderArray<T> g{}, h{};  ///< g[n][m] multiplies cos mλ, h[n][m] sin mλ; n = 0 and h[n][0] are zero
  T decimal_year{};
};

/// The IGRF table converted into T: every epoch's coefficients and the secular variation.
template <class T> class IgrfModel {
 public:
  /// Converts each printed value directly from its decimal text into T (via decimal.hpp), so that
  /// in mp50 the coefficients are the published decimals, not their double roundings.
  explicit IgrfModel(const rcac::magnetic::IgrfTable& table) {
    if (table.max_degree != kIgrfDegree)
      throw std::runtime_error("IGRF table: degree " + std::to_string(table.max_degree) + ", expected 13");
    if (table.epochs.size() < 2) throw std::runtime_error("IGRF table: fewer than two epochs");
    for (const std::string& e : table.epochs) epochs_.push_back(from_decimal<T>(e));
    step_years_ = epochs_[1] - epochs_[0];
    // The interpolation below finds the interval by division, so the epochs must be evenly spaced.
    for (std::size_t i = 1; i < epochs_.size(); ++i)
      if (epochs_[i] - epochs_[i - 1] != step_years_)
        throw std::runtime_error("IGRF table: epochs are not evenly spaced");
    per_epoch_.resize(epochs_.size());
    for (std::size_t i = 0; i < epochs_.size(); ++i) per_epoch_[i].decimal_year = epochs_[i];
    for (const rcac::magnetic::IgrfRow& r : table.rows) {
      for (std::size_t i = 0; i < epochs_.size(); ++i)
        slot(per_epoch_[i], r) = from_decimal<T>(r.epoch_values_nT[i]);
      slot(sv_nT_per_yr_, r) = from_decimal<T>(r.secular_variation_nT_per_yr);
    }
  }

  /// IGRF-14 from the table built into the library, converted once per scalar type.
  static const IgrfModel& igrf14() {
    static const IgrfModel model(rcac::magnetic::igrf14_table());
    return model;
  }

  T first_year() const { return epochs_.front(); }
  /// End of validity: the last model's epoch plus one interval (2030.0 for IGRF-14).
  T last_year() const { return epochs_.back() + step_years_; }
  const GaussCoefficients<T>& epoch(std::size_t i) const { return per_epoch_.at(i); }
  const GaussCoefficients<T>& secular_variation_nT_per_yr() const { return sv_nT_per_yr_; }

  /// The coefficients at a decimal year in [first_year, last_year]; throws InputError("decimal_year").
  GaussCoefficients<T> at(const T& decimal_year) const {
    using std::floor;
    if (!(decimal_year >= first_year() && decimal_year <= last_year()))  // also refuses NaN
      throw InputError("decimal_year", "IGRF-14 is defined for 1900.0 to 2030.0 only");
    GaussCoefficients<T> out;
    out.decimal_year = decimal_year;
    const std::size_t last = epochs_.size() - 1;
    if (decimal_year >= epochs_[last]) {
      // After the last epoch: g(t) = g(t_last) + (t − t_last) ġ (the SV column).
      const T dt = decimal_year - epochs_[last];
      for_each_nm([&](int n, int m) {
        out.g[n][m] = per_epoch_[last].g[n][m] + dt * sv_nT_per_yr_.g[n][m];
        out.h[n][m] = per_epoch_[last].h[n][m] + dt * sv_nT_per_yr_.h[n][m];
      });
      return out;
    }
    // Between epochs i and i+1: g(t) = g_i + f (g_{i+1} − g_i), f = (t − t_i)/Δ ∈ [0, 1). Before
    // 2000.0 the table prints 0 for n = 11…13, so 1995–2000 ramps those up from zero, as the IGRF
    // reference software does.
    std::size_t i = static_cast<std::size_t>(floor((decimal_year - epochs_[0]) / step_years_));
    if (i >= last) i = last - 1;
    if (decimal_year < epochs_[i]) --i;  // guards the division's rounding at an epoch
    const T f = (decimal_year - epochs_[i]) / step_years_;
    const GaussCoefficients<T>& a = per_epoch_[i];
    const GaussCoefficients<T>& b = per_epoch_[i + 1];
    for_each_nm([&](int n, int m) {
      out.g[n][m] = a.g[n][m] + f * (b.g[n][m] - a.g[n][m]);
      out.h[n][m] = a.h[n][m] + f * (b.h[n][m] - a.h[n][m]);
    });
    return out;
  }

 private:
  template <class F> static void for_each_nm(F&& f) {
    for (int n = 1; n <= kIgrfDegree; ++n)
      for (int m = 0; m <= n; ++m) f(n, m);
  }
  static T& slot(GaussCoefficients<T>& c, const rcac::magnetic::IgrfRow& r) {
    return r.kind == 'g' ? c.g[r.n][r.m] : c.h[r.n][r.m];
  }

  std::vector<T> epochs_;
  T step_years_{};
  std::vector<GaussCoefficients<T>> per_epoch_;
  GaussCoefficients<T> sv_nT_per_yr_;
};

/// Schmidt semi-normalized associated Legendre functions of cos θ and their θ-derivatives.
///
/// Normalization (the IGRF one, no Condon–Shortley phase):
///   P_n^m(cos θ) = P_{n,m}(cos θ)                          for m = 0,
///   P_n^m(cos θ) = sqrt(2 (n−m)! / (n+m)!) P_{n,m}(cos θ)  for m ≥ 1,
/// with P_{n,m}(x) = (1 − x²)^{m/2} dᵐP_n(x)/dxᵐ and P_n the Legendre polynomial.
///
/// Recursion (derived from the unnormalized one, (n−m) P_{n,m} = (2n−1) x P_{n−1,m} − (n+m−1) P_{n−2,m}):
///   P_0^0 = 1,  P_1^1 = sin θ,  P_n^n = sqrt((2n−1)/(2n)) sin θ P_{n−1}^{n−1}            (n ≥ 2),
///   P_n^m = [(2n−1) cos θ P_{n−1}^m − sqrt((n−1)² − m²) P_{n−2}^m] / sqrt(n² − m²)     (n > m),
/// with P_{m−1}^m = 0. The derivatives follow by differentiating the same recursions, and
/// P_n^m / sin θ (m ≥ 1) by the same recursions started at P_1^1 / sin θ = 1: every P_n^m with
/// m ≥ 1 carries a factor sinᵐ θ, so this quotient is a polynomial, finite at the poles, and the
/// east component needs no division by sin θ.
template <class T> struct SchmidtLegendre {
  DegreeOrderArray<T> P{};           ///< P_n^m(cos θ)
  DegreeOrderArray<T> dP_dtheta{};   ///< dP_n^m / dθ
  DegreeOrderArray<T> P_over_sin{};  ///< P_n^m / sin θ for m ≥ 1 (m = 0 unused, zero)
};

template <class T> SchmidtLegendre<T> schmidt_legendre(const T& cos_theta, const T& sin_theta) {
  using std::sqrt;
  const T& c = cos_theta;
  const T& s = sin_theta;
  SchmidtLegendre<T> L;
  L.P[0][0] = T(1);
  L.P[1][1] = s;
  L.dP_dtheta[1][1] = c;
  L.P_over_sin[1][1] = T(1);
  for (int n = 1; n <= kIgrfDegree; ++n) {
    if (n >= 2) {
      const T k = sqrt(T(2 * n - 1) / T(2 * n));
      L.P[n][n] = k * s * L.P[n - 1][n - 1];
      L.dP_dtheta[n][n] = k * (c * L.P[n - 1][n - 1] + s * L.dP_dtheta[n - 1][n - 1]);
      L.P_over_sin[n][n] = k * s * L.P_over_sin[n - 1][n - 1];
    }
    for (int m = 0; m < n; ++m) {
      const T root = sqrt(T(n * n - m * m));
      const T a = T(2 * n - 1) / root;
      const T b = sqrt(T((n - 1) * (n - 1) - m * m)) / root;  // zero when n = m + 1
      const bool has_nm2 = n - 2 >= m;
      const T P2 = has_nm2 ? L.P[n - 2][m] : T(0);
      const T dP2 = has_nm2 ? L.dP_dtheta[n - 2][m] : T(0);
      L.P[n][m] = a * c * L.P[n - 1][m] - b * P2;
      L.dP_dtheta[n][m] = a * (c * L.dP_dtheta[n - 1][m] - s * L.P[n - 1][m]) - b * dP2;
      if (m >= 1) {
        const T Q2 = has_nm2 ? L.P_over_sin[n - 2][m] : T(0);
        L.P_over_sin[n][m] = a * c * L.P_over_sin[n - 1][m] - b * Q2;
      }
    }
  }
  return L;
}

namespace detail {

template <class T> T require_finite(const T& v, const char* field) {
  using std::isfinite;
  using boost::multiprecision::isfinite;
  if (!isfinite(v)) throw InputError(field, "is not finite");
  return v;
}

/// (X, Y, Z) in nT at geocentric radius r (km), colatitude given by its cosine and sine, longitude λ.
template <class T>
Vec3<T> xyz_from_cos_sin_nT(const GaussCoefficients<T>& k, const T& radius_km, const T& cos_theta,
                            const T& sin_theta, const T& longitude_rad) {
  using std::cos;
  using std::sin;
  const SchmidtLegendre<T> L = schmidt_legendre(cos_theta, sin_theta);
  const T ratio = igrf_reference_radius_km<T>() / radius_km;
  std::array<T, kIgrfDegree + 1> cos_m{}, sin_m{};
  for (int m = 0; m <= kIgrfDegree; ++m) {
    cos_m[m] = cos(T(m) * longitude_rad);
    sin_m[m] = sin(T(m) * longitude_rad);
  }
  // B_r = Σ (a/r)^{n+2} (n+1) Σ_m (g cos mλ + h sin mλ) P_n^m
  // B_θ = −Σ (a/r)^{n+2} Σ_m (g cos mλ + h sin mλ) dP_n^m/dθ
  // B_φ = Σ (a/r)^{n+2} Σ_m m (g sin mλ − h cos mλ) P_n^m / sin θ
  T B_r(0), B_theta(0), B_phi(0);
  T ratio_pow = ratio * ratio;  // (a/r)^{n+2} at n = 0
  for (int n = 1; n <= kIgrfDegree; ++n) {
    ratio_pow *= ratio;
    T sum_r(0), sum_theta(0), sum_phi(0);
    for (int m = 0; m <= n; ++m) {
      const T gc_hs = k.g[n][m] * cos_m[m] + k.h[n][m] * sin_m[m];
      sum_r += gc_hs * L.P[n][m];
      sum_theta += gc_hs * L.dP_dtheta[n][m];
      if (m >= 1) sum_phi += T(m) * (k.g[n][m] * sin_m[m] - k.h[n][m] * cos_m[m]) * L.P_over_sin[n][m];
    }
    B_r += ratio_pow * T(n + 1) * sum_r;
    B_theta -= ratio_pow * sum_theta;
    B_phi += ratio_pow * sum_phi;
  }
  return Vec3<T>(-B_theta, B_phi, -B_r);
}

}  // namespace detail

/// (X north, Y east, Z down) in nT at a geocentric point: radius (km, > 0), colatitude in [0, π],
/// east longitude (rad). At the poles the local north and east are those of the meridian λ.
template <class T>
Vec3<T> field_xyz_geocentric_nT(const GaussCoefficients<T>& k, const T& radius_km, const T& colatitude_rad,
                                const T& longitude_rad) {
  using std::cos;
  using std::sin;
  detail::require_finite(radius_km, "radius_km");
  detail::require_finite(colatitude_rad, "colatitude_rad");
  detail::require_finite(longitude_rad, "longitude_rad");
  if (!(radius_km > T(0))) throw InputError("radius_km", "must be > 0");
  // A few ulps of slack so that a pole given in degrees (deg_to_rad(180) may round above π) is accepted.
  const T slack = T(1) + T(8) * epsilon<T>();
  if (colatitude_rad < T(0) || colatitude_rad > pi<T>() * slack) throw InputError("colatitude_rad", "must be in [0, pi]");
  return detail::xyz_from_cos_sin_nT(k, radius_km, cos(colatitude_rad), sin(colatitude_rad), longitude_rad);
}

/// A geodetic (WGS84) point as geocentric spherical coordinates, plus the angle δ between the two
/// local verticals (geodetic latitude − geocentric latitude), as cos δ and sin δ.
template <class T> struct GeocentricFromGeodetic {
  T radius_km, cos_colatitude, sin_colatitude, cos_delta, sin_delta;
};

/// The IGRF reference software's conversion (gg_to_geo), exact for the ellipsoid: with geodetic
/// latitude φ, ρ² = a² cos²φ + b² sin²φ,
///   r² = h (h + 2ρ) + (a⁴ cos²φ + b⁴ sin²φ)/ρ²,  cos δ = (h + ρ)/r,  sin δ = (a² − b²) sin φ cos φ/(ρ r),
/// and the geocentric colatitude θ = (π/2 − φ) + δ, kept as its cosine and sine (no acos, so the
/// poles lose no digits).
template <class T>
GeocentricFromGeodetic<T> geodetic_to_geocentric(const T& latitude_rad, const T& height_km) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T a = wgs84_equatorial_radius_km<T>();
  const T b = a * (T(1) - wgs84_flattening<T>());
  const T a2 = a * a, b2 = b * b;
  // Below h = −b²/a (≈ −6335 km) the normal can cross the axis or the equator plane before the
  // point, so (φ, h) no longer name one point the way geodetic coordinates mean.
  if (!(height_km > -b2 / a)) throw InputError("height_km", "must be above -b^2/a (about -6335 km)");
  const T sin_lat = sin(latitude_rad), cos_lat = cos(latitude_rad);  // cos, sin of geodetic colatitude
  const T s2 = cos_lat * cos_lat, c2 = sin_lat * sin_lat;
  const T rho = sqrt(a2 * s2 + b2 * c2);
  const T r2 = height_km * (height_km + T(2) * rho) + (a2 * a2 * s2 + b2 * b2 * c2) / (rho * rho);
  if (!(r2 > T(0))) throw InputError("height_km", "puts the point at or below the Earth's centre");
  const T r = sqrt(r2);
  GeocentricFromGeodetic<T> g;
  g.radius_km = r;
  g.cos_delta = (height_km + rho) / r;
  g.sin_delta = (a2 - b2) * sin_lat * cos_lat / (rho * r);
  g.cos_colatitude = sin_lat * g.cos_delta - cos_lat * g.sin_delta;
  g.sin_colatitude = cos_lat * g.cos_delta + sin_lat * g.sin_delta;
  return g;
}

/// (X north, Y east, Z down) in nT in the geodetic (WGS84) local frame at geodetic latitude in
/// [−π/2, π/2], east longitude (rad) and height above the ellipsoid (km): evaluated at the
/// equivalent geocentric point, then rotated by δ about the east axis, as the IGRF software does:
///   X_gd = X cos δ + Z sin δ,  Z_gd = Z cos δ − X sin δ.
template <class T>
Vec3<T> field_xyz_geodetic_nT(const GaussCoefficients<T>& k, const T& latitude_rad, const T& longitude_rad,
                              const T& height_km) {
  detail::require_finite(latitude_rad, "latitude_rad");
  detail::require_finite(longitude_rad, "longitude_rad");
  detail::require_finite(height_km, "height_km");
  const T limit = pi<T>() / T(2) * (T(1) + T(8) * epsilon<T>());  // slack as for the colatitude
  if (latitude_rad < -limit || latitude_rad > limit)
    throw InputError("latitude_rad", "must be in [-pi/2, pi/2]");
  const GeocentricFromGeodetic<T> gc = geodetic_to_geocentric(latitude_rad, height_km);
  const Vec3<T> b = detail::xyz_from_cos_sin_nT(k, gc.radius_km, gc.cos_colatitude, gc.sin_colatitude, longitude_rad);
  return Vec3<T>(b(0) * gc.cos_delta + b(2) * gc.sin_delta, b(1), b(2) * gc.cos_delta - b(0) * gc.sin_delta);
}

/// The field vector (nT) in Earth-fixed Cartesian components at an Earth-fixed position (m):
///   B = B_r r̂ + B_θ θ̂ + B_φ φ̂,  r̂ = (sθ cλ, sθ sλ, cθ), θ̂ = (cθ cλ, cθ sλ, −sθ), φ̂ = (−sλ, cλ, 0).
/// On the axis λ is taken as 0; the vector does not depend on it there (the field is smooth).
template <class T>
Vec3<T> field_earth_fixed_nT(const GaussCoefficients<T>& k, const Vec3<T>& position_earth_fixed_m) {
  using std::atan2;
  using std::sqrt;
  if (!all_finite(position_earth_fixed_m)) throw InputError("position_m", "is not finite");
  const T x = position_earth_fixed_m(0), y = position_earth_fixed_m(1), z = position_earth_fixed_m(2);
  const T p = sqrt(x * x + y * y);
  const T r = sqrt(p * p + z * z);
  if (!(r > T(0))) throw InputError("position_m", "radius must be > 0");
  const T ct = z / r, st = p / r;
  const T cl = p > T(0) ? x / p : T(1), sl = p > T(0) ? y / p : T(0);
  const T lon = p > T(0) ? atan2(y, x) : T(0);
  const Vec3<T> xyz = detail::xyz_from_cos_sin_nT(k, r / T(1000), ct, st, lon);
  const T B_r = -xyz(2), B_theta = -xyz(0), B_phi = xyz(1);
  return Vec3<T>(B_r * st * cl + B_theta * ct * cl - B_phi * sl,
                 B_r * st * sl + B_theta * ct * sl + B_phi * cl,
                 B_r * ct - B_theta * st);
}

/// The scalar potential V(r, θ, λ) of the header's formula, in nT·km, at an Earth-fixed position (m).
/// Not used by the simulation: the proof check differentiates it numerically and compares −∇V with
/// field_earth_fixed_nT, so it is written from the formula for V alone (it uses P_n^m, none of the
/// derivative recursions).
template <class T> T potential_nT_km(const GaussCoefficients<T>& k, const Vec3<T>& position_earth_fixed_m) {
  using std::atan2;
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  const T x = position_earth_fixed_m(0), y = position_earth_fixed_m(1), z = position_earth_fixed_m(2);
  const T p = sqrt(x * x + y * y);
  const T r_km = sqrt(p * p + z * z) / T(1000);
  const SchmidtLegendre<T> L = schmidt_legendre(T(z / (r_km * T(1000))), T(p / (r_km * T(1000))));
  const T lon = atan2(y, x);
  const T a = igrf_reference_radius_km<T>();
  T V(0);
  for (int n = 1; n <= kIgrfDegree; ++n) {
    T sum(0);
    for (int m = 0; m <= n; ++m) sum += (k.g[n][m] * cos(T(m) * lon) + k.h[n][m] * sin(T(m) * lon)) * L.P[n][m];
    V += pow(a / r_km, n + 1) * sum;
  }
  return a * V;
}

/// Convenience: IGRF-14 at a decimal year (throws InputError("decimal_year") outside 1900–2030).
template <class T> GaussCoefficients<T> igrf14_at(const T& decimal_year) {
  return IgrfModel<T>::igrf14().at(decimal_year);
}

}  // namespace rcac::reference::magnetic
