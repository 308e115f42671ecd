// System B physics in 50 digits: the generic reference code instantiated with mp50 agrees with
// long double to long double's precision, and the mp50 coefficients are the published decimals.
// (Separate from test_magnetic_field.cpp so that the multiprecision instantiation compiles alone.)
#include <gtest/gtest.h>

#include "rcac/common/noise.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
#include "rcac/reference/systems/magnetic/orbit.hpp"

#include <cstdio>

namespace rcac {
namespace {

using LD = long double;
namespace ref = rcac::reference::magnetic;
using rcac::reference::from_decimal;

// mp50 → long double (the nearest, through its decimal digits).
LD to_ld(const mp50& x) { return x.convert_to<long double>(); }

Vec3<LD> to_ld(const Vec3<mp50>& v) { return Vec3<LD>(to_ld(v(0)), to_ld(v(1)), to_ld(v(2))); }

TEST(MagneticMp50, CoefficientsAreTheDecimalValuesNotTheirDoubleRoundings) {
  const auto& m = ref::IgrfModel<mp50>::igrf14();
  const mp50 g10_2010 = m.epoch(22).g[1][0];  // printed -29496.57
  EXPECT_EQ(g10_2010, mp50("-29496.57"));
  EXPECT_NE(g10_2010, mp50(-29496.57));  // the double literal is another number
  EXPECT_LE(abs(g10_2010 * 100 + mp50(2949657)), mp50("1e-40"));
  EXPECT_EQ(m.secular_variation_nT_per_yr().g[1][0], mp50("12.6"));
  // 1/298.257223563 and μ likewise come from their decimal text.
  EXPECT_LE(abs(ref::mu_earth_m3_s2<mp50>() - mp50(3986004418LL) * mp50(100000)), mp50("1e-30"));
}

TEST(MagneticMp50, FieldAgreesWithLongDouble) {
  NoiseStream rng(50);
  double worst = 0;
  for (int k = 0; k < 12; ++k) {
    const double year = 1900.0 + 130.0 * (rng.next_uniform() - 0x1.0p-53);
    double colat = M_PI * rng.next_uniform();
    if (k == 0) colat = 0.0;
    if (k == 1) colat = M_PI - 1e-9;
    const double lon = 2 * M_PI * (rng.next_uniform() - 0.5), r_km = 6371.0 + 1629.0 * rng.next_uniform();
    const Vec3<mp50> a = ref::field_xyz_geocentric_nT(ref::igrf14_at(mp50(year)), mp50(r_km), mp50(colat), mp50(lon));
    const Vec3<LD> b = ref::field_xyz_geocentric_nT(ref::igrf14_at(LD(year)), LD(r_km), LD(colat), LD(lon));
    worst = std::max(worst, double((to_ld(a) - b).norm() / b.norm()));
    const double lat = M_PI / 2 - colat, h = r_km - 6371.0;
    const Vec3<mp50> ag = ref::field_xyz_geodetic_nT(ref::igrf14_at(mp50(year)), mp50(lat), mp50(lon), mp50(h));
    const Vec3<LD> bg = ref::field_xyz_geodetic_nT(ref::igrf14_at(LD(year)), LD(lat), LD(lon), LD(h));
    worst = std::max(worst, double((to_ld(ag) - bg).norm() / bg.norm()));
    const Vec3<mp50> p(mp50(r_km * 1e3 * std::sin(colat)), mp50(0), mp50(r_km * 1e3 * std::cos(colat)));
    const Vec3<mp50> ae = ref::field_earth_fixed_nT(ref::igrf14_at(mp50(year)), p);
    const Vec3<LD> be = ref::field_earth_fixed_nT(ref::igrf14_at(LD(year)), Vec3<LD>(to_ld(p)));
    worst = std::max(worst, double((to_ld(ae) - be).norm() / be.norm()));
  }
  EXPECT_LE(worst, 1e-16);  // long double carries ~1e-19; the sums lose a few digits
  std::printf("mp50 vs long double field: max |dB|/|B| %.3g\n", worst);
  // The 2010.0 check value in 50 digits.
  const Vec3<mp50> c = ref::field_xyz_geocentric_nT(ref::igrf14_at(mp50(2010)), mp50(6371), deg_to_rad(mp50(170)), mp50(0));
  EXPECT_LE(abs(c(0) - mp50("17529.48")), mp50("0.01"));
  EXPECT_LE(abs(c(1) - mp50("-7143.78")), mp50("0.01"));
  EXPECT_LE(abs(c(2) - mp50("-42722.46")), mp50("0.01"));
}

TEST(MagneticMp50, OrbitAndEarthRotationAgreeWithLongDouble) {
  const auto o50 = ref::table1_orbit<mp50>();
  const auto o = ref::table1_orbit<LD>();
  EXPECT_LE(std::abs(to_ld(o50.semi_major_axis_m()) / o.semi_major_axis_m() - 1), 1e-18L);
  // a³ n² = μ to the 50-digit precision (the Newton step after pow).
  const mp50 a = o50.semi_major_axis_m(), n = o50.mean_motion_rad_s();
  EXPECT_LE(abs(a * a * a * n * n / o50.mu_m3_s2 - 1), mp50("1e-48"));
  for (const double t : {0.0, 1234.5, 5615.0, 50000.0}) {
    EXPECT_LE((to_ld(o50.position_m(mp50(t))) - o.position_m(LD(t))).norm() / o.semi_major_axis_m(), 1e-17L);
    EXPECT_LE((to_ld(o50.velocity_m_s(mp50(t))) - o.velocity_m_s(LD(t))).norm(), 1e-13L);
    const LD era50 = to_ld(ref::default_epoch<mp50>().earth_rotation_angle_rad(mp50(t)));
    EXPECT_LE(std::abs(era50 - ref::default_epoch<LD>().earth_rotation_angle_rad(LD(t))), 1e-16L);
  }
  EXPECT_EQ(ref::default_epoch<mp50>().decimal_year(mp50(0)), mp50(2010));
}

}  // namespace
}  // namespace rcac
