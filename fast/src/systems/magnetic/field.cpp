#include "rcac/fast/systems/magnetic/field.hpp"

#include "rcac/reference/systems/magnetic/igrf_table.hpp"
#include "rcac/common/errors.hpp"  // rcac::InputError

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/SphericalHarmonic.hpp>
#include <erfa.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace rcac::fast::magnetic {
namespace {

constexpr int kN = 13;                                // IGRF-14 degree and order
constexpr double kReferenceRadius_m = 6371.2e3;       // a = 6371.2 km
constexpr int kCSize = (kN + 1) * (kN + 2) / 2;       // C_nm, n = 0…N, m = 0…n
constexpr int kSSize = kN * (kN + 1) / 2;             // S_nm, m ≥ 1

// GeographicLib's "column-major" layout: (n, m) at m N − m(m − 1)/2 + n; S without its m = 0 column.
constexpr int c_index(int n, int m) { return m * kN - m * (m - 1) / 2 + n; }
constexpr int s_index(int n, int m) { return c_index(n, m) - (kN + 1); }

// The table in double, in GeographicLib's layout: one (C, S) pair per epoch and the SV (nT/yr).
struct Table {
  std::vector<double> epochs;
  double step = 5.0, first = 0.0, last = 0.0;  // [first, last] = validity, last = last epoch + step
  std::vector<std::vector<double>> C, S;
  std::vector<double> C_sv, S_sv;

  Table() {
    const rcac::magnetic::IgrfTable& t = rcac::magnetic::igrf14_table();
    if (t.max_degree != kN) throw std::runtime_error("IGRF table: degree is not 13");
    for (const std::string& e : t.epochs) epochs.push_back(std::strtod(e.c_str(), nullptr));
    step = epochs[1] - epochs[0];
    first = epochs.front();
    last = epochs.back() + step;
    C.assign(epochs.size(), std::vector<double>(kCSize, 0.0));
    S.assign(epochs.size(), std::vector<double>(kSSize, 0.0));
    C_sv.assign(kCSize, 0.0);
    S_sv.assign(kSSize, 0.0);
    for (const rcac::magnetic::IgrfRow& r : t.rows) {
      // strtod rounds each printed decimal correctly to double.
      for (std::size_t i = 0; i < epochs.size(); ++i) {
        const double v = std::strtod(r.epoch_values_nT[i].c_str(), nullptr);
        (r.kind == 'g' ? C[i][c_index(r.n, r.m)] : S[i][s_index(r.n, r.m)]) = v;
      }
      const double sv = std::strtod(r.secular_variation_nT_per_yr.c_str(), nullptr);
      (r.kind == 'g' ? C_sv[c_index(r.n, r.m)] : S_sv[s_index(r.n, r.m)]) = sv;
    }
  }
};

const Table& table() {
  static const Table t;
  return t;
}

void require_finite(double v, const char* field) {
  if (!std::isfinite(v)) throw InputError(field, "is not finite");
}

void require_position(const Eigen::Vector3d& p) {
  if (!p.allFinite()) throw InputError("position_m", "is not finite");
  if (!(p.squaredNorm() > 0.0)) throw InputError("position_m", "radius must be > 0");
}

}  // namespace

// The recursion coefficients of Cunningham's V_nm, W_nm (Montenbruck & Gill, Satellite Orbits,
// eqs. 3.29–3.31), n ≤ N + 1: V_nm = f_nm z0 V_{n−1,m} − g_nm ρ V_{n−2,m}, and the factors
// k_nm = √(2 (n−m)! / (n+m)!) (1 for m = 0) that turn Schmidt semi-normalized Gauss
// coefficients into unnormalized ones.
struct Recursion {
  double f[kN + 2][kN + 2] = {}, g[kN + 2][kN + 2] = {}, k[kN + 1][kN + 1] = {};
  Recursion() {
    for (int m = 0; m <= kN + 1; ++m)
      for (int n = m + 1; n <= kN + 1; ++n) {
        f[n][m] = double(2 * n - 1) / double(n - m);
        g[n][m] = double(n + m - 1) / double(n - m);
      }
    for (int n = 0; n <= kN; ++n)
      for (int m = 0; m <= n; ++m) {
        long double ratio = 1.0L;  // (n−m)! / (n+m)! = 1 / ((n−m+1) ⋯ (n+m))
        for (int j = n - m + 1; j <= n + m; ++j) ratio /= j;
        k[n][m] = m == 0 ? 1.0 : static_cast<double>(std::sqrt(2.0L * ratio));
      }
  }
};
const Recursion& recursion() {
  static const Recursion r;
  return r;
}

