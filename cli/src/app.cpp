// The rcac command line: the top-level help, the dispatch to the commands (commands/), and the one
// place where errors become exit statuses and lines on standard error (docs/CLI.md).
#include "rcac/cli/app.hpp"

#include "commands/commands.hpp"
#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <utility>

namespace rcac::cli {

const std::vector<ExitStatusMeaning>& exit_status_meanings() {
  static const std::vector<ExitStatusMeaning> m = {
      {engine::kExitOk, "success; `compare`: within tolerance; `golden verify`: verified"},
      {engine::kExitBeyondTolerance,
       "`compare`: some value beyond tolerance, a reference column missing from the candidate, or different row counts"},
      {engine::kExitBadInput,
       "bad usage or bad input: one line `rcac: error: <field>: <reason>` on standard error, nothing written"},
      {engine::kExitDiverged,
       "`run`, `golden generate`: the closed loop diverged (state not finite, integrator step budget spent, or "
       "\\|ω\\| above `omega_divergence_bound_rad_s`); the summary is printed and the trace so far is written"},
      {engine::kExitGoldenFailed,
       "`golden verify`: a checksum, size, manifest key, CSV format or re-simulation check failed (one line naming "
       "the file)"},
      {engine::kExitInternal, "internal error (a bug; please report the message)"},
  };
  return m;
}

std::string exit_status_help() {
  std::string t = "Exit status:\n";
  for (const ExitStatusMeaning& e : exit_status_meanings()) {
    std::string plain;  // the Markdown without its code quotes and escapes
    for (const char* c = e.meaning; *c; ++c)
      if (*c != '`' && *c != '\\') plain += *c;
    t += "  " + std::to_string(static_cast<int>(e.status)) + " " + plain + "\n";
  }
  return t + "Documentation: docs/CLI.md (commands), docs/SCENARIO_FORMAT.md (scenario keys), docs/TRACE_FORMAT.md "
             "(trace columns).";
}

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

void print_error(const std::string& field_and_reason) {
  std::cout.flush();
  std::cerr << "rcac: error: " << one_line(field_and_reason) << std::endl;
}

int run_app(int argc, char** argv) {
  CLI::App app{
      "rcac " RCAC_VERSION ": retrospective cost adaptive control (RCAC) of spacecraft attitude, a verified numerical "
      "reference implementation.\n\nSystems:\n" + engine::systems_help() + "\n"
      "Commands:\n"
      "  run        one closed-loop run of a scenario: summary (settling time, final error, the system's own "
      "figures), optional trace and manifest\n"
      "  scenario   show a built-in scenario as a complete JSON file (to edit), or list them\n"
      "  eval       evaluate one component (" + engine::eval_component_names() + ") for a JSON request on stdin\n"
      "  golden     generate or verify a golden dataset (trace, Theta snapshots, manifest with checksums)\n"
      "  compare    compare a trace (yours) against a reference trace (e.g. a golden one), channel by channel\n"
      "  sweep      one closed loop per point of a grid (" + engine::sweep_names() + "), on every core\n\n"
      "Examples:\n"
      "  rcac run                                   # nominal scenario, reference path, long double\n"
      "  rcac run --scenario slew --path fast --json\n"
      "  rcac scenario show nominal > my.json       # edit, then: rcac run --scenario my.json\n"
      "  rcac run --set duration_s=20 --set options.covariance_update=joseph --out out/\n"
      "  rcac compare golden/nominal/trace.csv mytrace.csv --rtol 1e-6 --atol 1e-9\n"
      "Run 'rcac <command> --help' for the options of a command.",
      "rcac"};
  // The commands, in the order of `rcac --help`.
  using AddCommand = std::vector<Command> (*)(CLI::App&, const CommandContext&);
  const std::pair<std::string, AddCommand> all[] = {{"run", add_run},   {"sweep", add_sweep},   {"scenario", add_scenario},
                                                    {"eval", add_eval}, {"golden", add_golden}, {"compare", add_compare}};
  // Only the command named on the command line gets its options and help text (CommandContext).
  // Without a known command (rcac --help, a typo), all are built, so the help and the errors are complete.
  const std::string first_arg = argc > 1 ? argv[1] : "";
  bool known_command = false;
  for (const auto& [name, add] : all) known_command = known_command || first_arg == name;
  const std::string status_help = exit_status_help();
  if (!known_command) app.footer(status_help);
  app.set_version_flag("--version", std::string("rcac ") + RCAC_VERSION + " (precisions built: " + engine::precisions_built() + ")");
  app.require_subcommand(1);
  app.get_formatter()->column_width(34);
  std::vector<Command> commands;
  for (const auto& [name, add] : all)
    for (Command& c : add(app, {!known_command || first_arg == name, status_help})) commands.push_back(std::move(c));

  if (argc <= 1) {
    std::cout << app.help();
    print_error("usage: a command is required (run, scenario, eval, golden, compare)");
    return engine::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(std::string("usage: ") + e.what() + " (see rcac --help)");
    return engine::kExitBadInput;
  }

  for (const Command& c : commands)
    if (*c.app) return c.run();
  print_error("usage: a command is required (see rcac --help)");
  return engine::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  engine::set_command_line(std::vector<std::string>(argv, argv + argc));
  try {
    return run_app(argc, argv);
  } catch (...) {
    const engine::Failure f = engine::current_failure();
    print_error(f.text());
    return f.status;
  }
}

}  // namespace rcac::cli
