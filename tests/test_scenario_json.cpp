// Scenario files (docs/SCENARIO_FORMAT.md): complete and bit-exact round trips, strict reading
// (every bad input is an InputError naming its field), --set overrides, and no crash on any input.
#include "rcac/scenario/scenario_json.hpp"
#include "rcac/common/trace.hpp"

#include "input_error_support.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

namespace {

using json = nlohmann::json;
using rcac::InputError;
using rcac::Scenario;

using rcac::testing::error_of;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

std::filesystem::path temp_dir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("rcac_test_scenario_json_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(ScenarioJson, EveryBuiltinRoundTripsThroughJsonText) {
  for (const auto& name : rcac::builtin_scenario_names()) {
    SCOPED_TRACE(name);
    const Scenario s = rcac::builtin_scenario(name);
    const json j = rcac::scenario_to_json(s);
    const Scenario back = rcac::scenario_from_json_text(j.dump(2));
    EXPECT_EQ(rcac::scenario_to_json(back).dump(), j.dump());
    // A few fields directly, so the dump comparison is not the only witness.
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.system.index(), s.system.index());
    if (std::holds_alternative<rcac::sgcmg::Parameters>(s.system)) {
      EXPECT_EQ(back.sgcmg().variant, s.sgcmg().variant);
      EXPECT_EQ(back.sgcmg().J_B_kgm2, s.sgcmg().J_B_kgm2);
      EXPECT_EQ(back.sgcmg().wheels.size(), s.sgcmg().wheels.size());
    } else {
      EXPECT_EQ(back.magnetic().J_kgm2, s.magnetic().J_kgm2);
      EXPECT_EQ(back.magnetic().epoch_utc, s.magnetic().epoch_utc);
      EXPECT_EQ(back.magnetic().controller, s.magnetic().controller);
    }
    EXPECT_EQ(back.command_rate.size(), s.command_rate.size());
    EXPECT_EQ(back.command_attitude.angle_deg, s.command_attitude.angle_deg);
    EXPECT_EQ(back.duration_s, s.duration_s);
    EXPECT_EQ(back.noise_seed, s.noise_seed);
  }
}

TEST(ScenarioJson, TheJsonHasExactlyTheDocumentedKeys) {
  const json j = rcac::scenario_to_json(rcac::builtin_scenario("nominal"));
  std::set<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
  const std::set<std::string> expected = {
      "name", "description", "system", "plant", "J_B_kgm2", "inertia_rotation", "wheels", "face_angle_deg",
      "misalignment", "disturbance_torque_Nm", "initial_attitude", "initial_omega_rad_s", "initial_gimbal_deg",
      "initial_gimbal_offset_rad", "command_attitude", "command_rate", "omega_noise_std_rad_s", "noise_seed", "sample_time_s", "n_c", "eta_z",
      "eta_u", "eta_Theta", "k_w", "a", "H", "duration_s", "omega_divergence_bound_rad_s", "integrator_tolerance",
      "options"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["system"], "sgcmg");
  EXPECT_TRUE(j["H"].is_null());
  EXPECT_EQ(j["wheels"][0].size(), 5u);
  EXPECT_EQ(j["options"].size(), 7u);  // A-1, A-2, A-3, A-4, A-7 and the two of A-14
  EXPECT_EQ(j["options"]["covariance_update"], "symmetric");
  EXPECT_EQ(j["options"]["Theta_for_control"], "printed");
  EXPECT_EQ(j["options"]["gimbal_servo_time_constant_s"], 0.0);  // A-14 off: the paper's model
  EXPECT_EQ(j["options"]["gimbal_servo_B1_term"], "kept");
}

