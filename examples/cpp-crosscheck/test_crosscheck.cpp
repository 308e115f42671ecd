// The independent plant and performance variable (src/independent.cpp) against rcac::reference
// (long double) and rcac::fast (double), over random inputs drawn with the package's public
// generators (rcac/testing/generators.hpp). The independent code runs in double, so each bound is
// 64 ε of double on the size of the quantity; the worst cases are printed (measured over 20 000
// runs: 6 ε for the matrices, 8 ε and 10 ε for ẋ against the reference and the fast path, whose
// ω̇ passes through J⁻¹; 1.5 ε for z). A wrong term is off by O(1).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include "crosscheck/independent.hpp"
#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/systems/sgcmg/plant.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"
#include "rcac/testing/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using LD = long double;
namespace gen = rcac::testing;
namespace ref = rcac::reference;

constexpr double kEps = 2.220446049250313e-16;  // double's ε

// |a − b| / (1 + |b|), b the reference in long double.
template <class A, class B> double relative_error(const A& a, const B& b) {
  return double((a.template cast<LD>() - b).norm() / (1 + b.norm()));
}

// The worst error seen by one property, printed at the end of its test.
struct Worst {
  const char* what;
  double value = 0;
  void see(double e) { value = std::max(value, e); }
  ~Worst() { std::printf("%s: worst relative error %.3g (%.1f eps)\n", what, value, value / kEps); }
};

// A random plant: bus inertia and face angle from the generators, each CMG's inertias, mass, spin
// rate and position drawn around the nominal values of docs/MODEL.md §2. The same numbers feed the
// project's Parameters and the independent Spacecraft.
struct RandomPlant {
  rcac::sgcmg::Parameters params;
  crosscheck::Spacecraft spacecraft;
};

RandomPlant random_plant() {
  RandomPlant p;
  p.params = rcac::builtin_scenario("nominal").sgcmg();
  p.params.J_B_kgm2 = *gen::inertia<double>(1, 30);
  p.params.face_angle_deg = *gen::in_range<double>(10, 80, 12);
  p.params.disturbance_torque_Nm = *gen::vector<double>(3, 0.01);
  for (auto& w : p.params.wheels) {
    w.alpha_kgm2 = *gen::in_range<double>(0.005, 0.05, 12);
    w.beta_kgm2 = *gen::in_range<double>(0.005, 0.05, 12);
    w.mass_kg = *gen::in_range<double>(0, 0.01, 12);
    w.spin_rad_s = *gen::in_range<double>(100, 1000, 12);
    w.position_m = *gen::vector<double>(3, 0.2);
  }
  p.spacecraft.bus_inertia_kgm2 = p.params.J_B_kgm2;
  p.spacecraft.face_angle_rad = p.params.face_angle_deg * M_PI / 180;
  p.spacecraft.disturbance_torque_Nm = p.params.disturbance_torque_Nm;
  for (int i = 0; i < 4; ++i) {
    const auto& w = p.params.wheels[i];
    p.spacecraft.cmg[i] = {w.alpha_kgm2, w.beta_kgm2, w.mass_kg, w.spin_rad_s, w.position_m};
  }
  return p;
}

TEST(CrossCheck, NominalCmgJacobianHasThePublishedColumns) {
  // docs/MODEL.md §2: at θ = 0, ω = 0, B_CMG = −B₂ = 12 [C₁e₃ … C₄e₃], columns
  // [0, −12 cos β, 12 sin β], [12 cos β, 0, 12 sin β], [0, 12 cos β, 12 sin β], [−12 cos β, 0, 12 sin β].
  crosscheck::Spacecraft sc;
  sc.bus_inertia_kgm2 = Eigen::Vector3d(10, 25.0 / 3.0, 5).asDiagonal();
  sc.face_angle_rad = 54 * M_PI / 180;
  sc.disturbance_torque_Nm.setZero();
  const double c = 12 * std::cos(sc.face_angle_rad), s = 12 * std::sin(sc.face_angle_rad);
  for (auto& w : sc.cmg) w = {0.02, 0.012, 0.001, 600, Eigen::Vector3d::Zero()};
  crosscheck::Mat34 expected;
  expected << 0, c, 0, -c,
              -c, 0, c, 0,
              s, s, s, s;
  const crosscheck::Mat34 B = crosscheck::cmg_matrices(sc, crosscheck::Vec4::Zero(), crosscheck::Vec3::Zero()).B_cmg;
  EXPECT_LE((B - expected).cwiseAbs().maxCoeff(), 1e-13) << "B_CMG =\n" << B;
}

