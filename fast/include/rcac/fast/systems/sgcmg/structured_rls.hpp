// The RCAC update (A.30–A.31) for the filtered cost (A-2 default) with G_f = H/q (A.34) and scalar
// weights, separated by the SVD of H into independent scalar-measurement RLS problems.
//
// Benchmark that keeps it in fast/: BM_FastRcacStepStructured against BM_ReferenceRcacUpdateDoubleSymmetric
// (the reference update at double), bench/bench_main.cpp.
//
// Derivation (checked numerically by proofs_checks/proof_structured_rls.cpp):
//  Θ = vec M, M = [P_1 … Q_{n_c}] (l_u × p, p = dim φ = n_c (l_u + l_z), A-5), so Φ_{k−1} Θ = M φ_{k−1}
//  and Φ_{f,k} Θ = H M φ_{k−1}. With c_k = z_k − H u_{k−1} the k-th cost term (A.29, filtered) is
//     η_z |c_k + H M φ|² + η_u |H M φ|² = (η_z + η_u) |H M φ − y_k|² + const,  y_k = −η_z/(η_z+η_u) c_k.
//  With H = U Σ Vᵀ and M' = Vᵀ M (rows m'_j), |H M φ − y|² = Σ_j (σ_j m'_jᵀ φ − (Uᵀy)_j)² + const
//     = Σ_{σ_j > 0} (η_z+η_u) σ_j² (m'_jᵀ φ − t_j)² + const,  t_j = (Uᵀ y)_j / σ_j,
//  and the regularizer η_Θ |Θ|² = η_Θ Σ_j |m'_j|² (V orthogonal, Θ₀ = 0). So the batch cost is a sum
//  of independent problems, one per row m'_j: scalar RLS with regressor φ_{k−1}, weight
//  w_j = (η_z+η_u) σ_j² and target t_j, started at m'_j = 0, P_j = I/η_Θ. Rows with σ_j = 0 have
//  only the regularizer and never change.
//  Covariance: the Hessian of the batch cost is Σ_j (η_Θ I + w_j Σ_i φ_i φ_iᵀ) ⊗ v_j v_jᵀ
//  (using Φ_fᵀΦ_f = φφᵀ ⊗ HᵀH and HᵀH = Σ_j σ_j² v_j v_jᵀ), so the dense P of (A.31) is
//     P = Σ_j P_j ⊗ v_j v_jᵀ,  i.e. P[c l_u + a, d l_u + b] = Σ_j P_j(c, d) V(a, j) V(b, j),
//  i.e. P = (I_p ⊗ V) P' (I_p ⊗ V)ᵀ with P' the covariance of vec M' (vec Θ = (I_p ⊗ V) vec M'),
//  P'[c l_u + j, d l_u + i] = δ_ij P_j(c, d): block diagonal, blocks P_j, once vec M' is reordered
//  row by row (index j p + c instead of c l_u + j).
//
// Numerics: with the symmetric form each P_j is updated as P_j − v vᵀ with v = u/√g
// (u = P_j φ, g = 1/w_j + φᵀ u; the same as P_j − u uᵀ/g in exact arithmetic). Entry (r, c) and
// entry (c, r) then subtract the same product v_r v_c, so P_j stays symmetric exactly without a
// mirroring pass, and both u = P_j φ and the update run down whole contiguous columns. (Mirroring the
// lower triangle, a strided store, or a symmetric product over it, each cost about as much as the
// rest of the step.) With the Joseph option the product (I − K φᵀ) P_j (I − K φᵀ)ᵀ + K Kᵀ/w_j is
// formed in O(p²) (I − Kφᵀ is a rank-one change of I).
//
// A template so that the proof check can run the same code in long double; the fast path uses double.
#pragma once

#include "rcac/scenario/inputs.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rcac::fast::sgcmg {

