// System B physics (docs/MODEL.md §8): the IGRF-14 field in the reference path (long double) and the
// fast path (GeographicLib, double), the Table 1 orbit and the Earth rotation angle.
// The 50-digit instantiation is checked in test_magnetic_field_mp50.cpp (compiled separately).
#include <gtest/gtest.h>

#include "rcac/reference/systems/magnetic/igrf_table.hpp"
#include "rcac/common/noise.hpp"
#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/magnetic/orbit.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
#include "rcac/reference/systems/magnetic/orbit.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace rcac {
namespace {

using LD = long double;
namespace ref = rcac::reference::magnetic;
namespace fst = rcac::fast::magnetic;
using rcac::reference::from_decimal;

std::string read_project_file(const std::string& relative) {
  std::ifstream in(std::string(RCAC_SOURCE_DIR) + "/" + relative, std::ios::binary);
  EXPECT_TRUE(in.good()) << relative;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// ---- the published check values, read from the project's copy of CHECK_VALUES.md ----
struct CheckValue {
  std::string year, colat_deg, lon_deg, radius_km;  // as printed: converted per precision
  double X, Y, Z;
};

std::vector<CheckValue> check_values() {
  std::istringstream in(read_project_file("data/magnetic/igrf/CHECK_VALUES.md"));
  std::vector<CheckValue> out;
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 2 || line[0] != '|' || !std::isdigit(static_cast<unsigned char>(line[2]))) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string c; std::getline(row, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      if (b != std::string::npos) cells.push_back(c.substr(b, e - b + 1));
    }
    if (cells.size() != 7) continue;
    out.push_back({cells[0], cells[1], cells[2], cells[3], std::stod(cells[4]), std::stod(cells[5]), std::stod(cells[6])});
  }
  return out;
}

double max_abs_diff(const Eigen::Vector3d& a, double X, double Y, double Z) {
  return std::max({std::abs(a(0) - X), std::abs(a(1) - Y), std::abs(a(2) - Z)});
}

// Geodetic (WGS84) latitude and height of a geocentric point, by the classical fixed-point
// iteration in long double (independent of both paths' conversions).
struct Geodetic {
  LD lat_rad, height_km;
};
Geodetic geocentric_to_geodetic(LD radius_km, LD colat_rad) {
  const LD a = ref::wgs84_equatorial_radius_km<LD>(), f = ref::wgs84_flattening<LD>();
  const LD e2 = f * (2 - f);
  const LD p = radius_km * std::sin(colat_rad), z = radius_km * std::cos(colat_rad);
  LD lat = std::atan2(z, p * (1 - e2)), h = 0;
  for (int k = 0; k < 50; ++k) {
    const LD N = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
    h = p / std::cos(lat) - N;
    lat = std::atan2(z, p * (1 - e2 * N / (N + h)));
  }
  return {lat, h};
}

TEST(MagneticTable, EmbeddedTextIsTheProjectCopyWithItsRecordedMd5) {
  EXPECT_EQ(std::string(rcac::magnetic::igrf14_text()), read_project_file("data/magnetic/igrf/igrf14coeffs.txt"));
  EXPECT_EQ(std::string(rcac::magnetic::igrf14_md5()), "3606931c15c9234d9ba8e2e91b729cb0");
  EXPECT_NE(read_project_file("data/magnetic/igrf/SOURCE.md").find("3606931c15c9234d9ba8e2e91b729cb0"), std::string::npos);
}

TEST(MagneticTable, ParsesEveryRowAndTheFactsOfSourceMd) {
  const rcac::magnetic::IgrfTable& t = rcac::magnetic::igrf14_table();
  EXPECT_EQ(t.rows.size(), 195u);
  EXPECT_EQ(t.epochs.size(), 26u);
  EXPECT_EQ(t.epochs.front(), "1900.0");
  EXPECT_EQ(t.epochs.back(), "2025.0");
  EXPECT_EQ(t.max_degree, 13);
  const auto& m = ref::IgrfModel<LD>::igrf14();
  EXPECT_EQ(m.epoch(25).g[1][0], -29350.0L);
  EXPECT_EQ(m.secular_variation_nT_per_yr().g[1][0], from_decimal<LD>("12.6"));
  EXPECT_EQ(m.epoch(25).h[13][13], -0.5L);
  EXPECT_EQ(m.epoch(22).g[1][0], from_decimal<LD>("-29496.57"));  // 2010.0
  EXPECT_EQ(m.epoch(19).g[11][0], 0.0L);                           // 1995: degree ≤ 10 only
  EXPECT_EQ(m.first_year(), 1900.0L);
  EXPECT_EQ(m.last_year(), 2030.0L);
}

