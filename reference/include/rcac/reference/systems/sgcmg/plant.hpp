// System A plant (docs/MODEL.md §2): rigid bus with a pyramid of n SGCMGs, and the thruster-only variant.
//
// State x = [vec R_B (9, column-major); ω (3); θ (n)], θ the gimbal angles, with θ̇ = u (gimbal
// rates, the control); with the gimbal-rate servo of A-14, θ̇ = w, the servo's rate (cmg_rhs_servo).
// Written to be read against the paper; equation numbers are those of Zhao, Cruz, Bernstein (2019).
#pragma once

#include "rcac/scenario/scenario.hpp"
#include "rcac/reference/instantiation.hpp"
#include "rcac/reference/rotation.hpp"

#include <vector>

namespace rcac::reference::sgcmg {

using rcac::sgcmg::Parameters;
using rcac::sgcmg::Variant;
using rcac::sgcmg::Wheel;

template <class T> struct CmgPlant {
  Mat3<T> J_B;               ///< bus inertia about the bus centre of mass, kg·m²
  std::vector<Mat3<T>> C;    ///< mounting matrices C_i (A.32), misalignment (A.39) included
  std::vector<T> alpha;      ///< α_i, wheel inertia about its spin axis, kg·m²
  std::vector<T> beta;       ///< β_i, wheel inertia about the transverse axes, kg·m²
  std::vector<T> mass;       ///< m_i, kg
  std::vector<T> nu;         ///< ν_i, wheel spin rate, rad/s
  std::vector<Vec3<T>> r;    ///< r_i, wheel centre of mass in the bus frame, m
  Vec3<T> tau_dist;          ///< disturbance torque, N·m (bus frame)
  int n() const { return static_cast<int>(C.size()); }
  Mat3<T> J_i(int i) const { return Vec3<T>(alpha[i], beta[i], beta[i]).asDiagonal(); }  // (A.6)
};

template <class T> struct ThrusterPlant {
  Mat3<T> J_B;       ///< kg·m²
  Vec3<T> tau_dist;  ///< N·m
};

/// Everything of (A.9–A.15) at one state.
template <class T> struct CmgMatrices {
  std::vector<Mat3<T>> O;  ///< O_i(θ_i) (A.32)
  Mat3<T> J;               ///< (A.9–A.10)
  MatX<T> B1, B2, B_cmg;   ///< (A.13–A.15), 3 × n
  Vec3<T> wheel_momentum;  ///< Σ α_i ν_i O_i e₁, N·m·s
};

/// J_B after the optional rotation of the rotated-inertia sweep: R(θ,e)ᵀ J_B R(θ,e).
template <class T> Mat3<T> bus_inertia(const Parameters& s) {
  Mat3<T> J = exact_cast<T>(s.J_B_kgm2);
  if (s.inertia_rotation.angle_deg != 0) {
    const Mat3<T> R = rodrigues(deg_to_rad(T(s.inertia_rotation.angle_deg)),
                                exact_cast<T>(s.inertia_rotation.axis));
    J = (R.transpose() * J * R).eval();
  }
  return J;
}

/// The constant mounting matrices of the pyramid (A.32), face angle β.
template <class T> std::vector<Mat3<T>> pyramid_mounting(const T& beta_rad) {
  const Vec3<T> e1 = Vec3<T>::UnitX(), e2 = Vec3<T>::UnitY(), e3 = Vec3<T>::UnitZ();
  const T half_pi = pi<T>() / T(2);
  return {
      rodrigues<T>(beta_rad - half_pi, e1).transpose(),
      (rodrigues<T>(beta_rad - half_pi, e2).transpose() * rodrigues<T>(-half_pi, e3).transpose()).eval(),
      (rodrigues<T>(half_pi - beta_rad, e1).transpose() * rodrigues<T>(-pi<T>(), e3).transpose()).eval(),
      (rodrigues<T>(half_pi - beta_rad, e2).transpose() * rodrigues<T>(half_pi, e3).transpose()).eval(),
  };
}

template <class T> CmgPlant<T> make_cmg_plant(const Parameters& s) {
  CmgPlant<T> p;
  p.J_B = bus_inertia<T>(s);
  p.C = pyramid_mounting(deg_to_rad(T(s.face_angle_deg)));
  if (s.misalignment.angle_deg != 0) {  // (A.39), A-11 literal reading: O_i' = R(θ', e')ᵀ O_i
    const Mat3<T> Rm =
        rodrigues(deg_to_rad(T(s.misalignment.angle_deg)), exact_cast<T>(s.misalignment.axis));
    for (auto& Ci : p.C) Ci = (Rm.transpose() * Ci).eval();
  }
  for (const Wheel& w : s.wheels) {
    p.alpha.push_back(T(w.alpha_kgm2));
    p.beta.push_back(T(w.beta_kgm2));
    p.mass.push_back(T(w.mass_kg));
    p.nu.push_back(T(w.spin_rad_s));
    p.r.push_back(exact_cast<T>(w.position_m));
  }
  p.tau_dist = exact_cast<T>(s.disturbance_torque_Nm);
  return p;
}

template <class T> ThrusterPlant<T> make_thruster_plant(const Parameters& s) {
  return {bus_inertia<T>(s), exact_cast<T>(s.disturbance_torque_Nm)};
}

/// (A.9–A.15) at gimbal angles θ (rad) and bus rate ω (rad/s).
template <class T>
CmgMatrices<T> cmg_matrices(const CmgPlant<T>& p, const VecX<T>& gimbal_angle_rad, const Vec3<T>& omega) {
  const int n = p.n();
  const Vec3<T> e1 = Vec3<T>::UnitX(), e2 = Vec3<T>::UnitY(), e3 = Vec3<T>::UnitZ();
  const Mat3<T> e2x = cross_matrix(e2);
  CmgMatrices<T> m;
  m.J = p.J_B;
  m.B1.resize(3, n);
  m.B2.resize(3, n);
  m.wheel_momentum.setZero();
  for (int i = 0; i < n; ++i) {
    const Mat3<T> O = (p.C[i] * rodrigues(gimbal_angle_rad(i), e2)).eval();  // (A.32) O_i = C_i R(θ_i, e₂)
    const Mat3<T> Ji = p.J_i(i);
    const Mat3<T> rx = cross_matrix(p.r[i]);
    m.O.push_back(O);
    m.J += O * Ji * O.transpose() - p.mass[i] * rx * rx;                        // (A.9–A.10)
    m.B1.col(i) = -p.beta[i] * (O * e2);                                          // (A.13)
    m.B2.col(i) = O * (e2x * Ji - Ji * e2x) * O.transpose() * omega               // (A.14)
                  - p.alpha[i] * p.nu[i] * (O * e3);
    m.wheel_momentum += p.alpha[i] * p.nu[i] * (O * e1);
  }
  m.B_cmg = cross_matrix(omega) * m.B1 - m.B2;                                    // (A.15)
  return m;
}

/// (A.C2) J̇ = Σ u_i O_i (e₂^× J_i − J_i e₂^×) O_iᵀ.
template <class T>
Mat3<T> inertia_rate(const CmgPlant<T>& p, const CmgMatrices<T>& m, const VecX<T>& u) {
  const Mat3<T> e2x = cross_matrix<T>(Vec3<T>::UnitY());
  Mat3<T> Jdot = Mat3<T>::Zero();
  for (int i = 0; i < p.n(); ++i)
    Jdot += u(i) * m.O[i] * (e2x * p.J_i(i) - p.J_i(i) * e2x) * m.O[i].transpose();
  return Jdot;
}

/// (A.11) with u̇ = 0 (zero-order hold, as in the paper): J ω̇ = −ω × (J ω + Σ α ν O e₁) + B_CMG u + τ.
template <class T>
Vec3<T> cmg_omega_dot(const CmgPlant<T>& p, const CmgMatrices<T>& m, const Vec3<T>& omega,
                      const VecX<T>& u) {
  const Vec3<T> rhs = -omega.cross(m.J * omega + m.wheel_momentum) + m.B_cmg * u + p.tau_dist;
  return SpdFactorization<Mat3<T>>(m.J).solve(rhs);
}

/// (A.11) with the B₁u̇ term of (A.12) kept (A-14, the gimbal-rate servo): the actual gimbal rates
/// w and their derivative ẇ in place of u and u̇ = 0:
/// J ω̇ = −ω × (J ω + Σ α ν O e₁) + B_CMG w + τ + B₁ ẇ.
template <class T>
Vec3<T> cmg_omega_dot(const CmgPlant<T>& p, const CmgMatrices<T>& m, const Vec3<T>& omega, const VecX<T>& w,
                      const VecX<T>& w_dot) {
  const Vec3<T> rhs = -omega.cross(m.J * omega + m.wheel_momentum) + m.B_cmg * w + p.tau_dist + m.B1 * w_dot;
  return SpdFactorization<Mat3<T>>(m.J).solve(rhs);
}

/// The gimbal-rate servo of A-14 on one sample interval, in closed form: with u_k held and
/// ẇ = (u_k − w)/τ_g, w(t_k + s) = u_k + (w(t_k) − u_k) e^(−s/τ_g) and ẇ = −(w(t_k) − u_k) e^(−s/τ_g)/τ_g.
/// V is any vector type (VecX<T> here, the fast path's Vec4 at double); s ≥ 0 is the time since t_k.
template <class T, class V>
void gimbal_servo(const V& u, const V& w_at_sample, const T& s, const T& tau, V& w, V& w_dot) {
  using std::exp;
  const T decay = exp(T(-s / tau));
  const V lag = w_at_sample - u;  // w(t_k) − u_k
  w = u + lag * decay;
  w_dot = lag * T(-decay / tau);
}

/// The inertial angular momentum of (A.B25), N·m·s: R_B (J ω + Σ α ν O e₁ − B₁ u). With the servo
/// of A-14, u is the actual gimbal rate w.
template <class T>
Vec3<T> inertial_momentum(const Mat3<T>& R_B, const CmgMatrices<T>& m, const Vec3<T>& omega,
                          const VecX<T>& u) {
  return R_B * (m.J * omega + m.wheel_momentum - m.B1 * u);
}

// ---- ODE state packing: x = [vec R_B (9, column-major); ω (3); θ (n)] ----
template <class T> Mat3<T> state_R(const VecX<T>& x) { return Eigen::Map<const Mat3<T>>(x.data()); }
template <class T> Vec3<T> state_omega(const VecX<T>& x) { return x.template segment<3>(9); }
template <class T> VecX<T> state_gimbal_angle(const VecX<T>& x) { return x.tail(x.size() - 12); }
template <class T> VecX<T> pack_state(const Mat3<T>& R, const Vec3<T>& omega, const VecX<T>& gimbal_angle) {
  VecX<T> x(12 + gimbal_angle.size());
  x.template head<9>() = Eigen::Map<const VecX<T>>(R.data(), 9);
  x.template segment<3>(9) = omega;
  x.tail(gimbal_angle.size()) = gimbal_angle;
  return x;
}

/// Right-hand side ẋ of the CMG plant: Poisson (A.1), (A.11), θ̇ = u.
template <class T> VecX<T> cmg_rhs(const CmgPlant<T>& p, const VecX<T>& x, const VecX<T>& u) {
  const Mat3<T> R = state_R(x);
  const Vec3<T> omega = state_omega(x);
  const CmgMatrices<T> m = cmg_matrices(p, state_gimbal_angle(x), omega);
  const Mat3<T> Rdot = R * cross_matrix(omega);
  return pack_state<T>(Rdot, cmg_omega_dot(p, m, omega, u), u);
}

/// Right-hand side with the gimbal-rate servo of A-14: Poisson (A.1), (A.11) with B₁ẇ kept, θ̇ = w
/// (w, ẇ from gimbal_servo at the stage time).
template <class T>
VecX<T> cmg_rhs_servo(const CmgPlant<T>& p, const VecX<T>& x, const VecX<T>& w, const VecX<T>& w_dot) {
  const Mat3<T> R = state_R(x);
  const Vec3<T> omega = state_omega(x);
  const CmgMatrices<T> m = cmg_matrices(p, state_gimbal_angle(x), omega);
  const Mat3<T> Rdot = R * cross_matrix(omega);
  return pack_state<T>(Rdot, cmg_omega_dot(p, m, omega, w, w_dot), w);
}

/// Right-hand side of the thruster variant (A, VI.D.6): J_B ω̇ + ω × J_B ω = τ, τ = u.
template <class T> VecX<T> thruster_rhs(const ThrusterPlant<T>& p, const VecX<T>& x, const VecX<T>& u) {
  const Mat3<T> R = state_R(x);
  const Vec3<T> omega = state_omega(x);
  const Vec3<T> tau = u.template head<3>();
  const Vec3<T> omega_dot = SpdFactorization<Mat3<T>>(p.J_B).solve(Vec3<T>(-omega.cross(p.J_B * omega) + tau + p.tau_dist));
  return pack_state<T>((R * cross_matrix(omega)).eval(), omega_dot, VecX<T>());
}

/// Either variant behind one interface, u held (the servo of A-14 is cmg_rhs_servo). This ẋ does not
/// depend on t.
template <class T> struct Plant {
  Variant variant;
  CmgPlant<T> cmg;
  ThrusterPlant<T> thrusters;
  int control_dim() const { return variant == Variant::Cmg ? cmg.n() : 3; }
  VecX<T> rhs(const VecX<T>& x, const VecX<T>& u) const {
    return variant == Variant::Cmg ? cmg_rhs(cmg, x, u) : thruster_rhs(thrusters, x, u);
  }
};

template <class T> Plant<T> make_plant(const Parameters& s) {
  Plant<T> p{s.variant, {}, {}};
  if (s.variant == Variant::Cmg) p.cmg = make_cmg_plant<T>(s);
  else p.thrusters = make_thruster_plant<T>(s);
  return p;
}

// Compiled once per precision, in System A's closed loop (reference/src/systems/sgcmg/).
#define RCAC_REFERENCE_SGCMG_PLANT_TEMPLATES(EXTERN, T)                                                           \
  EXTERN template CmgPlant<T> make_cmg_plant<T>(const Parameters&);                                               \
  EXTERN template Plant<T> make_plant<T>(const Parameters&);                                                      \
  EXTERN template CmgMatrices<T> cmg_matrices<T>(const CmgPlant<T>&, const VecX<T>&, const Vec3<T>&);             \
  EXTERN template Mat3<T> inertia_rate<T>(const CmgPlant<T>&, const CmgMatrices<T>&, const VecX<T>&);             \
  EXTERN template VecX<T> cmg_rhs<T>(const CmgPlant<T>&, const VecX<T>&, const VecX<T>&);                         \
  EXTERN template VecX<T> cmg_rhs_servo<T>(const CmgPlant<T>&, const VecX<T>&, const VecX<T>&, const VecX<T>&);   \
  EXTERN template VecX<T> thruster_rhs<T>(const ThrusterPlant<T>&, const VecX<T>&, const VecX<T>&);
#define RCAC_REFERENCE_SGCMG_PLANT_EXTERN(T) RCAC_REFERENCE_SGCMG_PLANT_TEMPLATES(extern, T)
RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(RCAC_REFERENCE_SGCMG_PLANT_EXTERN)

}  // namespace rcac::reference::sgcmg
