// The rcac executable: the command line is in rcac_cli (cli/src), what it computes in rcac_engine.
#include "rcac/cli/app.hpp"

int main(int argc, char** argv) {
#ifdef RCAC_MPI_SIBLING
  // This rcac is linked statically (fast start-up) and so cannot load the MPI plugin: under an MPI
  // launcher it becomes its dynamically linked twin, which can (docs/SWEEPS.md, "MPI").
  if (const int status = rcac::cli::become_mpi_sibling_if_launched(argv, RCAC_MPI_SIBLING); status != 0) return status;
#endif
  return rcac::cli::main(argc, argv);
}
