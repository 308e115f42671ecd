// Trace CSV, read and compared as `rcac compare REFERENCE.csv CANDIDATE.csv [--plot]` does
// (engine/src/compare.cpp): parse_csv of both, compare_tables with keep_rows, the digits of each
// channel family against time, and both reports. Input: the reference CSV, optionally a line
// "===" and the candidate CSV (without it, the table is compared with itself).
#include "fuzz_common.hpp"

#include "rcac/common/compare.hpp"
#include "rcac/common/csv.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t at = input.find("\n===\n");
  const std::string a = at == std::string::npos ? input : input.substr(0, at + 1);
  const std::string b = at == std::string::npos ? input : input.substr(at + 5);
  rcac_fuzz::expect_input_errors([&] {
    const rcac::Table ref = rcac::parse_csv(a, "reference");
    const rcac::Table cand = rcac::parse_csv(b, "candidate");
    // The tolerances from the input's length, so that both sides of them are reached.
    const double rtol = (size % 3 == 0) ? 0.0 : (size % 3 == 1 ? 1e-9 : 1e-3);
    const double atol = (size % 5 == 0) ? 0.0 : 1e-12;
    const rcac::CompareResult r = rcac::compare_tables(ref, cand, {}, rtol, atol, true);
    const rcac::DigitsAgainstTime d = rcac::family_digits_against_time(ref, r, 20);
    for (const auto& family : d.digits)
      for (double v : family)
        if (!(v >= 0 && v <= d.cap)) rcac_fuzz::fail("family_digits_against_time: digits outside [0, cap]");
    (void)rcac::compare_report_text(r);
    (void)rcac::compare_report_json(r).dump();
    if (at == std::string::npos && !r.within_tolerance && r.missing_in_candidate.empty())
      rcac_fuzz::fail("a table is not within tolerance of itself");
  });
  return 0;
}