// Each mutation changes one member; the JSON must see it and carry it back. Together they cover
// every member of Scenario, so a member forgotten by scenario_to_json fails here.
TEST(ScenarioJson, EveryMemberIsWrittenAndReadBack) {
  const std::vector<std::pair<std::string, std::function<void(Scenario&)>>> mutations = {
      {"name", [](Scenario& s) { s.name = "other"; }},
      {"description", [](Scenario& s) { s.description = "d\u00e9j\u00e0 \"quoted\""; }},
      {"J_B_kgm2", [](Scenario& s) { s.sgcmg().J_B_kgm2(0, 1) = s.sgcmg().J_B_kgm2(1, 0) = 0.5; }},
      {"inertia_rotation.axis", [](Scenario& s) { s.sgcmg().inertia_rotation.axis = {0, 0, 1}; }},
      {"inertia_rotation.angle_deg", [](Scenario& s) { s.sgcmg().inertia_rotation.angle_deg = 30; }},
      {"wheels.alpha", [](Scenario& s) { s.sgcmg().wheels[1].alpha_kgm2 = 0.021; }},
      {"wheels.beta", [](Scenario& s) { s.sgcmg().wheels[2].beta_kgm2 = 0.013; }},
      {"wheels.mass", [](Scenario& s) { s.sgcmg().wheels[3].mass_kg = 0.002; }},
      {"wheels.spin", [](Scenario& s) { s.sgcmg().wheels[0].spin_rad_s = 500; }},
      {"wheels.position", [](Scenario& s) { s.sgcmg().wheels[0].position_m = {0.01, 0.02, 0.03}; }},
      {"face_angle_deg", [](Scenario& s) { s.sgcmg().face_angle_deg = 50; }},
      {"misalignment", [](Scenario& s) { s.sgcmg().misalignment = {{0, 1, 0}, 5}; }},
      {"disturbance_torque_Nm", [](Scenario& s) { s.sgcmg().disturbance_torque_Nm = {1e-3, 0, 0}; }},
      {"initial_attitude", [](Scenario& s) { s.initial_attitude = {{0, 1, 0}, 12.5}; }},
      {"initial_omega_rad_s", [](Scenario& s) { s.initial_omega_rad_s = {0.01, 0, -0.02}; }},
      {"initial_gimbal_deg", [](Scenario& s) { s.sgcmg().initial_gimbal_deg = {1, 2, 3, 4}; }},
      {"initial_gimbal_offset_rad", [](Scenario& s) { s.sgcmg().initial_gimbal_offset_rad = {1e-30, 0, 0, -2e-7}; }},
      {"command_attitude", [](Scenario& s) { s.command_attitude = {{0, 0, 1}, 33}; }},
      {"command_rate", [](Scenario& s) { s.command_rate = {{1.0, 2.0, {0, 0, 0.1}}}; }},
      {"omega_noise_std_rad_s", [](Scenario& s) { s.sgcmg().omega_noise_std_rad_s = 0.05; }},
      {"noise_seed", [](Scenario& s) { s.noise_seed = 18446744073709551615ull; }},
      {"sample_time_s", [](Scenario& s) { s.sample_time_s = 0.05; }},
      {"n_c", [](Scenario& s) { s.sgcmg().n_c = 3; }},
      {"eta_z", [](Scenario& s) { s.sgcmg().eta_z = 2; }},
      {"eta_u", [](Scenario& s) { s.sgcmg().eta_u = 0.5; }},
      {"eta_Theta", [](Scenario& s) { s.sgcmg().eta_Theta = 0.1; }},
      {"k_w", [](Scenario& s) { s.sgcmg().k_w = 0; }},
      {"a", [](Scenario& s) { s.a = {1, 2, 4}; }},
      {"H", [](Scenario& s) { s.sgcmg().H_override = rcac::sgcmg::target_model_H(s.sgcmg()); }},
      {"duration_s", [](Scenario& s) { s.duration_s = 20; }},
      {"omega_divergence_bound_rad_s", [](Scenario& s) { s.omega_divergence_bound_rad_s = 5; }},
      {"integrator_tolerance", [](Scenario& s) { s.integrator_tolerance = 1e-12; }},
      {"plant", [](Scenario& s) {
         s.sgcmg().variant = rcac::sgcmg::Variant::Thrusters;
         s.sgcmg().wheels.clear();
         s.sgcmg().initial_gimbal_deg.clear();
       }},
      {"covariance_update", [](Scenario& s) { s.sgcmg().options.covariance_update = rcac::CovarianceUpdate::Joseph; }},
      {"control_term", [](Scenario& s) { s.sgcmg().options.control_term = rcac::sgcmg::ControlTerm::Unfiltered; }},
      {"Theta_for_control",
       [](Scenario& s) { s.sgcmg().options.Theta_for_control = rcac::sgcmg::ThetaForControl::Updated; }},
      {"adapt_during_wait", [](Scenario& s) { s.sgcmg().options.adapt_during_wait = false; }},
      {"thruster_h_sign", [](Scenario& s) { s.sgcmg().options.thruster_h_sign = rcac::sgcmg::ThrusterHSign::Printed; }},
      {"gimbal_servo_time_constant_s", [](Scenario& s) { s.sgcmg().options.gimbal_servo_time_constant_s = 0.003; }},
      {"gimbal_servo_B1_term",
       [](Scenario& s) { s.sgcmg().options.gimbal_servo_B1_term = rcac::sgcmg::GimbalServoB1Term::Dropped; }},
  };
  // (The system itself, key "system", has one registered value, sgcmg; it is checked by
  // TheJsonHasExactlyTheDocumentedKeys and TheSystemKeyNamesTheSystemOfTheBase.)
  const std::string base = rcac::scenario_to_json(rcac::builtin_scenario("nominal")).dump();
  for (const auto& [what, mutate] : mutations) {
    SCOPED_TRACE(what);
    Scenario s = rcac::builtin_scenario("nominal");
    mutate(s);
    rcac::validate(s);
    const std::string dumped = rcac::scenario_to_json(s).dump();
    EXPECT_NE(dumped, base);
    const Scenario back = rcac::scenario_from_json_text(dumped);
    EXPECT_EQ(rcac::scenario_to_json(back).dump(), dumped);
  }
}

// nlohmann writes doubles in shortest round-trip form; check that parse(dump(x)) is x bit for bit,
// including subnormals, -0 and integral values (written "10.0", read back as a float).
RC_GTEST_PROP(ScenarioJson, DoublesRoundTripBitForBit, (std::uint64_t pattern)) {
  double x;
  std::memcpy(&x, &pattern, sizeof x);
  RC_PRE(std::isfinite(x));
  const json back = json::parse(json(x).dump());
  RC_ASSERT(back.is_number_float());
  RC_ASSERT(bits(back.get<double>()) == bits(x));
}

