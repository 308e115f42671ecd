// System B's RCAC in its retrospective-controls form (Cruz & Bernstein, section III; docs/MODEL.md
// §8.8), reference path, generic in the scalar T. One RcacBlock is one controller with l_u inputs
// and l_z performance components: the averaged controller is one block (l_u = 3, l_z = 6), the
// decentralized one three blocks (l_u = 1, l_z = 2 each).
//
// At sample k, with z(k) and the Markov parameter H (l_z × l_u) of the sample:
//  1. the newest retrospective control (B.26 per block; B-3 default: the newest only)
//       û(k−q_g) = argmin ‖R_Z^{1/2} (z(k−q_g+1) − H u(k−q_g) + H û)‖² + ‖R_U^{1/2} û‖²,
//     solved by Householder QR of the stacked [R_Z^{1/2} H; R_U^{1/2}] (no inverse, no normal
//     equations: R_Z = diag(ε I, ε² I) with ε = 1e-5 would square a condition number of 1e5);
//  2. the RLS step (B.31–B.33) on ‖û(k−q_g) − Θ φ(k−q_g−1)‖² (B-1: with the unit term, or as
//     printed without it, with the sign corrected; B-2: q_g, default 1);
//  3. u(k) = Θ φ(k−1) (B.28), φ(k−1) = [u(k−1); …; u(k−n_c); z(k−1); …; z(k−n_c)] (B.30).
#pragma once

#include "rcac/reference/rotation.hpp"
#include "rcac/scenario/systems/magnetic.hpp"

#include <Eigen/Dense>

#include <deque>

namespace rcac::reference::magnetic {

/// The retrospective control of one block: the minimizer of
/// (z − H u_prev + H û)ᵀ R_Z (z − H u_prev + H û) + ûᵀ R_U û, with R_Z, R_U diagonal (given as
/// their diagonals), by QR of the stacked least-squares problem.
template <class T>
VecX<T> retrospective_control(const MatX<T>& H, const VecX<T>& z, const VecX<T>& u_prev, const VecX<T>& R_Z_diag,
                              const VecX<T>& R_U_diag) {
  using std::sqrt;
  const Eigen::Index l_z = H.rows(), l_u = H.cols();
  MatX<T> A = MatX<T>::Zero(l_z + l_u, l_u);
  VecX<T> rhs = VecX<T>::Zero(l_z + l_u);
  const VecX<T> residual = z - H * u_prev;
  for (Eigen::Index i = 0; i < l_z; ++i) {
    const T w = sqrt(R_Z_diag(i));
    A.row(i) = w * H.row(i);
    rhs(i) = -w * residual(i);
  }
  for (Eigen::Index i = 0; i < l_u; ++i) A(l_z + i, i) = sqrt(R_U_diag(i));
  return Eigen::HouseholderQR<MatX<T>>(A).solve(rhs);
}

/// (B.32–B.33) with B-1: Θ ← Θ − (Θφ − û) φᵀP / g, P ← P − PφφᵀP / g, g = 1 + φᵀPφ (unit term,
/// default: the exact recursive minimizer of Σ‖û_j − Θφ_j‖² + tr((Θ − Θ₀) P₀⁻¹ (Θ − Θ₀)ᵀ)) or
/// g = φᵀPφ (printed, sign corrected: a projection, after which Θφ = û and Pφ = 0). No update
/// while φᵀPφ is not positive (φ = 0 in the first samples). P is kept symmetric.
template <class T>
void rls_step(MatX<T>& Theta, MatX<T>& P, const VecX<T>& phi, const VecX<T>& u_hat, rcac::magnetic::RlsNormalization n) {
  const VecX<T> Pphi = P * phi;
  const T phiPphi = phi.dot(Pphi);
  if (!(phiPphi > T(0))) return;
  const T g = n == rcac::magnetic::RlsNormalization::UnitTerm ? T(T(1) + phiPphi) : phiPphi;
  const VecX<T> e = Theta * phi - u_hat;
  Theta -= (e * Pphi.transpose()) / g;
  P -= (Pphi * Pphi.transpose()) / g;
  P = ((P + P.transpose()) / T(2)).eval();
}

/// One RCAC controller (B.27–B.33).
template <class T> class RcacBlock {
 public:
  RcacBlock(int l_u, int l_z, const rcac::magnetic::Parameters& p)
      : l_u_(l_u), l_z_(l_z), n_c_(p.n_c), q_g_(p.q_g), normalization_(p.rls_normalization),
        Theta_(MatX<T>::Zero(l_u, p.n_c * (l_u + l_z))),
        P_(MatX<T>(MatX<T>::Identity(p.n_c * (l_u + l_z), p.n_c * (l_u + l_z)) * T(p.P0))) {}

  int phi_dim() const { return n_c_ * (l_u_ + l_z_); }
  const MatX<T>& Theta() const { return Theta_; }
  const MatX<T>& P() const { return P_; }

  /// One step at sample k: z(k), its Markov parameter H, the weights' diagonals; returns u(k).
  VecX<T> step(const VecX<T>& z_k, const MatX<T>& H, const VecX<T>& R_Z_diag, const VecX<T>& R_U_diag) {
    z_.push_front(z_k);  // z_[j] = z(k − j)
    // 1–2. û(k − q_g) from z(k − q_g + 1) and u(k − q_g), fitted by Θ φ(k − q_g − 1).
    const int j = q_g_;
    if (static_cast<int>(u_.size()) >= j && static_cast<int>(z_.size()) >= j && static_cast<int>(phi_.size()) >= j) {
      const VecX<T> u_hat = retrospective_control<T>(H, z_[j - 1], u_[j - 1], R_Z_diag, R_U_diag);
      rls_step<T>(Theta_, P_, phi_[j - 1], u_hat, normalization_);
      last_u_hat_ = u_hat;
    }
    // 3. u(k) = Θ φ(k − 1).
    const VecX<T> phi = regressor();
    const VecX<T> u = Theta_ * phi;
    phi_.push_front(phi);  // phi_[j] = φ(k − 1 − j)
    u_.push_front(u);      // u_[j] = u(k − j)
    const size_t keep = static_cast<size_t>(std::max(n_c_, q_g_) + 1);
    while (z_.size() > keep) z_.pop_back();
    while (u_.size() > keep) u_.pop_back();
    while (phi_.size() > keep) phi_.pop_back();
    return u;
  }

  const VecX<T>& last_retrospective_control() const { return last_u_hat_; }

 private:
  /// φ(k − 1) = [u(k−1); …; u(k−n_c); z(k−1); …; z(k−n_c)] (B.30), zeros before the first sample.
  /// Called after z(k) is pushed and before u(k) is: u_[i] = u(k−1−i), z_[i+1] = z(k−1−i).
  VecX<T> regressor() const {
    VecX<T> phi = VecX<T>::Zero(phi_dim());
    for (int i = 0; i < n_c_; ++i) {
      if (i < static_cast<int>(u_.size())) phi.segment(i * l_u_, l_u_) = u_[i];
      if (i + 1 < static_cast<int>(z_.size())) phi.segment(n_c_ * l_u_ + i * l_z_, l_z_) = z_[i + 1];
    }
    return phi;
  }

  int l_u_, l_z_, n_c_, q_g_;
  rcac::magnetic::RlsNormalization normalization_;
  MatX<T> Theta_, P_;
  std::deque<VecX<T>> z_, u_, phi_;
  VecX<T> last_u_hat_;
};

}  // namespace rcac::reference::magnetic
