// Scenario JSON with --set overrides, read as `rcac run FILE --set K=V ...` reads them
// (load_scenario → scenario_from_json_text, then apply_overrides; engine/src/scenario_input.cpp
// load_scenario_with_overrides). Input: the JSON text, then optionally a line "--set" followed by
// one KEY=VALUE per line:
//   {"base": "nominal", "duration_s": 10}
//   --set
//   wheels[0].spin_rad_s=3
// Findings: a crash, a sanitizer report, an exception other than the input errors, or a scenario
// that was accepted but does not round-trip through scenario_to_json/scenario_from_json.
#include "fuzz_common.hpp"

#include "rcac/scenario/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string text = input;
  std::vector<std::string> sets;
  const size_t at = input.find("\n--set\n");
  if (at != std::string::npos) {
    text = input.substr(0, at + 1);
    for (auto& line : rcac_fuzz::split(input.substr(at + 7), "\n"))
      if (!line.empty()) sets.push_back(line);
  }
  rcac_fuzz::expect_input_errors([&] {
    rcac::Scenario s = rcac::scenario_from_json_text(text);
    if (!sets.empty()) rcac::apply_overrides(s, sets);
    // An accepted scenario is written back and re-read as `rcac scenario show` output is.
    const nlohmann::json j = rcac::scenario_to_json(s);
    rcac::Scenario back;
    try {
      back = rcac::scenario_from_json(j);
    } catch (const rcac::InputError& e) {
      rcac_fuzz::fail(std::string("an accepted scenario is refused when read back: ") + e.what() + "\n" + j.dump(2));
    }
    if (rcac::scenario_to_json(back) != j)
      rcac_fuzz::fail("scenario_from_json(scenario_to_json(s)) differs from s:\n" + j.dump(2));
  });
  return 0;
}
