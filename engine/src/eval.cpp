// `rcac eval`: one JSON request on standard input → one JSON response on standard output.
#include "rcac/engine/commands.hpp"
#include "systems/system_unit.hpp"
#include "rcac/engine/status.hpp"

#include "rcac/common/json.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace rcac::engine {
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
  const std::string component = component_name_of(rq);  // checked before the scenario is read
  const Scenario s = request_scenario(rq);
  nlohmann::json out = eval_engine(path, precision, rq, s);
  out["component"] = component;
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
  // Bad input, as for `rcac eval` (exit status 2), answers the line; any other error ends the command.
  try {
    return eval_request_text(line, path, precision);
  } catch (...) {
    const Failure f = current_failure("request");
    if (f.status != kExitBadInput) throw;
    return error(f.field, f.reason);
  }
}

namespace {

/// --lines: each line of standard input is one request; each response is written as soon as it is
/// ready, in order, so that a caller can stream requests through one process.
int eval_lines_sequential(std::istream& in, std::ostream& out, const std::string& path, const std::string& precision) {
  bool any_failed = false;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    bool failed = false;
    out << eval_line(line, n, path, precision, failed).dump() << "\n";
    out.flush();
    any_failed = any_failed || failed;
  }
  if (in.bad()) throw InputError("request", "cannot read standard input");
  return any_failed ? kExitBadInput : 0;
}

