// Performance variable (A.18–A.23), eigenangle (A.36) and the command frame (A.16), fast path.
#pragma once

#include "rcac/common/scenario.hpp"
#include "rcac/fast/types.hpp"

#include <vector>

namespace rcac::fast {

/// (A.18–A.23) z = [ω̃; S; s] with R̃ = R_Cᵀ R_B, ω̃ = ω − R̃ᵀ ω_C,
/// S = [a₃R̃₃₂ − a₂R̃₂₃, a₁R̃₁₃ − a₃R̃₃₁, a₂R̃₂₁ − a₁R̃₁₂], s = Σ a_i (1 − R̃_ii).
Vec7 performance_z(const Mat3& R_B, const Vec3& omega, const Mat3& R_C, const Vec3& omega_C, const Vec3& a);

/// (A.36) in degrees, as atan2(|vee(R − Rᵀ)|, (tr R − 1)/2) like reference::eigenangle_rad.
double eigenangle_deg(const Mat3& R);

struct Command {
  Mat3 R_C;
  Vec3 omega_C;  ///< rad/s, command-frame components
};

/// reference::command_at_sample<double> with the segment indices resolved once, so the per-sample
/// evaluation does no string or heap work; the arithmetic (and so every bit) is the same.
class CommandSchedule {
 public:
  explicit CommandSchedule(const Scenario& s);
  Command at(int k) const;

 private:
  struct Segment {
    int k0, k1;
    Vec3 w;
    double rate;
  };
  Mat3 R_C0_;
  double Ts_;
  std::vector<Segment> segments_;
};

}  // namespace rcac::fast
