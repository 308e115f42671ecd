// RCAC as used by System A (docs/MODEL.md §4; Zhao, Cruz, Bernstein 2019, section IV), reference form.
//
// Dense, literal linear algebra, with the paper's equation numbers. Θ is the RCAC parameter vector
// (spelled Theta); it has nothing to do with the gimbal angles θ (spelled gimbal_angle). The errata
// options that touch this file: A-1 (covariance form, in rls.hpp), A-2 (control term), A-3 (which Θ
// computes u_k), A-4 (adaptation during the waiting period), A-5 (vec is column-major), A-6
// ((R_z+R_u)⁻¹). The fast path reuses RcacConfig, updates_at, ordered_step and the dense update
// below at T = double (fast/.../systems/sgcmg/controller.hpp).
#pragma once

#include "rcac/reference/rls.hpp"
#include "rcac/reference/scalar.hpp"
#include "rcac/scenario/scenario.hpp"

#include <deque>
#include <stdexcept>

namespace rcac::reference::sgcmg {

using rcac::sgcmg::ControlTerm;
using rcac::sgcmg::ErrataOptions;
using rcac::sgcmg::ThetaForControl;

template <class T> struct RcacConfig {
  int l_u = 4, l_z = 7, n_c = 2;
  T eta_z = T(1), eta_u = T(1), eta_Theta = T(1) / T(100);  ///< R_z = η_z I, R_u = η_u I, R_Θ = η_Θ I
  int k_w = 5;
  MatX<T> H;  ///< target model G_f(q) = H / q (A.34), l_z × l_u
  ErrataOptions options;
  int phi_dim() const { return n_c * (l_u + l_z); }  ///< dim φ
  int Theta_dim() const { return l_u * phi_dim(); }  ///< l_Θ = l_u n_c (l_u + l_z)
};

template <class T> RcacConfig<T> make_rcac_config(const Scenario& s) {
  const rcac::sgcmg::Parameters& p = s.sgcmg();
  RcacConfig<T> c;
  c.l_u = control_dim(p);
  c.l_z = rcac::sgcmg::kPerformanceDim;
  c.n_c = p.n_c;
  c.eta_z = T(p.eta_z);
  c.eta_u = T(p.eta_u);
  c.eta_Theta = T(p.eta_Theta);
  c.k_w = p.k_w;
  c.H = target_model_H(p).cast<T>();
  c.options = p.options;
  return c;
}

/// (A.26) Φ = φᵀ ⊗ I_{l_u}, so that Φ Θ = [P_1 … Q_{n_c}] φ with Θ = vec[P_1 … Q_{n_c}].
template <class T> MatX<T> regressor_matrix(const VecX<T>& phi, int l_u) {
  MatX<T> Phi = MatX<T>::Zero(l_u, l_u * phi.size());
  for (Eigen::Index c = 0; c < phi.size(); ++c)
    for (int r = 0; r < l_u; ++r) Phi(r, c * l_u + r) = phi(c);
  return Phi;
}

/// The matrix [P_1 … P_{n_c} Q_1 … Q_{n_c}] (l_u × dim φ) whose column-major vec is Θ.
template <class T> MatX<T> controller_gains(const VecX<T>& Theta, int l_u) {
  return Eigen::Map<const MatX<T>>(Theta.data(), l_u, Theta.size() / l_u);
}

/// The RCAC state carried from step to step: Θ_k, P_k, and the last n_c controls and measurements.
template <class T> struct RcacState {
  VecX<T> Theta;          ///< Θ_k (l_Θ)
  MatX<T> P;              ///< P_k (l_Θ × l_Θ)
  std::deque<VecX<T>> u;  ///< u_{k−1}, …, u_{k−n_c} (newest first)
  std::deque<VecX<T>> z;  ///< z_{k−1}, …, z_{k−n_c}
  VecX<T> phi_prev;       ///< φ_{k−1}
};

/// Θ₀ = 0, P₀ = R_Θ⁻¹ = η_Θ⁻¹ I, values before k = 0 are zero (docs/MODEL.md §4).
template <class T> RcacState<T> initial_rcac_state(const RcacConfig<T>& c) {
  RcacState<T> s;
  s.Theta = VecX<T>::Zero(c.Theta_dim());
  s.P = MatX<T>::Identity(c.Theta_dim(), c.Theta_dim()) / c.eta_Theta;
  for (int i = 0; i < c.n_c; ++i) {
    s.u.push_back(VecX<T>::Zero(c.l_u));
    s.z.push_back(VecX<T>::Zero(c.l_z));
  }
  s.phi_prev = VecX<T>::Zero(c.phi_dim());
  return s;
}

/// (A.26) φ_k = [u_{k−1}; …; u_{k−n_c}; z_{k−1}; …; z_{k−n_c}].
template <class T> VecX<T> regressor(const RcacConfig<T>& c, const RcacState<T>& s) {
  VecX<T> phi(c.phi_dim());
  for (int i = 0; i < c.n_c; ++i) phi.segment(i * c.l_u, c.l_u) = s.u[i];
  for (int i = 0; i < c.n_c; ++i) phi.segment(c.n_c * c.l_u + i * c.l_z, c.l_z) = s.z[i];
  return phi;
}

/// (A.30) and the A-2 option: Θ_k, P_k → Θ_{k+1}, P_{k+1} from z_k, φ_{k−1}, u_{k−1} (and φ_k for A-2
/// unfiltered). The retrospective performance is (A.28) ẑ_k(Θ̂) = z_k + Φ_{f,k} Θ̂ − u_{f,k}.
template <class T>
void rcac_update(const RcacConfig<T>& c, VecX<T>& Theta, MatX<T>& P, const VecX<T>& phi_prev,
                 const VecX<T>& u_prev, const VecX<T>& z, const VecX<T>& phi) {
  const MatX<T> Phi_f = c.H * regressor_matrix(phi_prev, c.l_u);  // (A.34) Φ_{f,k} = H Φ_{k−1}
  const VecX<T> u_f = c.H * u_prev;                                // u_{f,k} = H u_{k−1}
  const MatX<T> I_z = MatX<T>::Identity(c.l_z, c.l_z);
  if (c.options.control_term == ControlTerm::Filtered) {
    // (A.30–A.31) with R_z = η_z I, R_u = η_u I of size l_z (A-2 default, A-6):
    //   Γ_k = (R_z+R_u)⁻¹ + Φ_f P Φ_fᵀ,
    //   Θ_{k+1} = Θ_k − P Φ_fᵀ Γ⁻¹ [Φ_f Θ_k + (R_z+R_u)⁻¹ R_z (z_k − u_f)].
    const MatX<T> W_inv = I_z / (c.eta_z + c.eta_u);
    const VecX<T> y = -(c.eta_z / (c.eta_z + c.eta_u)) * (z - u_f);
    weighted_rls_step(Theta, P, Phi_f, W_inv, y, c.options.covariance_update);
  } else {
    // A-2 as printed: η_z |z + Φ_f Θ − u_f|² + η_u |Φ_k Θ|², minimized exactly by stacking
    // Ψ = [Φ_f; Φ_k], W = diag(η_z I_{l_z}, η_u I_{l_u}), y = [u_f − z; 0].
    const int m = c.l_z + c.l_u;
    MatX<T> Psi(m, c.Theta_dim());
    Psi << Phi_f, regressor_matrix(phi, c.l_u);
    VecX<T> y = VecX<T>::Zero(m);
    y.head(c.l_z) = u_f - z;
    VecX<T> w_inv(m);
    w_inv << VecX<T>::Constant(c.l_z, T(1) / c.eta_z), VecX<T>::Constant(c.l_u, T(1) / c.eta_u);
    weighted_rls_step(Theta, P, Psi, MatX<T>(w_inv.asDiagonal()), y, c.options.covariance_update);
  }
}

/// Whether Θ is updated at step k: from k = 1 on by default, else only from k = k_w.
template <class T> bool updates_at(const RcacConfig<T>& c, int k) {
  return k >= 1 && (c.options.adapt_during_wait || k >= c.k_w);
}

/// The order of one step, written once for every update form: the control law with Θ_k
/// (as printed), the update if updates_at(k), or the update first and the law with Θ_{k+1}.
template <class T, class Law, class Update> void ordered_step(const RcacConfig<T>& c, int k, Law&& law, Update&& update) {
  if (c.options.Theta_for_control == ThetaForControl::Printed) law();
  if (updates_at(c, k)) update();
  if (c.options.Theta_for_control == ThetaForControl::Updated) law();
}

/// (A.24–A.25) u_k = 0 for k < k_w, else Φ_k Θ (Θ_k as printed, Θ_{k+1} with A-3 "updated").
template <class T> VecX<T> control_law(const RcacConfig<T>& c, int k, const VecX<T>& Theta, const VecX<T>& phi) {
  if (k < c.k_w) return VecX<T>::Zero(c.l_u);
  return regressor_matrix(phi, c.l_u) * Theta;
}

/// One complete RCAC step as a pure function (the `rcac eval` rcac_step component):
/// (k, Θ_k, P_k, φ_{k−1}, u_{k−1}, z_k, φ_k) → (Θ_{k+1}, P_{k+1}, u_k).
template <class T> struct RcacStepResult {
  VecX<T> Theta_next;
  MatX<T> P_next;
  VecX<T> u;
};

template <class T>
RcacStepResult<T> rcac_step(const RcacConfig<T>& c, int k, const VecX<T>& Theta, const MatX<T>& P,
                            const VecX<T>& phi_prev, const VecX<T>& u_prev, const VecX<T>& z,
                            const VecX<T>& phi) {
  RcacStepResult<T> r{Theta, P, VecX<T>()};
  ordered_step(
      c, k, [&] { r.u = control_law(c, k, r.Theta_next, phi); },
      [&] { rcac_update(c, r.Theta_next, r.P_next, phi_prev, u_prev, z, phi); });
  return r;
}

/// The controller in the loop: forms φ_k from its history, steps, and remembers u_k, z_k.
template <class T> class RcacController {
 public:
  explicit RcacController(RcacConfig<T> c) : c_(std::move(c)), s_(initial_rcac_state(c_)) {}

  /// z_k → u_k (and Θ_{k+1}, P_{k+1}).
  VecX<T> step(int k, const VecX<T>& z) {
    const VecX<T> phi = regressor(c_, s_);
    RcacStepResult<T> r = rcac_step(c_, k, s_.Theta, s_.P, s_.phi_prev, s_.u.front(), z, phi);
    s_.Theta = std::move(r.Theta_next);
    s_.P = std::move(r.P_next);
    s_.u.push_front(r.u);
    s_.u.pop_back();
    s_.z.push_front(z);
    s_.z.pop_back();
    s_.phi_prev = phi;
    return r.u;
  }
  const RcacConfig<T>& config() const { return c_; }
  const RcacState<T>& state() const { return s_; }

 private:
  RcacConfig<T> c_;
  RcacState<T> s_;
};

// Compiled once per precision, in System A's closed loop (reference/src/systems/sgcmg/).
#define RCAC_REFERENCE_SGCMG_RCAC_TEMPLATES(EXTERN, T)                                                          \
  EXTERN template void rcac_update<T>(const RcacConfig<T>&, VecX<T>&, MatX<T>&, const VecX<T>&, const VecX<T>&, \
                                      const VecX<T>&, const VecX<T>&);                                          \
  EXTERN template RcacStepResult<T> rcac_step<T>(const RcacConfig<T>&, int, const VecX<T>&, const MatX<T>&,     \
                                                 const VecX<T>&, const VecX<T>&, const VecX<T>&, const VecX<T>&);
#define RCAC_REFERENCE_SGCMG_RCAC_EXTERN(T) RCAC_REFERENCE_SGCMG_RCAC_TEMPLATES(extern, T)
RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(RCAC_REFERENCE_SGCMG_RCAC_EXTERN)

}  // namespace rcac::reference::sgcmg
