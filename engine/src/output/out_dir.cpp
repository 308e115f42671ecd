// Output directories: checked before any work, written atomically, removed again on failure.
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

OutDir prepare_out_dir(const std::string& dir, double needed_bytes) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw InputError("out", "the output directory name is empty");
  OutDir od;
  od.path = dir;
  auto cleanup = [&] {
    for (auto it = od.created.rbegin(); it != od.created.rend(); ++it) ::rmdir(it->c_str());
  };
  // Create missing components one by one, remembering which, so a failure can undo them.
  fs::path acc;
  for (const fs::path& part : fs::path(dir)) {
    acc /= part;
    if (part.empty() || part == "/") continue;
    const std::string p = acc.string();
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        cleanup();
        throw InputError("out", "cannot create directory " + dir + ": " + p + " exists and is not a directory");
      }
      continue;
    }
    if (::mkdir(p.c_str(), 0777) != 0) {
      const int err = errno;
      cleanup();
      throw InputError("out", "cannot create directory " + dir + ": " + p + ": " + std::strerror(err));
    }
    od.created.push_back(p);
  }
  // Probe: a file that can be created can be written (root ignores permission bits, access() lies).
  const std::string probe = dir + "/.rcac-probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int err = errno;
    cleanup();
    throw InputError("out", "cannot write in directory " + dir + ": " + std::strerror(err));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  struct statvfs fs_info {};
  if (needed_bytes > 0 && ::statvfs(dir.c_str(), &fs_info) == 0) {
    const double available = static_cast<double>(fs_info.f_bavail) * static_cast<double>(fs_info.f_frsize);
    if (available < needed_bytes) {
      cleanup();
      throw InputError("out", dir + " has " + bytes_text(available) + " free on its file system; the output needs about " +
                                  bytes_text(needed_bytes));
    }
  }
  return od;
}

double estimated_trace_bytes(const Scenario& s, const std::string& path, const std::string& precision) {
  std::string p = path, q = precision;
  const int digits = resolve_path_precision(p, q, false).digits10 + 3;  // max_digits10
  const double rows = static_cast<double>(sample_intervals(s)) + 1;
  // Each value: its digits, sign, point, exponent and separator.
  return rows * static_cast<double>(trace_columns(s).size()) * (digits + 8);
}

void write_outputs(const OutDir& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  // One writer at a time replaces the set in dir: an exclusive flock on the directory itself, held to the
  // end of this call (a second rcac writing the same directory waits, then replaces the whole set, so the
  // directory ends with one complete set, the last writer's). Best effort: where directories cannot be
  // locked (some network file systems) the files are written without the lock.
  const int dir_fd = ::open(dir.path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0)
    while (::flock(dir_fd, LOCK_EX) != 0 && errno == EINTR) {
    }
  struct CloseOnExit {
    int fd;
    ~CloseOnExit() {
      if (fd >= 0) ::close(fd);  // releases the lock
    }
  } close_on_exit{dir_fd};
  // Temporaries of these names (write_file_atomically's NAME.tmp.PID.N) are only created under the lock,
  // so any found now were left by a writer killed mid-write: never read, removed.
  if (DIR* d = ::opendir(dir.path.c_str())) {
    std::vector<std::string> stale;
    while (const struct dirent* e = ::readdir(d)) {
      const std::string entry = e->d_name;
      for (const auto& file : files) {
        const std::string prefix = file.first + ".tmp.";
        if (entry.size() > prefix.size() && entry.compare(0, prefix.size(), prefix) == 0) stale.push_back(entry);
      }
      if (entry.rfind(".rcac-probe.", 0) == 0 && entry != ".rcac-probe." + std::to_string(::getpid()))
        stale.push_back(entry);  // a probe of prepare_out_dir whose process was killed in that microsecond
    }
    ::closedir(d);
    for (const std::string& entry : stale) ::unlink((dir.path + "/" + entry).c_str());
  }
  // The last file is the manifest, which holds the others' checksums: the previous one is removed before any
  // file of the set is replaced, and the new one is renamed into place last. Killed at any moment, the
  // directory holds the previous complete set, data files without a manifest (no result: golden verify
  // refuses it), or the new complete set; never a manifest beside another run's data files.
  if (!files.empty()) ::unlink((dir.path + "/" + files.back().first).c_str());
  std::vector<std::string> written;
  try {
    for (const auto& [name, content] : files) {
      const std::string path = dir.path + "/" + name;
      write_file_atomically(path, content);
      written.push_back(path);
    }
  } catch (...) {
    for (const std::string& p : written) ::unlink(p.c_str());
    for (auto it = dir.created.rbegin(); it != dir.created.rend(); ++it) ::rmdir(it->c_str());
    throw;
  }
}

void abandon_out_dir(const OutDir& dir) {
  for (auto it = dir.created.rbegin(); it != dir.created.rend(); ++it) ::rmdir(it->c_str());
}

}  // namespace rcac::engine
