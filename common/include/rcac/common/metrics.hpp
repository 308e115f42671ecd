// Metrics of docs/MODEL.md §6 (A, VI.B), from a sampled eigenangle history (degrees).
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace rcac {

/// 3° settling threshold of (A, VI.B).
constexpr double kSettlingThresholdDeg = 3.0;

/// The smallest sample time T with φ_eig(t_k) ≤ threshold for every t_k ≥ T; empty if the last
/// sample exceeds it (settling time ∞).
inline std::optional<double> settling_time_s(const std::vector<double>& t_s, const std::vector<double>& phi_deg,
                                             double threshold_deg = kSettlingThresholdDeg) {
  std::optional<double> settled;
  for (size_t i = t_s.size(); i-- > 0;) {
    if (!(phi_deg[i] <= threshold_deg)) break;
    settled = t_s[i];
  }
  return settled;
}

/// Mean of φ_eig over the samples with t_k ≥ t_end − window (default the last 1 s).
inline double final_error_deg(const std::vector<double>& t_s, const std::vector<double>& phi_deg,
                              double window_s = 1.0) {
  if (t_s.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double t_end = t_s.back();
  double sum = 0;
  int count = 0;
  for (size_t i = 0; i < t_s.size(); ++i)
    if (t_s[i] >= t_end - window_s - 1e-9 * window_s) {
      sum += phi_deg[i];
      ++count;
    }
  return sum / count;
}

}  // namespace rcac
