// System A's fast path (fast/) against the reference path: plant, performance variable, command
// frame, RCAC updates (dense and structured), integrator, closed loop; and sin and cos.
//
// Tolerances, and why:
//  * single evaluations (plant, z): 1e-13 relative to the magnitude of the terms — a few hundred
//    ulps of double for expressions of a few dozen operations, rearranged but mathematically equal;
//  * dense RCAC update in double (reference::sgcmg::rcac_update<double>, which the fast path runs
//    whenever the structured update does not apply) vs (A.30–A.31) evaluated here from the cost:
//    the same operations in the same order, so agreement to the last bits (16 ε relative, for
//    kernel-level differences in summation order);
//  * structured vs dense RLS: 1000 ε κ(P), the bound of proofs_checks/sgcmg/proof_structured_rls;
//  * closed loop vs reference<long double>: the fast integrator's local error is ≤ rtol per
//    interval and the settling loop does not amplify it exponentially, so after N intervals the
//    trajectories agree to N · rtol (rad, rad/s, rotation-matrix entries).
#include <gtest/gtest.h>

#include "rcac/common/metrics.hpp"
#include "rcac/common/noise.hpp"
#include "rcac/fast/dopri5.hpp"
#include "rcac/fast/sincos.hpp"
#include "rcac/fast/systems/sgcmg/controller.hpp"
#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/fast/systems/sgcmg/structured_rls.hpp"
#include "rcac/fast/systems/sgcmg/system.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/systems/sgcmg/plant.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <vector>

#include "malloc_counter.hpp"

namespace {

using namespace rcac;
using LD = long double;
using fast::sgcmg::Mat3;
using fast::sgcmg::SmallVec;
using fast::sgcmg::Vec3;
using fast::sgcmg::Vec4;
using fast::sgcmg::Vec7;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Deterministic, portable random numbers for test inputs.
struct Rng {
  NoiseStream s{12345};
  double uniform(double lo, double hi) { return lo + (hi - lo) * s.next_uniform(); }
  double normal() { return s.next_gaussian(); }
  Vec3 vec3(double scale) { return Vec3(normal(), normal(), normal()) * scale; }
  Mat3 rotation() { return reference::rodrigues(uniform(-M_PI, M_PI), Vec3(vec3(1))); }
};

template <class A, class B> double max_abs_diff(const A& a, const B& b) {
  return (a.template cast<double>() - b.template cast<double>()).cwiseAbs().maxCoeff();
}

std::vector<Scenario> plant_scenarios() {
  std::vector<Scenario> v = {builtin_scenario("nominal"), builtin_scenario("misalignment"),
                             builtin_scenario("rotated-inertia"), builtin_scenario("passthrough")};
  Scenario odd = builtin_scenario("nominal");  // non-nominal wheels and face angle, a disturbance
  sgcmg::Parameters& p = odd.sgcmg();
  p.face_angle_deg = 61.5;
  p.wheels[2].alpha_kgm2 = 0.021;
  p.wheels[1].beta_kgm2 = 0.0125;
  p.wheels[3].mass_kg = 0.25;
  p.wheels[0].spin_rad_s = 450;
  p.disturbance_torque_Nm = Vec3(1e-3, -2e-3, 5e-4);
  v.push_back(odd);
  return v;
}

// ---------------------------------------------------------------- sin and cos (fast/sincos.hpp)

// The error of sincos_rad in units in the last place of the exact value, against long double
// (whose own error, ~2⁻¹¹ ulp of a double, is negligible at this scale).
double ulps_off(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::abs(e), std::numeric_limits<double>::infinity()) - std::abs(e);
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact)) / ulp;
}

// The bound of msun's kernels (fast/sincos.hpp), over the ranges that occur (gimbal angles of a few
// rad, up to thousands in long tumbling runs) and those that stress the reduction: near multiples
// of π/2 (cancellation, the second and third rounds) and up to the fallback limit 2²⁰ π/2.
TEST(FastSincos, WithinOneUlpOfLongDouble) {
  Rng rng;
  struct Range { double lo, hi; int n; };
  const Range ranges[] = {{-M_PI, M_PI, 1000000}, {-1e-3, 1e-3, 100000}, {-100, 100, 500000}, {-1.6e6, 1.6e6, 300000}};
  double worst = 0;
  long differs_from_libm = 0, count = 0;
  auto check = [&](double x) {
    double s, c;
    fast::sincos_rad(x, s, c);
    const double es = ulps_off(s, std::sin(static_cast<long double>(x)));
    const double ec = ulps_off(c, std::cos(static_cast<long double>(x)));
    worst = std::max({worst, es, ec});
    ASSERT_LE(std::max(es, ec), 1.0) << "x = " << x;
    differs_from_libm += (s != std::sin(x)) + (c != std::cos(x));
    count += 2;
  };
  for (const Range& r : ranges)
    for (int i = 0; i < r.n; ++i) check(rng.uniform(r.lo, r.hi));
  // Within a few ulps of k π/2 (k up to 10⁶): y is tiny and the reduction needs every round.
  for (int i = 0; i < 100000; ++i) {
    const long k = static_cast<long>(rng.uniform(-1e6, 1e6));
    const double x = static_cast<double>(k * (M_PIl / 2));
    check(x);
    check(std::nextafter(x, 0.0));
    check(std::nextafter(x, x > 0 ? 1e300 : -1e300));
  }
  std::printf("sincos_rad: worst %.3f ulp over %ld values; %.2f %% differ from libm's\n", worst, count,
              100.0 * differs_from_libm / count);
}

