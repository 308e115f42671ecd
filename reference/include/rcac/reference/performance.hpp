// Performance variable (SPEC 3): R̃, ω̃, S, s and z of (A.18–A.23), and the command frame (A.16).
#pragma once

#include "rcac/common/scenario.hpp"
#include "rcac/reference/rotation.hpp"

namespace rcac::reference {

template <class T> struct Performance {
  Mat3<T> R_tilde;      ///< (A.18) R̃ = R_Cᵀ R_B
  Vec3<T> omega_tilde;  ///< (A.20) ω̃ = ω − R̃ᵀ ω_C, rad/s
  Vec3<T> S;            ///< (A.21)
  T s;                  ///< (A.22)
  VecX<T> z;            ///< (A.23) z = [ω̃; S; s] ∈ R⁷
};

/// (A.21) S = Σ_i a_i (R̃ᵀ e_i) × e_i, written as the sum (the tests check the component form).
template <class T> Vec3<T> attitude_error_S(const Mat3<T>& R_tilde, const Vec3<T>& a) {
  Vec3<T> S = Vec3<T>::Zero();
  for (int i = 0; i < 3; ++i) {
    const Vec3<T> ei = Vec3<T>::Unit(i);
    S += a(i) * (R_tilde.transpose() * ei).cross(ei);
  }
  return S;
}

/// (A.22) s = tr(A − A R̃), A = diag(a).
template <class T> T attitude_error_s(const Mat3<T>& R_tilde, const Vec3<T>& a) {
  const Mat3<T> A = a.asDiagonal();
  return (A - A * R_tilde).trace();
}

/// (A.18–A.23) from the bus attitude and rate and the command attitude and rate.
template <class T>
Performance<T> performance(const Mat3<T>& R_B, const Vec3<T>& omega, const Mat3<T>& R_C,
                           const Vec3<T>& omega_C, const Vec3<T>& a) {
  Performance<T> p;
  p.R_tilde = R_C.transpose() * R_B;
  p.omega_tilde = omega - p.R_tilde.transpose() * omega_C;
  p.S = attitude_error_S(p.R_tilde, a);
  p.s = attitude_error_s(p.R_tilde, a);
  p.z.resize(7);
  p.z << p.omega_tilde, p.S, p.s;
  return p;
}

/// The command frame at sample k: ω_C piecewise constant on sample-aligned segments, and R_C from
/// Poisson's equation (A.16) solved exactly: R_C(t) = R_C(0) Π_segments R(|ω_j| d_j(t), ω_j),
/// d_j(t) the time spent in segment j before t (segments in time order).
template <class T> struct CommandAtSample {
  Mat3<T> R_C;
  Vec3<T> omega_C;  ///< rad/s, command-frame components
};

template <class T> CommandAtSample<T> command_at_sample(const Scenario& sc, int k) {
  using std::sqrt;
  CommandAtSample<T> c;
  c.R_C = rodrigues(deg_to_rad(T(sc.command_attitude.angle_deg)), exact_cast<T>(sc.command_attitude.axis));
  c.omega_C.setZero();
  const T Ts = T(sc.sample_time_s);
  for (size_t j = 0; j < sc.command_rate.size(); ++j) {
    const RateSegment& seg = sc.command_rate[j];
    const int k0 = sample_index(sc, seg.t_start_s, "command_rate.t_start_s");
    const int k1 = sample_index(sc, seg.t_end_s, "command_rate.t_end_s");
    const Vec3<T> w = exact_cast<T>(seg.omega_rad_s);
    if (k >= k0 && k < k1) c.omega_C = w;
    const int samples_inside = std::max(0, std::min(k, k1) - k0);
    const T rate = sqrt(w.squaredNorm());
    if (samples_inside > 0 && rate > T(0))
      c.R_C = (c.R_C * rodrigues(rate * T(samples_inside) * Ts, w)).eval();
  }
  return c;
}

}  // namespace rcac::reference
