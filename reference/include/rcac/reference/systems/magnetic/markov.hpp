// System B's linearization and Markov parameters (Cruz & Bernstein, section IV.B and V; docs/MODEL.md
// §8.5–§8.7), reference path, generic in the scalar T. The RCAC controllers (system.hpp) use
// them; the proof checks (proofs_checks/magnetic/proof_magnetic_markov.cpp) verify each against an
// independent computation.
//
// Notation: r̃ ∈ R⁹ stacks the rows of R̃ (B.34–B.35); M_a = [e₁^× e₂^× e₃^×] ∈ R^{3×9} (B.37);
// R_a = blockdiag(a₁ I₃, a₂ I₃, a₃ I₃) ∈ R^{9×9} (B.38: printed as the stacked column
// [a₁I₃; a₂I₃; a₃I₃], which is 9×3, while the text says 9×9; only the block-diagonal 9×9 matrix
// makes M_a R_a r̃ and M_a R_a M_aᵀ of (B.36), (B.49) defined; docs/ERRATA.md B-7).
#pragma once

#include "rcac/reference/rotation.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"

#include <Eigen/Dense>

namespace rcac::reference::magnetic {

template <class T> using Mat39 = Eigen::Matrix<T, 3, 9>;
template <class T> using Mat99 = Eigen::Matrix<T, 9, 9>;
template <class T> using Vec9 = Eigen::Matrix<T, 9, 1>;
template <class T> using Mat63 = Eigen::Matrix<T, 6, 3>;
template <class T> using Mat12 = Eigen::Matrix<T, 12, 12>;
template <class T> using Mat123 = Eigen::Matrix<T, 12, 3>;
template <class T> using Mat612 = Eigen::Matrix<T, 6, 12>;

/// (B.37) M_a = [e₁^× e₂^× e₃^×].
template <class T> Mat39<T> M_a() {
  Mat39<T> M;
  for (int i = 0; i < 3; ++i) M.template block<3, 3>(0, 3 * i) = cross_matrix(Vec3<T>(Vec3<T>::Unit(i)));
  return M;
}

/// (B.38) R_a = blockdiag(a₁ I₃, a₂ I₃, a₃ I₃) (the 9×9 reading, B-7).
template <class T> Mat99<T> R_a(const Vec3<T>& a) {
  Mat99<T> R = Mat99<T>::Zero();
  for (int i = 0; i < 3; ++i) R.template block<3, 3>(3 * i, 3 * i) = a(i) * Mat3<T>::Identity();
  return R;
}

/// (B.34–B.35) r̃ = [r̃₁ r̃₂ r̃₃]ᵀ, the rows of R̃ stacked into one column.
template <class T> Vec9<T> stacked_rows(const Mat3<T>& R_tilde) {
  Vec9<T> r;
  for (int i = 0; i < 3; ++i) r.template segment<3>(3 * i) = R_tilde.row(i).transpose();
  return r;
}

/// M = M_a R_a M_aᵀ (3×3), the matrix of (B.49–B.50), (B.60), (B.67).
template <class T> Mat3<T> M_matrix(const Vec3<T>& a) { return M_a<T>() * R_a<T>(a) * M_a<T>().transpose(); }

/// The linearization (B.43–B.45) about ω̃ = 0, R̃ = I, state x = [ω̃; r̃] ∈ R¹², for the input
/// matrix B_SC (3×3, body frame) and inertia J.
template <class T> struct ContinuousModel {
  Mat12<T> A_c;
  Mat123<T> B_c;
  Mat612<T> C_c;
};
template <class T> ContinuousModel<T> linearized_model(const Mat3<T>& J, const Mat3<T>& B_SC, const Vec3<T>& a) {
  ContinuousModel<T> m;
  m.A_c = Mat12<T>::Zero();
  m.A_c.template block<9, 3>(3, 0) = -M_a<T>().transpose();  // (B.43)
  m.B_c = Mat123<T>::Zero();
  m.B_c.template block<3, 3>(0, 0) = J.inverse() * B_SC;  // (B.44)
  m.C_c = Mat612<T>::Zero();
  m.C_c.template block<3, 3>(0, 0) = Mat3<T>::Identity();  // (B.45)
  m.C_c.template block<3, 9>(3, 3) = -M_a<T>() * R_a<T>(a);
  return m;
}

/// The discretization (B.46–B.48) with step h, as printed in closed form: A_c is nilpotent
/// (A_c² = 0), so e^{A_c h} = I + A_c h and ∫₀ʰ e^{A_c τ} dτ = h I + A_c h²/2 exactly.
template <class T> struct DiscreteModel {
  Mat12<T> A;
  Mat123<T> B;
  Mat612<T> E1;
};
template <class T> DiscreteModel<T> discretized_model(const Mat3<T>& J, const Mat3<T>& B_SC, const Vec3<T>& a, const T& h) {
  const Mat3<T> JB = J.inverse() * B_SC;
  DiscreteModel<T> d;
  d.A = Mat12<T>::Identity();
  d.A.template block<9, 3>(3, 0) = -h * M_a<T>().transpose();  // (B.46)
  d.B = Mat123<T>::Zero();
  d.B.template block<3, 3>(0, 0) = h * JB;                                       // (B.47)
  d.B.template block<9, 3>(3, 0) = -(h * h / T(2)) * M_a<T>().transpose() * JB;
  d.E1 = linearized_model(J, B_SC, a).C_c;  // (B.48)
  return d;
}

/// (B.49) 𝓗 = E₁ B = [h J⁻¹ B_SC; ½ h² M J⁻¹ B_SC], in its printed closed form.
template <class T> Mat63<T> markov_with_inertia(const Mat3<T>& J, const Mat3<T>& B_SC, const Vec3<T>& a, const T& h) {
  const Mat3<T> JB = J.inverse() * B_SC;
  Mat63<T> H;
  H.template topRows<3>() = h * JB;
  H.template bottomRows<3>() = (h * h / T(2)) * M_matrix(a) * JB;
  return H;
}

/// (B.50) H = α [h B_SC; ½ h² M B_SC] (the inertia removed); also (B.60) with B̃_SC for B_SC.
/// M = M_matrix(a), constant, which the loop computes once.
template <class T> Mat63<T> markov_parameter(const Mat3<T>& B_SC, const Mat3<T>& M, const T& h, const T& alpha) {
  Mat63<T> H;
  H.template topRows<3>() = alpha * h * B_SC;
  H.template bottomRows<3>() = alpha * (h * h / T(2)) * M * B_SC;
  return H;
}

/// (B.67) H_i′ = [h e_iᵀ B_SC e_i; ½ h² e_iᵀ M B_SC e_i] ∈ R², for axis i = 0, 1, 2 (no α, as
/// printed), with M = M_matrix(a).
template <class T> Eigen::Matrix<T, 2, 1> decentralized_markov_parameter(const Mat3<T>& B_SC, const Mat3<T>& M, const T& h, int i) {
  Eigen::Matrix<T, 2, 1> H;
  H(0) = h * B_SC(i, i);
  H(1) = (h * h / T(2)) * Mat3<T>(M * B_SC)(i, i);
  return H;
}

/// The averaging window of (B.57) (B-5): [0, window_s], sampled every step_s, by the composite
/// trapezoidal rule (of order h² for a smooth integrand, spectrally accurate for a periodic one).
struct AveragingWindow {
  double window_s = 15 * 5615.0;  ///< 15 orbits = 84 225 s, the whole number of orbits closest to a sidereal day
  double step_s = 10.0;           ///< the controller's step h
};

/// (B.56–B.57) B̃′ = (1/T) ∫₀ᵀ B′_SC(t) dt, B′_SC = −b′^× b′^× / (b′ᵀb′) with b′ the inertial field
/// of the environment (any environment with field_inertial_nT(t)).
template <class T, class Environment> Mat3<T> averaged_input_matrix(const Environment& env, const AveragingWindow& w) {
  const long n = static_cast<long>(w.window_s / w.step_s + 0.5);
  const T step = T(w.window_s) / T(n);
  Mat3<T> sum = Mat3<T>::Zero();
  for (long k = 0; k <= n; ++k) {
    const Mat3<T> B = torque_projector(Vec3<T>(env.field_inertial_nT(T(T(k) * step))), "b_inertial_nT");
    sum += (k == 0 || k == n) ? Mat3<T>(B / T(2)) : B;
  }
  return sum / T(n);
}

/// (B.58) B̃_SC = Rᵀ B̃′ R: the averaged matrix in the body frame at the current attitude.
template <class T> Mat3<T> body_averaged_input_matrix(const Mat3<T>& averaged_inertial, const Mat3<T>& R) {
  return R.transpose() * averaged_inertial * R;
}

}  // namespace rcac::reference::magnetic
