// `rcac eval`: one component for a JSON request on standard input, one JSON response line.
#include "commands.hpp"

#include "rcac/engine/commands.hpp"

#include <ext/stdio_filebuf.h>
#include <unistd.h>

#include <iostream>
#include <memory>

namespace rcac::cli {

std::vector<Command> add_eval(CLI::App& app, const CommandContext& c) {
  const auto args = std::make_shared<engine::EvalArgs>();
  engine::EvalArgs& ea = *args;
  CLI::App* eval = app.add_subcommand("eval", "evaluate one component (" + engine::eval_component_names() + "): JSON in, JSON out");
  if (c.define) {
    const std::string eval_details =
        "Read one JSON request on stdin, write one JSON response (one line) on stdout; with --lines, one request\n"
        "per line, one response line each, in order (many requests through one process).\n" +
        engine::eval_components_help() +
        "Optional in every request: \"scenario\" (built-in name, file, or scenario object; default nominal), \"id\" "
        "(echoed). Matrices are lists of rows. Numbers: JSON numbers or decimal strings (strings keep every digit in "
        "long-double/mp50). Output: double -> JSON numbers (shortest round trip); long-double, mp50, mp100 -> decimal "
        "strings with max_digits10 digits; non-finite -> \"nan\", \"inf\", \"-inf\"; interval -> every number as "
        "[\"lo\", \"hi\"], an enclosure of the exact value rounded outward (a branch the enclosures cannot decide is "
        "an error; docs/CLI.md \"Certified enclosures\").\n"
        "Example:\n"
        "  echo '{\"component\":\"performance\",\"R_B\":[[1,0,0],[0,1,0],[0,0,1]],\"omega\":[0,0,0],"
        "\"R_C\":[[1,0,0],[0,0,-1],[0,1,0]],\"omega_C\":[0,0,0]}' | rcac eval --precision mp50";
    eval->add_option("--path", ea.path, "reference (default) or fast (double)")->type_name("fast|reference");
    eval->add_option("--precision", ea.precision,
                     "reference: long-double (default), mp50, mp100, double, interval (certified enclosures); fast: double")
        ->type_name("P");
    eval->add_option("--request", ea.request_file, "read the request from FILE instead of stdin")->type_name("FILE");
    eval->add_flag("--lines", ea.lines,
                   "one request per line in, one response per line out, in order, each as soon as it is ready; a "
                   "bad line gets {\"line\": N, \"error\": {\"field\", \"reason\"}} in its place and the rest go on "
                   "(exit 2 if any line failed)");
    eval->add_option("--jobs,-j", ea.jobs, "with --lines: lines evaluated at once, one thread each (default 1); the "
                     "responses keep the order of the lines")->type_name("N");
    eval->footer(eval_details + "\n\n" + c.status_help);
  }
  return {{eval, [args] {
    if (!args->lines || !(args->request_file.empty() || args->request_file == "-"))
      return engine::eval_command(*args, std::cin, std::cout);
    // --lines from standard input: read it in blocks (std::cin, synchronized with C stdio, reads a
    // character at a time), so that the engine also sees whether more input is already there.
    __gnu_cxx::stdio_filebuf<char> block_reader(STDIN_FILENO, std::ios::in, 1 << 16);
    std::istream in(&block_reader);
    return engine::eval_command(*args, in, std::cout);
  }}};
}

}  // namespace rcac::cli
