// The reference closed loop (docs/MODEL.md §5–§7) in long double: the scenarios settle, the errata options
// behave as docs/ERRATA.md records.
#include <gtest/gtest.h>

#include "rcac/common/metrics.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac {
namespace {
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

}  // namespace
}  // namespace rcac
