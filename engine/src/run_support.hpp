// What every engine does around a run, whatever the system and the precision: the tolerance
// checks, the precision fields of the outcome, the trace rows, divergence and the Θ snapshots as
// decimal strings.
#pragma once

#include "numeric_io.hpp"
#include "rcac/engine/engine.hpp"
#include "rcac/reference/scalar.hpp"
#include "rcac/reference/trace_column.hpp"

#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>

namespace rcac::engine {

/// The integrator tolerance asked for by --tolerance (0 if none), checked: in (0, 1), and not below
/// the working precision's resolution, which the integrator could not meet (it would grind through
/// its step budget and report a false divergence). `remedy` says what to do instead.
template <class T> T requested_tolerance(const RunRequest& rq, const Scenario& sc, const std::string& remedy) {
  T tol = T(0);
  if (!rq.tolerance.empty()) {
    tol = parse_decimal<T>(rq.tolerance, "tolerance");
    if (!(tol > T(0)) || !(tol < T(1))) throw InputError("tolerance", "must be > 0 and < 1, got " + rq.tolerance);
  }
  const T eps = std::numeric_limits<T>::epsilon();
  char eps_text[32];
  std::snprintf(eps_text, sizeof eps_text, "%.3g", static_cast<double>(eps));
  const std::string why = " is below the resolution of " + precision_name<T>() + " (epsilon " + eps_text + "); " + remedy;
  if (tol > T(0) && tol < eps) throw InputError("tolerance", rq.tolerance + why);
  if (!(tol > T(0)) && sc.integrator_tolerance > 0 && T(sc.integrator_tolerance) < eps)
    throw InputError("integrator_tolerance", "is" + why);
  return tol;
}

/// A path's run settings (a LoopSettings) with what the run request asks of the loop: its
/// length, the Θ snapshots and the progress.
template <class Settings> Settings loop_settings(const RunRequest& rq) {
  Settings st;
  st.max_intervals = rq.max_intervals;
  st.Theta_snapshot_steps = rq.Theta_steps;
  st.progress = rq.progress;
  return st;
}

/// path, precision and digit counts of T.
template <class T> void set_precision(RunOutcome& o, const std::string& path) {
  o.path = path;
  o.precision = precision_name<T>();
  o.digits = std::numeric_limits<T>::max_digits10;
  o.digits10 = std::numeric_limits<T>::digits10;
}

/// The integrator of a reference run (reference::ExtrapolationRecord<T>) in its outcome: the
/// tolerance used, also as text in T, and the manifest's integrator block.
template <class Record> void set_reference_integrator(RunOutcome& o, const Record& r) {
  o.tolerance = static_cast<double>(r.tolerance);
  o.tolerance_text = to_decimal(r.tolerance);
  o.integrator = {{"method", r.method},
                 {"tolerance", o.tolerance_text},
                 {"tolerance_meaning", "relative and absolute per component: |err_i| <= tol (1 + |x_i|), restarted every sample"},
                 {"max_rows", r.max_rows},
                 {"stats",
                  {{"rhs_evaluations", r.stats.rhs_evaluations},
                   {"accepted_steps", r.stats.accepted_steps},
                   {"rejected_steps", r.stats.rejected_steps},
                   {"max_rows_used", r.stats.max_rows_used}}}};
}

/// The integrator of a fast run (fast::Dopri5Record) in its outcome: rtol as the tolerance, and
/// the manifest's integrator block.
template <class Record> void set_fast_integrator(RunOutcome& o, const Record& r) {
  o.tolerance = r.options.rtol;
  o.tolerance_text = to_decimal(r.options.rtol);
  o.integrator = {{"method", r.method},
                 {"rtol", to_decimal(r.options.rtol)},
                 {"atol", to_decimal(r.options.atol)},
                 {"tolerance", to_decimal(r.options.rtol)},
                 {"tolerance_meaning", "|err_i| <= atol + rtol max(|x_i|, |x_i,new|) per component, restarted every sample"},
                 {"max_steps_per_interval", r.options.max_steps_per_interval},
                 {"stats",
                  {{"rhs_evaluations", r.stats.rhs_evaluations},
                   {"accepted_steps", r.stats.accepted_steps},
                   {"rejected_steps", r.stats.rejected_steps}}}};
}

/// The metric series of every sample and, if `rows` (RunRequest::trace), one trace row per sample
/// (the system's trace_channels give the columns and values). Formatting every value is most of
/// a short fast run's time, so a run that writes no trace does not do it.
template <class Sample, class Channels> void add_trace_row(RunOutcome& o, const Sample& s, Channels&& channels, bool rows) {
  if (rows) {
    std::vector<std::string> row;
    row.reserve(o.trace.columns.size());
    channels(s, [&](const reference::TraceColumn& c, const auto& value) {
      row.push_back(c.is_step ? std::to_string(s.k) : to_decimal(value));
    });
    o.trace.rows.push_back(std::move(row));
  }
  o.t_s.push_back(static_cast<double>(s.t_s));
  o.phi_eig_deg.push_back(static_cast<double>(s.phi_eig_deg));
}
template <class Sample, class Channels>
void add_trace_rows(RunOutcome& o, const std::vector<Sample>& samples, Channels&& channels, bool rows) {
  if (rows) o.trace.rows.reserve(samples.size());
  for (const Sample& s : samples) add_trace_row(o, s, channels, rows);
}

/// What every run adapter reports alike from its run's result (r.diverged, r.divergence_reason,
/// r.Theta_snapshots): whether the run diverged and why, and Θ: its size, the layout of its vector,
/// and the snapshots k → Θ_{k+1} as decimal strings.
template <class Result> void add_run_end(RunOutcome& o, const Result& r, int Theta_dim, std::string Theta_layout) {
  o.diverged = r.diverged;
  o.divergence_reason = r.divergence_reason;
  o.Theta_dim = Theta_dim;
  o.Theta_layout = std::move(Theta_layout);
  for (const auto& [k, Theta] : r.Theta_snapshots) {
    std::vector<std::string> v;
    for (Eigen::Index i = 0; i < Theta.size(); ++i) v.push_back(to_decimal(Theta(i)));
    o.Theta_snapshots[k] = std::move(v);
  }
}

}  // namespace rcac::engine
