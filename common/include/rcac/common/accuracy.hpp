// How well one trace agrees with another: the one definition of digits of agreement, of channel
// families and the scale a channel is measured against, of which channels count toward a trace's
// smallest digits, and of the worst row and the worst channel. Used by `rcac compare`, the golden
// certification, the golden comparison test and the proof checks.
#pragma once

#include "rcac/common/csv.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace rcac {

/// Digits to which a value agrees with its reference: −log10(error / scale), clamped to [0, cap];
/// exact agreement (error 0) is cap; an error that is NaN or infinite, or not below the scale,
/// agrees to no digit. Computed in R (double or long double) so that callers keep their precision.
template <class R> double digits_of_agreement(R error, R scale, double cap) {
  const R rel = error / scale;
  if (!(rel > 0)) return std::isnan(rel) ? 0 : cap;
  if (!std::isfinite(rel)) return 0;
  return std::max(0.0, std::min(cap, static_cast<double>(-std::log10(rel))));
}

/// The family of a trace channel: its name without the index (R_B_12 → R_B, omega_3_rad_s →
/// omega_rad_s, gimbal_angle_2_rad → gimbal_angle_rad, Theta_17 → Theta). Digits of channels that
/// are zero in exact arithmetic by symmetry are measured against their family's scale, not against
/// their own rounding noise.
std::string channel_family(const std::string& column);

/// Smallest scale a family is measured against, in the channel's unit (1e-3 rad/s, rad, …): in
/// gimbal lock the whole ω family is zero in exact arithmetic (docs/ERRATA.md A-13), and is then
/// compared absolutely, in units of 1e-3.
constexpr double kFamilyScaleFloor = 1e-3;
/// The floor of a family by the unit its name ends in (docs/TRACE_FORMAT.md): torques in N·m
/// (`_Nm`) 1e-12 and coil dipoles in A·m² (`_Am2`) 1e-8, below which System B's controls are
/// physically nil (the published tuning commands ~1e-9 N·m, which a 1e-3 floor would call
/// noise); every other unit kFamilyScaleFloor.
double family_scale_floor(const std::string& family);

/// The largest finite |value| of a column of t (0 if none), read in R (strtod or strtold).
template <class R> R column_max_abs(const Table& t, size_t column);

/// Per family of t's columns (t is the reference): the largest finite |value| of the family, at
/// least its family_scale_floor.
template <class R> std::map<std::string, R> family_scales(const Table& t);

/// False for the measured channels, named X_meas_i… (docs/TRACE_FORMAT.md; System A's omega_meas_i,
/// System B's b_meas_i_nT): each is a computed channel plus noise drawn identically in every
/// precision, so it adds nothing to what the channel it measures shows and does not count toward
/// the smallest digits of a trace.
bool counts_toward_min_digits(const std::string& column);

/// The largest error of a channel and the first row attaining it (−1 while no error exceeds 0; a
/// NaN error is never the largest).
struct WorstRow {
  long double error = 0;
  long row = -1;
  void add(long double e, long r) {
    if (e > error) error = e, row = r;
  }
};

/// The channel with the fewest digits among those that count (counts_toward_min_digits); the first
/// one if several tie. digits starts at the cap.
struct WorstChannel {
  double digits;
  std::string column;  ///< empty while no channel has fewer digits than the cap
  explicit WorstChannel(double cap) : digits(cap) {}
  void add(const std::string& c, double d) {
    if (counts_toward_min_digits(c) && d < digits) digits = d, column = c;
  }
};

}  // namespace rcac
