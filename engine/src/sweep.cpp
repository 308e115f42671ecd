// `rcac sweep NAME`: one closed loop per point of a system's grid (its unit's sweeps;
// docs/SWEEPS.md), on every core and MPI process, resumable.
//
// Layout of --out DIR:
//   sweep.json         what the sweep is (name, grid, path, precision, --set): a resumed command must match it
//   points/NNNNNN.json one finished point (its parameters and metrics), written atomically
//   table.csv          every point's metrics, in grid order: bit for bit the same whatever --jobs
//   timing.csv         every point's wall time (kept out of table.csv, which must not vary between runs)
//   manifest.json      provenance (scenario, errata, integrator, seed, version) and the checksums
// A point is computed, then its file renamed into place, so an interrupted sweep leaves whole point
// files only; the same command then skips them. table.csv, timing.csv and manifest.json are written
// at the end, atomically. A lock file keeps a second process out of the same DIR.
#include "rcac/engine/commands.hpp"
#include "rcac/engine/output.hpp"
#include "systems/system_unit.hpp"
#include "mpi_world.hpp"
#include "numeric_io.hpp"
#include "shortest_decimal.hpp"

#include "rcac/common/csv.hpp"
#include "rcac/common/decimal.hpp"
#include "rcac/common/io.hpp"
#include "rcac/common/json.hpp"
#include "rcac/common/sha256.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fcntl.h>
#include <functional>
#include <limits>
#include <mutex>
#include <memory>
#include <optional>
#include <sys/file.h>
#include <thread>
#include <unistd.h>

