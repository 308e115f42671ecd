#include "rcac/fast/systems/sgcmg/controller.hpp"

#include <stdexcept>

namespace rcac::fast::sgcmg {

using Eigen::MatrixXd;
using Eigen::VectorXd;

Controller::Controller(const RcacConfig& c, bool allow_structured) : c_(c) {
  if (c.H.rows() != c.l_z || c.H.cols() != c.l_u) throw std::invalid_argument("Controller: H must be l_z x l_u");
  const int p = c.phi_dim();
  if (allow_structured && structured_applicable(c)) {
    structured_ = std::make_unique<StructuredRls<double>>(c.H, p, c.eta_z, c.eta_u, c.eta_Theta,
                                                          c.options.covariance_update);
  } else {
    dense_.emplace(c);
  }
  phi_ = VectorXd::Zero(p);  // values before k = 0 are zero
  phi_prev_ = VectorXd::Zero(p);
  u_prev_ = VectorXd::Zero(c.l_u);
}

std::string Controller::update_name() const {
  return std::string(structured_ ? "structured-svd/" : "dense/") + to_string(c_.options.covariance_update) + "/" +
         to_string(c_.options.control_term);
}

void Controller::step(int k, const Vec7& z, SmallVec& u) {
  if (dense_) {
    u = dense_->step(k, VectorXd(z));
    return;
  }
  const int l_u = c_.l_u, l_z = c_.l_z, n_c = c_.n_c;
  u_prev_ = phi_.head(l_u);  // u_{k−1}
  u.resize(l_u);
  reference::sgcmg::ordered_step(
      c_, k,
      [&] {  // (A.24–A.25): u_k = 0 for k < k_w, else u = V (M' φ)
        if (k < c_.k_w) u.setZero();
        else structured_->control(phi_, u);
      },
      [&] { structured_->update(phi_prev_, u_prev_, z, phi_); });  // φ_k: the next step's φ_{k−1}
  // φ_{k+1} = [u_k; u_{k−1} …; z_k; z_{k−1} …] (A.26).
  phi_prev_ = phi_;
  const int base = n_c * l_u;
  phi_.head(l_u) = u;
  phi_.segment(l_u, (n_c - 1) * l_u) = phi_prev_.segment(0, (n_c - 1) * l_u);
  phi_.segment(base, l_z) = z;
  phi_.segment(base + l_z, (n_c - 1) * l_z) = phi_prev_.segment(base, (n_c - 1) * l_z);
}

VectorXd Controller::Theta() const { return structured_ ? structured_->Theta_dense() : dense_->state().Theta; }
MatrixXd Controller::P() const { return structured_ ? structured_->P_dense() : dense_->state().P; }

}  // namespace rcac::fast::sgcmg
