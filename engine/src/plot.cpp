#include "plot.hpp"

#include "rcac/engine/commands.hpp"
#include "shortest_decimal.hpp"

#include "rcac/common/errors.hpp"
#include "rcac/common/io.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fcntl.h>
#include <spawn.h>
#include <string_view>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace rcac::engine {

std::string_view compare_plot_script();  // generated from engine/plot/compare_plot.py

namespace fs = std::filesystem;

namespace {

std::string extension_of(const std::string& path) { return fs::path(path).extension().string(); }

/// A private temporary directory, removed with everything in it when this object goes.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "rcac-plot-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw InputError("plot", "cannot create a temporary directory in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The interpreter $RCAC_PYTHON if set; else, tried in turn, the python3 on PATH, then Debian's
/// (whose python3-matplotlib a PATH python3 such as pyenv's may lack).
std::vector<std::string> python_candidates() {
  if (const char* p = std::getenv("RCAC_PYTHON")) return {p};
  std::vector<std::string> c;
  c.emplace_back("python3");
  c.emplace_back("/usr/bin/python3");
  return c;
}

/// Runs PYTHON SCRIPT ARGS… with its standard error in err_file; returns its exit status (127: not started).
int run_python(const std::string& python, const std::vector<std::string>& args, const std::string& err_file) {
  std::vector<char*> argv;
  std::vector<std::string> all = {python};
  all.insert(all.end(), args.begin(), args.end());
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

void check_plot_path(const std::string& out) {
  const std::string ext = extension_of(out);
  if (ext != ".png" && ext != ".svg") throw InputError("plot", "\"" + out + "\": the figure's name must end in .png or .svg");
  const fs::path dir = fs::absolute(out).parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("plot", "\"" + out + "\": no directory " + dir.string());
}

void plot_digits_against_time(const DigitsAgainstTime& d, const std::string& out, const std::string& title, double rtol) {
  check_plot_path(out);
  const TempDir tmp;
  std::string csv = d.x_label;
  for (const std::string& f : d.families) csv += "," + f;
  csv += "\n";
  for (size_t k = 0; k < d.x.size(); ++k) {
    csv += shortest_decimal(d.x[k]);
    for (const auto& family : d.digits) csv += "," + shortest_decimal(family[k]);
    csv += "\n";
  }
  const std::string script = tmp.path() + "/compare_plot.py", data = tmp.path() + "/digits.csv", err = tmp.path() + "/stderr";
  write_file_atomically(script, std::string(compare_plot_script()));
  write_file_atomically(data, csv);
  // Drawn beside out under a temporary name with out's extension (matplotlib picks the format from
  // it), then renamed: the figure is whole or absent.
  const std::string partial = out + ".tmp." + std::to_string(::getpid()) + extension_of(out);
  int status = 127;
  for (const std::string& python : python_candidates()) {
    status = run_python(python, {script, data, partial, title, shortest_decimal(d.cap), shortest_decimal(rtol)}, err);
    if (status == 0) break;
  }
  if (status != 0) {
    std::error_code ec;
    fs::remove(partial, ec);
    std::string why;
    try {
      why = read_text_file(err, "plot");
    } catch (...) {
    }
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    const size_t last = why.rfind('\n');
    if (last != std::string::npos) why = why.substr(last + 1);  // a traceback's last line says what failed
    if (status == 127 && why.empty()) why = "no python3 found";
    throw InputError("plot", "drawing " + out + " needs python3 with matplotlib (Debian: python3-matplotlib; scripts/setup.sh installs it): " +
                                 (why.empty() ? "python3 exited with status " + std::to_string(status) : why));
  }
  std::error_code ec;
  fs::rename(partial, out, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw InputError("plot", "cannot write " + out);
  }
}

}  // namespace rcac::engine
