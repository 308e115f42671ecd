// `rcac eval`: one JSON request on standard input → one JSON response on standard output.
#include "cli_internal.hpp"
#include "rcac/cli/app.hpp"

#include "rcac/common/json.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <iostream>
#include <iterator>
#include <sstream>

namespace rcac::cli {
namespace {

Scenario request_scenario(const nlohmann::json& rq) {
  const auto it = rq.find("scenario");
  if (it == rq.end()) return builtin_scenario("nominal");
  try {
    if (it->is_string()) return load_scenario(it->get<std::string>());
    if (it->is_object()) return scenario_from_json(*it);
  } catch (const InputError& e) {
    if (e.field() == "scenario") throw;
    throw InputError("scenario." + e.field(), e.reason());
  }
  throw InputError("scenario", "expected a built-in name, a file name or a scenario object, got " +
                                   std::string(it->type_name()));
}

}  // namespace

nlohmann::json eval_request_text(const std::string& text, std::string path, std::string precision) {
  resolve_path_precision(path, precision, true);
  // Strict: a duplicate key or an overflowing number is an error naming its path, e.g. "u[1]".
  const nlohmann::json rq = parse_json_strict(text, "request");
  if (!rq.is_object()) throw InputError("request", "expected a JSON object, got " + std::string(rq.type_name()));
  const auto c = rq.find("component");
  if (c == rq.end()) throw InputError("component", "missing (one of plant, performance, rcac_step, igrf, orbit, dipole_allocation, magnetic_plant)");
  if (!c->is_string()) throw InputError("component", "expected a string (plant, performance, rcac_step, igrf, orbit, dipole_allocation, magnetic_plant)");
  const Scenario s = request_scenario(rq);
  nlohmann::json out = eval_engine(path, precision, rq, s);
  out["component"] = *c;
  out["path"] = path;
  out["precision"] = precision;
  if (rq.contains("id")) out["id"] = rq["id"];
  return out;
}

nlohmann::json eval_line(const std::string& line, long line_number, const std::string& path,
                         const std::string& precision, bool& failed) {
  failed = false;
  auto error = [&](const std::string& field, const std::string& reason) {
    failed = true;
    return nlohmann::json{{"line", line_number}, {"error", {{"field", field}, {"reason", reason}}}};
  };
  if (line.find_first_not_of(" \t\r") == std::string::npos) return error("request", "empty line (expected one JSON request)");
  // The same three kinds of bad input that make `rcac eval` exit with status 2 (app.cpp).
  try {
    return eval_request_text(line, path, precision);
  } catch (const InputError& e) {
    return error(e.field(), e.reason());
  } catch (const nlohmann::json::exception& e) {
    return error("request", e.what());
  } catch (const std::invalid_argument& e) {
    return error("request", e.what());
  }
}

namespace {

/// --lines: each line of standard input is one request; each response is written and flushed as soon
/// as it is ready, in order, so that a caller can stream requests through one process.
int eval_lines(std::istream& in, const std::string& path, const std::string& precision) {
  bool any_failed = false;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    bool failed = false;
    std::cout << eval_line(line, n, path, precision, failed).dump() << "\n";
    std::cout.flush();
    any_failed = any_failed || failed;
  }
  if (in.bad()) throw InputError("request", "cannot read standard input");
  return any_failed ? kExitBadInput : 0;
}

}  // namespace

int cmd_eval(const EvalArgs& a) {
  // Path and precision checked before standard input is read.
  std::string path = a.path, precision = a.precision;
  resolve_path_precision(path, precision, true);
  if (a.lines) {
    if (a.request_file.empty() || a.request_file == "-") return eval_lines(std::cin, path, precision);
    std::istringstream file(read_text_file(a.request_file, "request"));
    return eval_lines(file, path, precision);
  }
  std::string text;
  if (a.request_file.empty() || a.request_file == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    if (std::cin.bad()) throw InputError("request", "cannot read standard input");
  } else {
    text = read_text_file(a.request_file, "request");
  }
  std::cout << eval_request_text(text, path, precision).dump() << "\n";
  std::cout.flush();
  return 0;
}

}  // namespace rcac::cli