template <class T> class StructuredRls {
 public:
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

  /// H: l_z × l_u target model; p = dim φ. form: Symmetric or Joseph (Literal has no structured form).
  StructuredRls(const Mat& H, int p, T eta_z, T eta_u, T eta_Theta, CovarianceUpdate form)
      : H_(H), p_(p), eta_z_(eta_z), eta_u_(eta_u), eta_Theta_(eta_Theta), form_(form) {
    using std::abs;
    if (form == CovarianceUpdate::Literal)
      throw std::invalid_argument("StructuredRls: the literal covariance form has no structured equivalent");
    const int l_u = static_cast<int>(H.cols());
    Eigen::JacobiSVD<Mat> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    V_ = svd.matrixV();
    const Vec sv = svd.singularValues();  // descending
    // Numerical rank: singular values below max(l_z, l_u) ε σ_max are rounding noise of an exactly
    // rank-deficient H (the (A.35) H has rank 3 of 4) and are treated as zero.
    const T cutoff = sv.size() > 0 ? T(std::max(H.rows(), H.cols())) * std::numeric_limits<T>::epsilon() * sv(0) : T(0);
    rank_ = 0;
    while (rank_ < sv.size() && sv(rank_) > cutoff) ++rank_;
    sigma_ = sv.head(rank_);
    Ur_ = svd.matrixU().leftCols(rank_);
    M_rotated_ = Mat::Zero(l_u, p);  // M' = Vᵀ M₀, M₀ = 0
    P_.assign(rank_, Mat::Identity(p, p) / eta_Theta);
    c_.resize(H.rows());
    d_.resize(rank_);
    u_.resize(p);
    K_.resize(p);
    Qphi_.resize(p);
    Mphi_.resize(l_u);
  }

  int rank() const { return rank_; }
  int l_u() const { return static_cast<int>(V_.rows()); }
  int p() const { return p_; }
  const Mat& V() const { return V_; }
  const Vec& sigma() const { return sigma_; }
  const Mat& rotated_gains() const { return M_rotated_; }  ///< M' = Vᵀ M
  const Mat& P_block(int j) const { return P_[j]; }

  /// One step (A.30–A.31): Θ_k, P_k → Θ_{k+1}, P_{k+1} from φ_{k−1}, u_{k−1}, z_k. No allocation.
  template <class A, class B, class C>
  void update(const Eigen::MatrixBase<A>& phi_prev, const Eigen::MatrixBase<B>& u_prev, const Eigen::MatrixBase<C>& z) {
    const T W = eta_z_ + eta_u_;
    c_.noalias() = H_ * u_prev;  // u_f = H u_{k−1} (A.34)
    c_ = z - c_;                 // c = z − u_f (elementwise: no temporary)
    d_.noalias() = Ur_.transpose() * c_;
    for (int j = 0; j < rank_; ++j) {
      const T w = W * sigma_(j) * sigma_(j);             // weight of row j
      const T target = -(eta_z_ / W) * d_(j) / sigma_(j);  // t_j
      Mat& P = P_[j];
      u_.noalias() = P * phi_prev;                        // P_j φ
      const T s = phi_prev.dot(u_);
      const T g = T(1) / w + s;                           // scalar Γ (A.30)
      const T innovation = M_rotated_.row(j).dot(phi_prev) - target;
      M_rotated_.row(j) -= (innovation / g) * u_.transpose();    // (A.30)
      if (form_ == CovarianceUpdate::Joseph) {
        joseph(P, phi_prev, g, w);
      } else {
        // (A.31) P − u uᵀ/g as P − v vᵀ, v = u/√g: exactly symmetric (see the head of this file).
        K_ = u_ / std::sqrt(g);
        const T* __restrict const v = K_.data();  // restrict: K_ is not in P (no alias check per column)
        for (int col = 0; col < p_; ++col) {
          const T vc = v[col];
          T* __restrict const Pc = P.data() + static_cast<Eigen::Index>(col) * p_;
          for (int row = 0; row < p_; ++row) Pc[row] -= v[row] * vc;
        }
      }
    }
  }

  /// u = M φ = V (M' φ) (A.25) for the gains held now.
  template <class A, class B> void control(const Eigen::MatrixBase<A>& phi, Eigen::MatrixBase<B>& u) {
    Mphi_.noalias() = M_rotated_ * phi;
    u.derived().noalias() = V_ * Mphi_;
  }

  /// Θ = vec(V M').
  Vec Theta_dense() const {
    const Mat M = V_ * M_rotated_;
    return Eigen::Map<const Vec>(M.data(), M.size());
  }
  /// P = Σ_j P_j ⊗ v_j v_jᵀ, P_j = I/η_Θ for σ_j = 0.
  Mat P_dense() const {
    const int l_u = this->l_u();
    Mat P = Mat::Zero(l_u * p_, l_u * p_);
    for (int j = 0; j < l_u; ++j) {
      const Mat vvT = V_.col(j) * V_.col(j).transpose();
      for (int cc = 0; cc < p_; ++cc)
        for (int dd = 0; dd < p_; ++dd) {
          const T Pj = j < rank_ ? P_[j](cc, dd) : (cc == dd ? T(1) / eta_Theta_ : T(0));
          if (Pj != T(0)) P.block(cc * l_u, dd * l_u, l_u, l_u) += Pj * vvT;
        }
    }
    return P;
  }

 private:
  // (I − K φᵀ) P (I − K φᵀ)ᵀ + K Kᵀ / w with K = P φ / g, as two rank-one changes:
  // Q = P − K (Pφ)ᵀ = (I − Kφᵀ) P, then Q (I − φKᵀ) = Q − (Q φ) Kᵀ.
  template <class A> void joseph(Mat& P, const Eigen::MatrixBase<A>& phi, const T& g, const T& w) {
    K_ = u_ / g;
    for (int col = 0; col < p_; ++col)
      for (int row = 0; row < p_; ++row) P(row, col) -= K_(row) * u_(col);
    Qphi_.noalias() = P * phi;
    for (int col = 0; col < p_; ++col)
      for (int row = 0; row < p_; ++row) P(row, col) += -Qphi_(row) * K_(col) + K_(row) * K_(col) / w;
    // Symmetrize: rounding leaves the product unsymmetric at the ε level.
    for (int col = 1; col < p_; ++col)
      for (int row = 0; row < col; ++row) P(row, col) = P(col, row) = (P(row, col) + P(col, row)) / T(2);
  }

  Mat H_, V_, Ur_;
  Vec sigma_;
  int p_ = 0, rank_ = 0;
  T eta_z_, eta_u_, eta_Theta_;
  CovarianceUpdate form_;
  Mat M_rotated_;
  std::vector<Mat> P_;
  Vec c_, d_, u_, K_, Qphi_, Mphi_;
};

}  // namespace rcac::fast::sgcmg