TEST(MagneticTable, MalformedTextIsRefused) {
  EXPECT_THROW(rcac::magnetic::parse_igrf_table("g 1 0 1\n"), std::runtime_error);  // no header
  std::string t(rcac::magnetic::igrf14_text());
  EXPECT_THROW(rcac::magnetic::parse_igrf_table(t.substr(0, t.size() / 2)), std::runtime_error);  // incomplete
  const std::string::size_type at = t.find("-29350.0");
  t.replace(at, 8, "-2935x.0");
  EXPECT_THROW(rcac::magnetic::parse_igrf_table(t), std::runtime_error);
}

TEST(MagneticTime, InterpolationHitsTheEpochsAndTheSecularVariationExtrapolates) {
  const auto& m = ref::IgrfModel<LD>::igrf14();
  for (std::size_t i = 0; i < 26; ++i) {
    const auto c = m.at(m.epoch(i).decimal_year);
    EXPECT_EQ(c.g[1][0], m.epoch(i).g[1][0]) << i;
    EXPECT_EQ(c.h[8][5], m.epoch(i).h[8][5]) << i;
  }
  // Half-way between 2005 and 2010: the mean.
  EXPECT_NEAR(m.at(2007.5L).g[1][1], (m.epoch(21).g[1][1] + m.epoch(22).g[1][1]) / 2, 1e-12L);
  // After 2025: g(2027.5) = g(2025) + 2.5 ġ.
  EXPECT_NEAR(m.at(2027.5L).g[1][0], -29350.0L + 2.5L * from_decimal<LD>("12.6"), 1e-12L);
  EXPECT_NEAR(m.at(2030.0L).h[1][1], from_decimal<LD>("4545.5") + 5 * from_decimal<LD>("-21.5"), 1e-12L);
  EXPECT_EQ(m.at(2030.0L).g[13][13], m.epoch(25).g[13][13]);  // no SV beyond degree 8
}

TEST(MagneticField, PublishedCheckValuesReferenceAndFastGeocentric) {
  const std::vector<CheckValue> cv = check_values();
  ASSERT_EQ(cv.size(), 3u);
  double worst_ref = 0, worst_fast = 0;
  for (const CheckValue& c : cv) {
    const LD year = from_decimal<LD>(c.year), r = from_decimal<LD>(c.radius_km);
    const LD colat = deg_to_rad(from_decimal<LD>(c.colat_deg)), lon = deg_to_rad(from_decimal<LD>(c.lon_deg));
    const Vec3<LD> b = ref::field_xyz_geocentric_nT(ref::igrf14_at(year), r, colat, lon);
    const double e_ref = max_abs_diff(b.cast<double>(), c.X, c.Y, c.Z);
    const fst::IgrfField field(static_cast<double>(year));
    const double e_fast =
        max_abs_diff(field.xyz_geocentric_nT(double(r), double(colat), double(lon)), c.X, c.Y, c.Z);
    EXPECT_LE(e_ref, 0.01) << c.year;
    EXPECT_LE(e_fast, 0.01) << c.year;
    worst_ref = std::max(worst_ref, e_ref);
    worst_fast = std::max(worst_fast, e_fast);
  }
  RecordProperty("max_error_reference_nT", std::to_string(worst_ref));
  RecordProperty("max_error_fast_nT", std::to_string(worst_fast));
  std::printf("check values, geocentric: max |error| reference %.3g nT, fast %.3g nT\n", worst_ref, worst_fast);
}