TEST(FastSincos, SpecialValues) {
  double s, c;
  fast::sincos_rad(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_FALSE(std::signbit(s));
  EXPECT_EQ(c, 1.0);
  fast::sincos_rad(-0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_TRUE(std::signbit(s));  // sin(−0) = −0
  EXPECT_EQ(c, 1.0);
  fast::sincos_rad(1e-300, s, c);
  EXPECT_EQ(s, 1e-300);
  EXPECT_EQ(c, 1.0);
  for (double x : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    fast::sincos_rad(x, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
  }
  // Past 2²⁰ π/2 the library's own reduction takes over (bit for bit std::sin, std::cos).
  for (double x : {1.7e6, -1e9, 1e300}) {
    fast::sincos_rad(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
}

// ---------------------------------------------------------------- plant (A.9–A.15)

TEST(FastPlant, MatricesAndRhsMatchReferenceAtRandomStates) {
  Rng rng;
  for (const Scenario& sc : plant_scenarios()) {
    const sgcmg::Parameters& sp = sc.sgcmg();
    const fast::sgcmg::CmgPlant fp = fast::sgcmg::make_cmg_plant(sp);
    const auto rl = reference::sgcmg::make_cmg_plant<LD>(sp);
    const auto rd = reference::sgcmg::make_cmg_plant<double>(sp);
    for (int trial = 0; trial < 200; ++trial) {
      Vec4 gimbal_angle, u;
      for (int i = 0; i < 4; ++i) gimbal_angle(i) = rng.uniform(-M_PI, M_PI), u(i) = rng.uniform(-1, 1);
      const Vec3 omega = rng.vec3(trial % 2 ? 1.0 : 0.05);
      const Mat3 R = rng.rotation();
      fast::sgcmg::CmgMatrices fm;
      fast::sgcmg::cmg_matrices(fp, gimbal_angle, omega, fm);
      const auto ml = reference::sgcmg::cmg_matrices<LD>(rl, gimbal_angle.cast<LD>(), omega.cast<LD>());
      const auto md = reference::sgcmg::cmg_matrices<double>(rd, gimbal_angle, omega);
      const double sJ = ml.J.cast<double>().norm(), sB = ml.B_cmg.cast<double>().norm();
      EXPECT_LE(max_abs_diff(fm.J, ml.J), 1e-13 * sJ) << sc.name;
      EXPECT_LE(max_abs_diff(fm.B1, ml.B1), 1e-13 * ml.B1.cast<double>().norm()) << sc.name;
      EXPECT_LE(max_abs_diff(fm.B2, ml.B2), 1e-13 * sB) << sc.name;
      EXPECT_LE(max_abs_diff(fm.B_cmg, ml.B_cmg), 1e-13 * sB) << sc.name;
      EXPECT_LE(max_abs_diff(fm.B_cmg, md.B_cmg), 1e-13 * sB) << sc.name;
      EXPECT_LE(max_abs_diff(fm.wheel_momentum, ml.wheel_momentum), 1e-13 * ml.wheel_momentum.cast<double>().norm());
      for (int i = 0; i < 4; ++i)
        EXPECT_LE(max_abs_diff(fast::sgcmg::gimbal_orientation(fp, i, gimbal_angle(i)), ml.O[i]), 1e-15);
      // (A.B21) B₁ does not depend on the gimbal angles or ω.
      EXPECT_EQ(fm.B1, fp.B1);

      // ω̇ (A.11) and the full right-hand side, scaled by the size of the terms of (A.11).
      const Vec3 wd_ref = reference::sgcmg::cmg_omega_dot<LD>(rl, ml, omega.cast<LD>(), u.cast<LD>()).cast<double>();
      const double terms = (omega.norm() * (sJ * omega.norm() + fm.wheel_momentum.norm()) + sB * u.norm()) /
                           Eigen::SelfAdjointEigenSolver<Mat3>(fm.J).eigenvalues()(0);
      EXPECT_LE((fast::sgcmg::cmg_omega_dot(fp, fm, omega, u) - wd_ref).cwiseAbs().maxCoeff(), 1e-13 * terms) << sc.name;
      fast::sgcmg::CmgState x, xd;
      Eigen::Map<Mat3>(x.data()) = R;
      x.segment<3>(9) = omega;
      x.tail<4>() = gimbal_angle;
      fast::sgcmg::cmg_rhs(fp, x, u, xd);
      const auto xd_ref = reference::sgcmg::cmg_rhs<LD>(rl, x.cast<LD>(), u.cast<LD>());
      EXPECT_LE(max_abs_diff(xd.head<9>(), xd_ref.head(9)), 1e-13 * omega.norm()) << sc.name;
      EXPECT_LE((xd.segment<3>(9) - xd_ref.segment(9, 3).cast<double>()).cwiseAbs().maxCoeff(), 1e-13 * terms);
      EXPECT_EQ(Vec4(xd.tail<4>()), u);
    }
  }
}

// σ_min(B_CMG): the fast √λ_min(B Bᵀ) against Eigen's JacobiSVD of B (min_singular_value_svd).
//  * Where the fast form applies (σ_min ≥ 1e-2 σ_max): |Δσ| ≤ 16 ε κ² σ, κ = σ_max/σ_min. Forming
//    B Bᵀ and the Jacobi rotations perturb λ_min by a few ε λ_max (Weyl), i.e. σ_min by ~ε κ²
//    relative; JacobiSVD's own relative error is ~ε κ. Measured over 3e5 random cases against a
//    long double SVD: ≤ 1.5 ε κ² for the fast form, ≤ 8.5 ε κ for JacobiSVD, ≤ 8.5 ε κ² between
//    the two, so 16 is twice the worst seen. The cases include clustered singular values (Eigen's
//    closed-form 3 × 3 eigenvalues were off by 1e-5 relative there).
//  * Nearer singularity, down to exactly singular (gimbal lock, A, VI.D.5): |Δσ| ≤ 16 ε σ_max, the
//    SVD's absolute accuracy. This needs the fallback to the SVD: √λ_min(B Bᵀ) is off by ~ε κ σ_max
//    there (~1e-8 σ_max at σ_min = 0). Checked once by removing the fallback: ~1000 of the
//    near-singular random cases then fail (Δσ up to ~1e-8 σ_max). The gimbal-lock B_CMG itself
//    passed even then (its small direction is nearly a row of B, which Jacobi resolves accurately),
//    so it is here as the case that matters, not as the one that proves the fallback.
TEST(FastPlant, MinSingularValueAgreesWithJacobiSvd) {
  using fast::sgcmg::Mat34;
  Rng rng;
  auto check = [](const Mat34& B, const char* what) {
    const Eigen::JacobiSVD<Mat34> svd(B);
    const double s_max = svd.singularValues().maxCoeff(), s_min = svd.singularValues().minCoeff();
    const double fast_sv = fast::sgcmg::min_singular_value(B);
    const double svd_sv = fast::sgcmg::min_singular_value_svd(B);
    EXPECT_EQ(svd_sv, s_min);
    if (s_min >= 1e-2 * s_max) {
      const double kappa = s_max / s_min;
      EXPECT_LE(std::abs(fast_sv - svd_sv), 16 * kEps * kappa * kappa * svd_sv) << what << " kappa " << kappa;
    } else {
      EXPECT_LE(std::abs(fast_sv - svd_sv), 16 * kEps * s_max) << what << " sigma_min/sigma_max " << s_min / s_max;
    }
  };
  // B = Q₁ diag(σ) Q₂ᵀ (3 × 4) with random orthogonal Q₁, Q₂.
  auto with_singular_values = [&](double s0, double s1, double s2) {
    Mat3 A;
    Eigen::Matrix4d C;
    for (int i = 0; i < 9; ++i) A(i) = rng.normal();
    for (int i = 0; i < 16; ++i) C(i) = rng.normal();
    const Mat3 Q1 = A.householderQr().householderQ();
    const Eigen::Matrix4d Q2 = C.householderQr().householderQ();
    Mat34 S = Mat34::Zero();
    S(0, 0) = s0, S(1, 1) = s1, S(2, 2) = s2;
    return Mat34(Q1 * S * Q2.transpose());
  };
  // B_CMG of the plants at random gimbal angles and rates.
  for (const Scenario& sc : plant_scenarios()) {
    const fast::sgcmg::CmgPlant fp = fast::sgcmg::make_cmg_plant(sc.sgcmg());
    for (int trial = 0; trial < 500; ++trial) {
      Vec4 gimbal_angle;
      for (int i = 0; i < 4; ++i) gimbal_angle(i) = rng.uniform(-M_PI, M_PI);
      fast::sgcmg::CmgMatrices m;
      fast::sgcmg::cmg_matrices(fp, gimbal_angle, rng.vec3(trial % 2 ? 1.0 : 0.05), m);
      check(m.B_cmg, "B_CMG");
    }
  }
  for (int trial = 0; trial < 2000; ++trial) {
    Mat34 B;
    for (int i = 0; i < 12; ++i) B(i) = rng.normal();
    check(B, "gaussian");
    const double s = std::pow(10.0, rng.uniform(-2, 0));  // σ_min/σ_max in [1e-2, 1]
    check(with_singular_values(10, 10 * rng.uniform(s, 1), 10 * s), "spread");
    check(with_singular_values(10, 10 * s * (1 + 1e-8 * rng.normal()), 10 * s), "clustered pair");
    check(with_singular_values(10, 10 * (1 + 1e-9 * rng.normal()), 10 * (1 + 1e-9 * rng.normal())), "cluster of 3");
  }
  // Near and at singularity, including the gimbal-lock start (σ_min ~ 1e-15 N·m·s/rad).
  for (double ratio : {0.99e-2, 5e-3, 1e-3, 1e-5, 1e-8, 1e-12, 1e-16, 0.0})
    for (int trial = 0; trial < 200; ++trial) check(with_singular_values(10, rng.uniform(ratio, 10), 10 * ratio), "near-singular");
  const Scenario lock = builtin_scenario("gimbal-lock");
  const fast::sgcmg::CmgPlant fp = fast::sgcmg::make_cmg_plant(lock.sgcmg());
  Vec4 lock_angle;
  for (int i = 0; i < 4; ++i) lock_angle(i) = deg_to_rad(lock.sgcmg().initial_gimbal_deg[i]);
  for (int trial = 0; trial < 20; ++trial) {
    fast::sgcmg::CmgMatrices m;
    fast::sgcmg::cmg_matrices(fp, lock_angle, trial == 0 ? Vec3(lock.initial_omega_rad_s) : rng.vec3(1e-3), m);
    check(m.B_cmg, "gimbal lock");
    if (trial == 0) EXPECT_LT(fast::sgcmg::min_singular_value(m.B_cmg), 1e-12);
  }
}

TEST(FastPlant, ThrusterRhsMatchesReference) {
  Rng rng;
  Scenario sc = builtin_scenario("thrusters");
  sc.sgcmg().inertia_rotation = {Vec3(1, 1, 1), 30};
  sc.sgcmg().disturbance_torque_Nm = Vec3(1e-3, 0, -1e-3);
  const fast::sgcmg::ThrusterPlant fp = fast::sgcmg::make_thruster_plant(sc.sgcmg());
  const auto rl = reference::sgcmg::make_thruster_plant<LD>(sc.sgcmg());
  for (int trial = 0; trial < 200; ++trial) {
    fast::sgcmg::ThrusterState x, xd;
    Eigen::Map<Mat3>(x.data()) = rng.rotation();
    const Vec3 omega = rng.vec3(0.5), u = rng.vec3(1);
    x.segment<3>(9) = omega;
    fast::sgcmg::thruster_rhs(fp, x, u, xd);
    const auto ref = reference::sgcmg::thruster_rhs<LD>(rl, x.cast<LD>(), u.cast<LD>());
    const double terms = (10 * omega.squaredNorm() + u.norm() + 2e-3) / 5.0;  // |J| ω² + |τ|, over λ_min(J)
    EXPECT_LE(max_abs_diff(xd.head<9>(), ref.head(9)), 1e-13 * omega.norm());
    EXPECT_LE(max_abs_diff(xd.tail<3>(), ref.tail(3)), 1e-13 * terms);
  }
}

// (A.C2) J̇ = Σ u_i O_i (e₂^× J_i − J_i e₂^×) O_iᵀ, checked by differentiating the fast J along the
// gimbal angles' rate u.
TEST(FastPlant, InertiaRateMatchesAC2) {
  Rng rng;
  const Scenario sc = builtin_scenario("nominal");
  const fast::sgcmg::CmgPlant fp = fast::sgcmg::make_cmg_plant(sc.sgcmg());
  const auto rl = reference::sgcmg::make_cmg_plant<LD>(sc.sgcmg());
  for (int trial = 0; trial < 20; ++trial) {
    Vec4 gimbal_angle, u;
    for (int i = 0; i < 4; ++i) gimbal_angle(i) = rng.uniform(-M_PI, M_PI), u(i) = rng.uniform(-1, 1);
    const double h = 1e-5;
    fast::sgcmg::CmgMatrices mp, mm;
    fast::sgcmg::cmg_matrices(fp, gimbal_angle + h * u, Vec3::Zero(), mp);
    fast::sgcmg::cmg_matrices(fp, gimbal_angle - h * u, Vec3::Zero(), mm);
    const Mat3 Jdot_fd = (mp.J - mm.J) / (2 * h);
    const auto ml = reference::sgcmg::cmg_matrices<LD>(rl, gimbal_angle.cast<LD>(), Eigen::Matrix<LD, 3, 1>::Zero());
    const Mat3 Jdot = reference::sgcmg::inertia_rate<LD>(rl, ml, u.cast<LD>()).cast<double>();
    // Central difference: truncation h² |J'''| ~ 1e-10 · 0.02, rounding ε |J| / h ~ 2e-11 · 10.
    EXPECT_LE((Jdot_fd - Jdot).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// ---------------------------------------------------------------- performance (A.18–A.23, A.36)

// The fast path has no performance code of its own: its z and φ_eig are those of
// reference::sgcmg::measure at double (z_of(reference::performance<double>), eigenangle_rad<double>).
// Checked: in double they agree with the long-double evaluation to a few hundred ulps.
TEST(FastPerformance, ZAndEigenangleMatchReference) {
  Rng rng;
  const Vec3 a(1, 2, 3);
  for (int trial = 0; trial < 500; ++trial) {
    const Mat3 RB = rng.rotation(), RC = rng.rotation();
    const Vec3 w = rng.vec3(0.3), wC = rng.vec3(0.2);
    const Vec7 z = reference::sgcmg::z_of(reference::performance<double>(RB, w, RC, wC, a));
    const auto ref = reference::sgcmg::z_of(
        reference::performance<LD>(RB.cast<LD>(), w.cast<LD>(), RC.cast<LD>(), wC.cast<LD>(), a.cast<LD>()));
    EXPECT_LE(max_abs_diff(z, ref), 1e-13 * 6);  // |S|, |s| ≤ Σ a_i = 6
    const Mat3 Rt = RC.transpose() * RB;
    const double phi_ref = double(rad_to_deg(reference::eigenangle_rad<LD>(Rt.cast<LD>())));
    EXPECT_LE(std::abs(rad_to_deg(reference::eigenangle_rad<double>(Rt)) - phi_ref), 1e-13 * 180);
  }
  // Near 0 and π the atan2 form keeps its relative accuracy.
  for (double ang : {1e-9, 1e-6, M_PI - 1e-6}) {
    const Mat3 R = reference::rodrigues(ang, Vec3(1, 2, 3));
    const double ref = double(rad_to_deg(reference::eigenangle_rad<LD>(R.cast<LD>())));
    EXPECT_LE(std::abs(rad_to_deg(reference::eigenangle_rad<double>(R)) - ref), 1e-12 * ref) << ang;
  }
}

// The command frame of (A.16) evaluated from the scenario at each sample, independently of
// reference::CommandSchedule (which both paths use: the schedule read once at construction).
reference::CommandAtSample<double> command_per_sample(const Scenario& sc, int k) {
  reference::CommandAtSample<double> c;
  c.R_C = reference::rodrigues(deg_to_rad(sc.command_attitude.angle_deg), Vec3(sc.command_attitude.axis));
  c.omega_C.setZero();
  const double Ts = sc.sample_time_s;
  for (const RateSegment& seg : sc.command_rate) {
    const int k0 = sample_index(sc, seg.t_start_s, "command_rate.t_start_s");
    const int k1 = sample_index(sc, seg.t_end_s, "command_rate.t_end_s");
    const Vec3 w = seg.omega_rad_s;
    if (k >= k0 && k < k1) c.omega_C = w;
    const int samples_inside = std::max(0, std::min(k, k1) - k0);
    const double rate = std::sqrt(w.squaredNorm());
    if (samples_inside > 0 && rate > 0) c.R_C = (c.R_C * reference::rodrigues(rate * double(samples_inside) * Ts, w)).eval();
  }
  return c;
}

// reference::CommandSchedule<double>, the schedule the fast loop uses (read once), and
// reference::command_at_sample<double>, bit for bit against the per-sample evaluation above.
TEST(FastPerformance, CommandScheduleIsReferenceCommandBitForBit) {
  Scenario sc = builtin_scenario("slew");
  sc.command_rate.push_back(RateSegment{20.0, 23.5, Vec3(-0.05, 0.02, 0.1)});
  const reference::CommandSchedule<double> cmd(sc);
  for (int k = 0; k <= sample_intervals(sc); ++k) {
    const auto ref = command_per_sample(sc, k);
    const reference::CommandAtSample<double> c = cmd.at(k);
    ASSERT_EQ(c.R_C, ref.R_C) << k;
    ASSERT_EQ(c.omega_C, ref.omega_C) << k;
    const auto once = reference::command_at_sample<double>(sc, k);
    ASSERT_EQ(once.R_C, ref.R_C) << k;
    ASSERT_EQ(once.omega_C, ref.omega_C) << k;
  }
}

// ---------------------------------------------------------------- RCAC updates (A.24–A.31)

// (A.30–A.31) in double, written here from the cost and independently of reference::sgcmg::rcac_update:
// Ψ column by column
// (Φ_{f,k} = H Φ_{k−1}: column c·l_u + a is φ_c H e_a; A-2 unfiltered stacks Φ_k below), W⁻¹ and y
// of the weighted problem, and the three A-1 forms in the order of reference::weighted_rls_step.
void dense_update_from_the_cost(const fast::sgcmg::RcacConfig& c, VectorXd& Theta, MatrixXd& P,
                                const VectorXd& phi_prev, const VectorXd& u_prev, const VectorXd& z,
                                const VectorXd& phi) {
  const bool filtered = c.options.control_term == sgcmg::ControlTerm::Filtered;
  const int l_u = c.l_u, l_z = c.l_z, p = c.phi_dim(), m = filtered ? l_z : l_z + l_u;
  MatrixXd Psi = MatrixXd::Zero(m, c.Theta_dim());
  for (int col = 0; col < p; ++col)
    for (int a = 0; a < l_u; ++a) Psi.block(0, col * l_u + a, l_z, 1) = c.H.col(a) * phi_prev(col);
  const VectorXd u_f = c.H * u_prev;  // u_{f,k} = H u_{k−1}
  MatrixXd W_inv = MatrixXd::Zero(m, m);
  VectorXd y = VectorXd::Zero(m);
  if (filtered) {
    W_inv.diagonal().setConstant(1 / (c.eta_z + c.eta_u));  // (R_z + R_u)⁻¹
    y = -(c.eta_z / (c.eta_z + c.eta_u)) * (z - u_f);        // (A.30)
  } else {
    W_inv.diagonal().head(l_z).setConstant(1 / c.eta_z);  // diag(η_z I, η_u I)⁻¹
    W_inv.diagonal().tail(l_u).setConstant(1 / c.eta_u);
    for (int col = 0; col < p; ++col)
      for (int a = 0; a < l_u; ++a) Psi(l_z + a, col * l_u + a) = phi(col);
    y.head(l_z) = u_f - z;
  }
  const MatrixXd Gamma = W_inv + (Psi * P) * Psi.transpose();
  const VectorXd innovation = Psi * Theta - y;
  switch (c.options.covariance_update) {
    case CovarianceUpdate::Literal: {  // left to right with an explicit Γ⁻¹, no symmetrization
      const MatrixXd K = (P * Psi.transpose()) * Eigen::PartialPivLU<MatrixXd>(Gamma).inverse();
      Theta -= K * innovation;
      P -= (K * Psi) * P;
      return;
    }
    case CovarianceUpdate::Symmetric: {
      const MatrixXd U = P * Psi.transpose();
      const Eigen::LDLT<MatrixXd> G(Gamma);
      Theta -= U * G.solve(innovation);
      P -= U * G.solve(MatrixXd(U.transpose()));
      for (Eigen::Index col = 0; col < P.cols(); ++col)  // P ← ½ (P + Pᵀ)
        for (Eigen::Index row = 0; row < col; ++row) P(row, col) = P(col, row) = (P(row, col) + P(col, row)) / 2;
      return;
    }
    case CovarianceUpdate::Joseph: {
      const MatrixXd U = P * Psi.transpose();
      const Eigen::LDLT<MatrixXd> G(Gamma);
      const MatrixXd K = G.solve(MatrixXd(U.transpose())).transpose();  // K = U Γ⁻¹
      Theta -= K * innovation;
      const MatrixXd A = MatrixXd::Identity(P.rows(), P.cols()) - K * Psi;
      P = A * P * A.transpose() + K * W_inv * K.transpose();
      return;
    }
  }
}

// The fast path runs reference::sgcmg::rcac_update<double> itself (in the loop when the structured
// update does not apply, and in `rcac eval`), so that update is checked against the evaluation from the cost above,
// for every A-1 form and both A-2 control terms, at an arbitrary Θ and SPD P; and the fast
// controller's dense update is checked to be the reference controller at double, step by step.
TEST(FastRcac, DenseStepEqualsReferenceDoubleForEveryForm) {
  Rng rng;
  for (auto form : {CovarianceUpdate::Literal, CovarianceUpdate::Symmetric, CovarianceUpdate::Joseph})
    for (auto term : {sgcmg::ControlTerm::Filtered, sgcmg::ControlTerm::Unfiltered})
      for (const char* name : {"nominal", "thrusters"}) {
        Scenario sc = builtin_scenario(name);
        sc.sgcmg().options.covariance_update = form;
        sc.sgcmg().options.control_term = term;
        sc.sgcmg().eta_u = 0.5;  // unequal weights, so the two control terms differ
        const fast::sgcmg::RcacConfig fc = reference::sgcmg::make_rcac_config<double>(sc);
        const int n = fc.Theta_dim(), p = fc.phi_dim();
        // An arbitrary SPD P (an `eval` request may carry any), arbitrary Θ.
        MatrixXd A(n, n);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) A(i, j) = rng.normal();
        MatrixXd P = A * A.transpose() / n + 0.1 * MatrixXd::Identity(n, n);
        VectorXd Theta(n), phi_prev(p), phi(p), u_prev(fc.l_u), z(fc.l_z);
        for (auto* v : {&Theta, &phi_prev, &phi, &u_prev, &z})
          for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = rng.normal();
        VectorXd Th_c = Theta, Th_r = Theta;
        MatrixXd P_c = P, P_r = P;
        dense_update_from_the_cost(fc, Th_c, P_c, phi_prev, u_prev, z, phi);
        reference::sgcmg::rcac_update<double>(fc, Th_r, P_r, phi_prev, u_prev, z, phi);
        const double tol_Th = 16 * kEps * Th_r.cwiseAbs().maxCoeff(), tol_P = 16 * kEps * P_r.cwiseAbs().maxCoeff();
        EXPECT_LE((Th_c - Th_r).cwiseAbs().maxCoeff(), tol_Th) << to_string(form) << " " << to_string(term) << " " << name;
        EXPECT_LE((P_c - P_r).cwiseAbs().maxCoeff(), tol_P) << to_string(form) << " " << to_string(term) << " " << name;
        EXPECT_NE(Th_r, Theta);  // it did update

        // The controller in the loop: dense unless the structured update applies (filtered, not literal).
        fast::sgcmg::Controller dense(fc, false), chosen(fc, true);
        EXPECT_FALSE(dense.structured());
        EXPECT_EQ(chosen.structured(), term == sgcmg::ControlTerm::Filtered && form != CovarianceUpdate::Literal)
            << chosen.update_name();
        reference::sgcmg::RcacController<double> ref(fc);
        double max_du = 0, max_u = 0;
        for (int k = 0; k < 40; ++k) {
          Vec7 zk;
          for (int i = 0; i < 7; ++i) zk(i) = (i < 3 ? 0.1 : 1.0) * rng.normal();
          SmallVec u;
          dense.step(k, zk, u);
          const VectorXd u_ref = ref.step(k, zk);
          max_u = std::max(max_u, u_ref.cwiseAbs().maxCoeff());
          max_du = std::max(max_du, (VectorXd(u) - u_ref).cwiseAbs().maxCoeff());
        }
        ASSERT_GT(max_u, 0.0);
        EXPECT_LE(max_du, 16 * kEps * max_u) << to_string(form) << " " << to_string(term) << " " << name;
        EXPECT_LE((dense.Theta() - ref.state().Theta).cwiseAbs().maxCoeff(),
                  16 * kEps * ref.state().Theta.cwiseAbs().maxCoeff());
        EXPECT_LE((dense.P() - ref.state().P).cwiseAbs().maxCoeff(), 16 * kEps * ref.state().P.cwiseAbs().maxCoeff());
      }
}

// A-3 × A-4: the eval component (reference::sgcmg::rcac_step<double>, what `rcac eval` runs for both
// paths) from the controller's state before each step
// agrees with what the reference controller RcacController<double> then does; and fast::Controller
// (dense and structured) follows RcacController<double> on the same z sequence.
TEST(FastRcac, ControllerFollowsReferenceSemanticsForA3AndA4) {
  for (auto tfc : {sgcmg::ThetaForControl::Printed, sgcmg::ThetaForControl::Updated})
    for (bool adapt : {true, false}) {
      Scenario sc = builtin_scenario("nominal");
      sc.sgcmg().options.Theta_for_control = tfc;
      sc.sgcmg().options.adapt_during_wait = adapt;
      const fast::sgcmg::RcacConfig fc = reference::sgcmg::make_rcac_config<double>(sc);
      reference::sgcmg::RcacController<double> ref(fc);
      fast::sgcmg::Controller dense(fc, false), structured(fc, true);
      ASSERT_FALSE(dense.structured());
      ASSERT_TRUE(structured.structured());
      Rng rng;
      double max_du_dense = 0, max_du_struct = 0, max_u = 0;
      for (int k = 0; k < 120; ++k) {
        Vec7 z;
        for (int i = 0; i < 7; ++i) z(i) = (i < 3 ? 0.1 : 1.0) * rng.normal() * std::exp(-k / 60.0);
        // The eval component, from the reference controller's state before the step (a copy: the
        // step changes it).
        const reference::sgcmg::RcacState<double> st = ref.state();
        const VectorXd phi = reference::sgcmg::regressor(ref.config(), st);
        const auto ev = reference::sgcmg::rcac_step<double>(ref.config(), k, st.Theta, st.P, st.phi_prev, st.u.front(),
                                                            VectorXd(z), phi);
        if (!reference::sgcmg::updates_at(ref.config(), k)) ASSERT_EQ(ev.Theta_next, st.Theta) << k;

        const VectorXd u_ref = ref.step(k, z);
        ASSERT_LE((ev.u - u_ref).cwiseAbs().maxCoeff(), 16 * kEps * (1 + u_ref.cwiseAbs().maxCoeff())) << k;
        ASSERT_LE((ev.Theta_next - ref.state().Theta).cwiseAbs().maxCoeff(),
                  16 * kEps * (1e-300 + ref.state().Theta.cwiseAbs().maxCoeff())) << k;
        SmallVec ud, us;
        dense.step(k, z, ud);
        structured.step(k, z, us);
        if (k < fc.k_w) {
          ASSERT_TRUE(ud.isZero(0.0) && us.isZero(0.0)) << k;  // (A.24)
        }
        max_u = std::max(max_u, u_ref.cwiseAbs().maxCoeff());
        max_du_dense = std::max(max_du_dense, (VectorXd(ud) - u_ref).cwiseAbs().maxCoeff());
        max_du_struct = std::max(max_du_struct, (VectorXd(us) - u_ref).cwiseAbs().maxCoeff());
      }
      ASSERT_GT(max_u, 0.01);
      // The dense controller repeats the reference arithmetic; the structured one agrees to its
      // rounding bound 1000 ε κ(P) (proofs_checks/sgcmg/proof_structured_rls).
      Eigen::SelfAdjointEigenSolver<MatrixXd> es(dense.P(), Eigen::EigenvaluesOnly);
      const double kappa = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
      EXPECT_LE(max_du_dense, 1e-12 * max_u) << to_string(tfc) << " adapt " << adapt;
      EXPECT_LE(max_du_struct, 1000 * kEps * kappa * max_u) << to_string(tfc) << " adapt " << adapt;
      EXPECT_LE((dense.Theta() - ref.state().Theta).cwiseAbs().maxCoeff(),
                1e-12 * ref.state().Theta.cwiseAbs().maxCoeff());
    }
}

TEST(FastRcac, StructuredEqualsDenseAndKeepsItsStructure) {
  for (auto form : {CovarianceUpdate::Symmetric, CovarianceUpdate::Joseph})
    for (const char* name : {"nominal", "thrusters"}) {
      Scenario sc = builtin_scenario(name);
      sc.sgcmg().options.covariance_update = form;
      sc.sgcmg().eta_z = 1.5;
      sc.sgcmg().eta_u = 0.5;
      const fast::sgcmg::RcacConfig fc = reference::sgcmg::make_rcac_config<double>(sc);
      fast::sgcmg::Controller dense(fc, false), structured(fc, true);
      Rng rng;
      for (int k = 0; k < 200; ++k) {
        Vec7 z;
        for (int i = 0; i < 7; ++i) z(i) = (i < 3 ? 0.1 : 1.0) * rng.normal();
        SmallVec u1, u2;
        dense.step(k, z, u1);
        structured.step(k, z, u2);
      }
      const MatrixXd Pd = dense.P(), Ps = structured.P();
      Eigen::SelfAdjointEigenSolver<MatrixXd> es(Pd, Eigen::EigenvaluesOnly);
      const double kappa = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
      ASSERT_GT(kappa, 10.0);  // the data did shape P
      const double bound = 1000 * kEps * kappa;
      EXPECT_LE((Ps - Pd).cwiseAbs().maxCoeff(), bound * Pd.cwiseAbs().maxCoeff()) << name << " " << to_string(form);
      EXPECT_LE((structured.Theta() - dense.Theta()).cwiseAbs().maxCoeff(),
                bound * dense.Theta().cwiseAbs().maxCoeff()) << name << " " << to_string(form);
      EXPECT_EQ(Ps, Ps.transpose());  // exactly symmetric
    }
  // The (A.35) H has rank 3: the row of M' along its null direction never changes, and each P_j
  // stays exactly symmetric.
  const fast::sgcmg::RcacConfig fc = reference::sgcmg::make_rcac_config<double>(builtin_scenario("nominal"));
  fast::sgcmg::StructuredRls<double> s(fc.H, fc.phi_dim(), 1, 1, 0.01, CovarianceUpdate::Symmetric);
  ASSERT_EQ(s.rank(), 3);
  EXPECT_NEAR(s.sigma()(0), 2 * std::sqrt(2.0), 8 * kEps);
  EXPECT_NEAR(s.sigma()(1), 2, 8 * kEps);
  EXPECT_NEAR(s.sigma()(2), 2, 8 * kEps);
  EXPECT_LE((fc.H * s.V().col(3)).norm(), 8 * kEps);
  Rng rng;
  VectorXd phi(fc.phi_dim()), u(4), z(7);
  for (int k = 0; k < 50; ++k) {
    for (auto* v : {&phi, &u, &z})
      for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = rng.normal();
    s.update(phi, u, z);
  }
  EXPECT_TRUE(s.rotated_gains().row(3).isZero(0.0));
  EXPECT_FALSE(s.rotated_gains().row(0).isZero(0.0));
  for (int j = 0; j < 3; ++j) EXPECT_EQ(s.P_block(j), s.P_block(j).transpose());
}

// The fused downdate-and-product of the structured update: the AVX2 build of it gives the same
// bits as the baseline one (so results do not depend on the CPU), and both compute P − v vᵀ
// exactly as written and (P − v vᵀ) f to rounding.
TEST(FastRcac, DowndateTimesIsTheSameBitsWithAndWithoutAvx2) {
#if !(defined(__x86_64__) && defined(__GNUC__))
  GTEST_SKIP() << "no AVX2 variant on this architecture";
#else
  if (!fast::sgcmg::detail::cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2";
  Rng rng;
  for (int p = 1; p <= 40; ++p) {
    MatrixXd A = MatrixXd::Zero(p, p);
    for (int r = 0; r < p; ++r)
      for (int c = 0; c < p; ++c) A(r, c) = rng.normal();
    const MatrixXd P0 = A * A.transpose();
    VectorXd v(p), f(p);
    for (int r = 0; r < p; ++r) {
      v(r) = rng.normal();
      f(r) = rng.normal();
    }
    MatrixXd P_base = P0, P_avx2 = P0;
    VectorXd y_base(p), y_avx2(p);
    fast::sgcmg::detail::downdate_times(P_base.data(), v.data(), f.data(), y_base.data(), p, false);
    fast::sgcmg::detail::downdate_times(P_avx2.data(), v.data(), f.data(), y_avx2.data(), p, true);
    EXPECT_EQ(P_base, P_avx2) << "p = " << p;
    EXPECT_EQ(y_base, y_avx2) << "p = " << p;
    for (int c = 0; c < p; ++c)
      for (int r = 0; r < p; ++r) ASSERT_EQ(P_base(r, c), P0(r, c) - v(r) * v(c)) << p;
    using MatLD = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
    using VecLD = Eigen::Matrix<LD, Eigen::Dynamic, 1>;
    const MatLD P_exact = P0.cast<LD>() - v.cast<LD>() * v.cast<LD>().transpose();
    const VectorXd y_exact = VecLD(P_exact * f.cast<LD>()).cast<double>();
    // Each entry is rounded once from |P0| + |v v| in size (the subtraction), then the p-term sum
    // of products: (p + 2) ε of Σ (|P0| + |v vᵀ|) |f|.
    const MatrixXd sizes = P0.cwiseAbs() + v.cwiseAbs() * v.cwiseAbs().transpose();
    const double scale = (sizes * f.cwiseAbs()).maxCoeff();
    EXPECT_LE((y_base - y_exact).cwiseAbs().maxCoeff(), (p + 2) * kEps * scale) << "p = " << p;
  }
#endif
}

// Shared work of the structured update (structured_rls.hpp): rows of equal σ share one P,
// and with phi_next the pass over P forms P_{k+1} φ_k for the next step.
//  * Sharing: in double the (A.35) σ's 2, 2 and the thruster H's three √2 come out bitwise equal,
//    so separate P_j for them would be the same numbers (same w_j, same φ, same operations); the
//    agreement of the shared update with the dense one is FastRcac.StructuredEqualsDense... above.
//    Here: the groups are found, and σ's that differ (by 1e-3 relative) are not grouped.
//  * Fused P φ: only the summation order of P φ changes, so Θ and P agree with the plain update to
//    the bound of the structured-vs-dense check above (1000 ε κ(P), proofs_checks/sgcmg/proof_structured_rls);
//    a phi_next that is not the next φ_{k−1} is not used (the results are then bit for bit the plain update's).
TEST(FastRcac, StructuredSharesEqualSigmaBlocksAndReusesTheFusedProduct) {
  for (auto form : {CovarianceUpdate::Symmetric, CovarianceUpdate::Joseph})
    for (const char* name : {"nominal", "thrusters"}) {
      const fast::sgcmg::RcacConfig fc = reference::sgcmg::make_rcac_config<double>(builtin_scenario(name));
      const int p = fc.phi_dim();
      fast::sgcmg::StructuredRls<double> plain(fc.H, p, 1.5, 0.5, 0.01, form), fused(fc.H, p, 1.5, 0.5, 0.01, form),
          wrong_next(fc.H, p, 1.5, 0.5, 0.01, form);
      ASSERT_EQ(plain.distinct_P_blocks(), std::string(name) == "nominal" ? 2 : 1) << name;
      ASSERT_EQ(&plain.P_block(1), &plain.P_block(2));
      Rng rng;
      VectorXd phi_prev = VectorXd::Zero(p), phi(p), u(fc.l_u), z(fc.l_z);
      for (int k = 0; k < 200; ++k) {
        for (auto* v : {&phi, &u, &z})
          for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = (v == &z && i < 3 ? 0.1 : 1.0) * rng.normal();
        plain.update(phi_prev, u, z);
        fused.update(phi_prev, u, z, phi);
        wrong_next.update(phi_prev, u, z, VectorXd(phi * 2.0));
        phi_prev = phi;
      }
      EXPECT_EQ(wrong_next.P_dense(), plain.P_dense()) << name << " " << to_string(form);
      EXPECT_EQ(wrong_next.Theta_dense(), plain.Theta_dense()) << name << " " << to_string(form);
      const MatrixXd Pp = plain.P_dense();
      Eigen::SelfAdjointEigenSolver<MatrixXd> es(Pp, Eigen::EigenvaluesOnly);
      const double kappa = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
      const double bound = 1000 * kEps * kappa;
      EXPECT_LE((fused.P_dense() - Pp).cwiseAbs().maxCoeff(), bound * Pp.cwiseAbs().maxCoeff()) << name;
      EXPECT_LE((fused.Theta_dense() - plain.Theta_dense()).cwiseAbs().maxCoeff(),
                bound * plain.Theta_dense().cwiseAbs().maxCoeff()) << name;
      // Symmetric: the fused product was used (its rounding differs; measured 1e-16…1e-13 relative in
      // P, 4e-13…1.4e-12 in Θ). Joseph forms P φ_next by the same product as the plain update's P φ,
      // so reusing it gives the same bits.
      if (form == CovarianceUpdate::Symmetric) EXPECT_NE(fused.Theta_dense(), plain.Theta_dense()) << name;
      else EXPECT_EQ(fused.Theta_dense(), plain.Theta_dense()) << name;
      for (int j = 0; j < fused.rank(); ++j) EXPECT_EQ(fused.P_block(j), fused.P_block(j).transpose());
    }
  const fast::sgcmg::RcacConfig fc = reference::sgcmg::make_rcac_config<double>(builtin_scenario("nominal"));
  MatrixXd H_split = fc.H;
  H_split.col(0) *= 1 + 1e-3;
  fast::sgcmg::StructuredRls<double> split(H_split, fc.phi_dim(), 1, 1, 0.01, CovarianceUpdate::Symmetric);
  EXPECT_EQ(split.distinct_P_blocks(), split.rank());
}

// ---------------------------------------------------------------- integrator

TEST(FastDopri5, ConvergesToExactSolutionAndLandsOnTheBoundary) {
  // ẋ = A x, A skew plus damping (a rotation-like linear system): x(t) = exp(A t) x0.
  using S = Eigen::Matrix<double, 12, 1>;
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  for (int i = 0; i < 6; ++i) {
    A(2 * i, 2 * i + 1) = 1.0 + i;
    A(2 * i + 1, 2 * i) = -(1.0 + i);
    A(2 * i, 2 * i) = A(2 * i + 1, 2 * i + 1) = -0.1 * i;
  }
  S x0 = S::Ones();
  const double dt = 0.1;
  const int intervals = 20;
  S exact = x0;
  {  // exact flow of each 2×2 block: e^{−a t} [[cos bt, sin bt], [−sin bt, cos bt]]
    const double t = dt * intervals;
    for (int i = 0; i < 6; ++i) {
      const double a = 0.1 * i, b = 1.0 + i, c = std::cos(b * t) * std::exp(-a * t), s = std::sin(b * t) * std::exp(-a * t);
      exact(2 * i) = c * x0(2 * i) + s * x0(2 * i + 1);
      exact(2 * i + 1) = -s * x0(2 * i) + c * x0(2 * i + 1);
    }
  }
  double previous_error = 1;
  for (double tol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    fast::Dopri5<12> ig({tol, tol, 100000});
    S x = x0;
    for (int k = 0; k < intervals; ++k) ig.integrate([&](double, const S& y, S& yd) { yd = A * y; }, x, k * dt, dt);
    const double err = (x - exact).cwiseAbs().maxCoeff();
    // Local errors ≤ tol per step, 5th-order propagation: global error within a small multiple
    // of tol times the number of steps.
    EXPECT_LE(err, 10 * tol * ig.stats().accepted_steps) << tol;
    EXPECT_LT(err, previous_error) << tol;
    previous_error = err;
  }
  // Clamping: constant ẋ = 1 from 0 for 7 intervals of 0.1 lands on 0.1 k as a sum of dt's.
  using S1 = Eigen::Matrix<double, 1, 1>;
  fast::Dopri5<1> ig1;
  S1 y = S1::Zero();
  double t = 0;
  for (int k = 0; k < 7; ++k) {
    ig1.integrate([](double, const S1&, S1& yd) { yd(0) = 1; }, y, t, 0.1);
    t += 0.1;
    EXPECT_NEAR(y(0), t, 4 * kEps * t);
  }
}

// f(t, x, ẋ) is called with the time of each stage, from the interval's start t0.
TEST(FastDopri5, PassesTheStageTimesToTheRightHandSide) {
  using S1 = Eigen::Matrix<double, 1, 1>;
  const double tol = 1e-10;
  fast::Dopri5<1> ig({tol, tol, 100000});
  S1 y = S1::Zero();  // ẏ = cos t, y(0) = 0: y = sin t
  double t_min = INFINITY, t_max = -INFINITY;
  for (int k = 0; k < 30; ++k) {
    const double t0 = 0.1 * k;
    ig.integrate(
        [&](double t, const S1&, S1& yd) {
          t_min = std::min(t_min, t - t0);
          t_max = std::max(t_max, t - t0);
          yd(0) = std::cos(t);
        },
        y, t0, 0.1);
    EXPECT_LE(std::abs(y(0) - std::sin(t0 + 0.1)), 10 * tol * ig.stats().accepted_steps) << k;
  }
  EXPECT_EQ(t_min, 0.0);  // the first stage of every interval is at t0
  EXPECT_LE(t_max, 0.1 * (1 + 4 * kEps));
}

TEST(FastDopri5, GuardThrowsInsteadOfHanging) {
  using S1 = Eigen::Matrix<double, 1, 1>;
  // ẏ = y², y(0) = 1 blows up at t = 1: an interval across it must throw.
  fast::Dopri5<1> ig({1e-10, 1e-12, 100000});
  S1 y = S1::Ones();
  EXPECT_THROW(ig.integrate([](double, const S1& v, S1& vd) { vd(0) = v(0) * v(0); }, y, 0.0, 2.0), std::runtime_error);
  // A step budget of 3 is spent at once by a tight tolerance.
  fast::Dopri5<1> ig2({1e-12, 1e-14, 3});
  S1 w = S1::Ones();
  EXPECT_THROW(ig2.integrate([](double, const S1& v, S1& vd) { vd(0) = std::cos(50 * v(0)); }, w, 0.0, 1.0),
               std::runtime_error);
  EXPECT_THROW(fast::Dopri5<1>({0, 0, 10}), std::invalid_argument);
}

// (A.B25) with u̇ = 0 and τ_dist = 0, R_B (J ω + Σ α ν O e₁ − B₁ u) is constant in each interval:
// a physics check of fast RHS and integrator together.
TEST(FastDopri5, InertialMomentumIsConservedOverAnInterval) {
  const Scenario sc = builtin_scenario("nominal");
  const fast::sgcmg::CmgPlant p = fast::sgcmg::make_cmg_plant(sc.sgcmg());
  Rng rng;
  const auto momentum = [&](const fast::sgcmg::CmgState& x, const Vec4& u) {
    fast::sgcmg::CmgMatrices m;
    fast::sgcmg::cmg_matrices(p, fast::sgcmg::state_gimbal_angle(x), fast::sgcmg::state_omega(x), m);
    return Vec3(fast::sgcmg::state_R(x) * (m.J * x.segment<3>(9) + m.wheel_momentum - m.B1 * u));
  };
  fast::Dopri5<16> ig;
  for (int trial = 0; trial < 10; ++trial) {
    fast::sgcmg::CmgState x;
    Eigen::Map<Mat3>(x.data()) = rng.rotation();
    x.segment<3>(9) = rng.vec3(0.1);
    for (int i = 0; i < 4; ++i) x(12 + i) = rng.uniform(-M_PI, M_PI);
    const Vec4 u(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 h0 = momentum(x, u);
    ig.integrate([&](double, const fast::sgcmg::CmgState& y, fast::sgcmg::CmgState& yd) { fast::sgcmg::cmg_rhs(p, y, u, yd); },
                 x, 0.0, 0.1);
    // |h| ~ 24 N·m·s; local errors ≤ 1e-10 relative over ~10 steps.
    EXPECT_LE((momentum(x, u) - h0).norm(), 1e-8 * h0.norm());
  }
}

// ---------------------------------------------------------------- closed loop

struct Trace {
  std::vector<double> t, phi;
};
Trace trace_of(const fast::sgcmg::FastRunResult& r) {
  Trace tr;
  for (const auto& s : r.samples) tr.t.push_back(s.t_s), tr.phi.push_back(s.phi_eig_deg);
  return tr;
}

// Fast vs reference<long double> sample by sample, to N · rtol.
void expect_agrees_with_reference(const Scenario& sc, int max_intervals) {
  reference::sgcmg::RunSettings<LD> rs;
  rs.max_intervals = max_intervals;
  const auto ref = reference::sgcmg::simulate<LD>(sc, rs);
  fast::sgcmg::FastSettings fs;
  fs.max_intervals = max_intervals;
  const auto f = fast::sgcmg::simulate(sc, fs);
  ASSERT_FALSE(ref.diverged);
  ASSERT_FALSE(f.diverged) << f.divergence_reason;
  ASSERT_EQ(f.samples.size(), ref.samples.size());
  const double bound = double(ref.samples.size()) * f.integrator.options.rtol;
  double dR = 0, dw = 0, du = 0, dphi = 0;
  for (size_t i = 0; i < f.samples.size(); ++i) {
    const auto& a = f.samples[i];
    const auto& b = ref.samples[i];
    ASSERT_EQ(a.k, b.k);
    ASSERT_EQ(a.t_s, double(b.t_s));
    dR = std::max(dR, max_abs_diff(a.R_B, b.R_B));
    dw = std::max(dw, max_abs_diff(a.omega_rad_s, b.omega_rad_s));
    du = std::max(du, max_abs_diff(VectorXd(a.u), b.u));
    dphi = std::max(dphi, std::abs(a.phi_eig_deg - double(b.phi_eig_deg)) * M_PI / 180);
    if (sc.sgcmg().variant == sgcmg::Variant::Cmg) {
      ASSERT_LE(max_abs_diff(VectorXd(a.gimbal_angle_rad), b.gimbal_angle_rad), bound);
      ASSERT_LE(std::abs(a.min_singular_value - double(b.min_singular_value)), 20 * bound) << i;  // |∂σ/∂x| ≲ 20 N·m·s
      ASSERT_EQ(a.gimbal_rate_rad_s.size(), b.gimbal_rate_rad_s.size());  // w(t_k) only with the servo
      if (a.gimbal_rate_rad_s.size() > 0)
        ASSERT_LE(max_abs_diff(VectorXd(a.gimbal_rate_rad_s), b.gimbal_rate_rad_s), bound) << i;
    } else {
      ASSERT_TRUE(std::isnan(a.min_singular_value));
      ASSERT_EQ(a.gimbal_angle_rad.size(), 0);
    }
  }
  EXPECT_LE(dR, bound) << sc.name;
  EXPECT_LE(dw, bound) << sc.name;
  EXPECT_LE(du, bound) << sc.name;
  EXPECT_LE(dphi, bound) << sc.name;
  // Same settling time to the sample whenever the run settles.
  const Trace tf = trace_of(f);
  std::vector<double> tr, pr;
  for (const auto& s : ref.samples) tr.push_back(double(s.t_s)), pr.push_back(double(s.phi_eig_deg));
  EXPECT_EQ(settling_time_s(tf.t, tf.phi), settling_time_s(tr, pr)) << sc.name;
}

TEST(FastClosedLoop, NominalSettlesAtTheReferenceSettlingTime) {
  const Scenario sc = builtin_scenario("nominal");
  const auto f = fast::sgcmg::simulate(sc);
  ASSERT_FALSE(f.diverged);
  EXPECT_EQ(f.rcac_update, "structured-svd/symmetric/filtered");
  EXPECT_EQ(f.samples.size(), 501u);
  const Trace tr = trace_of(f);
  const auto settled = settling_time_s(tr.t, tr.phi);
  ASSERT_TRUE(settled.has_value());
  EXPECT_NEAR(*settled, 21.6, 1e-9);  // the reference long-double value (checked below as well)
  EXPECT_LT(final_error_deg(tr.t, tr.phi), kSettlingThresholdDeg);
  EXPECT_EQ(f.integrator.options.rtol, 1e-10);
  EXPECT_EQ(f.integrator.options.atol, 1e-12);
  expect_agrees_with_reference(sc, -1);
}

TEST(FastClosedLoop, SlewAgreesWithReference) { expect_agrees_with_reference(builtin_scenario("slew"), -1); }

// the gimbal-rate servo (B₁ẇ kept) from the one closed form of reference::sgcmg::gimbal_servo;
// the paths agree sample by sample at τ_g = 50 ms (nominal) and 1 ms (slew, first 20 s).
TEST(FastClosedLoop, GimbalServoAgreesWithReference) {
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().options.gimbal_servo_time_constant_s = 0.05;
  expect_agrees_with_reference(sc, -1);
  Scenario slew = builtin_scenario("slew");
  slew.sgcmg().options.gimbal_servo_time_constant_s = 0.001;
  expect_agrees_with_reference(slew, 200);
}

// The servo's right-hand side: with w = u and ẇ = 0 it is cmg_rhs bit for bit, and its B₁ẇ term
// is the reference's.
TEST(FastPlant, ServoRhsMatchesReference) {
  const Scenario sc = builtin_scenario("nominal");
  const fast::sgcmg::CmgPlant p = fast::sgcmg::make_cmg_plant(sc.sgcmg());
  const auto rp = reference::sgcmg::make_cmg_plant<double>(sc.sgcmg());
  Rng rng;
  for (int trial = 0; trial < 20; ++trial) {
    fast::sgcmg::CmgState x;
    Eigen::Map<Mat3>(x.data()) = rng.rotation();
    x.segment<3>(9) = rng.vec3(0.1);
    for (int i = 0; i < 4; ++i) x(12 + i) = rng.uniform(-M_PI, M_PI);
    const Vec4 w(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec4 w_dot(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50));
    fast::sgcmg::CmgState a, b;
    fast::sgcmg::cmg_rhs_servo(p, x, w, Vec4::Zero(), a);
    fast::sgcmg::cmg_rhs(p, x, w, b);
    EXPECT_EQ(a, b);
    fast::sgcmg::cmg_rhs_servo(p, x, w, w_dot, a);
    const VectorXd r = reference::sgcmg::cmg_rhs_servo<double>(rp, VectorXd(x), VectorXd(w), VectorXd(w_dot));
    EXPECT_LE(max_abs_diff(a, r), 1e-13);
    EXPECT_EQ(a.tail<4>(), w);  // θ̇ = w
  }
}

// The gimbal-lock start is a singular configuration (σ_min(B_CMG) ≈ 1e-15): the escape from it is
// driven by rounding-level differences that grow about e-fold every 6 s, so only the first 60 s
// are comparable between precisions. (Measured: the fast path leaves 150° at 160.7 s whatever rtol
// in 1e-8…1e-13, so the seed is the working precision's rounding, not the integrator error; the
// settling time is 175.3 s fast, 125.2 s reference double, 196.8 s reference long double.)
TEST(FastClosedLoop, GimbalLockFirst60sAgreesWithReference) {
  const Scenario sc = builtin_scenario("gimbal-lock");
  expect_agrees_with_reference(sc, 600);
  fast::sgcmg::FastSettings fs;
  fs.max_intervals = 600;
  const auto f = fast::sgcmg::simulate(sc, fs);
  EXPECT_LT(f.samples.front().min_singular_value, 1e-12);
}

TEST(FastClosedLoop, ThrustersSettleAndAgreeWithReference) {
  const Scenario sc = builtin_scenario("thrusters");
  const auto f = fast::sgcmg::simulate(sc);
  ASSERT_FALSE(f.diverged) << f.divergence_reason;
  const Trace tr = trace_of(f);
  const auto settled = settling_time_s(tr.t, tr.phi);
  ASSERT_TRUE(settled.has_value());
  EXPECT_LT(*settled, 100.0);
  EXPECT_LT(final_error_deg(tr.t, tr.phi), 1e-3);
  expect_agrees_with_reference(sc, 600);
}

TEST(FastClosedLoop, LiteralCovarianceRunsThroughTheDenseLiteralUpdate) {
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().options.covariance_update = CovarianceUpdate::Literal;
  const auto lit = fast::sgcmg::simulate(sc);
  EXPECT_EQ(lit.rcac_update, "dense/literal/filtered");
  sc.sgcmg().options.covariance_update = CovarianceUpdate::Symmetric;
  fast::sgcmg::FastSettings dense_only;
  dense_only.allow_structured = false;
  const auto sym = fast::sgcmg::simulate(sc, dense_only);
  EXPECT_EQ(sym.rcac_update, "dense/symmetric/filtered");
  // A-1's mechanism: nothing keeps the literal P symmetric; the symmetric form is symmetric exactly.
  const double asym_lit = (lit.P_final - lit.P_final.transpose()).cwiseAbs().maxCoeff();
  EXPECT_GT(asym_lit, 0.0);
  EXPECT_EQ(sym.P_final, sym.P_final.transpose());
  ASSERT_EQ(lit.samples.size(), sym.samples.size());
}

TEST(FastClosedLoop, StructuredAndDenseClosedLoopsAgree) {
  const Scenario sc = builtin_scenario("nominal");
  fast::sgcmg::FastSettings dense_only;
  dense_only.allow_structured = false;
  const auto d = fast::sgcmg::simulate(sc, dense_only);
  const auto s = fast::sgcmg::simulate(sc);
  ASSERT_EQ(d.samples.size(), s.samples.size());
  const double bound = double(s.samples.size()) * s.integrator.options.rtol;
  double dR = 0, du = 0;
  for (size_t i = 0; i < s.samples.size(); ++i) {
    dR = std::max(dR, max_abs_diff(s.samples[i].R_B, d.samples[i].R_B));
    du = std::max(du, max_abs_diff(VectorXd(s.samples[i].u), VectorXd(d.samples[i].u)));
  }
  EXPECT_LE(dR, bound);
  EXPECT_LE(du, bound);
}

TEST(FastClosedLoop, NoiseIsTheReferenceStream) {
  const Scenario sc = builtin_scenario("angle-sweep");
  fast::sgcmg::FastSettings fs;
  fs.max_intervals = 30;
  const auto f = fast::sgcmg::simulate(sc, fs);
  NoiseStream n(sc.noise_seed);
  for (const auto& s : f.samples)
    for (int i = 0; i < 3; ++i)
      ASSERT_EQ(s.omega_meas_rad_s(i), s.omega_rad_s(i) + sc.sgcmg().omega_noise_std_rad_s * n.next_gaussian());
  // Without noise nothing is drawn and ω is measured exactly.
  const auto g = fast::sgcmg::simulate(builtin_scenario("nominal"), fs);
  for (const auto& s : g.samples) ASSERT_EQ(s.omega_meas_rad_s, s.omega_rad_s);
}

// The fast loop records z_k and φ_eig as the reference path computes them, from the recorded state
// (z_7 = s of (A.22) evaluated as tr(A − A R̃)), bit for bit.
TEST(FastClosedLoop, RecordedZAndEigenangleAreThoseOfTheRecordedState) {
  for (const char* name : {"slew", "angle-sweep", "thrusters"}) {
    const Scenario sc = builtin_scenario(name);
    fast::sgcmg::FastSettings fs;
    fs.max_intervals = 200;
    const auto f = fast::sgcmg::simulate(sc, fs);
    const reference::CommandSchedule<double> cmd(sc);
    for (const auto& s : f.samples) {
      const reference::CommandAtSample<double> c = cmd.at(s.k);
      const Vec7 z = reference::sgcmg::z_of(reference::performance<double>(s.R_B, s.omega_meas_rad_s, c.R_C, c.omega_C, sc.a));
      ASSERT_EQ(s.z, z) << name << " k = " << s.k;
      const Mat3 A = sc.a.asDiagonal();
      ASSERT_EQ(s.z(6), (A - A * Mat3(c.R_C.transpose() * s.R_B)).trace()) << name << " k = " << s.k;
      ASSERT_EQ(s.phi_eig_deg, rad_to_deg(reference::eigenangle_rad<double>(Mat3(c.R_C.transpose() * s.R_B))))
          << name << " k = " << s.k;
    }
  }
}

TEST(FastClosedLoop, SampleSemanticsProgressAndSnapshots) {
  const Scenario sc = builtin_scenario("nominal");
  fast::sgcmg::FastSettings fs;
  fs.max_intervals = 40;
  fs.Theta_snapshot_steps = {3, 40};
  std::vector<std::pair<int, int>> calls;
  fs.progress = [&](int k, int N) { calls.emplace_back(k, N); };
  const auto f = fast::sgcmg::simulate(sc, fs);
  ASSERT_EQ(f.samples.size(), 41u);  // k = 0..N inclusive
  ASSERT_EQ(calls.size(), 41u);
  for (int k = 0; k <= 40; ++k) {
    EXPECT_EQ(calls[k], std::make_pair(k, 40));
    EXPECT_EQ(f.samples[k].k, k);
    EXPECT_DOUBLE_EQ(f.samples[k].t_s, 0.1 * k);
    if (k < sc.sgcmg().k_w) EXPECT_TRUE(f.samples[k].u.isZero(0.0));
  }
  EXPECT_FALSE(f.samples[40].u.isZero(0.0));  // u_N is computed (and not integrated)
  ASSERT_EQ(f.Theta_snapshots.size(), 2u);
  EXPECT_EQ(f.Theta_snapshots.at(40), f.Theta_final);
  EXPECT_NE(f.Theta_snapshots.at(3), f.Theta_final);
  EXPECT_GT(f.integrator.stats.accepted_steps, 40);
}

TEST(FastClosedLoop, DivergenceIsReportedAndTheTraceKept) {
  Scenario sc = builtin_scenario("nominal");
  sc.omega_divergence_bound_rad_s = 0.05;
  const auto f = fast::sgcmg::simulate(sc);
  ASSERT_TRUE(f.diverged);
  EXPECT_NE(f.divergence_reason.find("omega_divergence_bound_rad_s"), std::string::npos) << f.divergence_reason;
  ASSERT_GT(f.samples.size(), 5u);
  EXPECT_LT(f.samples.size(), 501u);
  EXPECT_LE(f.samples.back().omega_rad_s.norm(), 0.05);  // the state that exceeded it is not sampled

  fast::sgcmg::FastSettings tight;
  tight.rtol = tight.atol = 1e-14;
  tight.max_steps_per_interval = 2;
  const auto g = fast::sgcmg::simulate(builtin_scenario("nominal"), tight);
  ASSERT_TRUE(g.diverged);
  EXPECT_NE(g.divergence_reason.find("dopri5"), std::string::npos) << g.divergence_reason;
  EXPECT_LT(g.samples.size(), 501u);
}

TEST(FastClosedLoop, ScenarioToleranceIsUsedAndRecorded) {
  Scenario sc = builtin_scenario("nominal");
  sc.integrator_tolerance = 1e-8;
  fast::sgcmg::FastSettings fs;
  fs.max_intervals = 10;
  const auto f = fast::sgcmg::simulate(sc, fs);
  EXPECT_EQ(f.integrator.options.rtol, 1e-8);
  EXPECT_EQ(f.integrator.options.atol, 1e-8);
  fs.rtol = 1e-9;
  fs.atol = 1e-11;
  const auto g = fast::sgcmg::simulate(sc, fs);
  EXPECT_EQ(g.integrator.options.rtol, 1e-9);
  EXPECT_EQ(g.integrator.options.atol, 1e-11);
  EXPECT_FALSE(f.integrator.method.empty());
}

#ifdef RCAC_COUNT_MALLOC
// Allocations happen before and after the per-sample loop, never inside it: the count does not
// grow with the number of samples (structured and dense updates, CMG and thrusters).
// The dense update is the reference controller at double (reference::sgcmg::RcacController,
// fast/.../controller.hpp), which allocates inside its step; for it the growth must be exactly that
// of the extra controller steps counted on their own, i.e. nothing else in the loop allocates.
TEST(FastClosedLoop, PerSampleLoopDoesNotAllocate) {
  for (const char* name : {"nominal", "thrusters", "angle-sweep", "slew"})
    for (bool structured : {true, false}) {
      const Scenario sc = builtin_scenario(name);
      fast::sgcmg::FastSettings fs;
      fs.allow_structured = structured;
      const int intervals[2] = {20, 200};
      long counts[2];
      for (int j = 0; j < 2; ++j) {
        fs.max_intervals = intervals[j];
        const long before = g_malloc_calls;
        const auto r = fast::sgcmg::simulate(sc, fs);
        counts[j] = g_malloc_calls - before;
        ASSERT_FALSE(r.diverged);
      }
      // The controller steps k = intervals[0] + 1 .. intervals[1] alone (allocation counts do not
      // depend on the values of z).
      fast::sgcmg::Controller ctl(reference::sgcmg::make_rcac_config<double>(sc), structured);
      ASSERT_EQ(ctl.structured(), structured);
      Rng rng;
      SmallVec u;
      long steps_alone = 0;
      for (int k = 0; k <= intervals[1]; ++k) {
        Vec7 z;
        for (int i = 0; i < 7; ++i) z(i) = (i < 3 ? 0.1 : 1.0) * rng.normal() * std::exp(-k / 60.0);
        const long before = g_malloc_calls;
        ctl.step(k, z, u);
        if (k > intervals[0]) steps_alone += g_malloc_calls - before;
      }
      if (structured) EXPECT_EQ(steps_alone, 0) << name;
      EXPECT_EQ(counts[1] - counts[0], steps_alone) << name << (structured ? " structured" : " dense");
      EXPECT_GT(counts[0], 0);  // the counter works
    }
}
#endif

}  // namespace
