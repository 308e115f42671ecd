// `rcac scenario show|list`: the built-in scenarios as complete JSON files, and their list.
#include "commands.hpp"

#include "rcac/engine/commands.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <iostream>
#include <memory>

namespace rcac::cli {

namespace {

int print_scenario(const std::string& name, const std::vector<std::string>& sets) {
  const Scenario s = engine::load_scenario_with_overrides(name, sets);
  std::cout << scenario_to_json(s).dump(2) << "\n";
  return engine::kExitOk;
}

int print_scenario_list() {
  const std::vector<std::string> names = builtin_scenario_names();
  size_t width = 0;
  for (const std::string& n : names) width = std::max(width, n.size());
  for (const std::string& n : names) {
    const Scenario s = builtin_scenario(n);
    const std::string system = system_name(s.system);
    std::cout << n << std::string(width + 2 - n.size(), ' ') << system << std::string(system.size() < 10 ? 10 - system.size() : 1, ' ')
              << s.description << "\n";
  }
  return engine::kExitOk;
}

}  // namespace

std::vector<Command> add_scenario(CLI::App& app, const CommandContext& c) {
  CLI::App* scen = app.add_subcommand("scenario", "built-in scenarios (docs/MODEL.md §7) as JSON files: list, show");
  scen->require_subcommand(1);
  struct ShowArgs {
    std::string name;
    std::vector<std::string> sets;
  };
  const auto args = std::make_shared<ShowArgs>();
  std::string& show_name = args->name;
  std::vector<std::string>& show_sets = args->sets;
  CLI::App* show = scen->add_subcommand(
      "show", "print a scenario as a complete JSON file (every key, docs/SCENARIO_FORMAT.md); edit it and pass it "
              "to 'rcac run --scenario FILE'");
  CLI::App* list = scen->add_subcommand("list", "list the built-in scenarios with a one-line description");
  if (c.define) {
    show->footer("Example:\n  rcac scenario show slew > my.json && rcac run --scenario my.json\n\n" + c.status_help);
    show->add_option("NAME", show_name, "built-in scenario name or scenario file")->required()->type_name("NAME|FILE");
    show->add_option("--set", show_sets, "override a key before printing (as for run)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);
    list->footer(c.status_help);
    scen->footer(c.status_help);
  }
  return {{show, [args] { return print_scenario(args->name, args->sets); }}, {list, [] { return print_scenario_list(); }}};
}

}  // namespace rcac::cli
