// System B's RCAC in its retrospective-controls form (Cruz & Bernstein, section III; docs/MODEL.md
// §8.8), reference path, generic in the scalar T. One RcacBlock is one controller with l_u inputs
// and l_z performance components: the averaged controller is one block (l_u = 3, l_z = 6), the
// decentralized one three blocks (l_u = 1, l_z = 2 each).
//
// At sample k, with z(k) and the Markov parameter H (l_z × l_u) of the sample:
//  1. the newest retrospective control (B.26 per block; B-3 default: the newest only; option
//     refit_all: all of the last s, recomputed with the current H and fitted in one batch)
//       û(k−q_g) = argmin ‖R_Z^{1/2} (z(k−q_g+1) − H u(k−q_g) + H û)‖² + ‖R_U^{1/2} û‖²,
//     solved by Householder QR of the stacked [R_Z^{1/2} H; R_U^{1/2}] (no inverse, no normal
//     equations: R_Z = diag(ε I, ε² I) with ε = 1e-5 would square a condition number of 1e5);
//  2. the RLS step (B.31–B.33) on ‖û(k−q_g) − Θ φ(k−q_g−1)‖² (B-1: with the unit term, or as
//     printed without it, with the sign corrected; B-2: q_g, default 1);
//  3. u(k) = Θ φ(k−1) (B.28), φ(k−1) = [u(k−1); …; u(k−n_c); z(k−1); …; z(k−n_c)] (B.30).
#pragma once

#include "rcac/reference/instantiation.hpp"
#include "rcac/reference/rotation.hpp"
#include "rcac/scenario/systems/magnetic.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <deque>
#include <vector>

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
  return least_squares_solve(A, rhs);
}

/// (B.32–B.33) with B-1: Θ ← Θ − (Θφ − û) φᵀP / g, P ← P − PφφᵀP / g, g = 1 + φᵀPφ (unit term,
/// default: the exact recursive minimizer of Σ‖û_j − Θφ_j‖² + tr((Θ − Θ₀) P₀⁻¹ (Θ − Θ₀)ᵀ)) or
/// g = φᵀPφ (printed, sign corrected: a projection, after which Θφ = û and Pφ = 0). No update
/// while φᵀPφ is not positive (φ = 0 in the first samples). With v = Pφ / g the downdate
/// (Pφ)_i v_j is computed for i ≥ j and mirrored, so P stays exactly symmetric without a
/// temporary n × n matrix.
template <class T>
void rls_step(MatX<T>& Theta, MatX<T>& P, const VecX<T>& phi, const VecX<T>& u_hat, rcac::magnetic::RlsNormalization n) {
  const VecX<T> Pphi = P * phi;
  const T phiPphi = phi.dot(Pphi);
  if (!decide<T>("the sign of φᵀPφ (B.32)", [&] { return phiPphi > T(0); })) return;
  const T g = n == rcac::magnetic::RlsNormalization::UnitTerm ? T(T(1) + phiPphi) : phiPphi;
  const VecX<T> v = Pphi / g;
  const VecX<T> e = Theta * phi - u_hat;
  Theta.noalias() -= e * v.transpose();
  const Eigen::Index dim = P.rows();
  for (Eigen::Index j = 0; j < dim; ++j) {
    P.col(j).tail(dim - j).noalias() -= Pphi.tail(dim - j) * v(j);
    P.row(j).tail(dim - j - 1) = P.col(j).tail(dim - j - 1).transpose();
  }
}

/// B-3 "refit_all": Θ = argmin Σ_j ‖û_j − Θφ_j‖² + tr(Θ P₀⁻¹ Θᵀ) over the given pairs (Θ₀ = 0), by
/// Householder QR of the stacked [P₀^{-1/2} I; φ_jᵀ …] with right-hand sides [0; û_jᵀ …].
template <class T>
MatX<T> batch_fit(const std::vector<VecX<T>>& phis, const std::vector<VecX<T>>& u_hats, const T& P0, Eigen::Index l_u) {
  using std::sqrt;
  const Eigen::Index n = phis.empty() ? 0 : phis.front().size(), m = static_cast<Eigen::Index>(phis.size());
  MatX<T> A = MatX<T>::Zero(n + m, n), B = MatX<T>::Zero(n + m, l_u);
  A.topRows(n).diagonal().setConstant(T(1) / sqrt(P0));
  for (Eigen::Index j = 0; j < m; ++j) {
    A.row(n + j) = phis[static_cast<size_t>(j)].transpose();
    B.row(n + j) = u_hats[static_cast<size_t>(j)].transpose();
  }
  return MatX<T>(least_squares_solve(A, B).transpose());
}

