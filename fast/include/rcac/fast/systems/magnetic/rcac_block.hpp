// System B's RCAC controller (B.27–B.33) in the fast path: the reference's RcacBlock
// (reference/.../systems/magnetic/rcac.hpp; read that one against the paper), its step and its
// storage (past z, u and φ in rings allocated once), over kernels of the fast path's own that
// are faster at double (bench/magnetic.cpp: BM_FastMagneticRlsStepLower against
// BM_ReferenceMagneticRlsStepDouble, BM_FastMagneticRetrospectiveControl against
// BM_ReferenceMagneticRetrospectiveControlDouble; docs/SPEED.md, "System B's RCAC block"):
//  - P is kept as its lower triangle only. Pφ is a symmetric matrix-vector product over that
//    triangle, and the rank-one downdate touches the triangle column by column (contiguous
//    memory); the reference writes the mirrored upper triangle too, a strided store that cost as
//    much as the rest of the step.
//  - The retrospective-control QR is on fixed-capacity matrices: the step allocates nothing.
// The arithmetic of each entry is the reference's, except the order of the sums in Pφ, so the
// two agree to rounding (tests/magnetic/test_magnetic_plant.cpp, test_fast_rcac_block.cpp).
#pragma once

#include "rcac/reference/systems/magnetic/rcac.hpp"
#include "rcac/scenario/systems/magnetic.hpp"

#include <Eigen/Dense>

namespace rcac::fast::magnetic {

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

/// The fast kernels of reference::magnetic::RcacBlock: P kept as its lower triangle, with the
/// RLS step's work vectors.
class FastRcacKernels {
 public:
  using Input = magnetic::Input;
  explicit FastRcacKernels(Eigen::Index phi_dim) : Pphi_(phi_dim), v_(phi_dim) {}
  /// P, both triangles, from the lower one.
  static Eigen::MatrixXd full_P(const Eigen::MatrixXd& P_lower) { return P_lower.selfadjointView<Eigen::Lower>(); }
  Input retrospective(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::VectorXd& z, const Eigen::VectorXd& u_prev,
                      const Eigen::VectorXd& R_Z_diag, const Eigen::VectorXd& R_U_diag) const {
    return retrospective_control(H, z, u_prev, R_Z_diag, R_U_diag);
  }
  void rls(Eigen::MatrixXd& Theta, Eigen::MatrixXd& P_lower, const Eigen::VectorXd& phi, const Input& u_hat,
           rcac::magnetic::RlsNormalization n) {
    rls_step_lower(Theta, P_lower, phi, u_hat, n, Pphi_, v_);
  }

 private:
  Eigen::VectorXd Pphi_, v_;
};

/// System B's fast RCAC controller: the reference's step over the fast kernels.
using RcacBlock = reference::magnetic::RcacBlock<double, FastRcacKernels>;

}  // namespace rcac::fast::magnetic
