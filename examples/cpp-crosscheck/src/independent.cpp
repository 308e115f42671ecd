// Written from the equations (docs/MODEL.md §1–§3), not from the rcac sources. Where a choice
// exists it differs from the project's on purpose, so that the cross-check compares two codings:
// elementary rotation matrices instead of Rodrigues' formula, J⁻¹ by Eigen's closed-form 3 × 3
// inverse instead of an LDLᵀ solve, S in its component form, s as Σ a_i (1 − R̃_ii).
#include "crosscheck/independent.hpp"

#include <cmath>

namespace crosscheck {

namespace {

Mat3 skew(const Vec3& v) {  // v^× with v^× y = v × y
  Mat3 m;
  m << 0, -v(2), v(1),
       v(2), 0, -v(0),
       -v(1), v(0), 0;
  return m;
}

// The wheel term of B₂ is −α ν O e₃ (A.14); the wrong variant flips it.
#ifdef CROSSCHECK_WRONG_VARIANT
constexpr double kWheelTermSign = +1;
#else
constexpr double kWheelTermSign = -1;
#endif

}  // namespace

Mat3 rotation_e1(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1, 0, 0,
       0, c, -s,
       0, s, c;
  return m;
}

Mat3 rotation_e2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0, s,
       0, 1, 0,
       -s, 0, c;
  return m;
}

Mat3 rotation_e3(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, -s, 0,
       s, c, 0,
       0, 0, 1;
  return m;
}

std::array<Mat3, 4> mounting(double beta) {
  const double half_pi = M_PI / 2;
  return {
      rotation_e1(beta - half_pi).transpose(),
      rotation_e2(beta - half_pi).transpose() * rotation_e3(-half_pi).transpose(),
      rotation_e1(half_pi - beta).transpose() * rotation_e3(-M_PI).transpose(),
      rotation_e2(half_pi - beta).transpose() * rotation_e3(half_pi).transpose(),
  };
}

CmgMatrices cmg_matrices(const Spacecraft& sc, const Vec4& gimbal_angle_rad, const Vec3& omega) {
  const std::array<Mat3, 4> C = mounting(sc.face_angle_rad);
  const Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY(), e3 = Vec3::UnitZ();
  CmgMatrices m;
  m.inertia_kgm2 = sc.bus_inertia_kgm2;
  m.wheel_momentum_Nms.setZero();
  for (int i = 0; i < 4; ++i) {
    const Cmg& w = sc.cmg[i];
    const Mat3 O = C[i] * rotation_e2(gimbal_angle_rad(i));  // O_i = C_i R(θ_i, e₂)
    const Mat3 Ji = Vec3(w.spin_inertia_kgm2, w.transverse_inertia_kgm2, w.transverse_inertia_kgm2).asDiagonal();
    const Mat3 rx = skew(w.position_m);
    const double h_wheel_Nms = w.spin_inertia_kgm2 * w.spin_rate_rad_s;  // α_i ν_i
    m.inertia_kgm2 += O * Ji * O.transpose() - w.mass_kg * rx * rx;
    m.B1.col(i) = -w.transverse_inertia_kgm2 * O * e2;
    m.B2.col(i) = O * (skew(e2) * Ji - Ji * skew(e2)) * O.transpose() * omega + kWheelTermSign * h_wheel_Nms * O * e3;
    m.wheel_momentum_Nms += h_wheel_Nms * O * e1;
  }
  m.B_cmg = skew(omega) * m.B1 - m.B2;
  return m;
}

State plant_rhs(const Spacecraft& sc, const State& x, const Vec4& u) {
  const Mat3 R = Eigen::Map<const Mat3>(x.data());  // column-major, as vec stacks columns
  const Vec3 omega = x.segment<3>(9);
  const Vec4 gimbal_angle_rad = x.tail<4>();
  const CmgMatrices m = cmg_matrices(sc, gimbal_angle_rad, omega);
  const Vec3 torque_Nm = -omega.cross(m.inertia_kgm2 * omega + m.wheel_momentum_Nms) + m.B_cmg * u +
                         sc.disturbance_torque_Nm;
  const Mat3 R_dot = R * skew(omega);
  State x_dot;
  x_dot.head<9>() = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(R_dot.data());
  x_dot.segment<3>(9) = m.inertia_kgm2.inverse() * torque_Nm;
  x_dot.tail<4>() = u;
  return x_dot;
}

Performance performance_variable(const Mat3& R_B, const Vec3& omega, const Mat3& R_C, const Vec3& omega_C,
                                 const Vec3& a) {
  const Mat3 Rt = R_C.transpose() * R_B;            // R̃ (A.18)
  const Vec3 omega_tilde = omega - Rt.transpose() * omega_C;  // (A.20)
  const Vec3 S(a(2) * Rt(2, 1) - a(1) * Rt(1, 2),  // (A.21), component form
               a(0) * Rt(0, 2) - a(2) * Rt(2, 0),
               a(1) * Rt(1, 0) - a(0) * Rt(0, 1));
  const double s = a(0) * (1 - Rt(0, 0)) + a(1) * (1 - Rt(1, 1)) + a(2) * (1 - Rt(2, 2));  // (A.22)
  Performance z;
  z << omega_tilde, S, s;
  return z;
}

bool wrong_variant() { return kWheelTermSign > 0; }

}  // namespace crosscheck