TEST(ScenarioJson, SpecialDoublesRoundTripThroughAScenario) {
  for (double x : {0.1, 1.0 / 3.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 10.0, 0.30000000000000004}) {
    SCOPED_TRACE(x);
    Scenario s = rcac::builtin_scenario("nominal");
    s.sgcmg().eta_Theta = x;  // any positive finite value is valid here
    s.initial_omega_rad_s = {-0.0, x, -x};
    const Scenario back = rcac::scenario_from_json_text(rcac::scenario_to_json(s).dump());
    EXPECT_EQ(bits(back.sgcmg().eta_Theta), bits(x));
    EXPECT_EQ(bits(back.initial_omega_rad_s(0)), bits(-0.0));
    EXPECT_EQ(bits(back.initial_omega_rad_s(2)), bits(-x));
  }
}

TEST(ScenarioJson, AFileGivesOnlyWhatItChangesOnTopOfItsBase) {
  const Scenario s = rcac::scenario_from_json_text(
      R"({"base": "slew", "duration_s": 20, "wheels": [{"spin_rad_s": 500}, {}, {}, {}],
          "options": {"covariance_update": "joseph"}})");
  const Scenario slew = rcac::builtin_scenario("slew");
  EXPECT_EQ(s.name, "slew");
  EXPECT_EQ(s.duration_s, 20);
  EXPECT_EQ(s.sgcmg().wheels[0].spin_rad_s, 500);
  EXPECT_EQ(s.sgcmg().wheels[0].position_m, slew.sgcmg().wheels[0].position_m);  // the rest of wheel 0 kept
  EXPECT_EQ(s.sgcmg().wheels[1].position_m, slew.sgcmg().wheels[1].position_m);
  EXPECT_EQ(s.sgcmg().options.covariance_update, rcac::CovarianceUpdate::Joseph);
  EXPECT_EQ(s.sgcmg().options.control_term, slew.sgcmg().options.control_term);
  ASSERT_EQ(s.command_rate.size(), 1u);
  EXPECT_EQ(s.command_rate[0].omega_rad_s, slew.command_rate[0].omega_rad_s);
  // No base: nominal.
  EXPECT_EQ(rcac::scenario_from_json(json::object()).name, "nominal");
  // Integral floats are accepted for integers, and integers for doubles.
  const Scenario t = rcac::scenario_from_json(json::parse(R"({"n_c": 3.0, "k_w": 0, "sample_time_s": 1})"));
  EXPECT_EQ(t.sgcmg().n_c, 3);
  EXPECT_EQ(t.sgcmg().k_w, 0);
  EXPECT_EQ(t.sample_time_s, 1.0);
}

// Format 1 spelled Θ (the RCAC parameters) "theta", like θ (the gimbal angles): files, manifests
// and --set written with the old names keep reading, and are written back with the new ones.
TEST(ScenarioJson, TheOldNamesOfTheThetaKeysAreStillRead) {
  const Scenario s = rcac::scenario_from_json_text(R"({"eta_theta": 0.5, "options": {"theta_for_control": "updated"}})");
  EXPECT_EQ(s.sgcmg().eta_Theta, 0.5);
  EXPECT_EQ(s.sgcmg().options.Theta_for_control, rcac::sgcmg::ThetaForControl::Updated);
  EXPECT_EQ(s.sgcmg().options.covariance_update, rcac::CovarianceUpdate::Symmetric);  // the rest of options kept
  const json j = rcac::scenario_to_json(s);
  EXPECT_FALSE(j.contains("eta_theta"));
  EXPECT_EQ(j["eta_Theta"], 0.5);
  EXPECT_FALSE(j["options"].contains("theta_for_control"));
  EXPECT_EQ(j["options"]["Theta_for_control"], "updated");
  Scenario t = rcac::builtin_scenario("nominal");
  rcac::apply_override(t, "eta_theta=0.25");
  EXPECT_EQ(t.sgcmg().eta_Theta, 0.25);
  rcac::apply_override(t, "options.theta_for_control=updated");
  EXPECT_EQ(t.sgcmg().options.Theta_for_control, rcac::sgcmg::ThetaForControl::Updated);
  rcac::apply_override(t, "eta_Theta=0.125");
  EXPECT_EQ(t.sgcmg().eta_Theta, 0.125);
  rcac::apply_override(t, "options.Theta_for_control=printed");
  EXPECT_EQ(t.sgcmg().options.Theta_for_control, rcac::sgcmg::ThetaForControl::Printed);
}

