// `rcac eval`: one JSON request on standard input → one JSON response on standard output.
#include "rcac/engine/commands.hpp"
#include "systems/system_unit.hpp"
#include "rcac/engine/status.hpp"

#include "rcac/common/json.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

namespace rcac::engine {
namespace {

/// The built-in scenarios, built once: most requests name one, or none (default_scenario_name()), and building
/// a scenario costs more than evaluating a fast component.
const Scenario* cached_builtin_scenario(const std::string& name) {
  static const std::map<std::string, Scenario> builtins = [] {
    std::map<std::string, Scenario> all;
    for (const std::string& n : builtin_scenario_names()) all.emplace(n, builtin_scenario(n));
    return all;
  }();
  const auto it = builtins.find(name);
  return it == builtins.end() ? nullptr : &it->second;
}

/// The request's scenario: a cached built-in one, or one of its own (kept in `own`).
const Scenario& request_scenario(const nlohmann::json& rq, std::optional<Scenario>& own) {
  const auto it = rq.find("scenario");
  if (it == rq.end()) return *cached_builtin_scenario(default_scenario_name());
  try {
    if (it->is_string()) {
      if (const Scenario* builtin = cached_builtin_scenario(it->get<std::string>())) return *builtin;
      return own.emplace(load_scenario(it->get<std::string>()));
    }
    if (it->is_object()) return own.emplace(scenario_from_json(*it));
  } catch (const InputError& e) {
    if (e.field() == "scenario") throw;
    throw InputError("scenario." + e.field(), e.reason());
  }
  throw InputError("scenario", "expected a built-in name, a file name or a scenario object, got " +
                                   std::string(it->type_name()));
}

}  // namespace

nlohmann::json eval_request_text(const std::string& text, std::string path, std::string precision) {
  const Precision& engine = resolve_path_precision(path, precision, true);
  // Strict: a duplicate key or an overflowing number is an error naming its path, e.g. "u[1]".
  const nlohmann::json rq = parse_json_strict(text, "request");
  if (!rq.is_object()) throw InputError("request", "expected a JSON object, got " + std::string(rq.type_name()));
  const std::string component = component_name_of(rq);  // checked before the scenario is read
  std::optional<Scenario> own;
  const Scenario& s = request_scenario(rq, own);
  nlohmann::json out = engine.eval(rq, s);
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
/// ready, in order, so that a caller can stream requests through one process. The output is
/// flushed whenever no further input is already read, that is before rcac could wait for input: a
/// caller that writes one line and waits for its answer gets it, and a file of requests is answered
/// without a write per line.
int eval_lines_sequential(std::istream& in, std::ostream& out, const std::string& path, const std::string& precision) {
  bool any_failed = false;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    bool failed = false;
    out << eval_line(line, n, path, precision, failed).dump() << "\n";
    if (in.rdbuf()->in_avail() <= 0) out.flush();
    any_failed = any_failed || failed;
  }
  out.flush();
  if (in.bad()) throw InputError("request", "cannot read standard input");
  return any_failed ? kExitBadInput : 0;
}

/// The state that --lines --jobs N shares between its reader, its workers and its writer (the
/// calling thread). Lines travel in chunks of consecutive lines, so that the threads meet once per
/// chunk, not once per line (a line of a fast component takes about 10 µs, a hand-over between
/// threads a few µs). Held by a shared_ptr so that a reader left blocked on standard input after
/// an error still has it.
class LinePipeline {
 public:
  /// At most this many lines are in flight (read, not yet written).
  static constexpr long kWindow = 4096;
  /// At most this many lines in a chunk. A chunk is handed out early, as soon as no further input is
  /// already there (a caller that writes one line and waits for its answer gets it).
  static constexpr std::size_t kChunkLines = 64;

  /// The reader: hands out the lines of `in`, numbered from 1, in chunks, while the window has room.
  void read(std::istream& in) {
    try {
      for (bool more = true; more;) {
        {
          std::unique_lock<std::mutex> lk(m_);
          room_cv_.wait(lk, [&] { return stop_ || read_ - written_ + static_cast<long>(kChunkLines) <= kWindow; });
          if (stop_) break;
        }
        Chunk c;
        c.first = read_ + 1;  // only this thread changes read_
        std::string line;
        while (c.lines.size() < kChunkLines && (more = static_cast<bool>(std::getline(in, line)))) {
          c.lines.push_back(std::move(line));
          if (in.rdbuf()->in_avail() <= 0) break;
        }
        if (c.lines.empty()) break;
        std::lock_guard<std::mutex> lk(m_);
        read_ += static_cast<long>(c.lines.size());
        queue_.push_back(std::move(c));
        work_cv_.notify_one();
      }
    } catch (...) {
      fail(std::current_exception());
    }
    std::lock_guard<std::mutex> lk(m_);
    read_failed_ = in.bad();
    input_over_ = true;
    work_cv_.notify_all();
    done_cv_.notify_all();
  }