// The same published points entered as geodetic coordinates: the geodetic result, rotated back by
// δ = φ_geodetic − φ_geocentric, must give the published geocentric components.
TEST(MagneticField, PublishedCheckValuesThroughTheGeodeticInput) {
  double worst_ref = 0, worst_fast = 0;
  for (const CheckValue& c : check_values()) {
    const LD year = from_decimal<LD>(c.year), r = from_decimal<LD>(c.radius_km);
    const LD colat = deg_to_rad(from_decimal<LD>(c.colat_deg)), lon = deg_to_rad(from_decimal<LD>(c.lon_deg));
    const Geodetic g = geocentric_to_geodetic(r, colat);
    // The reference conversion recovers the geocentric point.
    const auto gc = ref::geodetic_to_geocentric(g.lat_rad, g.height_km);
    EXPECT_NEAR(double(gc.radius_km), double(r), 1e-9);
    EXPECT_NEAR(double(std::atan2(gc.sin_colatitude, gc.cos_colatitude)), double(colat), 1e-12);
    const LD delta = g.lat_rad - (pi<LD>() / 2 - colat);
    auto back = [&](const Vec3<LD>& b) {
      return Eigen::Vector3d(double(b(0) * std::cos(delta) - b(2) * std::sin(delta)), double(b(1)),
                             double(b(2) * std::cos(delta) + b(0) * std::sin(delta)));
    };
    const Vec3<LD> b_ref = ref::field_xyz_geodetic_nT(ref::igrf14_at(year), g.lat_rad, lon, g.height_km);
    const fst::IgrfField field{double(year)};
    const Vec3<LD> b_fast = field.xyz_geodetic_nT(double(g.lat_rad), double(lon), double(g.height_km)).cast<LD>();
    const double e_ref = max_abs_diff(back(b_ref), c.X, c.Y, c.Z), e_fast = max_abs_diff(back(b_fast), c.X, c.Y, c.Z);
    EXPECT_LE(e_ref, 0.01) << c.year;
    EXPECT_LE(e_fast, 0.01) << c.year;
    worst_ref = std::max(worst_ref, e_ref);
    worst_fast = std::max(worst_fast, e_fast);
  }
  std::printf("check values, geodetic input: max |error| reference %.3g nT, fast %.3g nT\n", worst_ref, worst_fast);
}

// Reference (long double, explicit recursion) against fast (double, GeographicLib Clenshaw), at
// random dates, all latitudes (the exact poles and points within 1e-9 rad of them included) and
// radii 6371–8000 km, through all three inputs.
TEST(MagneticField, ReferenceAndFastAgreeAtRandomPoints) {
  NoiseStream rng(20261214);
  double worst_geocentric = 0, worst_earth_fixed = 0, worst_geodetic = 0, worst_clenshaw = 0;
  const int count = 1200;
  for (int k = 0; k < count; ++k) {
    const double year = 1900.0 + 130.0 * (rng.next_uniform() - 0x1.0p-53);  // [1900, 2030)
    double colat = M_PI * rng.next_uniform();
    if (k % 10 == 0) colat = (k % 20 == 0) ? 0.0 : M_PI;
    if (k % 10 == 1) colat = 1e-9 * rng.next_uniform();
    if (k % 10 == 2) colat = M_PI - 1e-9 * rng.next_uniform();
    const double lon = 2 * M_PI * (rng.next_uniform() - 0.5);
    const double r_km = 6371.0 + 1629.0 * rng.next_uniform();
    const auto coef = ref::igrf14_at(LD(year));
    const fst::IgrfField field(year);

    const Vec3<LD> a = ref::field_xyz_geocentric_nT(coef, LD(r_km), LD(colat), LD(lon));
    const Vec3<LD> b = field.xyz_geocentric_nT(r_km, colat, lon).cast<LD>();
    worst_geocentric = std::max(worst_geocentric, double((a - b).norm() / a.norm()));

    const Eigen::Vector3d p_m(r_km * 1e3 * std::sin(colat) * std::cos(lon), r_km * 1e3 * std::sin(colat) * std::sin(lon),
                              r_km * 1e3 * std::cos(colat));
    const Vec3<LD> ae = ref::field_earth_fixed_nT(coef, Vec3<LD>(p_m.cast<LD>()));
    const Vec3<LD> be = field.earth_fixed_nT(p_m).cast<LD>();
    worst_earth_fixed = std::max(worst_earth_fixed, double((ae - be).norm() / ae.norm()));
    // The fast path's two algorithms, Cunningham's recursion and GeographicLib's Clenshaw sum.
    const Eigen::Vector3d ce = field.earth_fixed_clenshaw_nT(p_m);
    worst_clenshaw = std::max(worst_clenshaw, (field.earth_fixed_nT(p_m) - ce).norm() / ce.norm());

    const double lat = M_PI / 2 - colat, h_km = r_km - 6371.0 - 10.0;  // heights −10 … 1619 km
    const Vec3<LD> ag = ref::field_xyz_geodetic_nT(coef, LD(lat), LD(lon), LD(h_km));
    const Vec3<LD> bg = field.xyz_geodetic_nT(lat, lon, h_km).cast<LD>();
    worst_geodetic = std::max(worst_geodetic, double((ag - bg).norm() / ag.norm()));
  }
  // Measured 1.5e-15, 1.4e-15, 1.8e-15 and 1.6e-15 (a few ulps: both paths sum in a stable order).
  EXPECT_LE(worst_geocentric, 1e-13);
  EXPECT_LE(worst_earth_fixed, 1e-13);
  EXPECT_LE(worst_geodetic, 1e-13);
  EXPECT_LE(worst_clenshaw, 1e-13);
  std::printf("reference vs fast, %d points: max |dB|/|B| geocentric %.3g, Earth-fixed %.3g, geodetic %.3g; "
              "fast recursion vs Clenshaw %.3g\n", count, worst_geocentric, worst_earth_fixed, worst_geodetic, worst_clenshaw);
}

