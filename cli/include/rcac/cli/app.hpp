// Entry point of the `rcac` command line (docs/CLI.md).
#pragma once

#include "rcac/engine/status.hpp"

#include <string>
#include <vector>

namespace rcac::cli {

using engine::ExitStatus;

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
