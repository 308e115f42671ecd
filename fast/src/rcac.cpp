#include "rcac/fast/rcac.hpp"

namespace rcac::fast {

using Eigen::MatrixXd;
using Eigen::VectorXd;

RcacConfig make_rcac_config(const Scenario& s) {
  RcacConfig c;
  c.l_u = control_dim(s);
  c.l_z = kPerformanceDim;
  c.n_c = s.n_c;
  c.eta_z = s.eta_z;
  c.eta_u = s.eta_u;
  c.eta_theta = s.eta_theta;
  c.k_w = s.k_w;
  c.H = target_model_H(s);
  c.options = s.options;
  return c;
}

DenseRcacUpdate::DenseRcacUpdate(const RcacConfig& c)
    : c_(c), m_(c.options.control_term == ControlTerm::Filtered ? c.l_z : c.l_z + c.l_u) {
  const int n = c.theta_dim();
  Psi_ = MatrixXd::Zero(m_, n);
  W_inv_ = MatrixXd::Zero(m_, m_);
  if (c.options.control_term == ControlTerm::Filtered) {
    W_inv_.diagonal().setConstant(1 / (c.eta_z + c.eta_u));  // (R_z + R_u)⁻¹
  } else {
    W_inv_.diagonal().head(c.l_z).setConstant(1 / c.eta_z);  // diag(η_z I, η_u I)⁻¹
    W_inv_.diagonal().tail(c.l_u).setConstant(1 / c.eta_u);
  }
  Gamma_.resize(m_, m_);
  Gamma_inv_.resize(m_, m_);
  PsiP_.resize(m_, n);
  U_.resize(n, m_);
  Ut_.resize(m_, n);
  X_.resize(m_, n);
  K_.resize(n, m_);
  KW_.resize(n, m_);
  KPsi_.resize(n, n);
  tmp_.resize(n, n);
  if (c.options.covariance_update == CovarianceUpdate::Joseph) A_.resize(n, n);
  y_ = VectorXd::Zero(m_);
  innovation_.resize(m_);
  sol_.resize(m_);
  u_f_.resize(c.l_z);
  dtheta_.resize(n);
  ldlt_ = Eigen::LDLT<MatrixXd>(m_);
  lu_ = Eigen::PartialPivLU<MatrixXd>(m_);
}

void DenseRcacUpdate::update(VectorXd& theta, MatrixXd& P, const VectorXd& phi_prev,
                             const Eigen::Ref<const VectorXd>& u_prev, const Eigen::Ref<const VectorXd>& z,
                             const VectorXd& phi) {
  const int l_u = c_.l_u, l_z = c_.l_z, p = c_.phi_dim();
  // (A.34) Φ_{f,k} = H Φ_{k−1}, Φ_{k−1} = φ_{k−1}ᵀ ⊗ I (A.26): column c·l_u + a is φ_c H e_a.
  // (One nonzero term per entry, so this equals H * regressor_matrix(φ) bit for bit.)
  for (int col = 0; col < p; ++col)
    for (int a = 0; a < l_u; ++a) Psi_.block(0, col * l_u + a, l_z, 1) = c_.H.col(a) * phi_prev(col);
  u_f_.noalias() = c_.H * u_prev;  // u_{f,k} = H u_{k−1}
  if (c_.options.control_term == ControlTerm::Filtered) {
    y_ = -(c_.eta_z / (c_.eta_z + c_.eta_u)) * (z - u_f_);  // (A.30): (R_z+R_u)⁻¹ R_z (z − u_f)
  } else {
    // A-2 as printed: Ψ = [Φ_f; Φ_k], y = [u_f − z; 0].
    for (int col = 0; col < p; ++col)
      for (int a = 0; a < l_u; ++a) {
        Psi_.block(l_z, col * l_u + a, l_u, 1).setZero();
        Psi_(l_z + a, col * l_u + a) = phi(col);
      }
    y_.head(l_z) = u_f_ - z;
  }
  // Γ = W⁻¹ + Ψ P Ψᵀ (A.30), in the order of reference::weighted_rls_step.
  PsiP_.noalias() = Psi_ * P;
  Gamma_.noalias() = PsiP_ * Psi_.transpose();
  Gamma_ += W_inv_;
  innovation_.noalias() = Psi_ * theta;
  innovation_ -= y_;
  switch (c_.options.covariance_update) {
    case CovarianceUpdate::Literal: {
      // As printed, left to right with an explicit Γ⁻¹ (MATLAB's P*Phi'*inv(Gamma)*Phi*P): no
      // symmetrization. Eigen's inverse() of a dynamic matrix is PartialPivLU(Γ).inverse().
      lu_.compute(Gamma_);
      Gamma_inv_ = lu_.inverse();
      U_.noalias() = P * Psi_.transpose();
      K_.noalias() = U_ * Gamma_inv_;
      dtheta_.noalias() = K_ * innovation_;
      theta -= dtheta_;
      KPsi_.noalias() = K_ * Psi_;
      tmp_.noalias() = KPsi_ * P;
      P -= tmp_;
      return;
    }
    case CovarianceUpdate::Symmetric: {
      U_.noalias() = P * Psi_.transpose();  // P Ψᵀ
      ldlt_.compute(Gamma_);
      sol_ = ldlt_.solve(innovation_);
      dtheta_.noalias() = U_ * sol_;
      theta -= dtheta_;
      Ut_ = U_.transpose();
      X_ = ldlt_.solve(Ut_);
      tmp_.noalias() = U_ * X_;
      P -= tmp_;  // (A.31)
      for (Eigen::Index col = 0; col < P.cols(); ++col)  // P ← ½ (P + Pᵀ)
        for (Eigen::Index row = 0; row < col; ++row) P(row, col) = P(col, row) = (P(row, col) + P(col, row)) / 2;
      return;
    }
    case CovarianceUpdate::Joseph: {
      U_.noalias() = P * Psi_.transpose();
      ldlt_.compute(Gamma_);
      Ut_ = U_.transpose();
      X_ = ldlt_.solve(Ut_);
      K_ = X_.transpose();  // K = U Γ⁻¹
      dtheta_.noalias() = K_ * innovation_;
      theta -= dtheta_;
      A_.setIdentity();
      A_.noalias() -= K_ * Psi_;
      tmp_.noalias() = A_ * P;
      P.noalias() = tmp_ * A_.transpose();  // (I − KΨ) P (I − KΨ)ᵀ
      KW_.noalias() = K_ * W_inv_;
      P.noalias() += KW_ * K_.transpose();  // + K W⁻¹ Kᵀ
      return;
    }
  }
}

RcacStepResult rcac_step(const RcacConfig& c, int k, const VectorXd& theta, const MatrixXd& P,
                         const VectorXd& phi_prev, const VectorXd& u_prev, const VectorXd& z, const VectorXd& phi) {
  RcacStepResult r{theta, P, VectorXd()};
  const auto law = [&](const VectorXd& th) -> VectorXd {
    if (k < c.k_w) return VectorXd::Zero(c.l_u);  // (A.24–A.25)
    return Eigen::Map<const MatrixXd>(th.data(), c.l_u, c.phi_dim()) * phi;
  };
  if (c.options.theta_for_control == ThetaForControl::Printed) r.u = law(theta);
  if (updates_at(c, k)) {
    DenseRcacUpdate upd(c);
    upd.update(r.theta_next, r.P_next, phi_prev, u_prev, z, phi);
  }
  if (c.options.theta_for_control == ThetaForControl::Updated) r.u = law(r.theta_next);
  return r;
}

Controller::Controller(const RcacConfig& c, bool allow_structured) : c_(c) {
  if (c.H.rows() != c.l_z || c.H.cols() != c.l_u) throw std::invalid_argument("Controller: H must be l_z x l_u");
  const int n = c.theta_dim(), p = c.phi_dim();
  if (allow_structured && structured_applicable(c)) {
    structured_ = std::make_unique<StructuredRls<double>>(c.H, p, c.eta_z, c.eta_u, c.eta_theta,
                                                          c.options.covariance_update);
  } else {
    dense_ = std::make_unique<DenseRcacUpdate>(c);
    theta_ = VectorXd::Zero(n);                         // Θ₀ = 0
    P_ = MatrixXd::Identity(n, n) / c.eta_theta;        // P₀ = R_Θ⁻¹
  }
  phi_ = VectorXd::Zero(p);  // values before k = 0 are zero
  phi_prev_ = VectorXd::Zero(p);
  z_dyn_ = VectorXd::Zero(c.l_z);
  u_prev_ = VectorXd::Zero(c.l_u);
}

std::string Controller::update_name() const {
  return std::string(structured_ ? "structured-svd/" : "dense/") + to_string(c_.options.covariance_update) + "/" +
         to_string(c_.options.control_term);
}

void Controller::control_law(int k, SmallVec& u) {
  u.resize(c_.l_u);
  if (k < c_.k_w) {  // (A.24): u_k = 0 for k < k_w
    u.setZero();
    return;
  }
  if (structured_) structured_->control(phi_, u);  // u = V (M' φ)
  else u.noalias() = Eigen::Map<const MatrixXd>(theta_.data(), c_.l_u, c_.phi_dim()) * phi_;  // (A.25–A.27)
}

void Controller::step(int k, const Vec7& z, SmallVec& u) {
  const int l_u = c_.l_u, l_z = c_.l_z, n_c = c_.n_c;
  u_prev_ = phi_.head(l_u);  // u_{k−1}
  if (c_.options.theta_for_control == ThetaForControl::Printed) control_law(k, u);  // Θ_k
  if (updates_at(c_, k)) {
    if (structured_) {
      structured_->update(phi_prev_, u_prev_, z);
    } else {
      z_dyn_ = z;
      dense_->update(theta_, P_, phi_prev_, u_prev_, z_dyn_, phi_);
    }
  }
  if (c_.options.theta_for_control == ThetaForControl::Updated) control_law(k, u);  // Θ_{k+1}
  // φ_{k+1} = [u_k; u_{k−1} …; z_k; z_{k−1} …] (A.26).
  phi_prev_ = phi_;
  const int base = n_c * l_u;
  phi_.head(l_u) = u;
  phi_.segment(l_u, (n_c - 1) * l_u) = phi_prev_.segment(0, (n_c - 1) * l_u);
  phi_.segment(base, l_z) = z;
  phi_.segment(base + l_z, (n_c - 1) * l_z) = phi_prev_.segment(base, (n_c - 1) * l_z);
}

VectorXd Controller::theta() const { return structured_ ? structured_->theta_dense() : theta_; }
MatrixXd Controller::P() const { return structured_ ? structured_->P_dense() : P_; }

}  // namespace rcac::fast
