// Gragg–Bulirsch–Stoer extrapolation integrator for the reference path.
//
// Why extrapolation: a 50-digit run needs local errors near 1e-40. A fifth-order pair would need
// ~1e8 steps per second of simulated time; extrapolation raises its order with the precision asked
// for (order 2j after j rows), so one sample interval of 0.1 s takes one or two steps of ~10–16 rows.
// Method (Hairer, Nørsett, Wanner, Solving ODEs I, II.9): the modified midpoint rule with n_j = 2j
// substeps (the Deuflhard sequence), Aitken–Neville extrapolation in (H/n_j)² towards H/n → 0,
// error estimate |T_jj − T_j,j−1| per component, scaled by tol (1 + |x_i|). Convergence against the
// tolerance is shown by the proof check integrator_convergence (proofs_checks/sgcmg/proof_dynamics.cpp).
#pragma once

#include "rcac/reference/scalar.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcac::reference {

struct IntegratorStats {
  long rhs_evaluations = 0;
  long accepted_steps = 0;
  long rejected_steps = 0;
  int max_rows_used = 0;
};

/// The reference path's default tolerance, every system: ε^(5/6), e.g. 1e-16 in long double,
/// 1e-42 in mp50, 1e-84 in mp100 (docs/MODEL.md §5).
template <class T> T default_extrapolation_tolerance() { return eps_five_sixths<T>(); }

template <class T> class ExtrapolationIntegrator {
 public:
  /// tolerance: relative and absolute per component; max_rows: rows of the extrapolation table.
  explicit ExtrapolationIntegrator(T tolerance, int max_rows = 18)
      : tol_(tolerance), max_rows_(max_rows) {
    if (!(tolerance > T(0))) throw std::invalid_argument("integrator tolerance must be > 0");
  }

  static std::string method() { return "gragg-bulirsch-stoer (modified midpoint, n_j = 2j, Aitken-Neville)"; }
  const T& tolerance() const { return tol_; }
  int max_rows() const { return max_rows_; }
  const IntegratorStats& stats() const { return stats_; }

  /// One sample interval of the sampled-data loop (reference/sampled_data_loop.hpp).
  template <class F, class Interval> void advance(const F& f, VecX<T>& x, const Interval& iv) {
    x = integrate(f, x, iv.t0, iv.t1);
  }

  /// Integrates ẋ = f(t, x) from t0 to t1 and returns x(t1); f(t, x, ẋ) writes ẋ (the sampled-data
  /// loop binds the held control u, so f is the plant's f(t, x, u)).
  template <class F> VecX<T> integrate(const F& f, VecX<T> x, const T& t0, const T& t1) {
    using std::abs;
    T t = t0;
    // h_proposed carries over between calls (the sample intervals are alike); h is the step tried.
    if (!(h_proposed_ > T(0))) h_proposed_ = t1 - t0;
    int failures = 0;
    long steps_here = 0;
    while (t < t1) {
      // A solution that needs this many steps in one call has blown up (or is stiff): stop, do not hang.
      if (++steps_here > 20000) throw std::runtime_error("extrapolation integrator: more than 20000 steps in one interval");
      T h = h_proposed_;
      bool last = false;
      if (t + h >= t1 || (t1 - (t + h)) < T(1e-3) * h) {
        h = t1 - t;
        last = true;
      }
      const VecX<T> f0 = eval(f, t, x);
      ++stats_.rhs_evaluations;
      bool accepted = false;
      T err = T(0);
      int j = 0;
      std::vector<VecX<T>> previous_row, row;  // T_{j−1, 0..j−1} and T_{j, 0..j}
      for (; j < max_rows_; ++j) {
        const int n_j = 2 * (j + 1);
        row.assign(1, modified_midpoint(f, t, x, f0, h, n_j));  // T_{j,0}
        // Aitken–Neville: T_{j,m} = T_{j,m−1} + (T_{j,m−1} − T_{j−1,m−1}) / ((n_j / n_{j−m})² − 1)
        for (int m = 1; m <= j; ++m) {
          const T ratio = T(n_j) / T(2 * (j - m + 1));
          row.push_back(row[m - 1] + (row[m - 1] - previous_row[m - 1]) / (ratio * ratio - T(1)));
        }
        if (j >= 1) {
          err = scaled_error(row[j], row[j - 1], x);
          if (err <= T(1)) {
            accepted = true;
            break;
          }
        }
        previous_row.swap(row);
      }
      if (!accepted) {
        ++stats_.rejected_steps;
        if (++failures > 60) throw std::runtime_error("extrapolation integrator: step size underflow");
        h_proposed_ = h * T(0.25);
        continue;
      }
      failures = 0;
      ++stats_.accepted_steps;
      stats_.max_rows_used = std::max(stats_.max_rows_used, j + 1);
      x = row[j];
      t = last ? t1 : T(t + h);
      // Step size: aim to converge around row target_row_; grow when convergence came early.
      const int target_row = std::max(3, max_rows_ / 2);
      T factor = T(1);
      if (j + 1 < target_row) factor = T(2);
      else if (j + 1 > target_row) factor = T(0.6);
      if (!last) h_proposed_ = h * factor;
      else if (h >= h_proposed_ * T(0.5))  // a truncated last step says little about the step size
        h_proposed_ = std::min(T(h_proposed_ * factor), T(T(4) * (t1 - t0)));
    }
    return x;
  }

 private:
  template <class F> static VecX<T> eval(const F& f, const T& t, const VecX<T>& x) {
    VecX<T> xdot(x.size());
    f(t, x, xdot);
    return xdot;
  }

  template <class F>
  VecX<T> modified_midpoint(const F& f, const T& t0, const VecX<T>& x0, const VecX<T>& f0, const T& H, int n) {
    const T h = H / T(n);
    VecX<T> z_prev = x0;
    VecX<T> z = x0 + h * f0;
    for (int m = 1; m < n; ++m) {
      VecX<T> z_next = z_prev + T(2) * h * eval(f, T(t0 + T(m) * h), z);
      z_prev = std::move(z);
      z = std::move(z_next);
    }
    stats_.rhs_evaluations += n - 1;
    return z;  // n even: an expansion in even powers of h (Gragg)
  }

  T scaled_error(const VecX<T>& a, const VecX<T>& b, const VecX<T>& x) const {
    using std::abs;
    T worst = T(0);
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      const T scale = tol_ * (T(1) + std::max(abs(x(i)), abs(a(i))));
      worst = std::max(worst, T(abs(a(i) - b(i)) / scale));
    }
    return worst;
  }

  T tol_;
  int max_rows_;
  T h_proposed_ = T(0);
  IntegratorStats stats_;
};

/// What a reference run reports of its integrator: the method, the tolerance and table size it
/// ran with, its work.
template <class T> struct ExtrapolationRecord {
  std::string method;
  T tolerance = T(0);
  int max_rows = 0;
  IntegratorStats stats;
};

template <class T> ExtrapolationRecord<T> record_of(const ExtrapolationIntegrator<T>& integrator) {
  return {ExtrapolationIntegrator<T>::method(), integrator.tolerance(), integrator.max_rows(), integrator.stats()};
}

}  // namespace rcac::reference
