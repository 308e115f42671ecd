// What each rcac command computes, before anything is printed: the engine's face to the command
// line (cli/), the Python module (python/) and the fuzz targets. Each function takes the command's
// arguments as a struct, checks them (InputError naming the option otherwise), does the work, writes
// the command's files, and returns what the command prints. Progress on long work goes to standard
// error when it is a terminal (output.hpp).
#pragma once

#include "rcac/common/compare.hpp"
#include "rcac/engine/engine.hpp"
#include "rcac/engine/status.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rcac::engine {

/// load_scenario(name_or_path) then apply_overrides(sets), then, if orbits is not empty (--orbits,
/// for a system that flies an orbit: orbit_period_s), duration_s = N orbits rounded up to whole samples.
Scenario load_scenario_with_overrides(const std::string& name_or_path, const std::vector<std::string>& sets,
                                      const std::string& orbits = "");

// ---- run ----
struct RunArgs {
  std::string scenario = default_scenario_name();
  std::string path = "reference";
  std::string precision;  ///< empty: the path's default
  std::vector<std::string> sets;
  std::string out;
  std::string tolerance;
  std::string orbits;  ///< --orbits N (a system that flies an orbit): the run length in orbits
  bool json = false;   ///< --json (printing only)
};

/// What `rcac run` computes, before it prints: the scenario, the outcome and the summary (the
/// --json object; with --out also written to DIR).
struct RunResult {
  Scenario scenario;
  RunOutcome outcome;
  nlohmann::json summary;
};
/// What a caller other than the command line asks of a run (the Python module, python/).
struct RunCommandOptions {
  bool trace_rows = false;       ///< build the decimal trace rows even without --out
  std::vector<int> Theta_steps;  ///< keep Θ_{k+1} after these steps k
  /// nullopt: the command line's "k/N" printer; else this (may be empty).
  std::optional<std::function<void(int, int)>> progress;
};
RunResult run_command(const RunArgs& a, const RunCommandOptions& opt = {});

// ---- eval ----
struct EvalArgs {
  std::string path = "reference";
  std::string precision;
  std::string request_file;  ///< empty or "-": standard input
  bool lines = false;        ///< --lines: one request per line, one response per line
  int jobs = 1;              ///< --lines --jobs N: lines evaluated at once, one thread each
};
/// `rcac eval`: the request from a.request_file, or `in` if that is empty or "-"; one response line
/// (or, with --lines, one per request line, in order, each as soon as it is ready) on `out`. Returns
/// the exit status: 0, or kExitBadInput if some line of --lines failed.
int eval_command(const EvalArgs& a, std::istream& in, std::ostream& out);
/// The response of `rcac eval` to the request text (path and precision as --path, --precision).
nlohmann::json eval_request_text(const std::string& text, std::string path, std::string precision);
/// `rcac eval --lines` for one line (numbered from 1): the response, or in its place
/// {"line": N, "error": {"field": …, "reason": …}} if the line is not a valid request; `failed` says which.
nlohmann::json eval_line(const std::string& line, long line_number, const std::string& path,
                         const std::string& precision, bool& failed);

// ---- golden ----
struct GoldenGenerateArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string precision = "mp50";
  std::string tolerance;
  std::string duration;
  std::string orbits;       ///< --orbits N (a system that flies an orbit): the run length in orbits
  std::string Theta_steps;  ///< --Theta-steps: steps k at which Θ_{k+1} is stored
  std::string certify_precision = "none";
  std::string certify_tolerance;
  double certify_window_s = 10;
  std::string out;
};
/// A golden dataset as `rcac golden generate` wrote it to a.out.
struct GoldenGenerated {
  Scenario scenario;
  RunOutcome outcome;
  nlohmann::json summary;        ///< as run_command's
  nlohmann::json certification;  ///< the manifest's "certification" (null without --certify-precision)
};
GoldenGenerated golden_generate(const GoldenGenerateArgs& a);