/// A fixed-capacity ring of equal-length vectors, newest first: (*this)[0] is the newest. The
/// controller's past z, u and φ, allocated once: a step allocates nothing for them.
template <class T> class VectorRing {
 public:
  VectorRing(int capacity, Eigen::Index length) : slots_(static_cast<size_t>(capacity), VecX<T>::Zero(length)) {}
  /// The slot that becomes [0]; the caller fills it (no allocation: same length).
  VecX<T>& push_front() {
    head_ = (head_ + capacity() - 1) % capacity();
    if (size_ < capacity()) ++size_;
    return slots_[static_cast<size_t>(head_)];
  }
  const VecX<T>& operator[](int i) const { return slots_[static_cast<size_t>((head_ + i) % capacity())]; }
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(slots_.size()); }

 private:
  std::vector<VecX<T>> slots_;
  int head_ = 0, size_ = 0;
};

/// The two kernels of a step, and how P is kept: here (B.26) by retrospective_control and
/// (B.32–B.33) by rls_step on the whole of P. The fast path brings its own, faster at double
/// (fast/.../systems/magnetic/rcac_block.hpp); the step around them is RcacBlock's, for both.
template <class T> struct ReferenceRcacKernels {
  using Input = VecX<T>;  ///< u(k) and û
  /// For a φ of phi_dim entries (the fast kernels size their work space by it).
  explicit ReferenceRcacKernels(Eigen::Index /*phi_dim*/) {}
  /// P from what the step keeps (here: all of it).
  static MatX<T> full_P(const MatX<T>& P) { return P; }
  Input retrospective(const MatX<T>& H, const VecX<T>& z, const VecX<T>& u_prev, const VecX<T>& R_Z_diag,
                      const VecX<T>& R_U_diag) const {
    return retrospective_control<T>(H, z, u_prev, R_Z_diag, R_U_diag);
  }
  void rls(MatX<T>& Theta, MatX<T>& P, const VecX<T>& phi, const Input& u_hat, rcac::magnetic::RlsNormalization n) {
    rls_step<T>(Theta, P, phi, u_hat, n);
  }
};