  /// A worker: evaluates chunks until the input is over or the pipeline stops. An error that is not
  /// bad input ends its chunk there, kept with its line, for the writer.
  void evaluate(const std::string& path, const std::string& precision) {
    try {
      while (true) {
        Chunk c;
        {
          std::unique_lock<std::mutex> lk(m_);
          work_cv_.wait(lk, [&] { return stop_ || !queue_.empty() || input_over_; });
          if (stop_ || queue_.empty()) return;
          c = std::move(queue_.front());
          queue_.pop_front();
        }
        Done d;
        for (std::size_t i = 0; i < c.lines.size(); ++i) {
          bool failed = false;
          try {
            d.texts.push_back(eval_line(c.lines[i], c.first + static_cast<long>(i), path, precision, failed).dump());
          } catch (...) {
            d.error = std::current_exception();
            break;
          }
          d.any_failed = d.any_failed || failed;
        }
        std::lock_guard<std::mutex> lk(m_);
        done_.emplace(c.first, std::move(d));
        done_cv_.notify_all();
      }
    } catch (...) {
      fail(std::current_exception());
    }
  }

  /// The writer: the responses in input order, each chunk as soon as it and every earlier one are
  /// ready. Returns whether some line failed; `error` is set to the first error that is not bad
  /// input, when its line's turn comes, after every earlier response has been written, as the
  /// sequential loop would.
  bool write(std::ostream& out, std::exception_ptr& error) {
    bool any_failed = false;
    while (true) {
      Done d;
      {
        std::unique_lock<std::mutex> lk(m_);
        if (done_.find(written_ + 1) == done_.end()) {
          lk.unlock();
          out.flush();  // nothing more to write at once: let the caller see what there is
          lk.lock();
        }
        done_cv_.wait(lk, [&] { return fatal_ || done_.count(written_ + 1) > 0 || (input_over_ && written_ == read_); });
        if (fatal_) {
          error = fatal_;
          break;
        }
        auto it = done_.find(written_ + 1);
        if (it == done_.end()) break;  // every line read has been written
        d = std::move(it->second);
        done_.erase(it);
      }
      for (const std::string& text : d.texts) out << text << "\n";
      any_failed = any_failed || d.any_failed;
      if (d.error) {
        error = d.error;
        break;
      }
      std::lock_guard<std::mutex> lk(m_);
      written_ += static_cast<long>(d.texts.size());
      room_cv_.notify_one();
    }
    return any_failed;
  }

  /// Stops the reader and the workers.
  void stop() {
    std::lock_guard<std::mutex> lk(m_);
    stop_ = true;
    work_cv_.notify_all();
    room_cv_.notify_all();
  }

  /// An error in a thread's own bookkeeping (out of memory, a thread that cannot start), for the writer.
  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lk(m_);
    if (!fatal_) fatal_ = std::move(e);
    done_cv_.notify_all();
  }

  bool read_failed() {
    std::lock_guard<std::mutex> lk(m_);
    return read_failed_;
  }

 private:
  struct Chunk {
    long first = 0;  ///< the number of its first line
    std::vector<std::string> lines;
  };
  struct Done {
    std::vector<std::string> texts;  ///< the responses, from the chunk's first line on
    bool any_failed = false;
    std::exception_ptr error;  ///< the line after the last text ended the command
  };
  std::mutex m_;
  std::condition_variable work_cv_, done_cv_, room_cv_;
  std::deque<Chunk> queue_;    // read, not yet taken by a worker
  std::map<long, Done> done_;  // evaluated, not yet written, by first line
  long read_ = 0, written_ = 0;
  bool input_over_ = false, stop_ = false, read_failed_ = false;
  std::exception_ptr fatal_;
};

/// --lines --jobs N: a reader thread hands out the lines, N workers evaluate them, and this thread
/// writes the responses in input order (LinePipeline).
int eval_lines_parallel(std::istream& in, std::ostream& out, const std::string& path, const std::string& precision,
                        int jobs) {
  const auto pipeline = std::make_shared<LinePipeline>();
  std::thread reader([pipeline, &in] { pipeline->read(in); });
  std::vector<std::thread> workers;
  try {
    for (int t = 0; t < jobs; ++t) workers.emplace_back([&] { pipeline->evaluate(path, precision); });
  } catch (...) {  // a thread that cannot be started: the others are stopped, then the error is reported
    pipeline->fail(std::current_exception());
  }
  std::exception_ptr error;
  const bool any_failed = pipeline->write(out, error);
  pipeline->stop();
  out.flush();
  for (std::thread& w : workers) w.join();
  if (error) {
    // The reader may be blocked on standard input, which the caller may keep open: the error ends
    // the process (main prints it), so that reader is not waited for (it holds the pipeline and
    // touches nothing else). A file's reader never blocks.
    if (&in == &std::cin) reader.detach();
    else reader.join();
    std::rethrow_exception(error);
  }
  reader.join();
  if (pipeline->read_failed()) throw InputError("request", "cannot read standard input");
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
    std::ifstream file(a.request_file, std::ios::binary);  // streamed: a file of 10⁵ lines is not copied
    if (!file) read_text_file(a.request_file, "request");  // throws the error that names why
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
