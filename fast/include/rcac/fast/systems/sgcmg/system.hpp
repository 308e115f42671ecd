// System A as one unit of the fast path: the loop adaptor for reference/sampled_data_loop.hpp with
// the fast path's own pieces (rearranged plant, Dormand–Prince 5(4), structured RLS), and the
// semantics of the reference path (samples k = 0..N, u_N computed but not integrated, the same
// noise draws, the same divergence rules, the same Sample record and trace channels).
#pragma once

#include "rcac/fast/dopri5.hpp"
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

struct FastSettings {
  double rtol = 0;  ///< 0: the scenario's integrator_tolerance if set, else 1e-10
  double atol = 0;  ///< 0: the scenario's integrator_tolerance if set, else 1e-12
  long max_steps_per_interval = 100000;
  int max_intervals = -1;                  ///< stop after this many intervals; −1: all
  bool allow_structured = true;            ///< false: always the dense update (for comparisons)
  std::vector<int> Theta_snapshot_steps;   ///< steps k after which Θ_{k+1} is kept (allocates there)
  std::function<void(int, int)> progress;  ///< (k, N), once per sample
  /// Each sample as it is taken (may be empty). With keep_samples = false the samples are only
  /// streamed here, not stored: a caller that needs a few numbers per sample then touches a few
  /// kB instead of ~200 kB (which cost more than the simulation in a whole `rcac run`, docs/SPEED.md).
  std::function<void(const Record&)> on_sample;
  bool keep_samples = true;
  bool keep_P_final = true;  ///< false: FastRunResult::P_final left empty (dense P is 62 kB at n_c = 2)
};

struct FastRunResult {
  std::vector<Record> samples;
  std::map<int, Eigen::VectorXd> Theta_snapshots;
  bool diverged = false;
  std::string divergence_reason;
  Dopri5Stats integrator;
  double rtol = 0, atol = 0;
  long max_steps_per_interval = 0;
  std::string integrator_method;
  std::string rcac_update;      ///< which update ran, e.g. "structured-svd/symmetric/filtered"
  Eigen::VectorXd Theta_final;  ///< Θ after the last step (dense)
  Eigen::MatrixXd P_final;      ///< P after the last step (dense, converted from the structured form)
};

FastRunResult simulate(const Scenario& s, const FastSettings& settings = {});

/// Integrator defaults of the fast path.
constexpr double kDefaultRtol = 1e-10, kDefaultAtol = 1e-12;

}  // namespace rcac::fast::sgcmg
