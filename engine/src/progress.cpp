// Progress of long work, "k/N" on standard error when it is a terminal.
#include "rcac/engine/output.hpp"

#include "rcac/common/bytes_text.hpp"
#include "rcac/common/metrics.hpp"
#include "rcac/common/noise.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <optional>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>


namespace rcac::engine {

namespace {
bool progress_line_open = false;  // a progress line without its newline is on the terminal
}  // namespace

std::function<void(int, int)> progress_printer(const std::string& label) {
  if (!::isatty(STDERR_FILENO)) return {};
  using clock = std::chrono::steady_clock;
  auto last = std::make_shared<clock::time_point>(clock::now());
  return [label, last](int k, int N) {
    const auto now = clock::now();
    // Quiet for short runs: the first line after 200 ms, the final one only if a line is open.
    if (k != N ? now - *last < std::chrono::milliseconds(200) : !progress_line_open) return;
    *last = now;
    std::fprintf(stderr, "\r%s: sample %d/%d (%3.0f%%)%s", label.c_str(), k, N, N > 0 ? 100.0 * k / N : 100.0,
                 k == N ? "\n" : "");
    std::fflush(stderr);
    progress_line_open = k != N;
  };
}

void progress_finish() {
  if (progress_line_open) std::fputc('\n', stderr);
  progress_line_open = false;
}

}  // namespace rcac::engine