TEST(ScenarioJson, TheSystemKeyNamesTheSystemOfTheBase) {
  for (const auto& name : rcac::builtin_scenario_names()) {
    SCOPED_TRACE(name);
    const Scenario s = rcac::builtin_scenario(name);
    const std::string expected = name.rfind("orbit-", 0) == 0 || name.rfind("M2", 0) == 0 ? "magnetic" : "sgcmg";
    EXPECT_EQ(rcac::system_name(s.system), expected);
    EXPECT_EQ(rcac::scenario_to_json(s)["system"], expected);
  }
  EXPECT_EQ(error_of([] { rcac::scenario_from_json_text(R"({"system": "magnetic", "base": "slew"})"); }).field(), "system");
  const Scenario s = rcac::scenario_from_json_text(R"({"system": "sgcmg", "base": "slew", "duration_s": 20})");
  EXPECT_EQ(s.name, "slew");
  EXPECT_EQ(s.duration_s, 20);
  // A file without the key (format 1) is of the base's system.
  EXPECT_EQ(rcac::scenario_from_json(json::object()).system.index(), rcac::builtin_scenario("nominal").system.index());
}

struct BadCase {
  std::string json_text;
  std::string field;
  std::string reason_contains;
};

TEST(ScenarioJson, EveryBadInputIsAnInputErrorNamingItsField) {
  const std::vector<BadCase> cases = {
      // structure and unknown keys
      {R"([1, 2])", "scenario", "expected a JSON object"},
      {R"({"duraton_s": 5})", "duraton_s", "unknown key (did you mean \"duration_s\"?)"},
      {R"({"wheels": [{}, {}, {"alfa_kgm2": 1}, {}]})", "wheels[2].alfa_kgm2", "unknown key"},
      {R"({"options": {"covariance": "literal"}})", "options.covariance", "unknown key"},
      {R"({"initial_attitude": {"axis": [1, 0, 0], "angle_rad": 1}})", "initial_attitude.angle_rad", "unknown key"},
      {R"({"zzzzzzzzzzzzzz": 1})", "zzzzzzzzzzzzzz", "known keys here"},
      // types
      {R"({"duration_s": "50"})", "duration_s", "expected a number"},
      {R"({"duration_s": true})", "duration_s", "expected a number"},
      {R"({"eta_z": "nan"})", "eta_z", "expected a number"},
      {R"({"a": [1, 2]})", "a", "expected an array of 3 numbers"},
      {R"({"a": 1})", "a", "expected an array of 3 numbers"},
      {R"({"a": [1, 2, "x"]})", "a[2]", "expected a number"},
      {R"({"J_B_kgm2": [[10, 0, 0], [0, 9, 0]]})", "J_B_kgm2", "3x3 matrix"},
      {R"({"J_B_kgm2": [[10, 0, 0], [0, 9, 0], [0, 0, null]]})", "J_B_kgm2[2][2]", "expected a number"},
      {R"({"wheels": {"alpha_kgm2": 1}})", "wheels", "expected an array of objects"},
      {R"({"wheels": [1, 2, 3, 4]})", "wheels[0]", "expected a JSON object"},
      {R"({"initial_gimbal_deg": [0, 0, "0", 0]})", "initial_gimbal_deg[2]", "expected a number"},
      {R"({"description": 5})", "description", "expected a string"},
      {R"({"options": {"adapt_during_wait": 1}})", "options.adapt_during_wait", "expected true or false"},
      {R"({"options": 3})", "options", "expected a JSON object"},
      {R"({"H": [[1, 2], [3]]})", "H", "all the same length"},
      {R"({"H": "none"})", "H", "expected null or a matrix"},
      // non-finite numbers
      {R"({"duration_s": 1e999})", "duration_s", "finite"},
      {R"({"a": [1, 2, -1e999]})", "a[2]", "finite"},
      {R"({"wheels": [{}, {"mass_kg": 1e400}, {}, {}]})", "wheels[1].mass_kg", "finite"},
      {R"({"J_B_kgm2": [[10, 0, 0], [0, 1e999, 0], [0, 0, 5]]})", "J_B_kgm2[1][1]", "finite"},
      // enums list what is allowed
      {R"({"options": {"covariance_update": "josef"}})", "options.covariance_update", "literal, symmetric, joseph"},
      {R"({"options": {"control_term": 1}})", "options.control_term", "filtered, unfiltered"},
      {R"({"options": {"Theta_for_control": "new"}})", "options.Theta_for_control", "printed, updated"},
      {R"({"options": {"theta_for_control": "new"}})", "options.Theta_for_control", "printed, updated"},  // old name
      {R"({"options": {"thruster_h_sign": "+"}})", "options.thruster_h_sign", "corrected, printed"},
      {R"({"plant": "wheels"})", "plant", "cmg, thrusters"},
      // integers
      {R"({"n_c": 2.5})", "n_c", "expected an integer"},
      {R"({"n_c": "2"})", "n_c", "expected an integer"},
      {R"({"n_c": 1e10})", "n_c", "expected an integer"},
      {R"({"n_c": 0})", "n_c", "[1, 50]"},
      {R"({"n_c": 51})", "n_c", "[1, 50]"},
      {R"({"k_w": -1})", "k_w", ">= 0"},
      {R"({"k_w": 0.5})", "k_w", "expected an integer"},
      {R"({"noise_seed": -1})", "noise_seed", "expected an integer in [0, 18446744073709551615]"},
      {R"({"noise_seed": 1.5})", "noise_seed", "expected an integer"},
      {R"({"noise_seed": 18446744073709551616})", "noise_seed", "expected an integer"},
      // physics, via validate()
      {R"({"J_B_kgm2": [[-10, 0, 0], [0, -9, 0], [0, 0, -5]]})", "J_B_kgm2", "not positive definite"},
      {R"({"J_B_kgm2": [[10, 11, 0], [11, 10, 0], [0, 0, 5]]})", "J_B_kgm2", "not positive definite"},
      {R"({"J_B_kgm2": [[10, 0, 0], [0, 1, 0], [0, 0, 1]]})", "J_B_kgm2", "triangle inequality"},
      {R"({"J_B_kgm2": [[10, 1, 0], [0, 9, 0], [0, 0, 5]]})", "J_B_kgm2", "not symmetric"},
      {R"({"J_B_kgm2": [[0, 0, 0], [0, 0, 0], [0, 0, 0]]})", "J_B_kgm2", "zero"},
      {R"({"a": [1, 1, 3]})", "a", "distinct"},
      {R"({"a": [0, 1, 2]})", "a", "positive"},
      {R"({"a": [-1, 1, 2]})", "a", "positive"},
      {R"({"initial_attitude": {"axis": [0, 0, 0]}})", "initial_attitude.axis", "non-zero"},
      {R"({"command_attitude": {"axis": [0, 0, 0], "angle_deg": 10}})", "command_attitude.axis", "non-zero"},
      {R"({"sample_time_s": 0})", "sample_time_s", "> 0"},
      {R"({"sample_time_s": -0.1})", "sample_time_s", "> 0"},
      {R"({"duration_s": 50.05})", "duration_s", "whole number of samples"},
      {R"({"duration_s": 0})", "duration_s", "> 0"},
      {R"({"command_rate": [{"t_start_s": 0.5, "t_end_s": 1.25, "omega_rad_s": [0, 0, 0]}]})",
       "command_rate[0].t_end_s", "whole number of samples"},
      {R"({"command_rate": [{"t_start_s": 1, "t_end_s": 0.5}]})", "command_rate[0].t_end_s", "after t_start_s"},
      {R"({"wheels": [{}, {}, {}]})", "wheels", "exactly 4 wheels"},
      {R"({"wheels": [{}, {"alpha_kgm2": 0.05}, {}, {}]})", "wheels[1].alpha_kgm2", "alpha <= 2 beta"},
      {R"({"wheels": [{}, {}, {"spin_rad_s": 0}, {}]})", "wheels[2].spin_rad_s", "> 0"},
      {R"({"initial_gimbal_deg": [0, 0, 0]})", "initial_gimbal_deg", "one angle per wheel"},
      {R"({"initial_gimbal_offset_rad": [1e-6]})", "initial_gimbal_offset_rad", "one offset per wheel"},
      {R"({"initial_gimbal_offset_rad": [0, 0, 0, "x"]})", "initial_gimbal_offset_rad[3]", "expected a number"},
      {R"({"plant": "thrusters", "wheels": [], "initial_gimbal_deg": [], "initial_gimbal_offset_rad": [0, 0, 0, 0]})",
       "initial_gimbal_offset_rad", "must be empty"},
      {R"({"eta_Theta": 0})", "eta_Theta", "> 0"},
      {R"({"eta_theta": 0})", "eta_Theta", "> 0"},  // the old name is read as eta_Theta
      {R"({"eta_z": 0, "eta_u": 0})", "eta_u", "eta_z + eta_u"},
      {R"({"H": [[1, 2, 3, 4]]})", "H", "7 x l_u"},
      {R"({"omega_noise_std_rad_s": -1})", "omega_noise_std_rad_s", ">= 0"},
      {R"({"integrator_tolerance": 1})", "integrator_tolerance", "[0, 1)"},
      {R"({"plant": "thrusters"})", "wheels", "must be empty"},
      {R"({"plant": "thrusters", "wheels": []})", "initial_gimbal_deg", "must be empty"},
      {R"({"base": "thrusters", "plant": "cmg"})", "wheels", "exactly 4 wheels"},
      // the system, and keys given under both their new and their old name
      {R"({"system": "other"})", "system", "unknown system \"other\" (known: sgcmg, magnetic"},  // and any system registered after them,
      {R"({"system": "other", "base": "nominal"})", "system", "the base scenario is of system \"sgcmg\""},
      {R"({"system": 5})", "system", "expected a string"},
      {R"({"eta_theta": 0.1, "eta_Theta": 0.2})", "eta_Theta", "given twice"},
      {R"({"options": {"theta_for_control": "updated", "Theta_for_control": "printed"}})", "options.Theta_for_control",
       "given twice"},
      // base
      {R"({"base": "nominl"})", "base", "unknown built-in scenario"},
      {R"({"base": 5})", "base", "expected a string"},
      // text level
      {R"({"duration_s": 5,})", "scenario", "invalid JSON at byte 18"},
      {R"({"duration_s": 5, "duration_s": 6})", "duration_s", "duplicate key"},
      {R"({"wheels": [{}, {"mass_kg": 1, "mass_kg": 2}]})", "wheels[1].mass_kg", "duplicate key"},
      {"", "scenario", "invalid JSON at byte"},
      {"{\"name\": \"a\xff\"}", "scenario", "invalid JSON"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.json_text);
    const InputError e = error_of([&] { rcac::scenario_from_json_text(c.json_text); });
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(e.reason().find(c.reason_contains), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos);
  }
}

