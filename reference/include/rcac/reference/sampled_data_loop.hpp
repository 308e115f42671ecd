// The sampled-data closed loop (docs/MODEL.md §5), written once for every system, both paths and
// every precision.
//
// At each sample k = 0..N: sample the true state and measure it, form z_k, run the controller step
// (u_k), hold u_k, integrate the plant ẋ = f(t, x, u_k) over [k T_s, (k+1) T_s] with an adaptive
// integrator restarted at the sample, and check for divergence. u_N is computed but not integrated.
//
// A System provides (see reference/systems/sgcmg/system.hpp, fast/.../systems/sgcmg/system.hpp):
//   Scalar, State, Sample                     the working precision, the ODE state, one sample's record
//   State initial_state()
//   Sample sample(int k, const Scalar& t_s, const State& x)   measurement, z_k, metrics (true state)
//   void control(int k, Sample& s)            the controller step: fills s.u
//   void rhs(const Scalar& t, const State& x, const Sample& held, State& xdot) const   f(t, x, u)
//   Scalar omega_norm(const State& x) const   |ω|, for the divergence bound
//   Scalar omega_bound() const                the bound, rad/s
// and, for run_closed_loop, vec Θ of its controller after the last step: Theta_vec().
// An Integrator provides advance(f, x, interval) with f(t, x, ẋ).
#pragma once

#include "rcac/reference/scalar.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcac {

/// One sample interval [t0, t1] = [k T_s, (k+1) T_s]; dt = T_s exactly, for integrators that step
/// in time since the sample.
template <class Scalar> struct SampleInterval {
  Scalar t0, t1, dt;
};

// The settings every closed-loop run of every path reads the same way.

/// What the caller of a closed-loop run asks of it, in every system and path (a path adds its
/// integrator's settings).
struct LoopSettings {
  int max_intervals = -1;                  ///< stop after this many intervals (e.g. the first 60 s of a golden trace); −1: all
  std::vector<int> Theta_snapshot_steps;   ///< samples k after whose controller step vec Θ is kept
  std::function<void(int, int)> progress;  ///< (k, N), once per sample
  /// false: the samples are not stored, only shown to the caller's observer as they are taken (a
  /// caller that needs a few numbers per sample then touches a few kB instead of a whole run's
  /// records, docs/SPEED.md).
  bool keep_samples = true;
};

/// The integrator tolerance of a run: the caller's if > 0, else the scenario's
/// integrator_tolerance if > 0, else the path's default.
template <class T> T run_tolerance(const T& requested, double scenario_tolerance, const T& path_default) {
  return requested > T(0) ? requested : scenario_tolerance > 0 ? T(scenario_tolerance) : path_default;
}

/// The sample intervals N of a run: the scenario's, at most max_intervals (−1: all).
inline int run_intervals(int scenario_intervals, int max_intervals) {
  return max_intervals >= 0 ? std::min(scenario_intervals, max_intervals) : scenario_intervals;
}

/// Whether Θ is kept after the update at sample k (the run's Theta_snapshot_steps).
inline bool is_snapshot_step(const std::vector<int>& snapshot_steps, int k) {
  return std::find(snapshot_steps.begin(), snapshot_steps.end(), k) != snapshot_steps.end();
}

/// How a loop ended: whole, stopped early on request, or diverged (the samples so far are kept).
struct LoopOutcome {
  bool diverged = false;
  std::string divergence_reason;
};

/// What a closed-loop run gives back in every system and path: its samples k = 0..N (up to the
/// divergence, if it diverged), vec Θ after the requested samples, and how it ended.
template <class Sample, class ThetaVector> struct LoopRun {
  std::vector<Sample> samples;
  std::map<int, ThetaVector> Theta_snapshots;  ///< k → vec Θ after the controller step at k
  bool diverged = false;
  std::string divergence_reason;
};

/// Runs samples k = 0..N through the loop; on_sample(sample) is called once per sample, after the
/// controller step and before the divergence checks, so a run that diverges keeps what it computed.
template <class System, class Integrator, class OnSample>
LoopOutcome run_sampled_data_loop(System& system, Integrator& integrator, int N,
                                  const typename System::Scalar& Ts, OnSample&& on_sample) {
  using Scalar = typename System::Scalar;
  using State = typename System::State;
  using std::sqrt;
  LoopOutcome out;
  State x = system.initial_state();
  const Scalar bound = system.omega_bound();
  for (int k = 0; k <= N; ++k) {
    const Scalar t_s = Scalar(k) * Ts;
    typename System::Sample smp = system.sample(k, t_s, x);
    system.control(k, smp);
    on_sample(smp);
    if (!all_finite(smp.u)) {
      out.diverged = true;
      out.divergence_reason = "control u_k is not finite at k = " + std::to_string(k);
      break;
    }
    if (k == N) break;
    const auto f = [&](const Scalar& t, const State& xx, State& xdot) { system.rhs(t, xx, smp, xdot); };
    try {
      integrator.advance(f, x, SampleInterval<Scalar>{t_s, Scalar(Scalar(k + 1) * Ts), Ts});
    } catch (const std::runtime_error& e) {  // step budget spent or step size underflow: the solution blew up
      out.diverged = true;
      out.divergence_reason = std::string(e.what()) + " in interval k = " + std::to_string(k);
      break;
    }
    if (!all_finite(x)) {
      out.diverged = true;
      out.divergence_reason = "state is not finite after interval k = " + std::to_string(k);
      break;
    }
    if (system.omega_norm(x) > bound) {
      out.diverged = true;
      out.divergence_reason = "|omega| exceeds omega_divergence_bound_rad_s after interval k = " + std::to_string(k);
      break;
    }
  }
  return out;
}

/// The sampled-data loop with what every run does around it: N from the scenario's intervals and
/// settings.max_intervals, the stored samples, the Θ snapshots, the progress, and the caller's
/// observe(sample) after each controller step (the system's controller state is then that of
/// sample k). Fills the loop part of `run`.
template <class System, class Integrator, class ThetaVector, class Observe>
void run_closed_loop(System& system, Integrator& integrator, int scenario_intervals, const typename System::Scalar& Ts,
                     const LoopSettings& settings, LoopRun<typename System::Sample, ThetaVector>& run,
                     Observe&& observe) {
  const int N = run_intervals(scenario_intervals, settings.max_intervals);
  if (settings.keep_samples) run.samples.reserve(static_cast<size_t>(N) + 1);
  const LoopOutcome outcome = run_sampled_data_loop(system, integrator, N, Ts, [&](const typename System::Sample& s) {
    if (is_snapshot_step(settings.Theta_snapshot_steps, s.k)) run.Theta_snapshots[s.k] = system.Theta_vec();
    observe(s);
    if (settings.keep_samples) run.samples.push_back(s);
    if (settings.progress) settings.progress(s.k, N);
  });
  run.diverged = outcome.diverged;
  run.divergence_reason = outcome.divergence_reason;
}

}  // namespace rcac
