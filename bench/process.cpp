// Benchmarks of whole rcac processes, as a user starts them (the executable RCAC_EXECUTABLE), and the
// benchmark executable's main. Run: cmake --build build --target rcac_bench && ./build/bench/rcac_bench
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

BENCHMARK_MAIN();

extern char** environ;

// ---------------------------------------------------------------- whole processes
// `rcac run --path fast` of the nominal scenario as a user runs it: spawn, run, exit (the 5 ms
// target of docs/SPEED.md), with /bin/true spawned the same way as the floor that no command can beat.
namespace {
void spawn_and_wait(benchmark::State& state, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("cannot start the process");
      break;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("the process failed");
      break;
    }
  }
  posix_spawn_file_actions_destroy(&actions);
}
}  // namespace

static void BM_ProcessRcacRunFastNominal(benchmark::State& state) {
  spawn_and_wait(state, {RCAC_EXECUTABLE, "run", "--path", "fast"});
}
BENCHMARK(BM_ProcessRcacRunFastNominal)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_ProcessTrue(benchmark::State& state) { spawn_and_wait(state, {"/bin/true"}); }
BENCHMARK(BM_ProcessTrue)->Unit(benchmark::kMillisecond)->UseRealTime();

// `rcac eval --lines --jobs N --path fast` with 100 000 plant requests (distinct gimbal angles and
// rates) through one process: items per second is the throughput an outside implementation checked at
// 10⁵ points gets (the goal is ≥ 100 000/s), process start and the writing of the responses included.
static void BM_ProcessRcacEvalLinesFastPlant100k(benchmark::State& state) {
  constexpr int kLines = 100000;
  char path[] = "/tmp/rcac_bench_eval_lines_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) {
    state.SkipWithError("cannot create the request file");
    return;
  }
  std::string text;
  for (int i = 0; i < kLines; ++i) {
    const double a = 1e-4 * i;
    text += "{\"component\":\"plant\",\"state\":{\"R\":[[1,0,0],[0,1,0],[0,0,1]],\"omega\":[" + std::to_string(0.01 + a) +
            ",0.02,-0.03],\"gimbal_angle\":[" + std::to_string(a) + ",0.5,-0.25,1.0]},\"u\":[0.1,-0.2," +
            std::to_string(0.3 - a) + ",0.05]}\n";
  }
  const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  if (!written) {
    state.SkipWithError("cannot write the request file");
  } else {
    spawn_and_wait(state, {RCAC_EXECUTABLE, "eval", "--lines", "--jobs", std::to_string(state.range(0)), "--path", "fast",
                           "--request", path});
    state.SetItemsProcessed(state.iterations() * kLines);
  }
  unlink(path);
}
BENCHMARK(BM_ProcessRcacEvalLinesFastPlant100k)->Arg(1)->Arg(2)->ArgName("jobs")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
