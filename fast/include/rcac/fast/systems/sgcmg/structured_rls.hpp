// The RCAC update (A.30–A.31) for the filtered cost (A-2 default) with G_f = H/q (A.34) and scalar
// weights, separated by the SVD of H into independent scalar-measurement RLS problems.
//
// Benchmark that keeps it in fast/: BM_FastRcacStepStructured against BM_ReferenceRcacUpdateDoubleSymmetric
// (the reference update at double), bench/sgcmg.cpp.
//
// Derivation (checked numerically by proofs_checks/sgcmg/proof_structured_rls.cpp):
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
// Work shared between the rows, for speed (docs/SPEED.md):
//  * Rows with equal σ_j have equal weights w_j and the same regressor, so their P_j are the same
//    matrix at every step: one P per distinct σ (the (A.35) H has σ = 2√2, 2, 2, the thruster H
//    √2 three times). σ's within max(l_z, l_u) ε σ_max of each other (the rank cutoff, below the
//    SVD's own accuracy) count as equal and take the first one's value; in double the (A.35) and
//    thruster σ's come out bitwise equal, so nothing changes in the results there.
//  * Given φ_k (update with phi_next, as the controller does: φ_k is known at step k), the pass that
//    updates P_j also forms P_{j,k+1} φ_k, a dot product per column (P_j is exactly symmetric, so
//    column c · φ is (P φ)_c). The next update, if its φ_{k−1} is bitwise that φ_k, starts from it
//    instead of a separate P φ. This changes P φ only in its summation order (rounding level).
//
// A template so that the proof check can run the same code in long double; the fast path uses double.
#pragma once

#include "rcac/scenario/inputs.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace rcac::fast::sgcmg {