struct IgrfField::Impl {
  double year = 0.0;
  double g_unnorm[kN + 1][kN + 1] = {}, h_unnorm[kN + 1][kN + 1] = {};  ///< [n][m], nT, from C and S
  std::vector<double> C = std::vector<double>(kCSize, 0.0);
  std::vector<double> S = std::vector<double>(kSSize, 0.0);
  // Holds iterators into C and S: they are overwritten in place by set_year, never reallocated.
  GeographicLib::SphericalHarmonic harmonic{C, S, kN, kReferenceRadius_m, GeographicLib::SphericalHarmonic::SCHMIDT};

  Impl() = default;
  Impl(const Impl& o) : year(o.year), C(o.C), S(o.S) { unnormalize(); }  // the harmonic is rebuilt on the copy's vectors
  Impl& operator=(const Impl&) = delete;

  void set_year(double y) {
    interpolate(y);
    unnormalize();
  }
  void unnormalize() {
    const Recursion& r = recursion();
    for (int n = 1; n <= kN; ++n)
      for (int m = 0; m <= n; ++m) {
        g_unnorm[n][m] = r.k[n][m] * C[c_index(n, m)];
        h_unnorm[n][m] = m == 0 ? 0.0 : r.k[n][m] * S[s_index(n, m)];
      }
  }
  void interpolate(double y) {
    const Table& t = table();
    if (!(y >= t.first && y <= t.last))  // also refuses NaN
      throw InputError("decimal_year", "IGRF-14 is defined for 1900.0 to 2030.0 only");
    year = y;
    const std::size_t last = t.epochs.size() - 1;
    if (y >= t.epochs[last]) {  // g(t) = g(t_last) + (t − t_last) ġ
      const double dt = y - t.epochs[last];
      for (int k = 0; k < kCSize; ++k) C[k] = t.C[last][k] + dt * t.C_sv[k];
      for (int k = 0; k < kSSize; ++k) S[k] = t.S[last][k] + dt * t.S_sv[k];
      return;
    }
    std::size_t i = static_cast<std::size_t>(std::floor((y - t.epochs[0]) / t.step));
    if (i >= last) i = last - 1;
    if (y < t.epochs[i]) --i;
    const double f = (y - t.epochs[i]) / t.step;  // g = g_i + f (g_{i+1} − g_i)
    for (int k = 0; k < kCSize; ++k) C[k] = t.C[i][k] + f * (t.C[i + 1][k] - t.C[i][k]);
    for (int k = 0; k < kSSize; ++k) S[k] = t.S[i][k] + f * (t.S[i + 1][k] - t.S[i][k]);
  }