namespace rcac::engine {

namespace {

namespace fs = std::filesystem;

/// A point's metric columns: settling_time_s, final_error_deg, the system's own, diverged,
/// divergence_reason.
std::vector<std::string> metric_columns(const SweepDefinition& d) {
  std::vector<std::string> columns = {"settling_time_s", "final_error_deg"};
  columns.insert(columns.end(), d.own_metrics.begin(), d.own_metrics.end());
  columns.insert(columns.end(), {"diverged", "divergence_reason"});
  return columns;
}

/// A point's metrics from the run summary, as text ("nan": never settled, or a metric the run has
/// none of; reason "none" if the run did not diverge, so that every field is non-empty, as the CSV
/// codec requires).
std::vector<std::string> metrics_of(const SweepDefinition& d, const nlohmann::json& summary) {
  auto num = [&](const char* key) {
    if (!summary.contains(key) || summary[key].is_null()) return std::string("nan");  // absent (a system's own key)
    const nlohmann::json& v = summary[key];
    if (v.is_string()) return v.get<std::string>();  // "nan" / "inf" of a non-finite value
    return shortest_decimal(v.get<double>());
  };
  std::string reason = summary["divergence_reason"].is_null() ? "none" : summary["divergence_reason"].get<std::string>();
  for (char& c : reason)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ';';  // the CSV codec has no quoting
  std::vector<std::string> metrics = {num("settling_time_s"), num("final_error_deg")};
  for (const std::string& key : d.own_metrics) metrics.push_back(num(key.c_str()));
  metrics.insert(metrics.end(), {summary["diverged"].get<bool>() ? "1" : "0", reason});
  return metrics;
}

std::string point_file(const std::string& dir, size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.json", i);
  return dir + "/points/" + name;
}

/// The finished point i, if its file exists and is this point's.
bool read_point(const std::string& dir, size_t i, const SweepDefinition& d, nlohmann::json& out) {
  const GridPoint& p = d.points[i];
  std::error_code ec;
  if (!fs::exists(point_file(dir, i), ec)) return false;
  try {
    nlohmann::json j = nlohmann::json::parse(read_text_file(point_file(dir, i), "point"));
    if (j.value("point", -1L) != static_cast<long>(i)) return false;
    for (const auto& [k, v] : p.params)
      if (j["params"].value(k, std::string()) != v) return false;
    if (j["metrics"].size() != metric_columns(d).size()) return false;
    out = std::move(j);
    return true;
  } catch (const std::exception&) {
    return false;  // not a point file of this sweep: computed again
  }
}

/// An exclusive lock on DIR/.lock for the life of the sweep; a second process is refused.
class DirLock {
 public:
  explicit DirLock(const std::string& dir) {
    const std::string path = dir + "/.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw InputError("out", "cannot create " + path);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError("out", dir + " is in use by another rcac sweep (" + path + " is locked); wait for it or use another --out");
    }
  }
  ~DirLock() { ::close(fd_); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

/// What every rank knows of the sweep before any work: its grid, every point's scenario (validated)
/// and the run settings. Built the same on every rank from the same arguments.
struct SweepSetup {
  std::string path, precision;
  SweepDefinition d;
  Scenario base;
  std::vector<Scenario> scenarios;
  RunRequest rq;
};

SweepSetup setup_sweep(const SweepArgs& a) {
  SweepSetup s;
  s.path = a.path;
  s.precision = a.precision;
  resolve_path_precision(s.path, s.precision, false);
  const Sweep& sweep = find_sweep(a.name);
  s.d = sweep.define(a.step.empty() ? sweep.default_step : parse_decimal<double>(a.step, "step"));
  if (a.jobs < 1 || a.jobs > 1024) throw InputError("jobs", "must be in 1..1024, got " + std::to_string(a.jobs));
  // Every point's scenario built and validated before any work: a bad --set is refused up front.
  s.base = load_scenario_with_overrides(s.d.base_scenario, a.sets);
  s.scenarios.reserve(s.d.points.size());
  for (const GridPoint& p : s.d.points) {
    std::vector<std::string> sets = a.sets;
    sets.insert(sets.end(), p.sets.begin(), p.sets.end());
    s.scenarios.push_back(load_scenario_with_overrides(s.d.base_scenario, sets));
  }
  s.rq.tolerance = a.tolerance;
  s.rq.trace = false;
  return s;
}

/// Point i's closed loop and its file content: parameters, metrics, wall time.
nlohmann::json compute_point(const SweepSetup& s, size_t i, std::optional<RunOutcome>* outcome) {
  const auto start = std::chrono::steady_clock::now();
  RunOutcome o = run_engine(s.path, s.precision, s.scenarios[i], s.rq);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json summary = run_summary(s.scenarios[i], o, wall);
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [k, v] : s.d.points[i].params) params[k] = v;
  if (outcome != nullptr) *outcome = std::move(o);
  return {{"point", i}, {"params", params}, {"metrics", metrics_of(s.d, summary)}, {"wall_time_s", shortest_decimal(wall)}};
}

// The MPI protocol (docs/SWEEPS.md, "MPI"). Rank 0 owns the output directory and hands out points one
// at a time; the threads of the other ranks each ask it for a point, sending the previous point's
// result with the request, until told to stop. Every other rank ends with kDone, even when it failed.
constexpr int kTagRequest = 1;  // rank > 0 → 0: the previous point's JSON (empty at first); wants a point
constexpr int kTagError = 2;    // rank > 0 → 0: a point failed (the message); wants the stop
constexpr int kTagDone = 3;     // rank > 0 → 0: all this rank's threads have stopped
constexpr int kTagReply = 4;    // 0 → rank: a point index, or "stop"

/// A rank other than 0: --jobs threads ask rank 0 for points and compute them. Prints nothing.
void sweep_worker_rank(MpiWorld& world, const SweepArgs& a) {
  std::optional<SweepSetup> s;
  try {
    s = setup_sweep(a);
  } catch (...) {
    world.send(0, kTagDone, "");  // rank 0 fails the same way and says why
    throw;
  }
  auto thread_body = [&] {
    std::string result;
    int tag = kTagRequest;
    for (;;) {
      const MpiWorld::Message reply = world.exchange(0, tag, result);
      if (reply.data == "stop") return;
      try {
        const size_t i = std::stoul(reply.data);
        if (i >= s->d.points.size()) throw std::runtime_error("rank 0 sent point " + reply.data + " of " + std::to_string(s->d.points.size()));
        result = compute_point(*s, i, nullptr).dump();
        tag = kTagRequest;
      } catch (const std::exception& e) {
        result = "rank " + std::to_string(world.rank()) + ", point " + reply.data + ": " + e.what();
        tag = kTagError;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < a.jobs; ++t) threads.emplace_back(thread_body);
  for (std::thread& t : threads) t.join();
  world.send(0, kTagDone, "");
}

/// The output directory of a sweep as rank 0 opens it, before any point is computed.
struct OpenSweepDir {
  std::string dir;
  OutDir out;
  std::unique_ptr<DirLock> lock;        ///< held until the sweep ends
  nlohmann::json definition;            ///< sweep.json: what the sweep is
  std::vector<nlohmann::json> results;  ///< one per point; the finished ones read back
  std::vector<size_t> todo;             ///< the points still to compute, in grid order
};

/// Creates or reopens dir: checked writable and large enough, locked against a second sweep, the
/// temporaries of an interrupted write removed, its sweep.json written or checked against this
/// sweep, and the finished points read back, so that the same command resumes.
OpenSweepDir open_sweep_dir(const SweepArgs& a, const SweepSetup& s, const std::string& dir) {
  const SweepDefinition& d = s.d;
  const std::string& path = s.path;
  const std::string& precision = s.precision;
  const size_t n = d.points.size();
  OpenSweepDir o;
  o.dir = dir;
  o.out = prepare_out_dir(dir, 600.0 * static_cast<double>(n) + 16384);  // a point file and a table row each
  fs::create_directories(dir + "/points");
  o.lock = std::make_unique<DirLock>(dir);
  // Temporaries of an interrupted write (write_file_atomically's NAME.tmp.PID.N) are never read; remove them.
  for (const auto& e : fs::directory_iterator(dir + "/points"))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path());
  for (const auto& e : fs::directory_iterator(dir))  // and of sweep.json (table.csv's etc.: write_outputs)
    if (e.path().filename().string().rfind("sweep.json.tmp.", 0) == 0) fs::remove(e.path());

  o.definition = {{"format", "rcac-sweep-definition/1"},
                {"sweep", d.name},
                {"base_scenario", d.base_scenario},
                {"step", shortest_decimal(d.step)},
                {"step_meaning", d.step_meaning},
                {"points", d.points.size()},
                {"path", path},
                {"precision", precision},
                {"tolerance", a.tolerance},
                {"sets", a.sets}};
  const std::string definition_file = dir + "/sweep.json";
  std::error_code ec;
  if (fs::exists(definition_file, ec)) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(read_text_file(definition_file, "out"));
    } catch (const nlohmann::json::exception&) {
      throw InputError("out", definition_file + " is not a sweep definition; use another --out or remove it");
    }
    if (old != o.definition)
      throw InputError("out", dir + " holds a different sweep (" + old.value("sweep", std::string("?")) +
                                  ", see its sweep.json); use another --out or remove it");
  } else {
    write_file_atomically(definition_file, o.definition.dump(2) + "\n");
  }
  // Finished points are kept; the rest are handed out in grid order to this rank's threads and the other ranks.
  o.results.resize(n);
  for (size_t i = 0; i < n; ++i)
    if (!read_point(dir, i, d, o.results[i])) o.todo.push_back(i);
  return o;
}

/// How rank 0 came by the points: read back or computed, by which rank, in how long.
struct SweepWork {
  size_t resumed = 0, computed = 0;
  std::vector<size_t> computed_by_rank;  ///< one per MPI rank
  int mpi_processes = 1;
  double wall = 0;  ///< s, of computing the points
};

/// table.csv's and timing.csv's rows in grid order, and what the summary counts over the points.
struct SweepTables {
  Table rows, timing_rows;
  size_t settled = 0, diverged = 0;
  double smallest = std::numeric_limits<double>::infinity();  ///< of the watched metric (d.own_metrics[0])
  long smallest_point = -1;
  nlohmann::json below = nlohmann::json::array();  ///< the points whose watched metric is below d.report_below
};

SweepTables tabulate_points(const SweepDefinition& d, const std::vector<nlohmann::json>& results) {
  const size_t n = d.points.size();
  // The tables, in grid order, through the CSV codec of traces (so read_csv and rcac compare --columns read them).
  SweepTables t;
  t.rows.columns = {"point"};
  t.rows.columns.insert(t.rows.columns.end(), d.param_columns.begin(), d.param_columns.end());
  const std::vector<std::string> metrics = metric_columns(d);
  t.rows.columns.insert(t.rows.columns.end(), metrics.begin(), metrics.end());
  const size_t diverged_column = 2 + d.own_metrics.size();
  t.timing_rows.columns = {"point", "wall_time_s"};
  for (size_t i = 0; i < n; ++i) {
    const nlohmann::json& r = results[i];
    std::vector<std::string> row = {std::to_string(i)};
    for (const std::string& c : d.param_columns) row.push_back(r["params"][c].get<std::string>());
    const std::vector<std::string> m = r["metrics"].get<std::vector<std::string>>();
    row.insert(row.end(), m.begin(), m.end());
    t.rows.rows.push_back(std::move(row));
    t.timing_rows.rows.push_back({std::to_string(i), r["wall_time_s"].get<std::string>()});
    if (m[0] != "nan") ++t.settled;
    if (m[diverged_column] == "1") ++t.diverged;
    if (d.own_metrics.empty()) continue;
    const double value = std::strtod(m[2].c_str(), nullptr);
    if (std::isfinite(value)) {
      if (value < t.smallest) t.smallest = value, t.smallest_point = static_cast<long>(i);
      if (value < d.report_below) {
        nlohmann::json entry = {{"point", i}, {"params", r["params"]}, {d.own_metrics[0], m[2]}};
        if (d.own_metrics.size() > 1) entry["time_s"] = m[3];
        t.below.push_back(std::move(entry));
      }
    }
  }
  return t;
}

/// The manifest's summary: the counts, how the points were computed, the smallest watched metric.
nlohmann::json sweep_summary(const SweepArgs& a, const SweepDefinition& d, const std::vector<nlohmann::json>& results,
                             const SweepTables& t, const SweepWork& w) {
  nlohmann::json summary = {{"points", d.points.size()},
                            {"resumed", w.resumed},
                            {"computed", w.computed},
                            {"settled", t.settled},
                            {"diverged", t.diverged},
                            {"jobs", a.jobs},
                            {"mpi_processes", w.mpi_processes},
                            {"computed_by_mpi_rank", w.computed_by_rank},
                            {"wall_time_s", w.wall},
                            {"points_per_s", w.computed == 0 || w.wall <= 0 ? nlohmann::json(nullptr) : nlohmann::json(w.computed / w.wall)}};
  if (t.smallest_point >= 0) {
    const std::string& key = d.own_metrics[0];
    summary["smallest_" + key] = {{"point", t.smallest_point},
                                  {"params", results[static_cast<size_t>(t.smallest_point)]["params"]},
                                  {key, shortest_decimal(t.smallest)}};
  }
  if (d.report_below > 0) summary[d.own_metrics.at(0) + "_below_" + shortest_decimal(d.report_below)] = t.below;
  return summary;
}

/// table.csv, timing.csv and manifest.json, written into the sweep's directory.
void write_sweep_files(const SweepSetup& s, const OpenSweepDir& opened, const SweepTables& t,
                       const nlohmann::json& summary, const std::optional<RunOutcome>& first_outcome) {
  const SweepDefinition& d = s.d;
  const std::string table = "# rcac " + std::string(RCAC_VERSION) + " sweep " + d.name + ", " + s.path + " path, " +
                            s.precision + ", step " + shortest_decimal(d.step) + " (" + d.step_meaning +
                            "); columns: docs/SWEEPS.md\n" + table_to_csv(t.rows);
  const std::string timing = "# rcac sweep " + d.name + ": wall time of each point's closed loop, s (varies run to run)\n" +
                             table_to_csv(t.timing_rows);
  // Provenance as for a run (scenario = the base with --set, errata, integrator, noise, version).
  RunOutcome o = first_outcome ? *first_outcome : run_engine(s.path, s.precision, s.base, [&] {
    RunRequest r = s.rq;
    r.max_intervals = 0;  // only the outcome's provenance fields are needed
    return r;
  }());
  // The integrator's settings, not one point's work: the outcome is of whichever point finished
  // first, so its step counts would vary from run to run with --jobs and MPI.
  o.integrator.erase("stats");
  nlohmann::json m = make_manifest("sweep", s.base, o, summary, {{"table.csv", table}, {"timing.csv", timing}});
  m["format"] = "rcac-sweep/1";
  m.erase("trace_columns");
  m.erase("rows");
  m["sweep"] = opened.definition;
  m["table_columns"] = t.rows.columns;
  write_outputs(opened.out, {{"table.csv", table}, {"timing.csv", timing}, {"manifest.json", m.dump(2) + "\n"}});
}

/// The end of a sweep on rank 0: table.csv and timing.csv in grid order, the summary, and the
/// manifest (provenance as for a run: the base scenario with --set, errata, integrator, noise,
/// version), written into the sweep's directory; what `rcac sweep` reports.
SweepReport write_sweep(const SweepArgs& a, const SweepSetup& s, const OpenSweepDir& opened, const SweepWork& w,
                        const std::optional<RunOutcome>& first_outcome) {
  const SweepDefinition& d = s.d;
  const SweepTables t = tabulate_points(d, opened.results);
  write_sweep_files(s, opened, t, sweep_summary(a, d, opened.results, t, w), first_outcome);

  SweepReport result;
  result.name = d.name;
  result.path = s.path;
  result.precision = s.precision;
  result.dir = opened.dir;
  result.points = d.points.size();
  result.resumed = w.resumed;
  result.computed = w.computed;
  result.settled = t.settled;
  result.diverged = t.diverged;
  result.jobs = a.jobs;
  result.mpi_processes = w.mpi_processes;
  result.watched_label = d.watched_label;
  result.watched_unit = d.watched_unit;
  result.smallest_point = t.smallest_point;
  result.smallest = shortest_decimal(t.smallest);
  result.below_threshold = d.report_below;
  result.below = d.report_below > 0 ? static_cast<long>(t.below.size()) : -1;
  result.wall_time_s = w.wall;
  return result;
}

/// Rank 0 while the points are computed: its threads, and the other ranks through the thread that
/// serves them, take the points still to do one at a time in grid order. Each finished point is
/// written to its file and kept; the first failure is kept and stops the handing out; a progress
/// line goes to standard error.
class PointDealer {
 public:
  explicit PointDealer(MpiWorld& world) : world_(world), computed_by_rank_(static_cast<size_t>(world.size()), 0) {}