TEST(ScenarioJson, NonFiniteValuesBuiltInCodeAreRejected) {
  json j = json::object();
  j["eta_z"] = std::nan("");
  EXPECT_EQ(error_of([&] { rcac::scenario_from_json(j); }).field(), "eta_z");
  j = json::object();
  j["a"] = json::array({1.0, INFINITY, 3.0});
  EXPECT_EQ(error_of([&] { rcac::scenario_from_json(j); }).field(), "a[1]");
}

TEST(ScenarioJson, LoadScenarioReadsBuiltinsAndFiles) {
  EXPECT_EQ(rcac::scenario_to_json(rcac::load_scenario("gimbal-lock")).dump(),
            rcac::scenario_to_json(rcac::builtin_scenario("gimbal-lock")).dump());

  const auto dir = temp_dir();
  const std::string path = (dir / "short.json").string();
  std::ofstream(path) << R"({"base": "passthrough", "name": "short", "duration_s": 10})";
  const Scenario s = rcac::load_scenario(path);
  EXPECT_EQ(s.name, "short");
  EXPECT_EQ(s.duration_s, 10);
  EXPECT_EQ(s.sgcmg().J_B_kgm2, rcac::builtin_scenario("passthrough").sgcmg().J_B_kgm2);

  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << "{\"duration_s\": 10\n";
  InputError e = error_of([&] { rcac::load_scenario(bad); });
  EXPECT_EQ(e.field(), "scenario");
  EXPECT_NE(e.reason().find("invalid JSON at byte"), std::string::npos) << e.what();

  e = error_of([&] { rcac::load_scenario((dir / "missing.json").string()); });
  EXPECT_EQ(e.field(), "scenario");
  EXPECT_NE(e.reason().find("cannot read " + (dir / "missing.json").string() + ": No such file"), std::string::npos)
      << e.what();
  EXPECT_NE(e.reason().find("not a built-in scenario"), std::string::npos) << e.what();

  // A directory opens but cannot be read (root can read any file, so this is the unreadable case
  // that holds for every user).
  e = error_of([&] { rcac::load_scenario(dir.string()); });
  EXPECT_EQ(e.field(), "scenario");
  EXPECT_NE(e.reason().find("cannot read " + dir.string() + ": Is a directory"), std::string::npos) << e.what();
  std::filesystem::remove_all(dir);
}