/// --lines --jobs N: a reader thread hands out the lines, N workers evaluate them, and this thread
/// writes the responses in input order, each as soon as it and every earlier one are ready (a caller
/// that writes one line and waits for its answer gets it). At most kWindow lines are in flight.
/// An error that is not bad input (e.g. out of memory) is rethrown here when its line's turn comes,
/// after every earlier response has been written, as the sequential loop would.
int eval_lines_parallel(std::istream& in, std::ostream& out, const std::string& path, const std::string& precision,
                        int jobs) {
  constexpr long kWindow = 4096;
  struct Done {
    std::string text;
    bool failed = false;
    std::exception_ptr error;
  };
  // Shared by the threads; held by a shared_ptr so that a reader left blocked on standard input
  // after an error (below) still has it.
  struct Shared {
    std::mutex m;
    std::condition_variable work_cv, done_cv, room_cv;
    std::deque<std::pair<long, std::string>> queue;  // read, not yet taken by a worker
    std::map<long, Done> done;                       // evaluated, not yet written
    long read = 0, written = 0;
    bool input_over = false, stop = false, read_failed = false;
    std::exception_ptr fatal;  // an error in a thread's own bookkeeping (out of memory), for the writer
  };
  const auto shared = std::make_shared<Shared>();
  Shared& sh = *shared;

  std::thread reader([shared, &in] {
    Shared& r = *shared;
    std::string line;
    try {
      while (true) {
        {
          std::unique_lock<std::mutex> lk(r.m);
          r.room_cv.wait(lk, [&] { return r.stop || r.read - r.written < kWindow; });
          if (r.stop) break;
        }
        if (!std::getline(in, line)) break;
        std::lock_guard<std::mutex> lk(r.m);
        r.queue.emplace_back(++r.read, std::move(line));
        r.work_cv.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(r.m);
      if (!r.fatal) r.fatal = std::current_exception();
    }
    std::lock_guard<std::mutex> lk(r.m);
    r.read_failed = in.bad();
    r.input_over = true;
    r.work_cv.notify_all();
    r.done_cv.notify_all();
  });
  std::vector<std::thread> workers;
  const auto worker = [&] {
    try {
      while (true) {
        std::pair<long, std::string> item;
        {
          std::unique_lock<std::mutex> lk(sh.m);
          sh.work_cv.wait(lk, [&] { return sh.stop || !sh.queue.empty() || sh.input_over; });
          if (sh.stop || sh.queue.empty()) return;
          item = std::move(sh.queue.front());
          sh.queue.pop_front();
        }
        Done d;
        try {
          d.text = eval_line(item.second, item.first, path, precision, d.failed).dump();
        } catch (...) {
          d.error = std::current_exception();
        }
        std::lock_guard<std::mutex> lk(sh.m);
        sh.done.emplace(item.first, std::move(d));
        sh.done_cv.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(sh.m);
      if (!sh.fatal) sh.fatal = std::current_exception();
      sh.done_cv.notify_all();
    }
  };
  try {
    for (int t = 0; t < jobs; ++t) workers.emplace_back(worker);
  } catch (...) {  // a thread that cannot be started: the others are stopped, then the error is reported
    std::lock_guard<std::mutex> lk(sh.m);
    if (!sh.fatal) sh.fatal = std::current_exception();
  }

  bool any_failed = false;
  std::exception_ptr error;
  while (true) {
    Done d;
    {
      std::unique_lock<std::mutex> lk(sh.m);
      if (sh.done.find(sh.written + 1) == sh.done.end()) {
        lk.unlock();
        out.flush();  // nothing more to write at once: let the caller see what there is
        lk.lock();
      }
      sh.done_cv.wait(lk, [&] { return sh.fatal || sh.done.count(sh.written + 1) > 0 || (sh.input_over && sh.written == sh.read); });
      if (sh.fatal) {
        error = sh.fatal;
        break;
      }
      auto it = sh.done.find(sh.written + 1);
      if (it == sh.done.end()) break;  // every line read has been written
      d = std::move(it->second);
      sh.done.erase(it);
    }
    if (d.error) {
      error = d.error;
      break;
    }
    out << d.text << "\n";
    any_failed = any_failed || d.failed;
    std::lock_guard<std::mutex> lk(sh.m);
    ++sh.written;
    sh.room_cv.notify_one();
  }
  {
    std::lock_guard<std::mutex> lk(sh.m);
    sh.stop = true;
    sh.work_cv.notify_all();
    sh.room_cv.notify_all();
  }
  out.flush();
  for (std::thread& w : workers) w.join();
  if (error) {
    // The reader may be blocked on standard input, which the caller may keep open: the error ends
    // the process (main prints it), so that reader is not waited for (it holds the shared state
    // and touches nothing else). A file's reader never blocks.
    if (&in == &std::cin) reader.detach();
    else reader.join();
    std::rethrow_exception(error);
  }
  reader.join();
  if (sh.read_failed) throw InputError("request", "cannot read standard input");
  return any_failed ? kExitBadInput : 0;
}

int eval_lines(std::istream& in, std::ostream& out, const std::string& path, const std::string& precision, int jobs) {
  return jobs <= 1 ? eval_lines_sequential(in, out, path, precision) : eval_lines_parallel(in, out, path, precision, jobs);
}

}  // namespace

int eval_command(const EvalArgs& a, std::istream& in, std::ostream& out) {
  // Path and precision checked before standard input is read.
  std::string path = a.path, precision = a.precision;
  resolve_path_precision(path, precision, true);
  if (a.jobs < 1 || a.jobs > 256) throw InputError("jobs", "must be in 1..256, got " + std::to_string(a.jobs));
  if (a.jobs > 1 && !a.lines) throw InputError("jobs", "only with --lines (one request is evaluated by one thread)");
  if (a.lines) {
    if (a.request_file.empty() || a.request_file == "-") return eval_lines(in, out, path, precision, a.jobs);
    std::istringstream file(read_text_file(a.request_file, "request"));
    return eval_lines(file, out, path, precision, a.jobs);
  }
  std::string text;
  if (a.request_file.empty() || a.request_file == "-") {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError("request", "cannot read standard input");
  } else {
    text = read_text_file(a.request_file, "request");
  }
  out << eval_request_text(text, path, precision).dump() << "\n";
  out.flush();
  return 0;
}

}  // namespace rcac::engine
