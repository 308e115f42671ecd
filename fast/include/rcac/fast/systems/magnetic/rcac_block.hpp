// System B's RCAC controller (B.27–B.33) in the fast path: the same step as the reference's
// RcacBlock (reference/.../systems/magnetic/rcac.hpp; read that one against the paper), written
// for speed. What differs, and why it is faster:
//  - P is kept as its lower triangle only. Pφ is a symmetric matrix-vector product over that
//    triangle, and the rank-one downdate touches the triangle column by column (contiguous
//    memory); the reference writes the mirrored upper triangle too, a strided store that cost as
//    much as the rest of the step.
//  - The past z, u and φ live in ring buffers allocated once; the step allocates nothing (the
//    retrospective-control QR is on fixed-capacity matrices).
// The arithmetic of each entry is the reference's, except the order of the sums in Pφ, so the
// two agree to rounding (tests/magnetic/test_fast_rcac_block.cpp).
// B-3 "refit_all" is the reference's batch fit (reference batch_fit at double): it is an option
// for studying the reading, not a speed path.
#pragma once

#include "rcac/scenario/systems/magnetic.hpp"

#include <Eigen/Dense>

#include <deque>
#include <vector>

namespace rcac::fast::magnetic {

/// A fixed-capacity ring of equal-length vectors, newest first: (*this)[0] is the newest.
class VectorRing {
 public:
  VectorRing(int capacity, Eigen::Index length)
      : slots_(static_cast<size_t>(capacity), Eigen::VectorXd::Zero(length)) {}
  /// The slot that becomes [0]; the caller fills it (no allocation: same length).
  Eigen::VectorXd& push_front() {
    head_ = (head_ + capacity() - 1) % capacity();
    if (size_ < capacity()) ++size_;
    return slots_[static_cast<size_t>(head_)];
  }
  const Eigen::VectorXd& operator[](int i) const { return slots_[static_cast<size_t>((head_ + i) % capacity())]; }
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(slots_.size()); }

 private:
  std::vector<Eigen::VectorXd> slots_;
  int head_ = 0, size_ = 0;
};

/// At most 3 inputs (the averaged controller): u, û returned without allocation.
using Input = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

/// (B.32–B.33) with B-1, as reference::magnetic::rls_step, on P's lower triangle (the strict upper
/// one is neither read nor written). Pphi and v are work vectors of P's size.
void rls_step_lower(Eigen::MatrixXd& Theta, Eigen::MatrixXd& P_lower, const Eigen::VectorXd& phi, const Input& u_hat,
                    rcac::magnetic::RlsNormalization n, Eigen::VectorXd& Pphi, Eigen::VectorXd& v);

/// (B.26), as reference::magnetic::retrospective_control: Householder QR of the stacked
/// [R_Z^{1/2} H; R_U^{1/2}], on matrices of at most 9 × 3 (no allocation).
Input retrospective_control(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::VectorXd& z,
                            const Eigen::VectorXd& u_prev, const Eigen::VectorXd& R_Z_diag,
                            const Eigen::VectorXd& R_U_diag);

class RcacBlock {
 public:
  RcacBlock(int l_u, int l_z, const rcac::magnetic::Parameters& p, int horizon);

  int phi_dim() const { return n_c_ * (l_u_ + l_z_); }
  const Eigen::MatrixXd& Theta() const { return Theta_; }
  /// P, both triangles (the step keeps only the lower one).
  Eigen::MatrixXd P() const;

  /// One step at sample k, as the reference's RcacBlock::step: z(k), H (l_z × l_u), the weights'
  /// diagonals; returns u(k).
  Input step(const Eigen::Ref<const Eigen::VectorXd>& z_k, const Eigen::Ref<const Eigen::MatrixXd>& H,
             const Eigen::VectorXd& R_Z_diag, const Eigen::VectorXd& R_U_diag);

 private:
  void refit_all(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::VectorXd& R_Z_diag,
                 const Eigen::VectorXd& R_U_diag);

  int l_u_, l_z_, n_c_, q_g_, horizon_;
  rcac::magnetic::RlsNormalization normalization_;
  rcac::magnetic::RetrospectiveFit fit_;
  double P0_;
  Eigen::MatrixXd Theta_, P_lower_;
  VectorRing z_, u_, phi_;           ///< z(k − j), u(k − j), φ(k − 1 − j), as the reference's deques
  Eigen::VectorXd Pphi_, v_;         ///< the RLS step's work vectors
  struct Retrospect {
    Eigen::VectorXd phi, z, u_prev;
  };
  std::deque<Retrospect> window_;    ///< refit_all: the newest horizon_ pairs, newest first
};

}  // namespace rcac::fast::magnetic
