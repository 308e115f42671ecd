#include "rcac/fast/systems/sgcmg/plant.hpp"

#include "rcac/reference/systems/sgcmg/plant.hpp"

#include <cmath>

namespace rcac::fast::sgcmg {
namespace {

inline Mat3 cross_matrix(const Vec3& x) {
  Mat3 m;
  m << 0, -x(2), x(1),
       x(2), 0, -x(0),
      -x(1), x(0), 0;
  return m;
}

/// J⁻¹ b for a symmetric positive definite 3 × 3 J, by Cholesky J = L Lᵀ written out: the same
/// arithmetic as Eigen's unblocked LLT, without its general-size bookkeeping (which cost more than
/// the rest of the right-hand side). Reads J's lower triangle.
inline Vec3 solve_spd3(const Mat3& J, const Vec3& b) {
  const double l00 = std::sqrt(J(0, 0));
  const double l10 = J(1, 0) / l00, l20 = J(2, 0) / l00;
  const double l11 = std::sqrt(J(1, 1) - l10 * l10);
  const double l21 = (J(2, 1) - l20 * l10) / l11;
  const double l22 = std::sqrt(J(2, 2) - l20 * l20 - l21 * l21);
  // L y = b, then Lᵀ x = y.
  const double y0 = b(0) / l00;
  const double y1 = (b(1) - l10 * y0) / l11;
  const double y2 = (b(2) - l20 * y0 - l21 * y1) / l22;
  const double x2 = y2 / l22;
  const double x1 = (y1 - l21 * x2) / l11;
  const double x0 = (y0 - l10 * x1 - l20 * x2) / l00;
  return Vec3(x0, x1, x2);
}

}  // namespace

CmgPlant make_cmg_plant(const Parameters& s) {
  // Construction only: reuse the reference geometry so that C_i (A.32, A.39) and J_B are the very
  // same doubles in both paths.
  const reference::sgcmg::CmgPlant<double> ref = reference::sgcmg::make_cmg_plant<double>(s);
  if (ref.n() != kWheels) throw InputError("wheels", "the fast path needs exactly 4 wheels");
  CmgPlant p;
  p.J_B = ref.J_B;
  p.J_const = ref.J_B;
  for (int i = 0; i < kWheels; ++i) {
    p.C[i] = ref.C[i];
    p.C_e1.col(i) = ref.C[i].col(0);
    p.C_e3.col(i) = ref.C[i].col(2);
    p.alpha(i) = ref.alpha[i];
    p.beta(i) = ref.beta[i];
    p.mass(i) = ref.mass[i];
    p.nu(i) = ref.nu[i];
    p.alpha_nu(i) = ref.alpha[i] * ref.nu[i];
    p.beta_minus_alpha(i) = ref.beta[i] - ref.alpha[i];
    p.r[i] = ref.r[i];
    p.B1.col(i) = -ref.beta[i] * ref.C[i].col(1);  // (A.13): O_i e₂ = C_i e₂
    const Mat3 rx = cross_matrix(ref.r[i]);
    p.J_const += ref.beta[i] * Mat3::Identity() - ref.mass[i] * rx * rx;  // (A.9–A.10), β_i I part
  }
  p.tau_dist = ref.tau_dist;
  return p;
}

ThrusterPlant make_thruster_plant(const Parameters& s) {
  const reference::sgcmg::ThrusterPlant<double> ref = reference::sgcmg::make_thruster_plant<double>(s);
  ThrusterPlant p;
  p.J_B = ref.J_B;
  p.J_B_llt.compute(ref.J_B);
  p.tau_dist = ref.tau_dist;
  return p;
}

Mat3 gimbal_orientation(const CmgPlant& p, int i, double gimbal_angle_rad) {
  const double c = std::cos(gimbal_angle_rad), s = std::sin(gimbal_angle_rad);
  Mat3 R;  // R(θ, e₂) (A.33)
  R << c, 0, s,
       0, 1, 0,
      -s, 0, c;
  return p.C[i] * R;
}

void cmg_matrices(const CmgPlant& p, const Vec4& gimbal_angle_rad, const Vec3& omega, CmgMatrices& m) {
  m.J = p.J_const;
  m.wheel_momentum.setZero();
  for (int i = 0; i < kWheels; ++i) {
    const double c = std::cos(gimbal_angle_rad(i)), s = std::sin(gimbal_angle_rad(i));
    const Vec3 o1 = c * p.C_e1.col(i) - s * p.C_e3.col(i);  // O_i e₁
    const Vec3 o3 = s * p.C_e1.col(i) + c * p.C_e3.col(i);  // O_i e₃
    m.o1.col(i) = o1;
    m.o3.col(i) = o3;
    m.J.noalias() += (p.alpha(i) - p.beta(i)) * (o1 * o1.transpose());                 // (A.9–A.10)
    m.B2.col(i) = p.beta_minus_alpha(i) * (o1 * o3.dot(omega) + o3 * o1.dot(omega))  // (A.14)
                  - p.alpha_nu(i) * o3;
    m.wheel_momentum += p.alpha_nu(i) * o1;
  }
  m.B1 = p.B1;                                                                          // (A.13)
  for (int i = 0; i < kWheels; ++i) m.B_cmg.col(i) = omega.cross(Vec3(p.B1.col(i))) - m.B2.col(i);  // (A.15)
}

Vec3 cmg_omega_dot(const CmgPlant& p, const CmgMatrices& m, const Vec3& omega, const Vec4& u) {
  const Vec3 rhs = -omega.cross(m.J * omega + m.wheel_momentum) + m.B_cmg * u + p.tau_dist;  // (A.11)
  return m.J.llt().solve(rhs);
}

namespace {
/// The right-hand side of cmg_rhs, and with kServo that of cmg_rhs_servo (+ B₁ẇ, the same
/// arithmetic otherwise): u is the held u_k, or the servo's rate w.
template <bool kServo>
inline void cmg_rhs_impl(const CmgPlant& p, const CmgState& x, const Vec4& u, const Vec4& u_dot, CmgState& xdot) {
  const Eigen::Map<const Mat3> R(x.data());
  const Vec3 omega = x.segment<3>(9);
  // J and the terms of (A.11) without forming B₂: B_CMG u = ω × (B₁ u) − B₂ u.
  Mat3 J = p.J_const;
  Vec3 h = Vec3::Zero();     // Σ α ν O e₁
  Vec3 B2u = Vec3::Zero();   // B₂ u (A.14)
  for (int i = 0; i < kWheels; ++i) {
    const double c = std::cos(x(12 + i)), s = std::sin(x(12 + i));
    const Vec3 o1 = c * p.C_e1.col(i) - s * p.C_e3.col(i);
    const Vec3 o3 = s * p.C_e1.col(i) + c * p.C_e3.col(i);
    J.noalias() += (p.alpha(i) - p.beta(i)) * (o1 * o1.transpose());
    h += p.alpha_nu(i) * o1;
    B2u += u(i) * (p.beta_minus_alpha(i) * (o1 * o3.dot(omega) + o3 * o1.dot(omega)) - p.alpha_nu(i) * o3);
  }
  const Vec3 B1u = p.B1 * u;
  Vec3 rhs = -omega.cross(J * omega + h) + omega.cross(B1u) - B2u + p.tau_dist;  // (A.11), (A.15)
  if constexpr (kServo) rhs += p.B1 * u_dot;                                     // (A.12): B₁ẇ
  Eigen::Map<Mat3>(xdot.data()) = R * cross_matrix(omega);                          // (A.1)
  xdot.segment<3>(9) = solve_spd3(J, rhs);
  xdot.tail<4>() = u;                                                                // θ̇ = u (or w)
}
}  // namespace

void cmg_rhs(const CmgPlant& p, const CmgState& x, const Vec4& u, CmgState& xdot) {
  cmg_rhs_impl<false>(p, x, u, u, xdot);
}

void cmg_rhs_servo(const CmgPlant& p, const CmgState& x, const Vec4& w, const Vec4& w_dot, CmgState& xdot) {
  cmg_rhs_impl<true>(p, x, w, w_dot, xdot);
}

void thruster_rhs(const ThrusterPlant& p, const ThrusterState& x, const Vec3& u, ThrusterState& xdot) {
  const Eigen::Map<const Mat3> R(x.data());
  const Vec3 omega = x.segment<3>(9);
  Eigen::Map<Mat3>(xdot.data()) = R * cross_matrix(omega);
  xdot.segment<3>(9) = p.J_B_llt.solve(Vec3(-omega.cross(p.J_B * omega) + u + p.tau_dist));
}

double min_singular_value(const Mat34& B) {
  const Eigen::JacobiSVD<Mat34> svd(B);
  return svd.singularValues().minCoeff();
}

}  // namespace rcac::fast::sgcmg
