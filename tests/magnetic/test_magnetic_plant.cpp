// System B's plant and loop: the plant's properties in long double (tests/magnetic/magnetic_plant_properties.hpp),
// the two paths' environments and closed loops against each other, the held dipole, the field
// noise, the coils' saturation, divergence, and the scenario checks that name the bad field.
#include "input_error_support.hpp"
#include "magnetic_plant_properties.hpp"
#include "rcac/fast/systems/magnetic/rcac_block.hpp"
#include "rcac/fast/systems/magnetic/system.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace rcac::testing::magnetic_plant {
namespace {

// Measured (one orbit, R_U = 1e-4): averaged |dR| 2.4e-12, |du| 1.2e-15 N·m of |u| ≤ 1.0e-4;
// decentralized |dR| 2.1e-10, |du| 1.3e-13 N·m of |u| ≤ 4.9e-4 (2.6e-10 relative). Bounds ~100×.
constexpr double RCAC_DR_BOUND = 3e-8, RCAC_DU_BOUND = 3e-8;

using LD = long double;
constexpr double kEps = std::numeric_limits<double>::epsilon();

RC_GTEST_PROP(MagneticPlantLongDouble, EnergyAndMomentumRatesMatchTheTorque, ()) { energy_and_momentum_rates<LD>(); }
RC_GTEST_PROP(MagneticPlantLongDouble, MotionDoesNotDependOnTheBodyAxes, ()) { body_axes_invariance<LD>(); }
RC_GTEST_PROP(MagneticPlantLongDouble, TorqueIsPerpendicularAndTheFieldIsOnlyRotated, ()) { torque_and_field_geometry<LD>(); }
RC_GTEST_PROP(MagneticPlantLongDouble, SaturationKeepsEveryCoilWithinItsLimit, ()) { allocation_and_saturation<LD>(); }
RC_GTEST_PROP(MagneticRcacLongDouble, RetrospectiveControlIsTheExactMinimizer, ()) { retrospective_control_is_the_minimizer<LD>(); }
RC_GTEST_PROP(MagneticRcacLongDouble, RlsIsTheBatchMinimizerAndThePrintedFormAProjection, ()) { rls_is_the_batch_minimizer<LD>(); }
RC_GTEST_PROP(MagneticRcacLongDouble, RefitAllWithAConstantHIsTheRls, ()) { refit_all_with_a_constant_H_is_the_rls<LD>(); }

// The fast path's RCAC pieces (fast/.../magnetic/rcac_block.hpp) against the reference's at
// double. One step from the same state: the lower-triangle RLS step and the fixed-capacity QR
// differ from the reference only in the order of sums, so they agree to a few ulps per term of
// those sums (the bounds: n ulps of each term's size, and the QR's condition number).
RC_GTEST_PROP(MagneticRcacFast, RlsStepIsTheReferenceStep, ()) {
  const int l_u = *rc::gen::element(1, 3), n = *rc::gen::inRange(1, 91);
  Eigen::MatrixXd Theta(l_u, n), A(n, n);
  Eigen::VectorXd phi(n);
  fast::magnetic::Input u_hat(l_u);
  for (int i = 0; i < l_u; ++i) u_hat(i) = grid(-1, 1);
  for (int j = 0; j < n; ++j) {
    phi(j) = grid(-1, 1);
    for (int i = 0; i < l_u; ++i) Theta(i, j) = grid(-1, 1);
    for (int i = 0; i < n; ++i) A(i, j) = grid(-1, 1);
  }
  const Eigen::MatrixXd P = A * A.transpose() / n + 1e-3 * Eigen::MatrixXd::Identity(n, n);  // SPD, symmetric
  for (auto norm : {rcac::magnetic::RlsNormalization::UnitTerm, rcac::magnetic::RlsNormalization::Printed}) {
    Eigen::MatrixXd Theta_ref = Theta, P_ref = P, Theta_fast = Theta, P_fast = P;
    P_fast.triangularView<Eigen::StrictlyUpper>().setConstant(std::nan(""));  // must not be read
    Eigen::VectorXd Pphi(n), v(n);
    refm::rls_step<double>(Theta_ref, P_ref, phi, Eigen::VectorXd(u_hat), norm);
    fast::magnetic::rls_step_lower(Theta_fast, P_fast, phi, u_hat, norm, Pphi, v);
    const Eigen::VectorXd Pphi_exact = P * phi;
    const double phiPphi = phi.dot(Pphi_exact);
    const double g = norm == rcac::magnetic::RlsNormalization::UnitTerm ? 1 + phiPphi : phiPphi;
    const double e_max = (Theta * phi - Eigen::VectorXd(u_hat)).cwiseAbs().maxCoeff();
    // Terms of Pφ and Θφ are at most |P| |φ| and |Θ| |φ|; the update is e (Pφ)ᵀ / g and (Pφ)(Pφ)ᵀ / g.
    const double Pphi_err = n * kEps * P.cwiseAbs().maxCoeff() * phi.cwiseAbs().sum();
    const double Pphi_max = Pphi_exact.cwiseAbs().maxCoeff();
    const double Theta_bound = 8 * (kEps * Theta.cwiseAbs().maxCoeff() +
                                    (n * kEps * Theta.cwiseAbs().maxCoeff() * phi.cwiseAbs().sum() * Pphi_max + e_max * Pphi_err) / g +
                                    e_max * Pphi_max * Pphi_err * n * kEps / (g * g));
    const double P_bound = 8 * (kEps * P.cwiseAbs().maxCoeff() + 2 * Pphi_max * Pphi_err / g);
    RC_ASSERT((Theta_ref - Theta_fast).cwiseAbs().maxCoeff() <= Theta_bound);
    const Eigen::MatrixXd dP = Eigen::MatrixXd(P_ref.triangularView<Eigen::Lower>()) - Eigen::MatrixXd(P_fast.triangularView<Eigen::Lower>());
    RC_ASSERT(dP.cwiseAbs().maxCoeff() <= P_bound);
  }
}

RC_GTEST_PROP(MagneticRcacFast, RetrospectiveControlIsTheReferenceOne, ()) {
  const int l_u = *rc::gen::element(1, 3), l_z = 2 * l_u;
  Eigen::MatrixXd H(l_z, l_u);
  Eigen::VectorXd z(l_z), u_prev(l_u), R_Z(l_z), R_U(l_u);
  for (int i = 0; i < l_z; ++i) {
    z(i) = grid(-1, 1);
    R_Z(i) = std::pow(10.0, -grid(0, 10));
    for (int j = 0; j < l_u; ++j) H(i, j) = grid(-1, 1);
  }
  for (int i = 0; i < l_u; ++i) {
    u_prev(i) = grid(-1, 1);
    R_U(i) = std::pow(10.0, -grid(0, 6));
  }
  const Eigen::VectorXd ref = refm::retrospective_control<double>(H, z, u_prev, R_Z, R_U);
  const Eigen::VectorXd fst = fast::magnetic::retrospective_control(H, z, u_prev, R_Z, R_U);
  Eigen::MatrixXd stacked(l_z + l_u, l_u);
  stacked << R_Z.cwiseSqrt().asDiagonal() * H, Eigen::MatrixXd(R_U.cwiseSqrt().asDiagonal());
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues();
  const double cond = sv(0) / sv(sv.size() - 1);
  RC_ASSERT((ref - fst).cwiseAbs().maxCoeff() <= 64 * kEps * cond * (1 + ref.cwiseAbs().maxCoeff()));
}

// The blocks over whole short runs, every layout, n_c, q_g, B-1 normalization and B-3 fit: this
// checks the bookkeeping (which φ, z and u enter each step, the horizon), which a wrong index
// would change at order one. The weights are kept well conditioned (R_U, P0 in [0.1, 1]) so that
// the closed recursion (u(k) enters φ) does not amplify the rounding differences of the steps.
// Measured over 10 000 runs (two seeds): at most 9 ulps of the scale in Θ, u or P; bound 100.
RC_GTEST_PROP(MagneticRcacFast, BlockStepsAsTheReferenceBlock, ()) {
  const bool averaged = *rc::gen::arbitrary<bool>();
  const int l_u = averaged ? 3 : 1, l_z = averaged ? 6 : 2, N = *rc::gen::inRange(1, 16);
  rcac::magnetic::Parameters p;
  p.n_c = *rc::gen::inRange(1, 11);
  p.q_g = *rc::gen::inRange(1, 4);
  p.P0 = std::pow(10.0, -grid(0, 1));
  p.R_U = std::pow(10.0, -grid(0, 1));
  const bool printed = *rc::gen::arbitrary<bool>();
  if (printed) p.rls_normalization = rcac::magnetic::RlsNormalization::Printed;
  const bool refit = *rc::gen::inRange(0, 4) == 0;
  if (refit) p.retrospective_fit = rcac::magnetic::RetrospectiveFit::RefitAll;
  const int horizon = *rc::gen::inRange(1, 30);
  refm::RcacBlock<double> reference(l_u, l_z, p, horizon);
  fast::magnetic::RcacBlock fast(l_u, l_z, p, horizon);
  const Eigen::VectorXd R_Z = Eigen::VectorXd::LinSpaced(l_z, 0.1, 1.0), R_U = Eigen::VectorXd::Constant(l_u, p.R_U);
  for (int k = 0; k < N; ++k) {
    // The printed normalization projects P onto ever smaller subspaces; once its rank is gone,
    // φᵀPφ is rounding and both divide by noise (docs/ERRATA.md B-1). Compared while P keeps at
    // least half its rank (the first update is at k = q_g).
    if (printed && !refit && k - p.q_g >= p.n_c * (l_u + l_z) / 2) break;
    Eigen::VectorXd z(l_z);
    Eigen::MatrixXd H(l_z, l_u);
    for (int i = 0; i < l_z; ++i) z(i) = grid(-1, 1);
    for (int i = 0; i < l_z; ++i)
      for (int j = 0; j < l_u; ++j) H(i, j) = grid(-1, 1);
    const Eigen::VectorXd u_ref = reference.step(z, H, R_Z, R_U);
    const Eigen::VectorXd u_fast = fast.step(z, H, R_Z, R_U);
    const double scale = 1.0 + reference.Theta().cwiseAbs().maxCoeff();
    RC_ASSERT((reference.Theta() - fast.Theta()).cwiseAbs().maxCoeff() <= 100 * kEps * scale);
    RC_ASSERT((u_ref - u_fast).cwiseAbs().maxCoeff() <= 100 * kEps * scale * (1.0 + u_ref.cwiseAbs().maxCoeff()));
    if (!refit) RC_ASSERT((reference.P() - fast.P()).cwiseAbs().maxCoeff() <= 100 * kEps * p.P0);
  }
}

// The fast environment (GeographicLib, ERFA, double orbit) and the reference one (own code, long
// double) at random dates, times and orbits: the two field evaluations along the orbit agree to
// ≤ 1e-9 relative, the Earth rotation angle to 1e-12 rad, the position to 1e-9 m per 7e6 m.
RC_GTEST_PROP(MagneticEnvironment, FastAndReferenceAgreeAlongTheOrbit, ()) {
  rcac::magnetic::Parameters p;
  p.epoch_utc = random_epoch();
  p.inclination_deg = grid(0, 180);
  p.raan_deg = grid(-180, 180);
  const double t = grid(0, 1e5);
  const refm::OrbitPoint<LD> r = refm::Environment<LD>(p).at(t);
  const refm::OrbitPoint<double> f = fast::magnetic::Environment(p).at(t);
  const Eigen::Vector3d rB = r.B_I_nT.cast<double>(), rr = r.r_I_m.cast<double>();
  RC_ASSERT((f.B_I_nT - rB).norm() <= 1e-9 * rB.norm());
  RC_ASSERT(std::abs(std::remainder(f.era_rad - static_cast<double>(r.era_rad), 2 * M_PI)) <= 1e-12);
  RC_ASSERT((f.r_I_m - rr).norm() <= 1e-9 * rr.norm());
  RC_ASSERT((fast::magnetic::Environment(p).field_inertial_nT(t) - f.B_I_nT).norm() == 0.0);
}

/// The scenario run in the fast path and in the long-double reference, and the largest differences
/// of R, ω (rad/s), the dipole (A·m²) and u between the two, with the largest |u| of the reference.
struct PathDifferences {
  double R = 0, omega = 0, dipole = 0, u = 0, u_max = 0;
};
PathDifferences fast_against_long_double(const Scenario& sc) {
  const auto ref = refm::simulate<LD>(sc);
  const auto fast = fast::magnetic::simulate(sc);
  EXPECT_FALSE(ref.diverged);
  EXPECT_FALSE(fast.diverged);
  EXPECT_EQ(ref.samples.size(), fast.samples.size());
  PathDifferences d;
  const auto worst = [](double& w, const auto& r, const auto& f) { w = std::max(w, (r.template cast<double>() - f).cwiseAbs().maxCoeff()); };
  for (size_t i = 0; i < std::min(ref.samples.size(), fast.samples.size()); ++i) {
    const auto& r = ref.samples[i];
    const auto& f = fast.samples[i];
    worst(d.R, r.R, f.R);
    worst(d.omega, r.omega_rad_s, f.omega_rad_s);
    worst(d.dipole, r.dipole_Am2, f.dipole_Am2);
    worst(d.u, r.u, f.u);
    d.u_max = std::max(d.u_max, static_cast<double>(r.u.cwiseAbs().maxCoeff()));
  }
  return d;
}

// The fast loop against the reference loop in long double: uncontrolled over one orbit, and the
// PD test controller over its first orbit (dipoles allocated from the field and held). The
// bounds are about 100 times what the runs show (R: 1.9e-13 and 2.9e-13; ω: 3.7e-18 and 1.6e-16
// rad/s; dipole: 0 and 3e-14 A·m²).
TEST(MagneticLoop, FastPathAgreesWithTheLongDoubleReference) {
  for (const auto& [name, hold] : {std::pair{"orbit-uncontrolled", rcac::magnetic::ActuationHold::Dipole},
                                   {"orbit-pd", rcac::magnetic::ActuationHold::Dipole},
                                   {"orbit-pd", rcac::magnetic::ActuationHold::Torque}}) {
    SCOPED_TRACE(std::string(name) + ", actuation_hold " + rcac::magnetic::to_string(hold));
    Scenario sc = builtin_scenario(name);
    sc.duration_s = 5620;
    sc.magnetic().actuation_hold = hold;
    const PathDifferences d = fast_against_long_double(sc);
    std::printf("%s, hold %s: max |dR| %.3g, max |d omega| %.3g rad/s, max |d dipole| %.3g A m^2\n", name,
                rcac::magnetic::to_string(hold).c_str(), d.R, d.omega, d.dipole);
    EXPECT_LE(d.R, 3e-11);
    EXPECT_LE(d.omega, 3e-14);
    EXPECT_LE(d.dipole, 3e-12);
  }
}

// The paper's RCAC controllers in the two paths over one orbit, at a weight that moves the body
// (R_U = 1e-4: the published 10 leaves the retrospective controls near 1e-9 N·m). The paths differ
// by their fields (≤ 1e-9 relative) and their integrators; the bounds are about 100 times the
// differences the runs show (printed).
TEST(MagneticRcacLoop, FastPathAgreesWithTheLongDoubleReference) {
  for (const char* name : {"M2R-arbitrary-averaged", "M2S-cylinder-decentralized"}) {
    SCOPED_TRACE(name);
    Scenario sc = builtin_scenario(name);
    sc.duration_s = 5620;
    sc.magnetic().R_U = 1e-4;
    const PathDifferences d = fast_against_long_double(sc);
    std::printf("%s: max |dR| %.3g, max |du| %.3g N m (max |u| %.3g N m)\n", name, d.R, d.u, d.u_max);
    EXPECT_GT(d.u_max, 1e-7);  // the controller acts
    EXPECT_LE(d.R, RCAC_DR_BOUND);
    EXPECT_LE(d.u, RCAC_DU_BOUND * d.u_max);
  }
}

// The dipole of sample k is the allocation of u_k with the measured field at the sample, and the
// plant integrates with it held while the field changes: the loop's right-hand side inside the
// interval is the plant's with d_k, and its torque differs from the torque at the sample.
TEST(MagneticLoop, TheDipoleIsHeldOverTheIntervalWhileTheFieldChanges) {
  const Scenario sc = builtin_scenario("orbit-pd");
  using System = refm::LoopSystem<LD, refm::Environment<LD>, VecX<LD>>;
  System system(sc, refm::Environment<LD>(sc.magnetic()));
  const VecX<LD> x = system.initial_state();
  refm::Sample<LD> s = system.sample(0, 0, x);
  system.control(0, s);
  const Vec3<LD> b_T = s.b_meas_nT * refm::tesla_per_nT<LD>();
  EXPECT_LE(norm(Vec3<LD>(s.dipole_Am2 - refm::dipole_for_torque(s.u, b_T))), 1e-18L * norm(s.dipole_Am2));
  EXPECT_GT(norm(s.u), 0.0L);
  const LD t_mid = 5;
  VecX<LD> from_loop, from_plant;
  system.rhs(t_mid, x, s, from_loop);
  system.plant().rhs(t_mid, x, s.dipole_Am2, from_plant);
  EXPECT_EQ(from_loop, from_plant);
  const Vec3<LD> b_mid = system.plant().body_field_nT(t_mid, refm::state_R(x)) * refm::tesla_per_nT<LD>();
  EXPECT_GT(norm(Vec3<LD>(refm::magnetic_torque(s.dipole_Am2, b_mid) - s.torque_Nm)), 1e-4L * norm(s.torque_Nm));
}

// The other reading of (B.54) (actuation_hold "torque"): u_k is held and re-allocated to the field
// at every instant, so the applied torque inside the interval is B_SC(t) u_k, the projection of u_k
// on the plane normal to the current field; the two readings give different closed loops.
TEST(MagneticLoop, TheTorqueHeldReadingAppliesTheProjectionOfUOnTheCurrentField) {
  Scenario sc = builtin_scenario("orbit-pd");
  sc.magnetic().actuation_hold = rcac::magnetic::ActuationHold::Torque;
  using System = refm::LoopSystem<LD, refm::Environment<LD>, VecX<LD>>;
  System system(sc, refm::Environment<LD>(sc.magnetic()));
  const VecX<LD> x = system.initial_state();
  refm::Sample<LD> s = system.sample(0, 0, x);
  system.control(0, s);
  const LD t_mid = 5;
  VecX<LD> xdot;
  system.rhs(t_mid, x, s, xdot);
  const Mat3<LD> J = system.plant().J();
  const Vec3<LD> omega = refm::state_omega(x);
  const Vec3<LD> applied = J * Vec3<LD>(refm::state_omega(xdot)) - Vec3<LD>((J * omega).cross(omega));
  const Vec3<LD> b_mid = system.plant().body_field_nT(t_mid, refm::state_R(x)) * refm::tesla_per_nT<LD>();
  const Vec3<LD> projected = refm::torque_projector(b_mid) * s.u;
  EXPECT_LE(norm(Vec3<LD>(applied - projected)), 1e-15L * norm(s.u));
  // The dipole-held reading applies d_k × b(t) instead, which is not B_SC(t) u_k.
  const Vec3<LD> held = refm::magnetic_torque(s.dipole_Am2, b_mid);
  EXPECT_GT(norm(Vec3<LD>(held - projected)), 1e-4L * norm(s.u));

  sc.duration_s = 5620;
  const auto torque_run = fast::magnetic::simulate(sc);
  sc.magnetic().actuation_hold = rcac::magnetic::ActuationHold::Dipole;
  const auto dipole_run = fast::magnetic::simulate(sc);
  EXPECT_GT((torque_run.samples.back().R - dipole_run.samples.back().R).cwiseAbs().maxCoeff(), 1e-6);
}

// Field noise: b_meas − b is N(0, σ²) per axis (sample standard deviation within 8 % of σ over
// 3 × 563 draws), the same draws in both paths, none when σ = 0; the allocation uses b_meas.
TEST(MagneticLoop, FieldNoiseIsDrawnIdenticallyInBothPathsAndOnlyWhereAsked) {
  Scenario sc = builtin_scenario("orbit-pd");
  sc.duration_s = 5620;
  sc.magnetic().field_noise_std_nT = 200;
  const auto ref = refm::simulate<LD>(sc);
  const auto fast = fast::magnetic::simulate(sc);
  double sum2 = 0, worst_path = 0;
  int n = 0;
  for (size_t i = 0; i < ref.samples.size(); ++i) {
    const Vec3<LD> e = ref.samples[i].b_meas_nT - ref.samples[i].b_nT;
    const Eigen::Vector3d ef = fast.samples[i].b_meas_nT - fast.samples[i].b_nT;
    worst_path = std::max(worst_path, (e.cast<double>() - ef).cwiseAbs().maxCoeff());
    sum2 += static_cast<double>(e.squaredNorm());
    n += 3;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 200.0, 16.0);
  EXPECT_LE(worst_path, 1e-9);
  sc.magnetic().field_noise_std_nT = 0;
  for (const auto& s : fast::magnetic::simulate(sc).samples) EXPECT_EQ(s.b_meas_nT, s.b_nT);
}

TEST(MagneticLoop, SaturatedCoilsStayWithinTheirLimit) {
  for (auto clip : {rcac::magnetic::DipoleClip::PerCoil, rcac::magnetic::DipoleClip::ScaleVector}) {
    Scenario sc = builtin_scenario("orbit-pd");
    sc.duration_s = 5620;
    sc.magnetic().dipole_limit_Am2 = 0.05;
    sc.magnetic().dipole_clip = clip;
    const auto run = fast::magnetic::simulate(sc);
    double largest = 0;
    for (const auto& s : run.samples) largest = std::max(largest, s.dipole_Am2.cwiseAbs().maxCoeff());
    EXPECT_LE(largest, 0.05);
    EXPECT_GE(largest, 0.05 * (1 - 1e-12));  // the limit is reached: the test saturates
  }
}

// A run that diverges stops, says why, and keeps the samples it computed.
TEST(MagneticLoop, ADivergentRunKeepsItsSamplesAndSaysWhy) {
  Scenario sc = builtin_scenario("orbit-uncontrolled");
  sc.omega_divergence_bound_rad_s = 0.0015;
  sc.initial_omega_rad_s = Eigen::Vector3d(0.001, -0.001, 0.0);  // |ω| = 1.4e-3 rad/s, below the bound
  sc.magnetic().controller = rcac::magnetic::Controller::Pd;
  sc.magnetic().pd_k_omega_Nms = 0;
  sc.magnetic().pd_k_S_Nm = 3e-5;  // an undamped stiff spring through the coils drives |ω| past the bound in ~70 s
  for (bool fast_path : {true, false}) {
    const LoopRun<refm::Sample<double>, VecX<double>> r =
        fast_path ? LoopRun<refm::Sample<double>, VecX<double>>(fast::magnetic::simulate(sc)) : refm::simulate<double>(sc);
    EXPECT_TRUE(r.diverged);
    EXPECT_NE(r.divergence_reason.find("omega_divergence_bound_rad_s"), std::string::npos) << r.divergence_reason;
    EXPECT_GT(r.samples.size(), 3u);
    EXPECT_LT(r.samples.size(), 563u);
    // The last sample kept is the last one computed: its rate is within the bound, the next was not.
    EXPECT_LE(r.samples.back().omega_rad_s.norm(), sc.omega_divergence_bound_rad_s);
  }
}

// Bad input: every check names the field and the reason.
TEST(MagneticScenario, BadInputNamesTheField) {
  const std::vector<std::pair<std::string, std::function<void(Scenario&)>>> cases = {
      {"J_kgm2", [](Scenario& s) { s.magnetic().J_kgm2(0, 1) = 0.3; }},
      {"J_kgm2", [](Scenario& s) { s.magnetic().J_kgm2(2, 2) = std::nan(""); }},
      {"J_kgm2", [](Scenario& s) { s.magnetic().J_kgm2 = -Eigen::Matrix3d::Identity(); }},
      {"J_kgm2", [](Scenario& s) { s.magnetic().J_kgm2 = Eigen::Vector3d(1, 1, 5).asDiagonal(); }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "1899-12-31T23:00:00"; }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "2031-01-01T00:00:00"; }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "2029-12-31T23:00:00"; }},  // the run crosses 2030.0
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "2010-02-30T00:00:00"; }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "2010-01-01 00:00:00"; }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "2010-01-01T24:00:00"; }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = "2010-01-01T00:00:00.Z"; }},
      {"epoch_utc", [](Scenario& s) { s.magnetic().epoch_utc = ""; }},
      {"dipole_limit_Am2", [](Scenario& s) { s.magnetic().dipole_limit_Am2 = 0.0; }},
      {"dipole_limit_Am2", [](Scenario& s) { s.magnetic().dipole_limit_Am2 = std::nan(""); }},
      {"field_noise_std_nT", [](Scenario& s) { s.magnetic().field_noise_std_nT = -1; }},
      {"field_noise_std_nT",
       [](Scenario& s) {
         s.magnetic().field_noise_std_nT = 10;
         s.magnetic().actuation_hold = rcac::magnetic::ActuationHold::Torque;
       }},
      {"orbit_period_s", [](Scenario& s) { s.magnetic().orbit_period_s = 3000; }},
      {"orbit_period_s", [](Scenario& s) { s.magnetic().orbit_period_s = INFINITY; }},
      {"inclination_deg", [](Scenario& s) { s.magnetic().inclination_deg = 181; }},
      {"raan_deg", [](Scenario& s) { s.magnetic().raan_deg = std::nan(""); }},
      {"pd_k_S_Nm", [](Scenario& s) { s.magnetic().pd_k_S_Nm = -1; }},
      {"initial_omega_rad_s", [](Scenario& s) { s.initial_omega_rad_s(1) = std::nan(""); }},
      {"initial_attitude.axis", [](Scenario& s) { s.initial_attitude.axis = Eigen::Vector3d::Zero(); }},
      {"a", [](Scenario& s) { s.a = Eigen::Vector3d(1, 1, 3); }},
  };
  for (const auto& [field, damage] : cases) {
    SCOPED_TRACE(field);
    Scenario sc = builtin_scenario("orbit-uncontrolled");
    damage(sc);
    const InputError e = error_of([&] { validate(sc); });
    EXPECT_EQ(e.field(), field) << e.reason();
    EXPECT_FALSE(e.reason().empty());
    // The runs refuse it the same way, before computing anything.
    EXPECT_EQ(error_of([&] { fast::magnetic::simulate(sc); }).field(), field);
  }
  // A zero field: no torque can be allocated.
  EXPECT_EQ(error_of([] { refm::dipole_for_torque<LD>(Vec3<LD>(1, 0, 0), Vec3<LD>::Zero(), "b"); }).field(), "b");
  // A file with a scenario key of the other system is refused with the nearest key named.
  const InputError other = error_of([] {
    rcac::scenario_from_json(nlohmann::json{{"base", "orbit-pd"}, {"J_B_kgm2", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}});
  });
  EXPECT_EQ(other.field(), "J_B_kgm2");
  EXPECT_NE(other.reason().find("J_kgm2"), std::string::npos) << other.reason();
}

TEST(MagneticScenario, EpochTextIsReadExactly) {
  const rcac::magnetic::Epoch e = rcac::magnetic::parse_epoch_utc("2010-01-01T12:30:15.25Z", "epoch_utc");
  EXPECT_EQ(e.julian_day_number, 2455198);  // JD 2455197.5 at 0h
  EXPECT_EQ(e.seconds_of_day, "45015.25");
  rcac::magnetic::Parameters p;
  p.epoch_utc = "2010-01-01T00:00:00";
  EXPECT_EQ(refm::epoch_of<LD>(p).decimal_year(0), 2010.0L);
  EXPECT_DOUBLE_EQ(rcac::magnetic::decimal_year_after(rcac::magnetic::epoch_of(p), 86400 * 365.0 / 2), 2010.5);
  EXPECT_EQ(rcac::magnetic::parse_epoch_utc("2000-02-29T00:00:00", "e").julian_day_number, 2451604);  // leap day
}

}  // namespace
}  // namespace rcac::testing::magnetic_plant
