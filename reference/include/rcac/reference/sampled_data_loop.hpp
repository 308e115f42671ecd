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
// An Integrator provides advance(f, x, interval) with f(t, x, ẋ).
#pragma once

#include "rcac/reference/scalar.hpp"

#include <algorithm>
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

}  // namespace rcac