TEST(CrossCheck, CmgMatricesMatchTheReference) {
  Worst worst{"J, B1, B2, B_CMG (A.9-A.15)"};
  const bool ok = rc::check("J, B1, B2, B_CMG = rcac::reference::sgcmg::cmg_matrices", [&worst] {
    const RandomPlant p = random_plant();
    const Eigen::VectorXd gimbal_angle_rad = *gen::vector<double>(4, 7);
    const Eigen::Vector3d omega_rad_s = *gen::vector<double>(3, 2);
    const auto mine = crosscheck::cmg_matrices(p.spacecraft, gimbal_angle_rad, omega_rad_s);
    const auto plant = ref::sgcmg::make_cmg_plant<LD>(p.params);
    const auto theirs = ref::sgcmg::cmg_matrices<LD>(plant, gimbal_angle_rad.cast<LD>(), omega_rad_s.cast<LD>());
    const double e[] = {relative_error(mine.inertia_kgm2, theirs.J), relative_error(mine.B1, theirs.B1),
                        relative_error(mine.B2, theirs.B2), relative_error(mine.B_cmg, theirs.B_cmg),
                        relative_error(mine.wheel_momentum_Nms, theirs.wheel_momentum)};
    for (const double x : e) worst.see(x);
    RC_ASSERT(relative_error(mine.inertia_kgm2, theirs.J) <= 64 * kEps);
    RC_ASSERT(relative_error(mine.B1, theirs.B1) <= 64 * kEps);
    RC_ASSERT(relative_error(mine.B2, theirs.B2) <= 64 * kEps);
    RC_ASSERT(relative_error(mine.B_cmg, theirs.B_cmg) <= 64 * kEps);
    RC_ASSERT(relative_error(mine.wheel_momentum_Nms, theirs.wheel_momentum) <= 64 * kEps);
  });
  EXPECT_TRUE(ok);
}

TEST(CrossCheck, PlantRightHandSideMatchesTheReferenceAndTheFastPath) {
  Worst worst_reference{"plant rhs vs reference"}, worst_fast{"plant rhs vs fast"};
  const bool ok = rc::check("x_dot = rcac::reference::sgcmg::cmg_rhs = rcac::fast::sgcmg::cmg_rhs", [&] {
    const RandomPlant p = random_plant();
    const Eigen::Matrix3d R_B = *gen::rotation<double>();
    const Eigen::Vector3d omega_rad_s = *gen::vector<double>(3, 2);
    const Eigen::Vector4d gimbal_angle_rad = *gen::vector<double>(4, 7);
    const Eigen::Vector4d gimbal_rate_rad_s = *gen::vector<double>(4, 1);
    crosscheck::State x;
    x << Eigen::Map<const Eigen::Matrix<double, 9, 1>>(R_B.data()), omega_rad_s, gimbal_angle_rad;
    const crosscheck::State mine = crosscheck::plant_rhs(p.spacecraft, x, gimbal_rate_rad_s);

    const auto plant = ref::sgcmg::make_cmg_plant<LD>(p.params);
    const rcac::VecX<LD> theirs = ref::sgcmg::cmg_rhs<LD>(plant, x.cast<LD>(), gimbal_rate_rad_s.cast<LD>());
    worst_reference.see(relative_error(mine, theirs));
    RC_ASSERT(relative_error(mine, theirs) <= 64 * kEps);

    const auto fast_plant = rcac::fast::sgcmg::make_cmg_plant(p.params);
    rcac::fast::sgcmg::CmgState fast;
    rcac::fast::sgcmg::cmg_rhs(fast_plant, x, gimbal_rate_rad_s, fast);
    worst_fast.see(relative_error(mine, fast.cast<LD>().eval()));
    RC_ASSERT(relative_error(mine, fast.cast<LD>().eval()) <= 64 * kEps);
  });
  EXPECT_TRUE(ok);
}

TEST(CrossCheck, PerformanceVariableMatchesTheReference) {
  Worst worst{"z (A.23)"};
  const bool ok = rc::check("z = rcac::reference::sgcmg::z_of(performance(...))", [&worst] {
    const Eigen::Matrix3d R_B = *gen::rotation<double>(), R_C = *gen::rotation<double>();
    const Eigen::Vector3d omega_rad_s = *gen::vector<double>(3, 2), omega_C_rad_s = *gen::vector<double>(3, 0.5);
    const Eigen::Vector3d a = *gen::principal_moments<double>(0.5, 5);  // positive weights a_i
    const crosscheck::Performance mine = crosscheck::performance_variable(R_B, omega_rad_s, R_C, omega_C_rad_s, a);
    const auto theirs = ref::sgcmg::z_of(ref::performance<LD>(R_B.cast<LD>(), omega_rad_s.cast<LD>(), R_C.cast<LD>(),
                                                              omega_C_rad_s.cast<LD>(), a.cast<LD>()));
    worst.see(relative_error(mine, theirs));
    RC_ASSERT(relative_error(mine, theirs) <= 64 * kEps);
  });
  EXPECT_TRUE(ok);
}

TEST(CrossCheck, TheFastLibraryLinksGeographicLibAndErfa) {
  // The package's rcac::fast is static and links both privately: these calls resolve only if the
  // installed config made them resolvable. ERA at J2000.0 is 2π · 0.7790572732640 (IERS 2010, (5.15)).
  EXPECT_NEAR(rcac::fast::magnetic::earth_rotation_angle_rad(2451545.0, 0.0), 2 * M_PI * 0.7790572732640, 1e-12);
  const rcac::fast::magnetic::IgrfField field(2025.0);
  const Eigen::Vector3d position_m(7.0e6, 1.0e6, -2.0e6);
  const Eigen::Vector3d recursion_nT = field.earth_fixed_nT(position_m);
  const Eigen::Vector3d clenshaw_nT = field.earth_fixed_clenshaw_nT(position_m);  // GeographicLib
  EXPECT_LE((recursion_nT - clenshaw_nT).norm(), 1e-12 * clenshaw_nT.norm());
  EXPECT_GT(clenshaw_nT.norm(), 1e4);  // tens of thousands of nT in low Earth orbit
}

TEST(CrossCheck, BuildVariant) {
  std::printf("independent implementation: %s variant\n", crosscheck::wrong_variant() ? "WRONG" : "correct");
  SUCCEED();
}

}  // namespace
