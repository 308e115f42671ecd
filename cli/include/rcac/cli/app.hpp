// Entry point of the `rcac` command line (docs/CLI.md).
#pragma once

#include <string>
#include <vector>

namespace rcac::cli {

/// Exit statuses of every rcac command (also in `rcac --help` and docs/CLI.md).
enum ExitStatus : int {
  kExitOk = 0,             ///< success; `compare`: within tolerance; `golden verify`: verified
  kExitBeyondTolerance = 1,///< `compare`: some value beyond tolerance, a missing column or row count mismatch
  kExitBadInput = 2,       ///< bad usage or input (one line `rcac: error: <field>: <reason>` on stderr)
  kExitDiverged = 3,       ///< `run` / `golden generate`: the closed loop diverged (trace kept)
  kExitGoldenFailed = 4,   ///< `golden verify`: checksum, completeness, format or re-simulation failed
  kExitInternal = 5,       ///< an unexpected internal error (a bug: please report it)
};

/// Parses argv, runs the command, catches every exception. Returns the exit status.
int main(int argc, char** argv);

/// If an MPI launcher started this process, replaces it (execv, same pid and environment) by the
/// executable `sibling` in this executable's directory; returns only on failure (exit status 2,
/// the error printed) or when no MPI launcher is involved (0).
int become_mpi_sibling_if_launched(char** argv, const char* sibling);

/// Each exit status with its meaning, in docs/CLI.md's Markdown: the one source of the --help footer
/// and of the table in docs/CLI.md (tests/cli/help.sh checks that they agree).
struct ExitStatusMeaning {
  ExitStatus status;
  const char* meaning;
};
const std::vector<ExitStatusMeaning>& exit_status_meanings();

/// The text of the exit statuses, as printed in every --help footer.
std::string exit_status_help();

}  // namespace rcac::cli
