#include "rcac/fast/systems/magnetic/rcac_block.hpp"

#include <cmath>

namespace rcac::fast::magnetic {

void rls_step_lower(Eigen::MatrixXd& Theta, Eigen::MatrixXd& P_lower, const Eigen::VectorXd& phi, const Input& u_hat,
                    rcac::magnetic::RlsNormalization n, Eigen::VectorXd& Pphi, Eigen::VectorXd& v) {
  Pphi.noalias() = P_lower.selfadjointView<Eigen::Lower>() * phi;
  const double phiPphi = phi.dot(Pphi);
  if (!(phiPphi > 0.0)) return;
  const double g = n == rcac::magnetic::RlsNormalization::UnitTerm ? 1.0 + phiPphi : phiPphi;
  v = Pphi / g;
  const Input e = Theta * phi - u_hat;
  Theta.noalias() -= e * v.transpose();
  const Eigen::Index dim = P_lower.rows();
  for (Eigen::Index c = 0; c < dim; ++c) P_lower.col(c).tail(dim - c).noalias() -= Pphi.tail(dim - c) * v(c);
}

Input retrospective_control(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::VectorXd& z,
                            const Eigen::VectorXd& u_prev, const Eigen::VectorXd& R_Z_diag,
                            const Eigen::VectorXd& R_U_diag) {
  using Stacked = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 9, 3>;
  using StackedRhs = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1>;
  const Eigen::Index l_z = H.rows(), l_u = H.cols();
  Stacked A = Stacked::Zero(l_z + l_u, l_u);
  StackedRhs rhs = StackedRhs::Zero(l_z + l_u);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> residual = z - H * u_prev;
  for (Eigen::Index i = 0; i < l_z; ++i) {
    const double w = std::sqrt(R_Z_diag(i));
    A.row(i) = w * H.row(i);
    rhs(i) = -w * residual(i);
  }
  for (Eigen::Index i = 0; i < l_u; ++i) A(l_z + i, i) = std::sqrt(R_U_diag(i));
  return Eigen::HouseholderQR<Stacked>(A).solve(rhs);
}

}  // namespace rcac::fast::magnetic
