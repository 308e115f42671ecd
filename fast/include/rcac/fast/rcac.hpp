// RCAC (SPEC 4; A, section IV), fast path in double.
//
// Two updates of Θ, P:
//  * DenseRcacUpdate: the arithmetic of reference::rcac_update / weighted_rls_step (all A-1 forms,
//    both A-2 control terms, any P), with workspace allocated once.
//  * StructuredRls (structured_rls.hpp): for the filtered cost (A-2 default) with a stable
//    covariance form (A-1 not Literal), one scalar RLS per nonzero singular value of H.
// Controller picks the structured update when it applies and the dense one otherwise
// follow reference::rcac_step exactly.
#pragma once

#include "rcac/common/scenario.hpp"
#include "rcac/fast/structured_rls.hpp"
#include "rcac/fast/types.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace rcac::fast {

struct RcacConfig {
  int l_u = 4, l_z = kLz, n_c = 2;
  double eta_z = 1, eta_u = 1, eta_theta = 0.01;
  int k_w = 5;
  Eigen::MatrixXd H;  ///< (A.34) G_f = H/q, l_z × l_u
  ErrataOptions options;
  int phi_dim() const { return n_c * (l_u + l_z); }
  int theta_dim() const { return l_u * phi_dim(); }
};

RcacConfig make_rcac_config(const Scenario& s);

/// Whether Θ is updated at step k, as reference::updates_at.
inline bool updates_at(const RcacConfig& c, int k) { return k >= 1 && (c.options.adapt_during_wait || k >= c.k_w); }

/// The structured update is exact for the filtered cost; Literal must stay literal.
inline bool structured_applicable(const RcacConfig& c) {
  return c.options.control_term == ControlTerm::Filtered && c.options.covariance_update != CovarianceUpdate::Literal;
}

/// (A.30–A.31) dense, in double: Ψ = Φ_f (filtered) or [Φ_f; Φ_k] (A-2 unfiltered), then the A-1 form.
class DenseRcacUpdate {
 public:
  explicit DenseRcacUpdate(const RcacConfig& c);
  /// Θ_k, P_k → Θ_{k+1}, P_{k+1} from φ_{k−1}, u_{k−1}, z_k (and φ_k for A-2 unfiltered).
  void update(Eigen::VectorXd& theta, Eigen::MatrixXd& P, const Eigen::VectorXd& phi_prev,
              const Eigen::Ref<const Eigen::VectorXd>& u_prev, const Eigen::Ref<const Eigen::VectorXd>& z,
              const Eigen::VectorXd& phi);

 private:
  RcacConfig c_;
  int m_;  // rows of Ψ
  Eigen::MatrixXd Psi_, W_inv_, Gamma_, Gamma_inv_, PsiP_, U_, Ut_, X_, K_, KPsi_, tmp_, A_, KW_;
  Eigen::VectorXd y_, innovation_, sol_, u_f_, dtheta_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

/// One complete RCAC step as a pure function (the `rcac eval` rcac_step component), dense, for any
/// Θ_k and P_k: (k, Θ_k, P_k, φ_{k−1}, u_{k−1}, z_k, φ_k) → (Θ_{k+1}, P_{k+1}, u_k). Allocates.
struct RcacStepResult {
  Eigen::VectorXd theta_next;
  Eigen::MatrixXd P_next;
  Eigen::VectorXd u;
};
RcacStepResult rcac_step(const RcacConfig& c, int k, const Eigen::VectorXd& theta, const Eigen::MatrixXd& P,
                         const Eigen::VectorXd& phi_prev, const Eigen::VectorXd& u_prev, const Eigen::VectorXd& z,
                         const Eigen::VectorXd& phi);

/// The controller in the loop: holds Θ, P (dense or structured) and φ; step() allocates nothing.
class Controller {
 public:
  /// allow_structured = false forces the dense update (for comparisons).
  explicit Controller(const RcacConfig& c, bool allow_structured = true);

  /// z_k → u_k (and Θ_{k+1}, P_{k+1}), with as reference::rcac_step.
  void step(int k, const Vec7& z, SmallVec& u);

  bool structured() const { return structured_ != nullptr; }
  /// "structured-svd/symmetric", "dense/literal", …: recorded with every run.
  std::string update_name() const;
  const RcacConfig& config() const { return c_; }
  /// Θ and P now, dense (converted from the structured form if that is in use). Allocates.
  Eigen::VectorXd theta() const;
  Eigen::MatrixXd P() const;
  const Eigen::VectorXd& phi() const { return phi_; }  ///< φ_{k+1} after step k

 private:
  void control_law(int k, SmallVec& u);

  RcacConfig c_;
  std::unique_ptr<StructuredRls<double>> structured_;
  std::unique_ptr<DenseRcacUpdate> dense_;
  Eigen::VectorXd theta_;  // dense path only
  Eigen::MatrixXd P_;      // dense path only
  Eigen::VectorXd phi_, phi_prev_, z_dyn_;
  Eigen::VectorXd u_prev_;
};

}  // namespace rcac::fast