  /// Answers the other ranks until each has said kDone; once failed, every answer is "stop".
  void serve_other_ranks();
  /// For a sweep that failed before its points: the other ranks are told to stop, so that they end.
  void stop_other_ranks() {
    failed_ = true;
    serve_other_ranks();
  }
  /// Computes opened.todo on --jobs threads and the other ranks, storing the results in opened;
  /// rethrows the first failure. Returns the wall time, s.
  double compute(const SweepArgs& a, const SweepSetup& s, OpenSweepDir& opened);

  const std::vector<size_t>& computed_by_rank() const { return computed_by_rank_; }
  const std::optional<RunOutcome>& first_outcome() const { return first_outcome_; }

 private:
  void compute_on_this_rank();               // one thread's loop
  void wait_or_stop(const SweepArgs& a);      // the calling thread, until the threads end
  void accept(nlohmann::json point, int rank);  // a finished point: its file, its result, progress
  void keep_failure(std::exception_ptr e);
  void report(bool final);

  MpiWorld& world_;
  const SweepSetup* s_ = nullptr;
  OpenSweepDir* opened_ = nullptr;
  std::vector<size_t> todo_;
  size_t resumed_ = 0;
  std::atomic<size_t> next_{0}, done_{0};
  std::atomic<bool> failed_{false};
  std::exception_ptr failure_;
  std::mutex mutex_;  // results, failure, first_outcome, progress output, running
  int running_ = 0;   // threads still computing
  std::condition_variable threads_ended_;
  std::vector<size_t> computed_by_rank_;
  std::optional<RunOutcome> first_outcome_;
  std::chrono::steady_clock::time_point t0_, last_report_;
  bool tty_ = false;
};

void PointDealer::serve_other_ranks() {
  for (int finished = 0; finished < world_.size() - 1;) {
    const MpiWorld::Message m = world_.receive(-1);
    if (m.tag == kTagDone) {
      ++finished;
      continue;
    }
    if (m.tag == kTagError) {
      keep_failure(std::make_exception_ptr(std::runtime_error(m.data)));
    } else if (!m.data.empty()) {
      try {
        accept(nlohmann::json::parse(m.data), m.source);
      } catch (...) {
        keep_failure(std::current_exception());
      }
    }
    const size_t j = failed_ ? todo_.size() : next_++;
    world_.send(m.source, kTagReply, j < todo_.size() ? std::to_string(todo_[j]) : "stop");
  }
}

double PointDealer::compute(const SweepArgs& a, const SweepSetup& s, OpenSweepDir& opened) {
  s_ = &s;
  opened_ = &opened;
  todo_ = opened.todo;
  resumed_ = s.d.points.size() - todo_.size();
  t0_ = std::chrono::steady_clock::now();
  tty_ = ::isatty(STDERR_FILENO);
  last_report_ = t0_;
  std::vector<std::thread> threads;
  const int jobs = static_cast<int>(std::min<size_t>(static_cast<size_t>(a.jobs), std::max<size_t>(todo_.size(), 1)));
  running_ = jobs;
  for (int t = 0; t < jobs; ++t)
    threads.emplace_back([this] {
      compute_on_this_rank();
      std::lock_guard<std::mutex> g(mutex_);
      --running_;
      threads_ended_.notify_all();
    });
  serve_other_ranks();  // this thread answers the other ranks while the threads compute
  wait_or_stop(a);
  for (std::thread& t : threads) t.join();
  if (failure_) std::rethrow_exception(failure_);
  report(true);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void PointDealer::wait_or_stop(const SweepArgs& a) {
  if (!a.stop_requested) return;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!threads_ended_.wait_for(lock, std::chrono::milliseconds(100), [this] { return running_ == 0; })) {
    lock.unlock();
    const bool stop = a.stop_requested();  // outside the lock: it may wait (for Python's GIL)
    lock.lock();
    if (stop && !failed_) {
      failure_ = std::make_exception_ptr(SweepStopped(
          "rcac sweep " + s_->d.name + ": stopped; the finished points are kept in " + opened_->dir +
          "/points (the same sweep run again resumes)"));
      failed_ = true;
    }
  }
}

void PointDealer::compute_on_this_rank() {
  for (;;) {
    const size_t j = next_++;
    if (j >= todo_.size() || failed_) return;
    try {
      std::optional<RunOutcome> o;
      nlohmann::json pj = compute_point(*s_, todo_[j], &o);
      {
        std::lock_guard<std::mutex> g(mutex_);
        if (!first_outcome_) first_outcome_ = std::move(o);
      }
      accept(std::move(pj), 0);
    } catch (...) {
      keep_failure(std::current_exception());
      return;
    }
  }
}

void PointDealer::accept(nlohmann::json pj, int rank) {
  const long i = pj.value("point", -1L);
  if (i < 0 || static_cast<size_t>(i) >= s_->d.points.size())
    throw std::runtime_error("a result for no point of this sweep: " + pj.dump());
  write_file_atomically(point_file(opened_->dir, static_cast<size_t>(i)), pj.dump() + "\n");
  std::lock_guard<std::mutex> g(mutex_);
  opened_->results[static_cast<size_t>(i)] = std::move(pj);
  ++computed_by_rank_[static_cast<size_t>(rank)];
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_report_ > std::chrono::milliseconds(tty_ ? 200 : 10000)) {
    last_report_ = now;
    report(false);
  }
}