// At the poles the east component is the limit of B_φ; the values there continue those nearby.
TEST(MagneticField, PolesAreTheLimitsOfTheNearbyField) {
  const auto coef = ref::igrf14_at(2010.0L);
  for (const LD lon : {0.0L, 1.0L, -2.5L}) {
    for (const LD pole : {0.0L, pi<LD>()}) {
      const LD near = pole == 0 ? 1e-10L : pole - 1e-10L;
      const Vec3<LD> at = ref::field_xyz_geocentric_nT(coef, 6800.0L, pole, lon);
      const Vec3<LD> by = ref::field_xyz_geocentric_nT(coef, 6800.0L, near, lon);
      EXPECT_TRUE(all_finite(at));
      EXPECT_LE(double((at - by).norm()), 1e-4);  // |∂B/∂θ| ~ 1e5 nT/rad times 1e-10 rad
    }
  }
  // On the axis the Earth-fixed vector is the same from every meridian.
  const Vec3<LD> axis = ref::field_earth_fixed_nT(coef, Vec3<LD>(0, 0, 6.8e6L));
  const Vec3<LD> off = ref::field_earth_fixed_nT(coef, Vec3<LD>(1e-4L, -2e-4L, 6.8e6L));
  EXPECT_LE(double((axis - off).norm()), 1e-5);  // 3e-11 rad off the axis
  const fst::IgrfField field(2010.0);
  EXPECT_LE(double((axis - field.earth_fixed_nT(Eigen::Vector3d(0, 0, 6.8e6)).cast<LD>()).norm() / axis.norm()), 1e-12);
}

TEST(MagneticField, BadInputIsRefusedNamingTheField) {
  auto field_of = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const InputError& e) {
      return e.field();
    }
    return "(no error)";
  };
  const LD nan = std::numeric_limits<LD>::quiet_NaN();
  for (const LD y : {1899.999L, 2030.001L, nan, -std::numeric_limits<LD>::infinity()}) {
    EXPECT_EQ(field_of([&] { ref::igrf14_at(y); }), "decimal_year");
    EXPECT_EQ(field_of([&] { fst::IgrfField f{double(y)}; }), "decimal_year");
  }
  EXPECT_EQ(field_of([&] { fst::IgrfField(2000.0).set_decimal_year(2031.0); }), "decimal_year");
  const auto coef = ref::igrf14_at(2000.0L);
  const fst::IgrfField fast(2000.0);
  EXPECT_EQ(field_of([&] { ref::field_earth_fixed_nT(coef, Vec3<LD>(nan, 0, 7e6L)); }), "position_m");
  EXPECT_EQ(field_of([&] { ref::field_earth_fixed_nT(coef, Vec3<LD>(0, 0, 0)); }), "position_m");
  EXPECT_EQ(field_of([&] { fast.earth_fixed_nT(Eigen::Vector3d(7e6, double(nan), 0)); }), "position_m");
  EXPECT_EQ(field_of([&] { fast.earth_fixed_nT(Eigen::Vector3d::Zero()); }), "position_m");
  for (const LD r : {0.0L, -6371.2L}) {
    EXPECT_EQ(field_of([&] { ref::field_xyz_geocentric_nT(coef, r, 1.0L, 0.0L); }), "radius_km");
    EXPECT_EQ(field_of([&] { fast.xyz_geocentric_nT(double(r), 1.0, 0.0); }), "radius_km");
  }
  EXPECT_EQ(field_of([&] { ref::field_xyz_geocentric_nT(coef, nan, 1.0L, 0.0L); }), "radius_km");
  EXPECT_EQ(field_of([&] { fast.xyz_geocentric_nT(double(nan), 1.0, 0.0); }), "radius_km");
  EXPECT_EQ(field_of([&] { ref::field_xyz_geocentric_nT(coef, 7000.0L, 3.2L, 0.0L); }), "colatitude_rad");
  EXPECT_EQ(field_of([&] { fast.xyz_geocentric_nT(7000.0, -0.1, 0.0); }), "colatitude_rad");
  EXPECT_EQ(field_of([&] { ref::field_xyz_geodetic_nT(coef, 1.6L, 0.0L, 400.0L); }), "latitude_rad");
  EXPECT_EQ(field_of([&] { fast.xyz_geodetic_nT(0.5, double(nan), 400.0); }), "longitude_rad");
  EXPECT_EQ(field_of([&] { ref::field_xyz_geodetic_nT(coef, 0.0L, 0.0L, -7000.0L); }), "height_km");
  EXPECT_EQ(field_of([&] { fast.xyz_geodetic_nT(0.3, 0.0, -6340.0); }), "height_km");
  EXPECT_NO_THROW(fast.xyz_geodetic_nT(0.3, 0.0, -6000.0));
  // The poles themselves, given in degrees, are accepted.
  EXPECT_NO_THROW(ref::field_xyz_geocentric_nT(coef, 7000.0L, deg_to_rad(180.0L), 0.0L));
  EXPECT_NO_THROW(fast.xyz_geodetic_nT(-90.0 * M_PI / 180.0, 0.0, 0.0));
}

