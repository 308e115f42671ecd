// `rcac compare`: a trace (yours) against a reference trace, channel by channel.
#include "commands.hpp"

#include "rcac/engine/commands.hpp"

#include <iostream>
#include <memory>

namespace rcac::cli {

namespace {

int print_compare(const engine::CompareArgs& a) {
  const CompareResult r = engine::compare_command(a);
  if (a.json) std::cout << compare_report_json(r).dump(2) << "\n";
  else std::cout << compare_report_text(r);
  std::cout.flush();
  return r.within_tolerance ? engine::kExitOk : engine::kExitBeyondTolerance;
}

}  // namespace

std::vector<Command> add_compare(CLI::App& app, const CommandContext& c) {
  const auto args = std::make_shared<engine::CompareArgs>();
  engine::CompareArgs& ca = *args;
  CLI::App* cmp = app.add_subcommand("compare", "compare a trace (yours) with a reference trace (e.g. golden), channel by channel");
  if (c.define) {
    const std::string cmp_details =
        "Compare CANDIDATE.csv against REFERENCE.csv (traces, docs/TRACE_FORMAT.md). Columns are matched by name in "
        "any order; extra candidate columns are ignored; rows by index. Per channel: max absolute and relative "
        "difference, digits of agreement (-log10 max_rel), first sample beyond tolerance (|c - r| > atol + rtol |r|). "
        "Within tolerance only if no value is beyond it, no column is missing and the row counts are equal. "
        "Your trace: a header line with the documented column names, one row per sample k = 0..N; '#' lines are "
        "comments; any decimal notation.\n"
        "Example (your trace against a golden one):\n"
        "  rcac compare golden/nominal/trace.csv my_trace.csv --rtol 1e-9 --atol 1e-12\n"
        "  rcac compare golden/nominal/trace.csv my_trace.csv --plot digits.png";
    cmp->add_option("REFERENCE", ca.reference, "reference trace, e.g. a golden trace.csv")->required()->type_name("REFERENCE.csv");
    cmp->add_option("CANDIDATE", ca.candidate, "trace to check (yours)")->required()->type_name("CANDIDATE.csv");
    cmp->add_option("--columns", ca.columns, "compare only these columns; default: every reference column except k")
        ->type_name("a,b,...");
    cmp->add_option("--rtol", ca.rtol, "relative tolerance (default 1e-6)")->type_name("R");
    cmp->add_option("--atol", ca.atol, "absolute tolerance (default 1e-9)")->type_name("A");
    cmp->add_flag("--json", ca.json, "print the report as JSON (compare_report_json) instead of text");
    cmp->add_option("--plot", ca.plot,
                    "also draw OUT.png or OUT.svg: the digits of agreement of each channel family (R_B, omega, theta, ...) "
                    "against time, each |candidate - reference| measured against the family's largest |reference| value "
                    "(python3 + matplotlib); shows where your trace departs from the reference")
        ->type_name("OUT.png");
    cmp->footer(cmp_details + "\n\n" + c.status_help);
  }
  return {{cmp, [args] { return print_compare(*args); }}};
}

}  // namespace rcac::cli