void PointDealer::keep_failure(std::exception_ptr e) {
  std::lock_guard<std::mutex> g(mutex_);
  if (!failure_) failure_ = std::move(e);
  failed_ = true;
}

void PointDealer::report(bool final) {
  const size_t n = s_->d.points.size();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const size_t k = done_.load();
  const double rate = elapsed > 0 ? k / elapsed : 0;
  const double left = rate > 0 ? (todo_.size() - k) / rate : 0;
  std::fprintf(stderr, "%srcac sweep %s: %zu/%zu points (%zu resumed), %.1f points/s, about %.0f s left%s",
               tty_ ? "\r" : "", s_->d.name.c_str(), resumed_ + k, n, resumed_, rate, left, (final || !tty_) ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace

SweepReport sweep_command(const SweepArgs& a) {
  MpiWorld world;  // a world of one unless started by mpirun
  if (world.rank() > 0) {
    sweep_worker_rank(world, a);
    SweepReport worker;
    worker.worker_rank = true;
    return worker;
  }

  // Rank 0. Until the other ranks have all said kDone, every exit path must keep answering them.
  PointDealer dealer(world);
  std::optional<SweepSetup> setup;
  std::optional<OpenSweepDir> opened;
  const std::string dir = a.out.empty() ? "sweep-" + a.name : a.out;
  try {
    setup = setup_sweep(a);
    opened = open_sweep_dir(a, *setup, dir);
  } catch (...) {
    dealer.stop_other_ranks();
    throw;
  }
  SweepWork w;
  w.resumed = setup->d.points.size() - opened->todo.size();
  w.computed = opened->todo.size();
  w.mpi_processes = world.size();
  w.wall = dealer.compute(a, *setup, *opened);
  w.computed_by_rank = dealer.computed_by_rank();
  return write_sweep(a, *setup, *opened, w, dealer.first_outcome());
}

}  // namespace rcac::engine