// ---- Earth rotation ----
TEST(MagneticEarthRotation, ReferenceEraMatchesEraEra00) {
  NoiseStream rng(7);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const double jd = 2415020.5 + 47482.0 * rng.next_uniform();  // 1900 … 2030
    const double day = std::floor(jd), frac = jd - day;          // both exact in double
    for (const auto& [a, b] : {std::pair{day, frac}, std::pair{frac, day}, std::pair{jd, 0.0}}) {
      const LD era_ref = ref::earth_rotation_angle_rad(LD(a), LD(b));
      const double era_erfa = fst::earth_rotation_angle_rad(a, b);
      LD d = era_ref - LD(era_erfa);
      d -= 2 * pi<LD>() * std::round(d / (2 * pi<LD>()));  // across 0 / 2π
      worst = std::max(worst, double(std::abs(d)));
    }
  }
  EXPECT_LE(worst, 1e-12);
  std::printf("ERA reference (long double) vs eraEra00: max |difference| %.3g rad\n", worst);
  // At J2000.0 UT1 the angle is the constant term alone.
  EXPECT_NEAR(double(ref::earth_rotation_angle_rad(2451545.0L, 0.0L)), 2 * M_PI * 0.7790572732640, 1e-15);
  // One sidereal rotation later (86400 / 1.00273781191135448 s) the angle is back.
  const auto ep = ref::default_epoch<LD>();
  const LD sidereal_day_s = 86400.0L / from_decimal<LD>("1.00273781191135448");
  LD d = ep.earth_rotation_angle_rad(sidereal_day_s) - ep.earth_rotation_angle_rad(0.0L);
  d -= 2 * pi<LD>() * std::round(d / (2 * pi<LD>()));
  EXPECT_LE(double(std::abs(d)), 1e-12);
}

TEST(MagneticEarthRotation, RotationAndDecimalYear) {
  const Mat3<LD> R = ref::inertial_to_earth_fixed(0.7L);
  EXPECT_LE(double((R * R.transpose() - Mat3<LD>::Identity()).norm()), 1e-18);
  // A point on the inertial x axis appears at Earth-fixed longitude −ERA.
  const Vec3<LD> e = R * Vec3<LD>(1, 0, 0);
  EXPECT_NEAR(double(std::atan2(e(1), e(0))), -0.7, 1e-15);
  EXPECT_LE((fst::inertial_to_earth_fixed(0.7) - R.cast<double>()).norm(), 1e-15);

  EXPECT_EQ(ref::default_epoch<LD>().decimal_year(0.0L), 2010.0L);
  EXPECT_EQ(ref::decimal_year(2451544.5L, 0.0L), 2000.0L);                   // 2000-01-01T00:00
  EXPECT_NEAR(double(ref::decimal_year(2460493.5L, 0.0L)), 2024.5, 1e-15);  // 2024-07-02, day 183 of 366
  EXPECT_NEAR(double(ref::decimal_year(2415020.5L, 0.0L)), 1900.0, 1e-15);  // 1900 is not a leap year
  NoiseStream rng(11);
  for (int k = 0; k < 500; ++k) {
    const double day = std::floor(2415020.5 + 47482.0 * rng.next_uniform()) + 0.5, frac = rng.next_uniform() * 0.999;
    EXPECT_NEAR(double(ref::decimal_year(LD(day), LD(frac))), fst::decimal_year(day, frac), 1e-11);
  }
}

