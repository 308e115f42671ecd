// The allowed disagreement between each path and the golden traces, in one place.
//
// Metric: per channel, normwise digits d = −log10(max_k |x_k − g_k| / scale) over the trace, with
// scale the largest |g| of the channel's family (R_B, omega, gimbal_angle, z, u, …), at least 1e-3
// (rcac/common/accuracy.hpp: digits_of_agreement, family_scales);
// a path passes when the smallest d over the compared channels is at least the limit below.
// Each limit is the measured value (tests/test_golden_comparison prints it; README and
// golden/README.md record it) rounded down, less one digit. The margin is for platform
// differences: a one-ulp change in a libm result grows through the closed loop exactly as the
// path's own rounding does (the loop amplifies differences by a factor that grows with time,
// measured per 10 s window by the same test), so a factor of 10 covers it; more would hide a
// real change of method, less would fail on another compiler.
#pragma once

#include <map>
#include <string>

namespace rcac::testing {

struct GoldenLimit {
  double fast_double_digits;        ///< fast path (Dormand–Prince, rtol 1e-10) vs golden
  double reference_long_double_digits;  ///< reference path in long double vs golden
};

inline const std::map<std::string, GoldenLimit>& golden_limits() {
  // measured (2026-12-13, this machine, `./build/tests/test_golden_comparison`): fast / long double
  static const std::map<std::string, GoldenLimit> limits = {
      {"nominal", {8, 12}},            // measured 9.66 / 13.17
      {"slew", {9, 13}},               // measured 10.07 / 14.44
      {"gimbal-lock-60s", {5, 6}},     // measured 6.72 / 7.43 (ω family absolute, 1e-3 rad/s; A-13)
      {"thrusters-60s", {8, 15}},      // measured 9.76 / 16.33
      {"angle-sweep-noisy", {9, 12}},  // measured 10.17 / 13.77
      // System B (measured 2026-12-15): the loop's sensitivity grows over the two orbits (digits per
      // window fall by about two from the first orbit to the second, as the golden's certification does).
      {"M2S-cylinder-decentralized-2orbits", {10, 13}},  // measured 11.34 / 14.44 (11.33 before the fast RCAC block and field recursion)
      {"M2R-arbitrary-averaged-2orbits", {9, 13}},  // measured 10.98 / 14.50 (10.65 before)
      {"M2R-arbitrary-averaged-published-1orbit", {10, 14}},  // measured 12.29 / 15.87 (11.89 before; torques ~1e-9 N m, floor 1e-12)
  };
  return limits;
}

}  // namespace rcac::testing