TEST(ScenarioJson, OverridesSetOneKeyEach) {
  Scenario s = rcac::builtin_scenario("nominal");
  rcac::apply_override(s, "duration_s=20");
  EXPECT_EQ(s.duration_s, 20);
  rcac::apply_override(s, "options.covariance_update=literal");
  EXPECT_EQ(s.sgcmg().options.covariance_update, rcac::CovarianceUpdate::Literal);
  rcac::apply_override(s, "options.adapt_during_wait=false");
  EXPECT_FALSE(s.sgcmg().options.adapt_during_wait);
  rcac::apply_override(s, "a=[1,2,4]");
  EXPECT_EQ(s.a, Eigen::Vector3d(1, 2, 4));
  rcac::apply_override(s, "a[2]=5");
  EXPECT_EQ(s.a, Eigen::Vector3d(1, 2, 5));
  rcac::apply_override(s, "wheels[0].spin_rad_s=500");
  EXPECT_EQ(s.sgcmg().wheels[0].spin_rad_s, 500);
  EXPECT_EQ(s.sgcmg().wheels[1].spin_rad_s, 600);
  rcac::apply_override(s, "J_B_kgm2=[[10,0,0],[0,9,0],[0,0,5]]");
  EXPECT_EQ(s.sgcmg().J_B_kgm2(1, 1), 9);
  rcac::apply_override(s, "J_B_kgm2[0][0]=12");
  EXPECT_EQ(s.sgcmg().J_B_kgm2(0, 0), 12);
  rcac::apply_override(s, "name=my run");  // not JSON: taken as a string
  EXPECT_EQ(s.name, "my run");
  rcac::apply_override(s, "description=\"5\"");
  EXPECT_EQ(s.description, "5");
  rcac::apply_override(s, "noise_seed=18446744073709551615");
  EXPECT_EQ(s.noise_seed, 18446744073709551615ull);
  rcac::apply_override(s, "initial_attitude.angle_deg=0.1");
  EXPECT_EQ(s.initial_attitude.angle_deg, 0.1);
  rcac::apply_override(s, "command_rate[0]={\"t_start_s\":1,\"t_end_s\":2,\"omega_rad_s\":[0,0,0.1]}");  // appends
  ASSERT_EQ(s.command_rate.size(), 1u);
  EXPECT_EQ(s.command_rate[0].t_end_s, 2);
  Eigen::MatrixXd H = rcac::sgcmg::target_model_H(s.sgcmg());
  H(6, 0) = 0.25;
  rcac::apply_override(s, "H=" + json(std::vector<std::vector<double>>{
                                     {0, 1, 0, -1}, {-1, 0, 1, 0}, {1, 1, 1, 1}, {0, 1, 0, -1}, {-1, 0, 1, 0},
                                     {1, 1, 1, 1}, {0.25, 0, 0, 0}}).dump());
  ASSERT_TRUE(s.sgcmg().H_override.has_value());
  EXPECT_EQ(*s.sgcmg().H_override, H);
  rcac::apply_override(s, "H[6][0]=0.5");
  EXPECT_EQ((*s.sgcmg().H_override)(6, 0), 0.5);
  rcac::apply_override(s, "H=null");
  EXPECT_FALSE(s.sgcmg().H_override.has_value());
}