// ---- orbit (Table 1) ----
TEST(MagneticOrbit, Table1CircularOrbit) {
  const ref::CircularOrbit<LD> o = ref::table1_orbit<LD>();
  const LD a = o.semi_major_axis_m(), n = o.mean_motion_rad_s();
  EXPECT_NEAR(double(a), 6827984.3979, 1e-3);  // (μ T²/4π²)^{1/3}
  EXPECT_LE(double(std::abs(a * a * a * n * n / o.mu_m3_s2 - 1)), 1e-18);
  EXPECT_NEAR(double(a - ref::wgs84_equatorial_radius_km<LD>() * 1000), 449847.4, 0.1);  // "450 km"
  const Vec3<LD> r0 = o.position_m(0);
  EXPECT_LE(double((r0 - Vec3<LD>(a, 0, 0)).norm()), 1e-9);  // ascending node on +x at t = 0
  const fst::CircularOrbit of;
  for (int k = 0; k <= 100; ++k) {
    const LD t = 56.15L * k;
    const Vec3<LD> r = o.position_m(t), v = o.velocity_m_s(t);
    EXPECT_NEAR(double(r.norm() / a), 1.0, 1e-17);
    EXPECT_NEAR(double(v.norm() / (a * n)), 1.0, 1e-17);
    EXPECT_LE(double(std::abs(r.dot(v)) / (r.norm() * v.norm())), 1e-17);
    const Vec3<LD> h = r.cross(v);
    EXPECT_NEAR(double(std::acos(h(2) / h.norm())), 87.0 * M_PI / 180.0, 1e-12);  // inclination
    EXPECT_NEAR(double(std::atan2(h(0), -h(1))), 0.0, 1e-12);                      // RAAN
    // v = dr/dt, by a central difference.
    const LD dt = 1e-3L;
    EXPECT_LE(double(((o.position_m(t + dt) - o.position_m(t - dt)) / (2 * dt) - v).norm() / v.norm()), 1e-9);
    EXPECT_LE(double((o.position_m(t + o.period_s) - r).norm() / a), 1e-15);  // period
    EXPECT_LE((of.position_m(double(t)) - r.cast<double>()).norm() / double(a), 1e-14);
    EXPECT_LE((of.velocity_m_s(double(t)) - v.cast<double>()).norm() / double(a * n), 1e-14);
  }
  // Maximum latitude reached = inclination (87°): the orbit passes within 3° of the poles.
  const Vec3<LD> top = o.position_m(o.period_s / 4);
  EXPECT_NEAR(double(std::asin(top(2) / top.norm())), 87.0 * M_PI / 180.0, 1e-15);
}

// The field along the orbit, inertial components, both paths: the orbit, ERA and field together.
TEST(MagneticOrbit, FieldAlongTheOrbitInInertialComponents) {
  const auto o = ref::table1_orbit<LD>();
  const auto ep = ref::default_epoch<LD>();
  const fst::CircularOrbit of;
  fst::IgrfField field(2010.0);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const LD t = 28.075L * k;
    const LD era = ep.earth_rotation_angle_rad(t);
    const Mat3<LD> R = ref::inertial_to_earth_fixed(era);
    const Vec3<LD> B_I = R.transpose() * ref::field_earth_fixed_nT(ref::igrf14_at(ep.decimal_year(t)), Vec3<LD>(R * o.position_m(t)));
    field.set_decimal_year(fst::decimal_year(2455197.5, double(t) / 86400));
    const Eigen::Matrix3d Rf = fst::inertial_to_earth_fixed(fst::earth_rotation_angle_rad(2455197.5, double(t) / 86400));
    const Eigen::Vector3d B_If = Rf.transpose() * field.earth_fixed_nT(Rf * of.position_m(double(t)));
    worst = std::max(worst, double((B_I - B_If.cast<LD>()).norm() / B_I.norm()));
    // At 450 km the field is 18 000 – 50 000 nT.
    EXPECT_GT(double(B_I.norm()), 1.5e4);
    EXPECT_LT(double(B_I.norm()), 6e4);
  }
  EXPECT_LE(worst, 1e-9);
}

}  // namespace
}  // namespace rcac
