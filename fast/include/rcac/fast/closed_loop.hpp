// The sampled-data closed loop of SPEC section 5, fast path: the semantics of
// reference/closed_loop.hpp (samples k = 0..N, u_N computed but not integrated, the same noise
// draws, the same divergence rules) with Dormand–Prince 5(4) and the structured RCAC update.
#pragma once

#include "rcac/common/scenario.hpp"
#include "rcac/fast/dopri5.hpp"
#include "rcac/fast/types.hpp"

#include <Eigen/Dense>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rcac::fast {

/// One sample of a run. Fixed-size members only, so appending a record never allocates beyond the
/// vector's reserved storage.
struct Record {
  int k = 0;
  double t_s = 0;
  Mat3 R_B;
  Vec3 omega_rad_s;
  SmallVec theta_rad;        ///< gimbal angles (size 0 for thrusters)
  Vec3 omega_meas_rad_s;     ///< ω + noise, what RCAC saw
  Vec7 z;                    ///< (A.23)
  SmallVec u;                ///< u_k: gimbal rates (CMG) or torque (thrusters)
  double phi_eig_deg = 0;    ///< (A.36), true state
  double min_singular_value = 0;  ///< σ_min(B_CMG); NaN for thrusters
};

struct FastSettings {
  double rtol = 0;  ///< 0: the scenario's integrator_tolerance if set, else 1e-10
  double atol = 0;  ///< 0: the scenario's integrator_tolerance if set, else 1e-12
  long max_steps_per_interval = 100000;
  int max_intervals = -1;                  ///< stop after this many intervals; −1: all
  bool allow_structured = true;            ///< false: always the dense update (for comparisons)
  std::vector<int> theta_snapshot_steps;   ///< steps k after which Θ_{k+1} is kept (allocates there)
  std::function<void(int, int)> progress;  ///< (k, N), once per sample
};

struct FastRunResult {
  std::vector<Record> samples;
  std::map<int, Eigen::VectorXd> theta_snapshots;
  bool diverged = false;
  std::string divergence_reason;
  Dopri5Stats integrator;
  double rtol = 0, atol = 0;
  long max_steps_per_interval = 0;
  std::string integrator_method;
  std::string rcac_update;  ///< which update ran, e.g. "structured-svd/symmetric/filtered"
  Eigen::VectorXd theta_final;  ///< Θ after the last step (dense)
  Eigen::MatrixXd P_final;      ///< P after the last step (dense, converted from the structured form)
};

FastRunResult simulate(const Scenario& s, const FastSettings& settings = {});

}  // namespace rcac::fast
