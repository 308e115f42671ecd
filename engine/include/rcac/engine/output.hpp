// The files and lines every command writes: the record of the command line, output directories
// written atomically, progress, run summaries, trace.csv and manifests.
#pragma once

#include "rcac/engine/engine.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace rcac::engine {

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
/// space than that, before any work (a full disk is found up front, not after a long run).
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

/// One line of a run summary's text: "  label", padded to 22 columns, then the text.
std::string summary_line(const std::string& label, const std::string& text);

/// %.*g
std::string format_g(double x, int digits = 6);

}  // namespace rcac::engine
