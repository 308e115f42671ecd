// Under an MPI launcher, the statically linked rcac hands over to its dynamically linked twin, which
// can load the MPI plugin (docs/SWEEPS.md, "MPI").
#include "rcac/cli/app.hpp"
#include "rcac/engine/commands.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace rcac::cli {

int become_mpi_sibling_if_launched(char** argv, const char* sibling) {
  if (!engine::launched_by_mpi()) return 0;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string target = ec ? std::string(sibling) : (exe.parent_path() / sibling).string();
  ::execv(target.c_str(), argv);
  const int err = errno;
  std::fprintf(stderr, "rcac: error: mpi: started by an MPI launcher, but this statically linked rcac cannot load MPI, "
                       "and its MPI twin %s cannot be started (%s); build with libopenmpi-dev installed\n",
               target.c_str(), std::strerror(err));
  return engine::kExitBadInput;
}

}  // namespace rcac::cli
