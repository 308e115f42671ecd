#include "rcac/fast/systems/magnetic/rcac_block.hpp"

#include "rcac/reference/systems/magnetic/rcac.hpp"

#include <algorithm>
#include <cmath>

namespace rcac::fast::magnetic {

namespace {
int history_length(const rcac::magnetic::Parameters& p) { return std::max(p.n_c, p.q_g) + 1; }
}  // namespace

RcacBlock::RcacBlock(int l_u, int l_z, const rcac::magnetic::Parameters& p, int horizon)
    : l_u_(l_u), l_z_(l_z), n_c_(p.n_c), q_g_(p.q_g), horizon_(horizon), normalization_(p.rls_normalization),
      fit_(p.retrospective_fit), P0_(p.P0), Theta_(Eigen::MatrixXd::Zero(l_u, p.n_c * (l_u + l_z))),
      P_lower_(Eigen::MatrixXd::Identity(p.n_c * (l_u + l_z), p.n_c * (l_u + l_z)) * p.P0),
      z_(history_length(p), l_z), u_(history_length(p), l_u), phi_(history_length(p), p.n_c * (l_u + l_z)),
      Pphi_(p.n_c * (l_u + l_z)), v_(p.n_c * (l_u + l_z)) {}

Eigen::MatrixXd RcacBlock::P() const { return P_lower_.selfadjointView<Eigen::Lower>(); }

Input RcacBlock::step(const Eigen::Ref<const Eigen::VectorXd>& z_k, const Eigen::Ref<const Eigen::MatrixXd>& H,
                      const Eigen::VectorXd& R_Z_diag, const Eigen::VectorXd& R_U_diag) {
  z_.push_front() = z_k;  // z_[j] = z(k − j)
  // 1–2. û(k − q_g) from z(k − q_g + 1) and u(k − q_g), fitted by Θ φ(k − q_g − 1).
  const int j = q_g_;
  if (u_.size() >= j && z_.size() >= j && phi_.size() >= j) {
    if (fit_ == rcac::magnetic::RetrospectiveFit::Newest) {
      rls_step_lower(Theta_, P_lower_, phi_[j - 1], retrospective_control(H, z_[j - 1], u_[j - 1], R_Z_diag, R_U_diag),
                     normalization_, Pphi_, v_);
    } else {
      window_.push_front({phi_[j - 1], z_[j - 1], u_[j - 1]});
      while (static_cast<int>(window_.size()) > horizon_) window_.pop_back();
      refit_all(H, R_Z_diag, R_U_diag);
    }
  }
  // 3. u(k) = Θ φ(k − 1), φ(k − 1) = [u(k−1); …; u(k−n_c); z(k−1); …; z(k−n_c)] (B.30), zeros
  // before the first sample. u_[i] = u(k−1−i) (u(k) is not pushed yet), z_[i+1] = z(k−1−i).
  Eigen::VectorXd& phi = phi_.push_front();  // phi_[j] = φ(k − 1 − j)
  phi.setZero();
  for (int i = 0; i < n_c_; ++i) {
    if (i < u_.size()) phi.segment(i * l_u_, l_u_) = u_[i];
    if (i + 1 < z_.size()) phi.segment(n_c_ * l_u_ + i * l_z_, l_z_) = z_[i + 1];
  }
  Input u = Theta_ * phi;
  u_.push_front() = u;  // u_[j] = u(k − j)
  return u;
}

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

void RcacBlock::refit_all(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::VectorXd& R_Z_diag,
                          const Eigen::VectorXd& R_U_diag) {
  std::vector<Eigen::VectorXd> phis, u_hats;
  for (const Retrospect& r : window_) {
    if (!(r.phi.squaredNorm() > 0.0)) continue;  // φ = 0 constrains nothing, as in rls_step
    phis.push_back(r.phi);
    u_hats.push_back(retrospective_control(H, r.z, r.u_prev, R_Z_diag, R_U_diag));
  }
  if (phis.empty()) return;
  Theta_ = reference::magnetic::batch_fit<double>(phis, u_hats, P0_, l_u_);
  // The batch fit has no covariance to carry: P is not used under refit_all.
}

}  // namespace rcac::fast::magnetic
