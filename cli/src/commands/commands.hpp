// The rcac commands, one file each: its options and help (CLI11), the engine call, and what it
// prints. app.cpp builds the top-level command line from these and dispatches to the one named.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace rcac::cli {

/// A command (or sub-command) as app.cpp dispatches it: its CLI11 node and what runs when it was
/// named on the command line (returns the exit status).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// What each command's definition is given.
struct CommandContext {
  /// Define the options and help texts. Only the command named on the command line gets them:
  /// building all of them took longer than a whole fast run (docs/SPEED.md, "Whole process").
  bool define = true;
  std::string status_help;  ///< the exit-status footer of every --help
};

std::vector<Command> add_run(CLI::App& app, const CommandContext& c);
std::vector<Command> add_sweep(CLI::App& app, const CommandContext& c);
std::vector<Command> add_scenario(CLI::App& app, const CommandContext& c);  ///< scenario show, scenario list
std::vector<Command> add_eval(CLI::App& app, const CommandContext& c);
std::vector<Command> add_golden(CLI::App& app, const CommandContext& c);    ///< golden generate, golden verify
std::vector<Command> add_compare(CLI::App& app, const CommandContext& c);

/// The --precision help of run and sweep.
extern const char* const kPrecisionHelp;

}  // namespace rcac::cli