  // B = −∇V with V = a Σ_n Σ_m (a/r)^{n+1} (g̃_nm cos mλ + h̃_nm sin mλ) P_nm(cos θ) = a Σ (g̃ V_nm + h̃ W_nm)
  // in Cunningham's Cartesian form: V_nm, W_nm by recursion from the position alone (no angles, no
  // pole singularity), and ∇ of each term from V, W of degree n + 1 (Montenbruck & Gill, eq. 3.33,
  // with GM/R → a, so the gradient's prefactor is a/a = 1). Unnormalized coefficients g̃ = k g
  // are safe in double to degree 14: |V_nm| ≤ (2m−1)!! ≈ 2e14 and k_nm ≥ 7e-14.
  Eigen::Vector3d field(double x_m, double y_m, double z_m) const {
    constexpr int M = kN + 1;  // V, W to degree and order N + 1
    constexpr double a = kReferenceRadius_m;
    const Recursion& rc = recursion();
    const double r2 = x_m * x_m + y_m * y_m + z_m * z_m;
    const double x0 = a * x_m / r2, y0 = a * y_m / r2, z0 = a * z_m / r2, rho = a * a / r2;
    double V[M + 1][M + 1], W[M + 1][M + 1];
    V[0][0] = a / std::sqrt(r2);
    W[0][0] = 0.0;
    for (int m = 0; m <= M; ++m) {
      if (m > 0) {
        V[m][m] = (2 * m - 1) * (x0 * V[m - 1][m - 1] - y0 * W[m - 1][m - 1]);
        W[m][m] = (2 * m - 1) * (x0 * W[m - 1][m - 1] + y0 * V[m - 1][m - 1]);
      }
      if (m < M) {
        V[m + 1][m] = rc.f[m + 1][m] * z0 * V[m][m];
        W[m + 1][m] = rc.f[m + 1][m] * z0 * W[m][m];
      }
      for (int n = m + 2; n <= M; ++n) {
        V[n][m] = rc.f[n][m] * z0 * V[n - 1][m] - rc.g[n][m] * rho * V[n - 2][m];
        W[n][m] = rc.f[n][m] * z0 * W[n - 1][m] - rc.g[n][m] * rho * W[n - 2][m];
      }
    }
    double gx = 0.0, gy = 0.0, gz = 0.0;  // ∇V (nT)
    for (int n = 1; n <= kN; ++n) {
      const double C0 = g_unnorm[n][0];
      gx -= C0 * V[n + 1][1];
      gy -= C0 * W[n + 1][1];
      gz -= (n + 1) * C0 * V[n + 1][0];
      for (int m = 1; m <= n; ++m) {
        const double C = g_unnorm[n][m], S = h_unnorm[n][m];
        const double f = double((n - m + 2) * (n - m + 1));
        gx += 0.5 * ((-C * V[n + 1][m + 1] - S * W[n + 1][m + 1]) + f * (C * V[n + 1][m - 1] + S * W[n + 1][m - 1]));
        gy += 0.5 * ((-C * W[n + 1][m + 1] + S * V[n + 1][m + 1]) + f * (-C * W[n + 1][m - 1] + S * V[n + 1][m - 1]));
        gz += (n - m + 1) * (-C * V[n + 1][m] - S * W[n + 1][m]);
      }
    }
    return Eigen::Vector3d(-gx, -gy, -gz);
  }

  // The same field by GeographicLib's Clenshaw summation: it sums Σ (a/r)^{n+1} (…) and its
  // gradient (1/m), so B (nT) = −a ∇(that sum), with a in metres.
  Eigen::Vector3d field_clenshaw(double x_m, double y_m, double z_m) const {
    double gx, gy, gz;
    harmonic(x_m, y_m, z_m, gx, gy, gz);
    return Eigen::Vector3d(-kReferenceRadius_m * gx, -kReferenceRadius_m * gy, -kReferenceRadius_m * gz);
  }
};

