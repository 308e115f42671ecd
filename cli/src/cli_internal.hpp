// Shared pieces of the rcac commands (internal to rcac_cli_lib).
#pragma once

#include "rcac/cli/engine.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rcac::cli {

/// A golden-verification failure: exit status 4, printed like an InputError.
class VerifyError : public InputError {
 public:
  using InputError::InputError;
};

/// The command line as given (for manifests), set once by main().
const std::vector<std::string>& command_line();
void set_command_line(std::vector<std::string> argv);
std::string command_line_text();

/// An output directory, created if missing (with parents) and checked writable before any work,
/// so a long run does not end in "cannot write". InputError("out", …) otherwise.
struct OutDir {
  std::string path;
  std::vector<std::string> created;  ///< directories this call created (removed again on failure)
};
/// needed_bytes > 0: also refused (InputError "out") when the directory's file system has less free
/// space than that, before any work (issue 12: a full disk is found up front, not after a long run).
OutDir prepare_out_dir(const std::string& dir, double needed_bytes = 0);
/// About how many bytes the trace of s takes in `precision` (rows × columns × characters per value).
double estimated_trace_bytes(const Scenario& s, const std::string& path, const std::string& precision);
/// Writes every (name, content) atomically into dir, the last one (the manifest) last, under an
/// exclusive flock of dir, after removing the previous last file and the temporaries and probes of
/// killed writers. Killed at any moment, dir holds the previous set, data without a manifest (which
/// golden verify refuses), or the new set (tests/cli/kill9.sh). If one write fails, the files
/// written by this call and the directories prepare_out_dir created are removed.
void write_outputs(const OutDir& dir, const std::vector<std::pair<std::string, std::string>>& files);
/// Removes the directories prepare_out_dir created (when the command fails before writing).
void abandon_out_dir(const OutDir& dir);

/// Progress "k/N" on stderr, only when stderr is a terminal (else an empty function).
std::function<void(int, int)> progress_printer(const std::string& label);
/// Ends a progress line left open by a run that stopped early.
void progress_finish();

/// The summary of a run: metrics (docs/MODEL.md §6) and provenance; the --json object of `rcac run`.
nlohmann::json run_summary(const Scenario& s, const RunOutcome& o, double wall_time_s);
/// The same as a human-readable block.
std::string summary_text(const Scenario& s, const RunOutcome& o, const nlohmann::json& summary,
                         const std::string& command = "rcac run");

/// trace.csv text: a provenance comment line, then table_to_csv.
std::string trace_csv_text(const Scenario& s, const RunOutcome& o);

/// The manifest of `rcac run --out` and `rcac golden generate` (docs/CLI.md, "Manifest").
/// files: name → content, each recorded with its SHA-256.
nlohmann::json make_manifest(const std::string& kind, const Scenario& s, const RunOutcome& o,
                             const nlohmann::json& summary,
                             const std::vector<std::pair<std::string, std::string>>& files);
/// Keys every manifest has (checked by `rcac golden verify`).
const std::vector<std::string>& manifest_required_keys();

/// load_scenario(name_or_path) then apply_overrides(sets), then, if orbits is not empty (--orbits,
/// System B only), duration_s = N orbits rounded up to whole samples.
Scenario load_scenario_with_overrides(const std::string& name_or_path, const std::vector<std::string>& sets,
                                      const std::string& orbits = "");

/// %.*g
std::string format_g(double x, int digits = 6);

// ---- the commands ----
struct RunArgs {
  std::string scenario = "nominal";
  std::string path = "reference";
  std::string precision;  ///< empty: the path's default
  std::vector<std::string> sets;
  std::string out;
  std::string tolerance;
  std::string orbits;  ///< --orbits N (System B): the run length in orbits
  bool json = false;
};
int cmd_run(const RunArgs& a);

/// What `rcac run` computes, before it prints: the scenario, the outcome and the summary (the
/// --json object; with --out also written to DIR, as cmd_run does).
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

int cmd_scenario_show(const std::string& name, const std::vector<std::string>& sets);
int cmd_scenario_list();

struct EvalArgs {
  std::string path = "reference";
  std::string precision;
  std::string request_file;  ///< empty or "-": standard input
  bool lines = false;        ///< --lines: one request per line, one response per line
  int jobs = 1;              ///< --lines --jobs N: lines evaluated at once, one thread each
};
int cmd_eval(const EvalArgs& a);
/// The response of `rcac eval` to the request text (path and precision as --path, --precision).
nlohmann::json eval_request_text(const std::string& text, std::string path, std::string precision);
/// `rcac eval --lines` for one line (numbered from 1): the response, or in its place
/// {"line": N, "error": {"field": …, "reason": …}} if the line is not a valid request; `failed` says which.
nlohmann::json eval_line(const std::string& line, long line_number, const std::string& path,
                         const std::string& precision, bool& failed);

struct GoldenGenerateArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string precision = "mp50";
  std::string tolerance;
  std::string duration;
  std::string orbits;       ///< --orbits N (System B): the run length in orbits
  std::string Theta_steps;  ///< --Theta-steps: steps k at which Θ_{k+1} is stored
  std::string certify_precision = "none";
  std::string certify_tolerance;
  double certify_window_s = 10;
  std::string out;
};
int cmd_golden_generate(const GoldenGenerateArgs& a);

struct GoldenVerifyArgs {
  std::string dir;
  std::string precision;  ///< empty: the manifest's
  int samples = 10;       ///< sample intervals re-simulated
};
int cmd_golden_verify(const GoldenVerifyArgs& a);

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

struct CompareArgs {
  std::string reference, candidate;
  std::string columns;
  double rtol = 1e-6, atol = 1e-9;
  bool json = false;
  std::string plot;  ///< OUT.png or OUT.svg: digits of agreement of each family against time
};
int cmd_compare(const CompareArgs& a);
/// What `rcac compare` computes (and draws, with --plot) before it prints the report.
CompareResult compare_command(const CompareArgs& a);

struct SweepArgs {
  std::string name;       ///< angle-sweep, inertia-grid, rotated-inertia, passthrough, misalignment
  std::string path = "fast";
  std::string precision;  ///< empty: the path's default
  std::string tolerance;
  std::string step;       ///< empty: the sweep's default grid step (docs/SWEEPS.md)
  std::vector<std::string> sets;
  std::string out;        ///< empty: sweep-NAME
  int jobs = 1;
};
int cmd_sweep(const SweepArgs& a);

}  // namespace rcac::cli
