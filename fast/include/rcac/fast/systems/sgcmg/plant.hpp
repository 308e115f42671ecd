// System A plant (docs/MODEL.md §2), fast path: the same mathematics as
// reference/systems/sgcmg/plant.hpp (A.9–A.15),
// rearranged so that one right-hand side costs a few hundred flops and no allocation.
// Benchmark that keeps it in fast/: BM_FastCmgRhs against BM_ReferenceCmgRhsDouble (bench/sgcmg.cpp).
//
// Rearrangements (exact identities, not approximations):
//  * O_i = C_i R(θ_i, e₂), so O_i e₁ = cos θ_i C_i e₁ − sin θ_i C_i e₃, O_i e₂ = C_i e₂,
//    O_i e₃ = sin θ_i C_i e₁ + cos θ_i C_i e₃ (A.32).
//  * O_i J_i O_iᵀ = β_i I + (α_i − β_i) o₁ o₁ᵀ since O_i is orthogonal and J_i = diag(α, β, β) (A.6),
//    so J = J_const + Σ (α_i − β_i) o₁ o₁ᵀ with J_const = J_B + Σ (β_i I − m_i r_i^× r_i^×) (A.9–A.10).
//  * B₁ column i = −β_i C_i e₂ is constant (A.13, A.B21).
//  * e₂^× J_i − J_i e₂^× = (β_i − α_i)(e₁e₃ᵀ + e₃e₁ᵀ), so B₂ column i =
//    (β_i − α_i)(o₁ (o₃·ω) + o₃ (o₁·ω)) − α_i ν_i o₃ (A.14).
#pragma once

#include "rcac/fast/systems/sgcmg/types.hpp"
#include "rcac/scenario/scenario.hpp"

#include <array>

namespace rcac::fast::sgcmg {

using rcac::sgcmg::Parameters;

struct CmgPlant {
  Mat3 J_B;                  ///< bus inertia (after the optional rotation), kg·m²
  Mat3 J_const;              ///< J_B + Σ (β_i I − m_i r_i^× r_i^×), kg·m²
  std::array<Mat3, kWheels> C;  ///< mounting matrices (A.32), misalignment (A.39) folded in
  Mat34 C_e1, C_e3;          ///< columns C_i e₁, C_i e₃
  Mat34 B1;                  ///< (A.13), constant
  Vec4 alpha, beta, mass, nu;
  Vec4 alpha_nu;             ///< α_i ν_i, N·m·s
  Vec4 beta_minus_alpha;     ///< β_i − α_i
  std::array<Vec3, kWheels> r;
  Vec3 tau_dist;             ///< N·m
};

struct ThrusterPlant {
  Mat3 J_B;
  Eigen::LLT<Mat3> J_B_llt;  ///< factored once
  Vec3 tau_dist;
};

/// Everything of (A.9–A.15) at one state.
struct CmgMatrices {
  Mat34 o1, o3;           ///< columns O_i e₁, O_i e₃
  Mat3 J;                 ///< (A.9–A.10)
  Mat34 B1, B2, B_cmg;    ///< (A.13–A.15)
  Vec3 wheel_momentum;    ///< Σ α_i ν_i O_i e₁
};

/// From the scenario, with the geometry of reference::make_cmg_plant (same C_i bit for bit).
CmgPlant make_cmg_plant(const Parameters& s);
ThrusterPlant make_thruster_plant(const Parameters& s);

/// O_i(θ_i) = C_i R(θ_i, e₂) (A.32).
Mat3 gimbal_orientation(const CmgPlant& p, int i, double gimbal_angle_rad);

/// (A.9–A.15) at gimbal angles θ and rate ω.
void cmg_matrices(const CmgPlant& p, const Vec4& gimbal_angle_rad, const Vec3& omega, CmgMatrices& m);

/// (A.11) with u̇ = 0: ω̇ = J⁻¹ (−ω × (J ω + Σ α ν O e₁) + B_CMG u + τ).
Vec3 cmg_omega_dot(const CmgPlant& p, const CmgMatrices& m, const Vec3& omega, const Vec4& u);

/// ẋ of the CMG plant: Poisson (A.1), (A.11), θ̇ = u. No allocation.
void cmg_rhs(const CmgPlant& p, const CmgState& x, const Vec4& u, CmgState& xdot);

/// ẋ with the gimbal-rate servo of A-14: (A.11) with B₁ẇ kept, the actual rates w in place of u,
/// θ̇ = w (w, ẇ from reference::sgcmg::gimbal_servo at the stage time). No allocation.
void cmg_rhs_servo(const CmgPlant& p, const CmgState& x, const Vec4& w, const Vec4& w_dot, CmgState& xdot);

/// ẋ of the thruster variant (A, VI.D.6): J_B ω̇ + ω × J_B ω = τ + τ_dist, τ = u.
void thruster_rhs(const ThrusterPlant& p, const ThrusterState& x, const Vec3& u, ThrusterState& xdot);

/// σ_min(B_CMG), no heap: √λ_min(B Bᵀ) by Jacobi rotations of the 3 × 3 B Bᵀ where
/// λ_min ≥ 1e-4 λ_max (relative error ≲ 1e-12), else min_singular_value_svd.
double min_singular_value(const Mat34& B);
/// σ_min(B_CMG) by Eigen's JacobiSVD of the fixed 3 × 4 matrix: the fallback of min_singular_value
/// near singularity, and its check (tests/sgcmg/test_fast_path.cpp).
double min_singular_value_svd(const Mat34& B);

// ---- state packing (column-major vec R_B) ----
template <class State> Mat3 state_R(const State& x) { return Eigen::Map<const Mat3>(x.data()); }
template <class State> Vec3 state_omega(const State& x) { return x.template segment<3>(9); }
inline Vec4 state_gimbal_angle(const CmgState& x) { return x.tail<4>(); }

}  // namespace rcac::fast::sgcmg