IgrfField::IgrfField(double decimal_year) : impl_(std::make_unique<Impl>()) { impl_->set_year(decimal_year); }
IgrfField::IgrfField(const IgrfField& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
IgrfField& IgrfField::operator=(const IgrfField& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
IgrfField::IgrfField(IgrfField&&) noexcept = default;
IgrfField& IgrfField::operator=(IgrfField&&) noexcept = default;
IgrfField::~IgrfField() = default;

void IgrfField::set_decimal_year(double y) { impl_->set_year(y); }
double IgrfField::decimal_year() const { return impl_->year; }

Eigen::Vector3d IgrfField::earth_fixed_nT(const Eigen::Vector3d& p) const {
  require_position(p);
  return impl_->field(p(0), p(1), p(2));
}

Eigen::Vector3d IgrfField::earth_fixed_clenshaw_nT(const Eigen::Vector3d& p) const {
  require_position(p);
  return impl_->field_clenshaw(p(0), p(1), p(2));
}

Eigen::Vector3d IgrfField::xyz_geocentric_nT(double radius_km, double colatitude_rad, double longitude_rad) const {
  require_finite(radius_km, "radius_km");
  require_finite(colatitude_rad, "colatitude_rad");
  require_finite(longitude_rad, "longitude_rad");
  if (!(radius_km > 0.0)) throw InputError("radius_km", "must be > 0");
  if (colatitude_rad < 0.0 || colatitude_rad > M_PI * (1.0 + 8.0 * 2.2204460492503131e-16))
    throw InputError("colatitude_rad", "must be in [0, pi]");
  const double ct = std::cos(colatitude_rad), st = std::sin(colatitude_rad);
  const double cl = std::cos(longitude_rad), sl = std::sin(longitude_rad);
  const double r = radius_km * 1e3;
  const Eigen::Vector3d B = impl_->field(r * st * cl, r * st * sl, r * ct);
  // Local spherical basis r̂, θ̂ (south), φ̂ (east); X = −B_θ, Y = B_φ, Z = −B_r.
  const Eigen::Vector3d r_hat(st * cl, st * sl, ct), theta_hat(ct * cl, ct * sl, -st), phi_hat(-sl, cl, 0.0);
  return Eigen::Vector3d(-B.dot(theta_hat), B.dot(phi_hat), -B.dot(r_hat));
}

Eigen::Vector3d IgrfField::xyz_geodetic_nT(double latitude_rad, double longitude_rad, double height_km) const {
  require_finite(latitude_rad, "latitude_rad");
  require_finite(longitude_rad, "longitude_rad");
  require_finite(height_km, "height_km");
  if (std::abs(latitude_rad) > M_PI / 2 * (1.0 + 8.0 * 2.2204460492503131e-16))
    throw InputError("latitude_rad", "must be in [-pi/2, pi/2]");
  // The reference's bound (igrf.hpp): below −b²/a the geodetic coordinates are not one-to-one.
  const double a_km = 6378.137, b_km = a_km * (1.0 - 1.0 / 298.257223563);
  if (!(height_km > -b_km * b_km / a_km)) throw InputError("height_km", "must be above -b^2/a (about -6335 km)");
  const double lat_deg = latitude_rad * (180.0 / M_PI), lon_deg = longitude_rad * (180.0 / M_PI);
  double x, y, z;
  GeographicLib::Geocentric::WGS84().Forward(lat_deg, lon_deg, height_km * 1e3, x, y, z);
  const Eigen::Vector3d B = impl_->field(x, y, z);
  // Geodetic local basis (the columns of Geocentric's rotation matrix): east, north, up.
  const double cp = std::cos(latitude_rad), sp = std::sin(latitude_rad);
  const double cl = std::cos(longitude_rad), sl = std::sin(longitude_rad);
  const Eigen::Vector3d east(-sl, cl, 0.0), north(-sp * cl, -sp * sl, cp), up(cp * cl, cp * sl, sp);
  return Eigen::Vector3d(B.dot(north), B.dot(east), -B.dot(up));
}

double earth_rotation_angle_rad(double jd_ut1_a, double jd_ut1_b) { return eraEra00(jd_ut1_a, jd_ut1_b); }

double decimal_year(double jd_a, double jd_b) {
  int iy, im, id;
  double fd;
  if (eraJd2cal(jd_a, jd_b, &iy, &im, &id, &fd) != 0) throw InputError("julian_date", "outside ERFA's calendar range");
  double m0a, m0b, m1a, m1b;  // MJD of 1 January of this year and of the next, 0h
  eraCal2jd(iy, 1, 1, &m0a, &m0b);
  eraCal2jd(iy + 1, 1, 1, &m1a, &m1b);
  const double start_jd = m0a + m0b;  // = 2400000.5 + MJD
  const double days = (jd_a - start_jd) + jd_b;
  return iy + days / ((m1a + m1b) - start_jd);
}

Eigen::Matrix3d inertial_to_earth_fixed(double era_rad) {
  const double c = std::cos(era_rad), s = std::sin(era_rad);
  Eigen::Matrix3d R;
  R << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

}  // namespace rcac::fast::magnetic
