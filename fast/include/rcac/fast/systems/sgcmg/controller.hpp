// System A's RCAC controller in the fast path (docs/MODEL.md §4).
//
// The configuration, the update timing, the ordering and the dense update (all A-1
// forms, both A-2 control terms) are the reference templates at T = double
// (reference/systems/sgcmg/rcac.hpp). What is the fast path's own is the structured update
// (structured_rls.hpp), used for the filtered cost (A-2 default) with a stable covariance form (A-1
// not literal); the benchmark that keeps it here is BM_FastRcacStepStructured against
// BM_ReferenceRcacUpdateDoubleSymmetric (bench/sgcmg.cpp).
#pragma once

#include "rcac/fast/systems/sgcmg/structured_rls.hpp"
#include "rcac/fast/systems/sgcmg/types.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"

#include <Eigen/Dense>

#include <memory>
#include <optional>
#include <string>

namespace rcac::fast::sgcmg {

using RcacConfig = reference::sgcmg::RcacConfig<double>;

/// The structured update is exact for the filtered cost; Literal must stay literal.
inline bool structured_applicable(const RcacConfig& c) {
  return c.options.control_term == rcac::sgcmg::ControlTerm::Filtered &&
         c.options.covariance_update != CovarianceUpdate::Literal;
}

/// The controller in the loop: holds Θ, P (structured, or the reference controller at double) and φ.
/// step() allocates nothing on the structured update.
class Controller {
 public:
  /// allow_structured = false forces the dense reference update (for comparisons).
  explicit Controller(const RcacConfig& c, bool allow_structured = true);

  /// z_k → u_k (and Θ_{k+1}, P_{k+1}), with as reference::sgcmg::rcac_step.
  void step(int k, const Vec7& z, SmallVec& u);

  bool structured() const { return structured_ != nullptr; }
  /// "structured-svd/symmetric/filtered", "dense/literal/filtered", …: recorded with every run.
  std::string update_name() const;
  const RcacConfig& config() const { return c_; }
  /// Θ and P now, dense (converted from the structured form if that is in use). Allocates.
  Eigen::VectorXd Theta() const;
  Eigen::MatrixXd P() const;

 private:
  RcacConfig c_;
  std::unique_ptr<StructuredRls<double>> structured_;
  std::optional<reference::sgcmg::RcacController<double>> dense_;
  Eigen::VectorXd phi_, phi_prev_;  // structured path: φ_k, φ_{k−1}
  Eigen::VectorXd u_prev_;
};

}  // namespace rcac::fast::sgcmg
