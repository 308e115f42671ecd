// Dormand–Prince 5(4) with error control (Hairer, Nørsett, Wanner, Solving ODEs I, II.4–II.5;
// the pair of MATLAB's ode45, which the paper used), fixed-size state, no allocation.
//
// Used once per sample interval (advance(), called by reference/sampled_data_loop.hpp): it starts afresh from x(t_k) with a new right-hand side
// (u_k changed), so the FSAL stage is recomputed at the start of every interval; inside it the
// last stage of an accepted step is reused as the first of the next (FSAL). The step is clamped so
// that the last step ends exactly on the sample boundary; no interpolation is needed.
//
// Error norm: max over components of |err_i| / (atol + rtol max(|x_i|, |x_i,new|)) (the max norm,
// stricter than Hairer's RMS norm). Step-size control: h ← h · min(5, max(0.2, 0.9 err^(−1/5))),
// no growth right after a rejection.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rcac::fast {

struct Dopri5Options {
  double rtol = 1e-10;
  double atol = 1e-12;
  long max_steps_per_interval = 100000;  ///< accepted + rejected; exceeded → std::runtime_error
};

struct Dopri5Stats {
  long rhs_evaluations = 0;
  long accepted_steps = 0;
  long rejected_steps = 0;
};

template <int N> class Dopri5 {
 public:
  using State = Eigen::Matrix<double, N, 1>;

  explicit Dopri5(const Dopri5Options& o = {}) : opt_(o) {
    if (!(o.rtol > 0) || !(o.atol >= 0)) throw std::invalid_argument("dopri5: rtol must be > 0 and atol >= 0");
    if (o.max_steps_per_interval < 1) throw std::invalid_argument("dopri5: max_steps_per_interval must be >= 1");
  }
  static std::string method() { return "dormand-prince 5(4), max-norm error control, steps clamped to sample boundaries"; }
  const Dopri5Options& options() const { return opt_; }
  const Dopri5Stats& stats() const { return stats_; }

  /// x ← x(t + dt) for the autonomous ẋ = f(x) (f(x, xdot) writes xdot). Throws std::runtime_error
  /// when the step budget of one interval is spent or the step size underflows (never hangs).
  /// One sample interval of the sampled-data loop: from x(t0) over dt = T_s (exactly; steps are
  /// taken in the time since the sample, so the step control is the same at every sample).
  template <class F, class Interval> void advance(const F& f, State& x, const Interval& iv) { integrate(f, x, iv.t0, iv.dt); }

  /// Integrates ẋ = f(t, x) over [t0, t0 + dt]; f(t, x, ẋ) writes ẋ.
  template <class F> void integrate(const F& f, State& x, double t0, double dt) {
    // Butcher tableau of Dormand & Prince (1980).
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
    // e = b (5th order) − b̂ (4th order)
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                     e6 = 22.0 / 525, e7 = -1.0 / 40;
    if (!(dt > 0)) return;
    if (!(h_ > 0)) h_ = dt;  // the first interval starts with a whole interval and lets control cut it
    f(t0, x, k1_);            // FSAL reset: u changed at the sample
    ++stats_.rhs_evaluations;
    double t = 0;
    long steps = 0;
    bool reject_before = false;
    const double h_min = 16 * std::numeric_limits<double>::epsilon() * dt;
    while (t < dt) {
      if (++steps > opt_.max_steps_per_interval)
        throw std::runtime_error("dopri5: more than " + std::to_string(opt_.max_steps_per_interval) +
                                 " steps in one sample interval");
      const double h_planned = h_;
      double h = h_;
      bool last = false;
      if (t + 1.01 * h >= dt) {  // clamp (or stretch by < 1 %) to land exactly on the boundary
        h = dt - t;
        last = true;
      }
      y_ = x + h * a21 * k1_;
      f(t0 + t + h * (1.0 / 5), y_, k2_);
      y_ = x + h * (a31 * k1_ + a32 * k2_);
      f(t0 + t + h * (3.0 / 10), y_, k3_);
      y_ = x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
      f(t0 + t + h * (4.0 / 5), y_, k4_);
      y_ = x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
      f(t0 + t + h * (8.0 / 9), y_, k5_);
      y_ = x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
      f(t0 + t + h, y_, k6_);
      x_new_ = x + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
      f(t0 + t + h, x_new_, k7_);
      stats_.rhs_evaluations += 6;
      err_vec_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
      double err = 0;
      for (int i = 0; i < N; ++i) {
        const double sc = opt_.atol + opt_.rtol * std::max(std::abs(x(i)), std::abs(x_new_(i)));
        const double ri = std::abs(err_vec_(i)) / sc;
        if (!(ri <= err)) err = ri;  // written so that a NaN propagates (std::max would drop it)
      }
      // A non-finite stage or estimate (overflow, NaN) rejects the step and shrinks h, so a
      // blow-up ends in the step-size underflow or step budget error, never in a NaN "solution".
      if (!std::isfinite(err) || !x_new_.allFinite()) err = std::numeric_limits<double>::infinity();
      double fac = err > 0 ? 0.9 * std::pow(err, -0.2) : 5.0;
      fac = std::min(5.0, std::max(0.2, fac));
      if (err <= 1) {
        ++stats_.accepted_steps;
        x = x_new_;
        k1_ = k7_;  // FSAL
        t = last ? dt : t + h;
        if (reject_before) fac = std::min(fac, 1.0);
        // A clamped last step says little about the step size the dynamics allow: keep the plan.
        h_ = last && h < h_planned ? std::max(h_planned, h * fac) : h * fac;
        reject_before = false;
      } else {
        ++stats_.rejected_steps;
        h_ = h * fac;
        reject_before = true;
        if (!(h_ >= h_min))
          throw std::runtime_error("dopri5: step size underflow (solution not finite or blowing up)");
      }
    }
  }

 private:
  Dopri5Options opt_;
  Dopri5Stats stats_;
  double h_ = 0;  ///< proposed step, carried between intervals (they are alike)
  State k1_, k2_, k3_, k4_, k5_, k6_, k7_, y_, x_new_, err_vec_;
};

}  // namespace rcac::fast