namespace detail {
/// P ← P − v vᵀ column by column (P is p × p, column-major) and y = P f with the updated P (P is
/// exactly symmetric, so column c · f is (P f)_c), in four partial sums per column, rows ≡ 0…3
/// mod 4, added as (s₀ + s₁) + (s₂ + s₃). Written so that any vector width computes the same
/// sums in the same order: the SSE2 build (two lanes) and the AVX2 one (four) give the same bits.
template <class T>
inline __attribute__((always_inline)) void downdate_times_body(T* __restrict P, const T* __restrict v,
                                                               const T* __restrict f, T* __restrict y, int p) {
  for (int col = 0; col < p; ++col) {
    const T vc = v[col];
    T* __restrict const Pc = P + static_cast<std::ptrdiff_t>(col) * p;
    T acc[4] = {0, 0, 0, 0};
    int row = 0;
    for (; row + 3 < p; row += 4)
      for (int l = 0; l < 4; ++l) {
        const T a = Pc[row + l] - v[row + l] * vc;
        Pc[row + l] = a;
        acc[l] += a * f[row + l];
      }
    for (int l = 0; row < p; ++row, ++l) {
      const T a = Pc[row] - v[row] * vc;
      Pc[row] = a;
      acc[l] += a * f[row];
    }
    y[col] = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
/// The same code for CPUs with AVX2 (no FMA: -ffp-contract=off keeps products and sums apart).
__attribute__((target("avx2"))) inline void downdate_times_avx2(double* P, const double* v, const double* f, double* y,
                                                                int p) {
  downdate_times_body(P, v, f, y, p);
}
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

/// downdate_times_body, on AVX2 where the CPU has it (double only); use_avx2 = false forces the
/// baseline code (tests/sgcmg/test_fast_path.cpp compares the two bit for bit).
template <class T> inline void downdate_times(T* P, const T* v, const T* f, T* y, int p, bool use_avx2 = true) {
#if defined(__x86_64__) && defined(__GNUC__)
  if constexpr (std::is_same_v<T, double>) {
    if (use_avx2 && cpu_has_avx2()) {
      downdate_times_avx2(P, v, f, y, p);
      return;
    }
  }
#endif
  (void)use_avx2;
  downdate_times_body(P, v, f, y, p);
}
}  // namespace detail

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
    // Groups of equal σ (descending, so consecutive), one P each (see the head of this file).
    group_of_.resize(rank_);
    int groups = 0;
    for (int j = 0; j < rank_; ++j) {
      if (j > 0 && sigma_(j - 1) - sigma_(j) <= cutoff) {
        sigma_(j) = sigma_(j - 1);
      } else {
        group_begin_.push_back(j);
        ++groups;
      }
      group_of_[j] = groups - 1;
    }
    group_begin_.push_back(rank_);
    Ur_ = svd.matrixU().leftCols(rank_);
    M_rotated_ = Mat::Zero(l_u, p);  // M' = Vᵀ M₀, M₀ = 0
    P_.assign(groups, Mat::Identity(p, p) / eta_Theta);
    Pphi_next_.assign(groups, Vec::Zero(p));
    phi_next_ = Vec::Zero(p);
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
  const Mat& P_block(int j) const { return P_[group_of_[j]]; }  ///< P_j, j < rank()
  int distinct_P_blocks() const { return static_cast<int>(P_.size()); }  ///< one per distinct σ

  /// One step (A.30–A.31): Θ_k, P_k → Θ_{k+1}, P_{k+1} from φ_{k−1}, u_{k−1}, z_k. No allocation.
  template <class A, class B, class C>
  void update(const Eigen::MatrixBase<A>& phi_prev, const Eigen::MatrixBase<B>& u_prev, const Eigen::MatrixBase<C>& z) {
    const bool reuse = begin_step(phi_prev);
    step(phi_prev, u_prev, z, false, reuse);
  }
  /// The same step, and P_{k+1} φ_k formed on the way for the next step, whose φ_{k−1} is normally
  /// this phi_next = φ_k (used only if it is bitwise the same vector).
  template <class A, class B, class C, class D>
  void update(const Eigen::MatrixBase<A>& phi_prev, const Eigen::MatrixBase<B>& u_prev, const Eigen::MatrixBase<C>& z,
              const Eigen::MatrixBase<D>& phi_next) {
    if (phi_next.size() != p_) throw std::invalid_argument("StructuredRls::update: phi_next must have size p");
    const bool reuse = begin_step(phi_prev);  // before phi_next_ is overwritten
    phi_next_ = phi_next;
    step(phi_prev, u_prev, z, true, reuse);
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
          const T Pj = j < rank_ ? P_block(j)(cc, dd) : (cc == dd ? T(1) / eta_Theta_ : T(0));
          if (Pj != T(0)) P.block(cc * l_u, dd * l_u, l_u, l_u) += Pj * vvT;
        }
    }
    return P;
  }

 private:
  /// Whether the previous step's P φ_next is this step's P φ_{k−1} (φ_{k−1} bitwise that φ_next);
  /// either way it is used up.
  template <class A> bool begin_step(const Eigen::MatrixBase<A>& phi_prev) {
    const bool reuse = next_phi_valid_ && phi_prev.size() == p_ && (phi_prev.array() == phi_next_.array()).all();
    next_phi_valid_ = false;
    return reuse;
  }

  template <class A, class B, class C>
  void step(const Eigen::MatrixBase<A>& phi_prev, const Eigen::MatrixBase<B>& u_prev, const Eigen::MatrixBase<C>& z,
            bool form_next, bool reuse) {
    const T W = eta_z_ + eta_u_;
    c_.noalias() = H_ * u_prev;  // u_f = H u_{k−1} (A.34)
    c_ = z - c_;                 // c = z − u_f (elementwise: no temporary)
    d_.noalias() = Ur_.transpose() * c_;
    for (int grp = 0; grp < static_cast<int>(P_.size()); ++grp) {
      const int j0 = group_begin_[grp], j1 = group_begin_[grp + 1];
      const T w = W * sigma_(j0) * sigma_(j0);  // weight of the rows j0 … j1−1
      Mat& P = P_[grp];
      if (reuse) u_.swap(Pphi_next_[grp]);  // P_j φ from the previous step's pass (no copy)
      else u_.noalias() = P * phi_prev;      // P_j φ
      const T s = phi_prev.dot(u_);
      const T g = T(1) / w + s;  // scalar Γ (A.30)
      for (int j = j0; j < j1; ++j) {
        const T target = -(eta_z_ / W) * d_(j) / sigma_(j);  // t_j
        const T innovation = M_rotated_.row(j).dot(phi_prev) - target;
        M_rotated_.row(j) -= (innovation / g) * u_.transpose();  // (A.30)
      }
      if (form_ == CovarianceUpdate::Joseph) {
        joseph(P, phi_prev, g, w);
        if (form_next) Pphi_next_[grp].noalias() = P * phi_next_;
      } else {
        // (A.31) P − u uᵀ/g as P − v vᵀ, v = u/√g: exactly symmetric (see the head of this file).
        K_ = u_ / std::sqrt(g);
        const T* __restrict const v = K_.data();  // restrict: K_ is not in P (no alias check per column)
        if (form_next) {
          // The same update, and (P φ_k)_c = (column c of the updated P) · φ_k (detail::downdate_times).
          detail::downdate_times(P.data(), v, phi_next_.data(), Pphi_next_[grp].data(), p_);
        } else {
          for (int col = 0; col < p_; ++col) {
            const T vc = v[col];
            T* __restrict const Pc = P.data() + static_cast<Eigen::Index>(col) * p_;
            for (int row = 0; row < p_; ++row) Pc[row] -= v[row] * vc;
          }
        }
      }
    }
    next_phi_valid_ = form_next;
  }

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
  std::vector<Mat> P_;              ///< one per group of equal σ
  std::vector<int> group_of_;       ///< row j → its group
  std::vector<int> group_begin_;    ///< group g has the rows group_begin_[g] … group_begin_[g+1] − 1
  std::vector<Vec> Pphi_next_;      ///< P_g φ_next_ (valid if next_phi_valid_)
  Vec phi_next_;
  bool next_phi_valid_ = false;
  Vec c_, d_, u_, K_, Qphi_, Mphi_;
};

}  // namespace rcac::fast::sgcmg
