// The precision-independent face of one closed-loop run or one component evaluation.
//
// Each working precision is compiled in its own translation unit (cli/src/reference_*.cpp,
// cli/src/fast_engine.cpp); everything above this header sees only strings and doubles, so the
// slow multiprecision templates are instantiated once.
#pragma once

#include "rcac/common/scenario.hpp"
#include "rcac/common/trace.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rcac::cli {

struct RunRequest {
  std::string tolerance;           ///< decimal string; empty: the scenario's, else the path's default
  int max_intervals = -1;          ///< stop after this many sample intervals; −1: the whole scenario
  std::vector<int> theta_steps;    ///< keep Θ_{k+1} after these steps k
  std::function<void(int, int)> progress;  ///< (k, N) once per sample, may be empty
};

struct RunOutcome {
  std::string path;       ///< "reference" or "fast"
  std::string precision;  ///< "double", "long-double", "mp50", "mp100"
  int digits = 17;        ///< significant decimal digits written per value (max_digits10)
  int digits10 = 15;      ///< decimal digits the precision carries (numeric_limits::digits10)
  Table trace;            ///< columns of docs/TRACE_FORMAT.md, values as decimal strings
  std::vector<double> t_s, phi_eig_deg, min_sv;  ///< for the metrics, converted from the samples
  bool diverged = false;
  std::string divergence_reason;
  nlohmann::json integrator;  ///< method, tolerance(s), statistics
  double tolerance = 0;       ///< the integrator tolerance used (rtol for the fast path)
  std::string tolerance_text; ///< the same, in the working precision
  std::map<int, std::vector<std::string>> theta_snapshots;  ///< k → Θ_{k+1} as decimal strings
  int theta_dim = 0;          ///< l_Θ
  std::string rcac_update;    ///< which RCAC update ran
};

/// The trace columns of docs/TRACE_FORMAT.md for this scenario's plant.
std::vector<std::string> trace_columns(const Scenario& s);

// ---- one translation unit each ----
RunOutcome run_reference_double(const Scenario& s, const RunRequest& r);
RunOutcome run_reference_long_double(const Scenario& s, const RunRequest& r);
RunOutcome run_reference_mp50(const Scenario& s, const RunRequest& r);
RunOutcome run_reference_mp100(const Scenario& s, const RunRequest& r);
RunOutcome run_fast(const Scenario& s, const RunRequest& r);

/// `rcac eval`: request (already parsed, "scenario" already resolved into s) → response.
nlohmann::json eval_reference_double(const nlohmann::json& request, const Scenario& s);
nlohmann::json eval_reference_long_double(const nlohmann::json& request, const Scenario& s);
nlohmann::json eval_reference_mp50(const nlohmann::json& request, const Scenario& s);
nlohmann::json eval_fast(const nlohmann::json& request, const Scenario& s);

/// Checks path and precision and fills in the default precision ("long-double" for the reference
/// path, "double" for the fast path). InputError("path"/"precision", …) otherwise.
/// eval = true: the precisions `rcac eval` offers (no mp100).
void resolve_path_precision(std::string& path, std::string& precision, bool eval);

/// Dispatch on path and precision (resolved).
RunOutcome run_engine(const std::string& path, const std::string& precision, const Scenario& s, const RunRequest& r);
nlohmann::json eval_engine(const std::string& path, const std::string& precision, const nlohmann::json& request,
                           const Scenario& s);

}  // namespace rcac::cli