TEST(ScenarioJson, BadOverridesAreInputErrorsAndLeaveTheScenarioUnchanged) {
  const Scenario original = rcac::builtin_scenario("nominal");
  const std::string before = rcac::scenario_to_json(original).dump();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"duration_s", "--set"},
      {"=5", "--set"},
      {"duraton_s=5", "duraton_s"},
      {"wheels[0].alfa_kgm2=1", "wheels[0].alfa_kgm2"},
      {"wheels[7].mass_kg=1", "wheels[7]"},
      {"wheels[x].mass_kg=1", "wheels[x].mass_kg"},
      {"options.covariance_update=josef", "options.covariance_update"},
      {"duration_s=abc", "duration_s"},
      {"duration_s=1e999", "duration_s"},
      {"a=[1,2,1e999]", "a[2]"},
      {"a=[1,1,3]", "a"},
      {"a=[1,2,3", "a"},  // a JSON syntax error, not the string "[1,2,3"
      {"H[0][0]=1", "H"},
      {"H=[[1,2,3],[4,5,6],[7,8,9]]", "H"},
      {"n_c=0", "n_c"},
      {"sample_time_s=0.3", "duration_s"},  // 50 s is not a whole number of 0.3 s samples
      {"plant=thrusters", "wheels"},
      {"options.covariance_update.x=1", "options.covariance_update.x"},
      {"base=slew", "base"},
      {"name=\xff", "name"},  // not JSON, and not UTF-8 either
  };
  for (const auto& [kv_binding, field] : cases) {
    const std::string kv = kv_binding;  // C++17 lambdas cannot capture a structured binding (clang++ refuses)
    SCOPED_TRACE(kv);
    Scenario s = original;
    const InputError e = error_of([&] { rcac::apply_override(s, kv); });
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(rcac::scenario_to_json(s).dump(), before);
  }
}

TEST(ScenarioJson, AnObjectGivenToSetMergesWithTheCurrentValues) {
  Scenario s = rcac::scenario_from_json_text(R"({"wheels": [{"spin_rad_s": 500}, {}, {}, {}]})");
  rcac::apply_override(s, "wheels[0]={\"mass_kg\":0.002}");
  EXPECT_EQ(s.sgcmg().wheels[0].mass_kg, 0.002);
  EXPECT_EQ(s.sgcmg().wheels[0].spin_rad_s, 500);  // from the current scenario, not from nominal
  rcac::apply_override(s, "options={\"control_term\":\"unfiltered\"}");
  EXPECT_EQ(s.sgcmg().options.control_term, rcac::sgcmg::ControlTerm::Unfiltered);
  EXPECT_EQ(s.sgcmg().options.covariance_update, rcac::CovarianceUpdate::Symmetric);
  // The same through scenario_from_json_onto, and "base" still overrides the start.
  const Scenario t = rcac::scenario_from_json_onto(json::parse(R"({"wheels": [{}, {}, {}, {}]})"), &s);
  EXPECT_EQ(t.sgcmg().wheels[0].spin_rad_s, 500);
  const Scenario u = rcac::scenario_from_json_onto(json::parse(R"({"base": "nominal"})"), &s);
  EXPECT_EQ(u.sgcmg().wheels[0].spin_rad_s, 600);
}

TEST(ScenarioJson, OverridesThatAreOnlyValidTogetherCanBeAppliedTogether) {
  Scenario s = rcac::builtin_scenario("nominal");
  rcac::apply_overrides(s, {"sample_time_s=0.3", "duration_s=51"});
  EXPECT_EQ(s.sample_time_s, 0.3);
  EXPECT_EQ(s.duration_s, 51);
  rcac::apply_overrides(s, {"plant=thrusters", "wheels=[]", "initial_gimbal_deg=[]"});
  EXPECT_EQ(s.sgcmg().variant, rcac::sgcmg::Variant::Thrusters);
  EXPECT_EQ(rcac::sgcmg::control_dim(s.sgcmg()), 3);
}

std::string docs_file(const std::string& name) {
  // RCAC_SOURCE_DIR (tests/CMakeLists.txt) is the source tree; __FILE__ is not absolute when ccache
  // rewrites paths relative to CCACHE_BASEDIR, and the test must not depend on its working directory.
  return (std::filesystem::path(RCAC_SOURCE_DIR) / "docs" / name).string();
}

