// The reference closed loop (docs/MODEL.md §5–§7) in long double: the scenarios settle, the errata options
// behave as docs/ERRATA.md records, and its trace has the columns docs/TRACE_FORMAT.md documents.
#include <gtest/gtest.h>

#include "rcac/common/metrics.hpp"
#include "rcac/common/trace.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

#include <filesystem>

namespace rcac {
namespace {

TEST(TraceFormat, TheDocumentedExampleHasTheColumnsTheLoopWrites) {
  const auto doc_path = std::filesystem::path(RCAC_SOURCE_DIR) / "docs" / "TRACE_FORMAT.md";
  const std::string doc = read_text_file(doc_path.string(), "doc");
  const size_t example = doc.find("## Example");
  ASSERT_NE(example, std::string::npos);
  const size_t begin = doc.find("```\n", example) + 4;
  const size_t end = doc.find("```", begin);
  const Table t = parse_csv(doc.substr(begin, end - begin), "TRACE_FORMAT.md");
  std::vector<std::string> expected = {"k", "t_s"};
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j) expected.push_back("R_B_" + std::to_string(i) + std::to_string(j));
  for (int i = 1; i <= 3; ++i) expected.push_back("omega_" + std::to_string(i) + "_rad_s");
  for (int i = 1; i <= 4; ++i) expected.push_back("gimbal_angle_" + std::to_string(i) + "_rad");
  for (int i = 1; i <= 3; ++i) expected.push_back("omega_meas_" + std::to_string(i) + "_rad_s");
  for (int i = 1; i <= 7; ++i) expected.push_back("z_" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) expected.push_back("u_" + std::to_string(i));
  expected.push_back("phi_eig_deg");
  expected.push_back("min_sv_B_cmg");
  EXPECT_EQ(t.columns, expected);
  // ... which are the columns the code writes (one definition: reference::sgcmg::trace_channels).
  EXPECT_EQ(reference::sgcmg::trace_column_names(builtin_scenario("nominal").sgcmg()), expected);
  ASSERT_EQ(t.rows.size(), 1u);
}

using reference::sgcmg::simulate;
using sgcmg::ControlTerm;
using sgcmg::ThetaForControl;
using sgcmg::ThrusterHSign;
using LD = long double;

struct Outcome {
  std::optional<double> settling_time_s;
  double final_error_deg;
  bool diverged;
  double min_sv;
};

Outcome run(const Scenario& sc) {
  const auto r = simulate<LD>(sc);
  std::vector<double> t, phi;
  double min_sv = INFINITY;
  for (const auto& s : r.samples) {
    t.push_back(static_cast<double>(s.t_s));
    phi.push_back(static_cast<double>(s.phi_eig_deg));
    min_sv = std::min(min_sv, static_cast<double>(s.min_singular_value));
  }
  return {settling_time_s(t, phi), final_error_deg(t, phi), r.diverged, min_sv};
}

TEST(ReferenceClosedLoop, NominalRestToRestSettles) {
  const Outcome o = run(builtin_scenario("nominal"));
  ASSERT_FALSE(o.diverged);
  ASSERT_TRUE(o.settling_time_s.has_value());
  EXPECT_LT(*o.settling_time_s, 40.0);  // A, Fig. 7: settles well inside the 50 s run
  EXPECT_LT(o.final_error_deg, 0.5);
  std::cout << "nominal: settling " << *o.settling_time_s << " s, final error " << o.final_error_deg << " deg\n";
}

TEST(ReferenceClosedLoop, SlewIsTracked) {
  const Outcome o = run(builtin_scenario("slew"));
  ASSERT_FALSE(o.diverged);
  ASSERT_TRUE(o.settling_time_s.has_value());
  EXPECT_LT(o.final_error_deg, 0.5);
}

TEST(ReferenceClosedLoop, EveryCombinationOfA3AndA4SettlesTheNominalScenario) {
  for (auto Theta_for_control : {ThetaForControl::Printed, ThetaForControl::Updated})
    for (bool adapt : {true, false}) {
      Scenario sc = builtin_scenario("nominal");
      sc.sgcmg().options.Theta_for_control = Theta_for_control;
      sc.sgcmg().options.adapt_during_wait = adapt;
      const Outcome o = run(sc);
      EXPECT_FALSE(o.diverged);
      EXPECT_TRUE(o.settling_time_s.has_value()) << to_string(Theta_for_control) << " adapt=" << adapt;
      std::cout << "A-3 " << to_string(Theta_for_control) << ", A-4 adapt_during_wait=" << adapt
                << ": settling " << o.settling_time_s.value_or(-1) << " s\n";
    }
}

TEST(ReferenceClosedLoop, TheUnfilteredControlTermAsPrintedDivergesTheNominalScenario) {
  // A-2 as printed, with A-3 as printed: the gimbal rates blow up within seconds (docs/ERRATA.md).
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().options.control_term = ControlTerm::Unfiltered;
  const Outcome o = run(sc);
  EXPECT_TRUE(o.diverged);
  // ... while with Θ_{k+1} in the control law (A-3 updated) the same cost settles.
  sc.sgcmg().options.Theta_for_control = ThetaForControl::Updated;
  const Outcome updated = run(sc);
  EXPECT_FALSE(updated.diverged);
  EXPECT_TRUE(updated.settling_time_s.has_value());
  std::cout << "A-2 unfiltered + A-3 updated: settling " << updated.settling_time_s.value_or(-1) << " s\n";
}

TEST(ReferenceClosedLoop, ThrustersWithTheCorrectedTargetModelSettle) {
  Scenario sc = builtin_scenario("thrusters");
  sc.duration_s = 150;
  const Outcome o = run(sc);
  ASSERT_FALSE(o.diverged);
  ASSERT_TRUE(o.settling_time_s.has_value());
  std::cout << "thrusters (A-7 corrected): settling " << *o.settling_time_s << " s\n";
}

TEST(ReferenceClosedLoop, ThrustersWithThePrintedTargetModelSignDoNotSettle) {
  // H = [−I₃; −I₃; 0] has the opposite sign of the plant's Markov parameter.
  Scenario sc = builtin_scenario("thrusters");
  sc.sgcmg().options.thruster_h_sign = ThrusterHSign::Printed;
  sc.duration_s = 60;
  const Outcome o = run(sc);
  EXPECT_TRUE(o.diverged || !o.settling_time_s.has_value());
  std::cout << "thrusters (A-7 printed): diverged " << o.diverged << ", final error " << o.final_error_deg << " deg\n";
}

TEST(ReferenceClosedLoop, GimbalLockStartEscapesAndSettles) {
  Scenario sc = builtin_scenario("gimbal-lock");
  const Outcome o = run(sc);
  ASSERT_FALSE(o.diverged);
  ASSERT_TRUE(o.settling_time_s.has_value());
  std::cout << "gimbal-lock: settling " << *o.settling_time_s << " s, min sigma(B_cmg) " << o.min_sv << "\n";
}

TEST(ReferenceClosedLoop, ADivergentRunStopsAndKeepsItsTrace) {
  Scenario sc = builtin_scenario("nominal");
  sc.omega_divergence_bound_rad_s = 0.05;  // the nominal slew exceeds this within seconds
  const auto r = simulate<LD>(sc);
  EXPECT_TRUE(r.diverged);
  EXPECT_FALSE(r.divergence_reason.empty());
  EXPECT_GT(r.samples.size(), 5u);
  EXPECT_LT(r.samples.size(), 501u);
}

// ---- the B₁u̇ term of (A.12) and the gimbal-rate servo ----

/// h_I of (A.B25) at sample k with gimbal rate rate (u or w), long double.
Vec3<LD> momentum_at(const reference::sgcmg::CmgPlant<LD>& p, const reference::sgcmg::Sample<LD>& s, const VecX<LD>& rate) {
  const auto m = reference::sgcmg::cmg_matrices(p, VecX<LD>(s.gimbal_angle_rad), s.omega_rad_s);
  return reference::sgcmg::inertial_momentum(s.R_B, m, s.omega_rad_s, rate);
}

// With the servo on and τ_dist = 0, h_I = R_B (J ω + Σ α ν O e₁ − B₁ w) is one constant through
// the whole closed loop: at every sample w(t_k) is continuous and the transients inside the
// intervals exchange momentum through B₁ẇ. τ_g = 50 ms leaves e^(−2) of each transient at the next
// sample, so the samples fall inside the transients. The same sum with the commanded u_k in
// place of w moves by orders of magnitude more (so the check can fail).
TEST(ReferenceClosedLoop, GimbalServoConservesInertialMomentumThroughItsTransients) {
  for (double tau : {0.05, 0.001}) {
    SCOPED_TRACE(tau);
    Scenario sc = builtin_scenario("nominal");
    sc.sgcmg().options.gimbal_servo_time_constant_s = tau;
    reference::sgcmg::RunSettings<LD> st;
    st.max_intervals = 200;  // 20 s: the slew and most of the settling
    const auto r = simulate<LD>(sc, st);
    ASSERT_FALSE(r.diverged) << r.divergence_reason;
    const auto p = reference::sgcmg::make_cmg_plant<LD>(sc.sgcmg());
    ASSERT_EQ(r.samples.front().gimbal_rate_rad_s.size(), 4);
    EXPECT_EQ(r.samples.front().gimbal_rate_rad_s.cwiseAbs().maxCoeff(), 0.0L);  // w(0) = 0
    const Vec3<LD> h0 = momentum_at(p, r.samples.front(), VecX<LD>(r.samples.front().gimbal_rate_rad_s));
    LD drift = 0, drift_u = 0, max_w = 0;
    for (const auto& s : r.samples) {
      drift = std::max(drift, LD((momentum_at(p, s, VecX<LD>(s.gimbal_rate_rad_s)) - h0).norm()));
      drift_u = std::max(drift_u, LD((momentum_at(p, s, VecX<LD>(s.u)) - h0).norm()));
      max_w = std::max(max_w, LD(s.gimbal_rate_rad_s.cwiseAbs().maxCoeff()));
    }
    std::cout << "servo tau_g " << tau << " s: max |h_I - h_I(0)| " << double(drift) << " N m s (|h_I| "
              << double(h0.norm()) << "); with u_k in place of w " << double(drift_u) << "; max |w| " << double(max_w)
              << " rad/s\n";
    EXPECT_GT(max_w, 0.1L);                   // the gimbals do move
    EXPECT_LE(drift, 1e-12L * 12);            // integrator tolerance ~1.6e-16 per step, |α ν| = 12 N·m·s
    EXPECT_GE(drift_u, 1e6L * (drift + 1e-18L));
    // The servo's lag alone (options.gimbal_servo_B1_term = dropped) does not conserve it.
    sc.sgcmg().options.gimbal_servo_B1_term = sgcmg::GimbalServoB1Term::Dropped;
    const auto rd = simulate<LD>(sc, st);
    ASSERT_FALSE(rd.diverged) << rd.divergence_reason;
    LD drift_dropped = 0;
    for (const auto& s : rd.samples)
      drift_dropped = std::max(drift_dropped, LD((momentum_at(p, s, VecX<LD>(s.gimbal_rate_rad_s)) - h0).norm()));
    std::cout << "  B1 w_dot dropped: max |h_I - h_I(0)| " << double(drift_dropped) << " N m s\n";
    EXPECT_GE(drift_dropped, 1e6L * (drift + 1e-18L));
  }
}

// With the option off (the paper's model), h_I with the held u_k is constant inside each interval
// and jumps by −R_B B₁ (u_k − u_{k−1}) at t_k (docs/MODEL.md §2): the impulse the dropped term would
// have applied.
TEST(ReferenceClosedLoop, WithoutTheServoTheInertialMomentumJumpsByTheDroppedImpulse) {
  Scenario sc = builtin_scenario("nominal");
  reference::sgcmg::RunSettings<LD> st;
  st.max_intervals = 200;
  const auto r = simulate<LD>(sc, st);
  ASSERT_FALSE(r.diverged);
  EXPECT_EQ(r.samples.front().gimbal_rate_rad_s.size(), 0);  // no servo, no w columns
  const auto p = reference::sgcmg::make_cmg_plant<LD>(sc.sgcmg());
  const auto B1 = reference::sgcmg::cmg_matrices(p, VecX<LD>(r.samples[0].gimbal_angle_rad), r.samples[0].omega_rad_s).B1;
  LD worst = 0, largest_jump = 0;
  for (size_t k = 1; k < r.samples.size(); ++k) {
    const auto& a = r.samples[k - 1];
    const auto& b = r.samples[k];
    const Vec3<LD> jump = momentum_at(p, b, VecX<LD>(b.u)) - momentum_at(p, a, VecX<LD>(a.u));
    const Vec3<LD> predicted = -b.R_B * B1 * VecX<LD>(VecX<LD>(b.u) - VecX<LD>(a.u));
    worst = std::max(worst, LD((jump - predicted).norm()));
    largest_jump = std::max(largest_jump, LD(predicted.norm()));
  }
  std::cout << "servo off: largest momentum jump " << double(largest_jump) << " N m s, max |jump - predicted| "
            << double(worst) << "\n";
  EXPECT_LE(worst, 1e-12L * 12);
  EXPECT_GE(largest_jump, 1e6L * (worst + 1e-18L));
}

TEST(ReferenceClosedLoop, TheServoOptionIsCheckedAndRecorded) {
  Scenario sc = builtin_scenario("nominal");
  for (double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    sc.sgcmg().options.gimbal_servo_time_constant_s = bad;
    try {
      validate(sc);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("options.gimbal_servo_time_constant_s"), std::string::npos) << e.what();
    }
  }
  Scenario th = builtin_scenario("thrusters");
  th.sgcmg().options.gimbal_servo_time_constant_s = 0.01;
  EXPECT_THROW(validate(th), InputError);
  sc.sgcmg().options.gimbal_servo_time_constant_s = 0.01;
  const auto names = reference::sgcmg::trace_column_names(sc.sgcmg());
  EXPECT_EQ(names.back(), "gimbal_rate_4_rad_s");
  EXPECT_EQ(names.size(), reference::sgcmg::trace_column_names(builtin_scenario("nominal").sgcmg()).size() + 4);
  const auto errata = sgcmg::errata_json(sc, sc.sgcmg(), "1e-16");
  EXPECT_NE(errata.at("A-14").get<std::string>().find("gimbal_servo_time_constant_s = 0.01"), std::string::npos);
}

}  // namespace
}  // namespace rcac