struct GoldenVerifyArgs {
  std::string dir;
  std::string precision;  ///< empty: the manifest's
  int samples = 10;       ///< sample intervals re-simulated
};
/// What `rcac golden verify` checked, when every check passed (VerifyError naming the file otherwise).
struct GoldenVerified {
  std::vector<std::string> files;  ///< the files whose SHA-256 and size matched
  size_t trace_rows = 0, trace_columns = 0;
  int samples = 0;                 ///< K: sample intervals re-simulated (k = 0..K)
  std::string path, precision;     ///< of the re-simulation
  bool same_precision = true;      ///< the manifest's precision (else agreement to that precision only)
  double tolerance = 0;            ///< rtol = atol of the agreement
  double min_digits = 0;           ///< the fewest digits of agreement over the channels
};
GoldenVerified golden_verify(const GoldenVerifyArgs& a);

/// A golden (or run --out) directory as `rcac golden verify` reads it before its checks of form and
/// its re-simulation: the manifest (complete), its scenario, and every listed file, each checked
/// against its SHA-256 and size. VerifyError naming the file otherwise.
struct GoldenCase {
  nlohmann::json manifest;
  Scenario scenario;
  bool golden = false;                  ///< kind "golden" (Theta.csv present), else a run --out
  std::map<std::string, Table> tables;  ///< file name → table
};
GoldenCase read_golden_case(const std::string& dir);
/// The same from texts: the manifest's, and read_file(name) for each file it lists (dir only names
/// the directory in messages). What the fuzz target fuzz_golden_manifest calls.
GoldenCase golden_case_from_texts(const std::string& dir, const std::string& manifest_text,
                                  const std::function<std::string(const std::string&)>& read_file);
/// The checks of form `rcac golden verify` makes before it re-simulates: the trace's columns and
/// rows against the scenario and the manifest, Theta.csv against Theta_steps and Theta_dim.
/// Returns Theta_steps. VerifyError naming the file otherwise.
std::vector<int> check_golden_case(const GoldenCase& g);

// ---- compare ----
struct CompareArgs {
  std::string reference, candidate;
  std::string columns;
  double rtol = 1e-6, atol = 1e-9;
  bool json = false;
  std::string plot;  ///< OUT.png or OUT.svg: digits of agreement of each family against time
};
/// What `rcac compare` computes (and draws, with --plot) before it prints the report.
CompareResult compare_command(const CompareArgs& a);

// ---- sweep ----
struct SweepArgs {
  std::string name;       ///< angle-sweep, inertia-grid, rotated-inertia, passthrough, misalignment
  std::string path = "fast";
  std::string precision;  ///< empty: the path's default
  std::string tolerance;
  std::string step;       ///< empty: the sweep's default grid step (docs/SWEEPS.md)
  std::vector<std::string> sets;
  std::string out;        ///< empty: sweep-NAME
  int jobs = 1;
  /// If set, asked by the calling thread every 0.1 s while the points are computed (for example:
  /// has the user pressed Ctrl-C?). true stops the handing out of points; those computing finish
  /// and are kept, so the same sweep run again resumes, and sweep_command throws SweepStopped.
  std::function<bool()> stop_requested;
};
/// A sweep stopped by SweepArgs::stop_requested.
struct SweepStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// What `rcac sweep` wrote to dir ({table.csv, timing.csv, manifest.json}), for its report. On an MPI
/// rank other than 0 the sweep's points are computed for rank 0 and `worker_rank` is set; nothing else.
struct SweepReport {
  bool worker_rank = false;
  std::string name, path, precision, dir;
  size_t points = 0, resumed = 0, computed = 0, settled = 0, diverged = 0;
  int jobs = 1, mpi_processes = 1;
  /// The sweep's watched metric (System A: σ_min(B_CMG), "min sv", N m s/rad), as its definition names it.
  std::string watched_label, watched_unit;
  long smallest_point = -1;           ///< the point of its smallest finite value; −1: none
  std::string smallest;               ///< that value, shortest round-trip decimal
  double below_threshold = 0;         ///< > 0: the runs below it are counted (passthrough: 0.1)
  long below = -1;                    ///< runs with the watched metric < below_threshold; −1 if none is set
  double wall_time_s = 0;
};
SweepReport sweep_command(const SweepArgs& a);

/// True when the environment shows an MPI launcher (OpenMPI, PMIx or PMI variables).
bool launched_by_mpi();

}  // namespace rcac::engine