TEST(ScenarioJson, TheDocumentedExampleReadsAndEveryKeyIsDocumented) {
  const std::string doc = rcac::read_text_file(docs_file("SCENARIO_FORMAT.md"), "doc");
  const size_t begin = doc.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const size_t end = doc.find("```", begin + 8);
  const Scenario ex = rcac::scenario_from_json_text(doc.substr(begin + 8, end - begin - 8));
  EXPECT_EQ(ex.name, "slew-short-joseph");
  EXPECT_EQ(ex.duration_s, 20);
  EXPECT_EQ(ex.sgcmg().options.covariance_update, rcac::CovarianceUpdate::Joseph);

  for (const char* builtin : {"slew", "orbit-pd"}) {
  SCOPED_TRACE(builtin);
  const json j = rcac::scenario_to_json(rcac::builtin_scenario(builtin));
  for (auto it = j.begin(); it != j.end(); ++it) {
    EXPECT_NE(doc.find("| `" + it.key() + "` |"), std::string::npos) << it.key();
    const json& v = it.value();
    const json* obj = v.is_object() ? &v : (v.is_array() && !v.empty() && v[0].is_object() ? &v[0] : nullptr);
    if (!obj || it.key().find("rotation") != std::string::npos || it.key().find("attitude") != std::string::npos ||
        it.key() == "misalignment")
      continue;  // rotations are documented once as {"axis", "angle_deg"}
    const std::string prefix = it.key() + (v.is_array() ? "[i]." : ".");
    for (auto k = obj->begin(); k != obj->end(); ++k)
      EXPECT_NE(doc.find("| `" + prefix + k.key() + "` |"), std::string::npos) << prefix + k.key();
  }
  }
}

// A file that names its system and no base starts from that system's first built-in scenario, and
// reads back what the writer wrote (a manifest's scenario has no base).
TEST(ScenarioJson, AFileOfSystemBWithoutBaseStartsFromItsFirstBuiltin) {
  json j = rcac::scenario_to_json(rcac::builtin_scenario("orbit-pd"));
  const Scenario back = rcac::scenario_from_json(j);
  EXPECT_EQ(rcac::scenario_to_json(back).dump(), j.dump());
  const Scenario minimal = rcac::scenario_from_json(json{{"system", "magnetic"}, {"duration_s", 100}});
  EXPECT_EQ(rcac::system_name(minimal.system), "magnetic");
  EXPECT_EQ(minimal.sample_time_s, 10);
  EXPECT_EQ(error_of([] { rcac::scenario_from_json(json{{"system", "wheels"}}); }).field(), "system");
}

// Arbitrary damage to a valid scenario file: the reader either accepts it or throws InputError,
// never anything else (and never crashes).
RC_GTEST_PROP(ScenarioJson, NoTextCrashesTheReader, ()) {
  std::string text = rcac::scenario_to_json(rcac::builtin_scenario("slew")).dump();
  const int edits = *rc::gen::inRange(1, 6);
  static const std::string alphabet = "{}[]\":,.-+eE0123456789 truefalsn\\x\xff";
  for (int i = 0; i < edits; ++i) {
    const size_t pos = *rc::gen::inRange<size_t>(0, text.size());
    const char c = alphabet[*rc::gen::inRange<size_t>(0, alphabet.size())];
    switch (*rc::gen::inRange(0, 3)) {
      case 0: text[pos] = c; break;
      case 1: text.erase(pos, 1); break;
      default: text.insert(pos, 1, c); break;
    }
  }
  try {
    rcac::scenario_from_json_text(text);
  } catch (const InputError&) {
  }
}

json random_json(int depth) {
  switch (*rc::gen::inRange(0, depth > 0 ? 9 : 7)) {
    case 0: return nullptr;
    case 1: return *rc::gen::arbitrary<bool>();
    case 2: return *rc::gen::arbitrary<int>();
    case 3: return *rc::gen::element(-1e308, 1e-320, 0.5, 3.0, 1e20, -0.0, 18446744073709551615.0);
    case 4: return *rc::gen::element<std::string>("", "nan", "literal", "cmg", "1", "\xc3\xa9");
    case 5: return *rc::gen::arbitrary<std::uint64_t>();
    case 6: return *rc::gen::arbitrary<std::int64_t>();
    case 7: {
      json a = json::array();
      const int n = *rc::gen::inRange(0, 8);
      for (int i = 0; i < n; ++i) a.push_back(random_json(depth - 1));
      return a;
    }
    default: {
      json o = json::object();
      const int n = *rc::gen::inRange(0, 4);
      for (int i = 0; i < n; ++i)
        o[*rc::gen::element<std::string>("axis", "angle_deg", "alpha_kgm2", "x", "t_end_s")] = random_json(depth - 1);
      return o;
    }
  }
}

// Any JSON value at any key of a complete scenario: accepted or an InputError.
RC_GTEST_PROP(ScenarioJson, NoValueAtAnyKeyCrashesTheReader, ()) {
  json j = rcac::scenario_to_json(rcac::builtin_scenario("nominal"));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  const std::string key = *rc::gen::elementOf(keys);
  j[key] = random_json(2);
  try {
    const Scenario s = rcac::scenario_from_json(j);
    // Whatever was accepted writes back to the same JSON (the reader lost nothing).
    const std::string dumped = rcac::scenario_to_json(s).dump();
    RC_ASSERT(rcac::scenario_to_json(rcac::scenario_from_json_text(dumped)).dump() == dumped);
  } catch (const InputError&) {
  }
}

}  // namespace