/// One RCAC controller (B.27–B.33), its step over the kernels K (ReferenceRcacKernels, or the fast
/// path's).
template <class T, class K = ReferenceRcacKernels<T>> class RcacBlock {
 public:
  using Input = typename K::Input;

  RcacBlock(int l_u, int l_z, const rcac::magnetic::Parameters& p, int horizon)
      : l_u_(l_u), l_z_(l_z), n_c_(p.n_c), q_g_(p.q_g), horizon_(horizon), normalization_(p.rls_normalization),
        fit_(p.retrospective_fit), P0_(T(p.P0)), Theta_(MatX<T>::Zero(l_u, phi_dim())),
        P_(MatX<T>(MatX<T>::Identity(phi_dim(), phi_dim()) * T(p.P0))), z_(history_length(p), l_z),
        u_(history_length(p), l_u), phi_(history_length(p), phi_dim()), k_(phi_dim()) {}

  int phi_dim() const { return n_c_ * (l_u_ + l_z_); }
  const MatX<T>& Theta() const { return Theta_; }
  MatX<T> P() const { return K::full_P(P_); }

  /// One step at sample k: z(k), its Markov parameter H (l_z × l_u), the weights' diagonals;
  /// returns u(k).
  template <class ZVector, class HMatrix>
  Input step(const ZVector& z_k, const HMatrix& H, const VecX<T>& R_Z_diag, const VecX<T>& R_U_diag) {
    z_.push_front() = z_k;  // z_[j] = z(k − j)
    // 1–2. û(k − q_g) from z(k − q_g + 1) and u(k − q_g), fitted by Θ φ(k − q_g − 1).
    const int j = q_g_;
    if (u_.size() >= j && z_.size() >= j && phi_.size() >= j) {
      if (fit_ == rcac::magnetic::RetrospectiveFit::Newest) {
        k_.rls(Theta_, P_, phi_[j - 1], k_.retrospective(H, z_[j - 1], u_[j - 1], R_Z_diag, R_U_diag), normalization_);
      } else {
        window_.push_front({phi_[j - 1], z_[j - 1], u_[j - 1]});
        while (static_cast<int>(window_.size()) > horizon_) window_.pop_back();
        refit_all(H, R_Z_diag, R_U_diag);
      }
    }
    // 3. u(k) = Θ φ(k − 1), φ(k − 1) = [u(k−1); …; u(k−n_c); z(k−1); …; z(k−n_c)] (B.30), zeros
    // before the first sample. u_[i] = u(k−1−i) (u(k) is not pushed yet), z_[i+1] = z(k−1−i).
    VecX<T>& phi = phi_.push_front();  // phi_[j] = φ(k − 1 − j)
    phi.setZero();
    for (int i = 0; i < n_c_; ++i) {
      if (i < u_.size()) phi.segment(i * l_u_, l_u_) = u_[i];
      if (i + 1 < z_.size()) phi.segment(n_c_ * l_u_ + i * l_z_, l_z_) = z_[i + 1];
    }
    Input u = Theta_ * phi;
    u_.push_front() = u;  // u_[j] = u(k − j)
    return u;
  }

 private:
  /// One fitted pair's data: φ, and the z and u from which its retrospective control is computed.
  struct Retrospect {
    VecX<T> phi, z, u_prev;
  };

  static int history_length(const rcac::magnetic::Parameters& p) { return std::max(p.n_c, p.q_g) + 1; }

  /// B-3 refit_all: every û of the window recomputed with the current H, then the batch fit (no
  /// covariance to carry: P is not used under refit_all).
  template <class HMatrix> void refit_all(const HMatrix& H, const VecX<T>& R_Z_diag, const VecX<T>& R_U_diag) {
    std::vector<VecX<T>> phis, u_hats;
    for (const Retrospect& r : window_) {
      if (!(r.phi.squaredNorm() > T(0))) continue;  // φ = 0 constrains nothing, as in rls_step
      phis.push_back(r.phi);
      u_hats.push_back(k_.retrospective(H, r.z, r.u_prev, R_Z_diag, R_U_diag));
    }
    if (!phis.empty()) Theta_ = batch_fit<T>(phis, u_hats, P0_, l_u_);
  }

  int l_u_, l_z_, n_c_, q_g_, horizon_;
  rcac::magnetic::RlsNormalization normalization_;
  rcac::magnetic::RetrospectiveFit fit_;
  T P0_;
  MatX<T> Theta_, P_;                ///< P as K keeps it
  VectorRing<T> z_, u_, phi_;        ///< z(k − j), u(k − j), φ(k − 1 − j)
  std::deque<Retrospect> window_;    ///< refit_all: the newest horizon_ pairs, newest first
  K k_;
};

// Compiled once per precision, in System B's closed loop (reference/src/systems/magnetic/).
#define RCAC_REFERENCE_MAGNETIC_RCAC_TEMPLATES(EXTERN, T)                                                       \
  EXTERN template VecX<T> retrospective_control<T>(const MatX<T>&, const VecX<T>&, const VecX<T>&,              \
                                                   const VecX<T>&, const VecX<T>&);                            \
  EXTERN template void rls_step<T>(MatX<T>&, MatX<T>&, const VecX<T>&, const VecX<T>&,                        \
                                   rcac::magnetic::RlsNormalization);                                         \
  EXTERN template MatX<T> batch_fit<T>(const std::vector<VecX<T>>&, const std::vector<VecX<T>>&, const T&,      \
                                       Eigen::Index);
#define RCAC_REFERENCE_MAGNETIC_RCAC_EXTERN(T) RCAC_REFERENCE_MAGNETIC_RCAC_TEMPLATES(extern, T)
RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(RCAC_REFERENCE_MAGNETIC_RCAC_EXTERN)

}  // namespace rcac::reference::magnetic
