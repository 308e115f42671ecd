// System A as one unit of the fast path: the loop adaptor for reference/sampled_data_loop.hpp with
// the fast path's own pieces (rearranged plant, Dormand–Prince 5(4), structured RLS), and the
// semantics of the reference path (samples k = 0..N, u_N computed but not integrated, the same
// noise draws, the same divergence rules, the same Sample record and trace channels).
#pragma once

#include "rcac/fast/closed_loop.hpp"
#include "rcac/fast/systems/sgcmg/types.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"
#include "rcac/scenario/scenario.hpp"

#include <Eigen/Dense>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rcac::fast::sgcmg {

/// One sample of a run: the reference path's record at double (fixed sizes: appending a record
/// never allocates beyond the vector's reserved storage).
using Record = reference::sgcmg::Sample<double>;

struct FastSettings : FastLoopSettings {
  bool allow_structured = true;  ///< false: always the dense update (for comparisons)
  /// Each sample as it is taken (may be empty); with keep_samples = false the samples reach only this.
  std::function<void(const Record&)> on_sample;
  bool keep_P_final = true;  ///< false: FastRunResult::P_final left empty (dense P is 62 kB at n_c = 2)
};

struct FastRunResult : LoopRun<Record, Eigen::VectorXd> {
  Dopri5Record integrator;
  std::string rcac_update;      ///< which update ran, e.g. "structured-svd/symmetric/filtered"
  Eigen::VectorXd Theta_final;  ///< Θ after the last step (dense)
  Eigen::MatrixXd P_final;      ///< P after the last step (dense, converted from the structured form)
};

FastRunResult simulate(const Scenario& s, const FastSettings& settings = {});

}  // namespace rcac::fast::sgcmg
