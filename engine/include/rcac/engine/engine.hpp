// The precision-independent face of one closed-loop run or one component evaluation, and the
// registry of precisions.
//
// Each working precision is compiled in its own translation unit (engine/src/precisions/*.cpp);
// everything above this header sees only strings and doubles, so the slow multiprecision
// templates are instantiated once.
#pragma once

#include "rcac/common/trace.hpp"
#include "rcac/scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rcac::engine {

struct RunRequest {
  std::string tolerance;           ///< decimal string; empty: the scenario's, else the path's default
  int max_intervals = -1;          ///< stop after this many sample intervals; −1: the whole scenario
  std::vector<int> Theta_steps;    ///< keep Θ_{k+1} (the RCAC parameters) after these steps k
  bool trace = true;               ///< build the decimal trace rows; false: the metric series only (a run with nothing to write)
  std::function<void(int, int)> progress;  ///< (k, N) once per sample, may be empty
};

struct RunOutcome {
  std::string path;       ///< "reference" or "fast"
  std::string precision;  ///< "double", "long-double", "mp50", "mp100"
  int digits = 17;        ///< significant decimal digits written per value (max_digits10)
  int digits10 = 15;      ///< decimal digits the precision carries (numeric_limits::digits10)
  Table trace;            ///< columns of docs/TRACE_FORMAT.md, values as decimal strings; no rows unless RunRequest::trace
  std::vector<double> t_s, phi_eig_deg;  ///< the metrics' series (docs/MODEL.md §6), one value per sample
  bool diverged = false;
  std::string divergence_reason;
  nlohmann::json integrator;  ///< method, tolerance(s), statistics
  double tolerance = 0;       ///< the integrator tolerance used (rtol for the fast path)
  std::string tolerance_text; ///< the same, in the working precision
  std::map<int, std::vector<std::string>> Theta_snapshots;  ///< k → Θ_{k+1} as decimal strings
  int Theta_dim = 0;          ///< l_Θ
  std::string Theta_layout;   ///< what row k of Theta.csv holds, for its header line
  std::string rcac_update;    ///< which RCAC update ran
  /// The system's own results, merged into the run summary (System A: min_singular_value; System
  /// B: per_orbit, settling); null if none.
  nlohmann::json system_report;
};

/// The trace columns of docs/TRACE_FORMAT.md for this scenario's system.
std::vector<std::string> trace_columns(const Scenario& s);

/// The `rcac eval` components of every system, in registration order: "plant, performance, …".
std::string eval_component_names();
/// Their lines of `rcac eval --help`: each request and its response, under a heading per system
/// that says which scenario the request needs.
std::string eval_components_help();
/// The `rcac sweep` names of every system: "angle-sweep, inertia-grid, …".
std::string sweep_names();
/// Their lines of `rcac sweep --help`, one per sweep: "  NAME  the grid; --step in UNIT, default S (N points)".
std::string sweeps_help();
/// The registered systems, a line each for `rcac --help`: "  System A  what it is".
std::string systems_help();
/// Each system's own figures of the run summary, for `rcac run --help`: "System A: …; System B: …".
std::string summary_figures_help();

/// One precision of one path: what it is called, how many digits it carries, and how to run and
/// evaluate in it. The one list is precisions() (engine/src/precisions.cpp).
struct Precision {
  std::string path;       ///< "reference" or "fast"
  std::string name;       ///< "double", "long-double", "mp50", "mp100"
  int digits10 = 0;       ///< decimal digits carried (numeric_limits::digits10)
  std::function<RunOutcome(const Scenario&, const RunRequest&)> run;
  /// `rcac eval` in this precision; empty if not offered.
  std::function<nlohmann::json(const nlohmann::json&, const Scenario&)> eval;
  bool is_default = false;  ///< the path's default precision
};
const std::vector<Precision>& precisions();
/// "reference long-double, reference double, …, fast double": what this rcac was built with
/// (-DRCAC_MULTIPRECISION=OFF leaves out mp50 and mp100); printed by `rcac --version`.
std::string precisions_built();

/// Checks path and precision and fills in the path's default precision. InputError("path" /
/// "precision", …) otherwise. eval = true: only the precisions `rcac eval` offers.
const Precision& resolve_path_precision(std::string& path, std::string& precision, bool eval);

/// Dispatch on path and precision (resolved). (`rcac eval` calls resolve_path_precision(…).eval itself.)
RunOutcome run_engine(const std::string& path, const std::string& precision, const Scenario& s, const RunRequest& r);

}  // namespace rcac::engine
