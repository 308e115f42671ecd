// An independent implementation of System A's plant right-hand side (rigid bus + pyramid of four
// single-gimbal CMGs) and of its performance variable z, written from the equations of Zhao, Cruz,
// Bernstein (2019) as docs/MODEL.md §2–§3 state them, in double with Eigen and no rcac header.
// test_crosscheck.cpp checks it against rcac::reference.
#pragma once

#include <Eigen/Dense>

#include <array>

namespace crosscheck {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat34 = Eigen::Matrix<double, 3, 4>;
/// x = [vec R_B (9, column-major); ω (3); θ (4)].
using State = Eigen::Matrix<double, 16, 1>;
/// z = [ω̃; S; s] (A.23).
using Performance = Eigen::Matrix<double, 7, 1>;

/// One single-gimbal CMG (A.6): inertia diag(α, β, β) in its gimbal frame (spin e₁, gimbal e₂, output e₃).
struct Cmg {
  double spin_inertia_kgm2;        ///< α
  double transverse_inertia_kgm2;  ///< β
  double mass_kg;
  double spin_rate_rad_s;          ///< ν
  Vec3 position_m;                 ///< r, bus frame
};

struct Spacecraft {
  Mat3 bus_inertia_kgm2;  ///< J_B
  double face_angle_rad;  ///< β of the pyramid (A.32)
  std::array<Cmg, 4> cmg;
  Vec3 disturbance_torque_Nm;
};

struct CmgMatrices {
  Mat3 inertia_kgm2;        ///< J(θ) (A.9–A.10)
  Mat34 B1, B2, B_cmg;      ///< (A.13–A.15)
  Vec3 wheel_momentum_Nms;  ///< Σ α_i ν_i O_i e₁
};

/// Rotations about the coordinate axes, R(φ, e_k) of (A.33) written out.
Mat3 rotation_e1(double angle_rad);
Mat3 rotation_e2(double angle_rad);
Mat3 rotation_e3(double angle_rad);

/// The mounting matrices C₁…C₄ of the pyramid (A.32).
std::array<Mat3, 4> mounting(double face_angle_rad);

/// (A.9–A.15) at gimbal angles θ and bus rate ω.
CmgMatrices cmg_matrices(const Spacecraft& sc, const Vec4& gimbal_angle_rad, const Vec3& omega_rad_s);

/// ẋ: Poisson (A.1), (A.11) with u̇ = 0, θ̇ = u (u the gimbal rates).
State plant_rhs(const Spacecraft& sc, const State& x, const Vec4& gimbal_rate_rad_s);

/// z of (A.18), (A.20–A.23) with A = diag(a).
Performance performance_variable(const Mat3& R_B, const Vec3& omega_rad_s, const Mat3& R_C,
                                 const Vec3& omega_C_rad_s, const Vec3& a);

/// True when built with CROSSCHECK_WRONG_VARIANT (the deliberate error in B₂).
bool wrong_variant();

}  // namespace crosscheck
