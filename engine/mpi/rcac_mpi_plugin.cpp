// The MPI transport of `rcac sweep`, as a plugin that rcac loads only when it was started by an
// MPI launcher (engine/src/mpi_world.cpp). Kept out of the rcac executable because linking libmpi
// costs every rcac process ~4 ms of start-up, twice a whole single run (docs/SWEEPS.md, "MPI").
//
// A C interface of byte messages: nothing of C++ or of MPI's types crosses the dlopen boundary.
#include <mpi.h>

#include <cstdio>

extern "C" {

/// MPI_Init_thread with MPI_THREAD_SERIALIZED (rcac's threads call MPI one at a time, under a mutex).
/// Returns 0, or 1 with a message in err.
int rcac_mpi_init(int* rank, int* size, char* err, int err_len) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    std::snprintf(err, static_cast<size_t>(err_len), "MPI_Init_thread failed");
    return 1;
  }
  if (provided < MPI_THREAD_SERIALIZED) {
    std::snprintf(err, static_cast<size_t>(err_len), "the MPI library gives thread level %d, rcac needs MPI_THREAD_SERIALIZED", provided);
    MPI_Finalize();
    return 1;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return 0;
}

int rcac_mpi_send(int dest, int tag, const char* data, int n) {
  return MPI_Send(data, n, MPI_CHAR, dest, tag, MPI_COMM_WORLD) == MPI_SUCCESS ? 0 : 1;
}

/// Waits for a message from `source` (-1: any) and reports its source, tag and length in bytes.
int rcac_mpi_probe(int source, int* out_source, int* out_tag, int* out_n) {
  MPI_Status status;
  if (MPI_Probe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, &status) != MPI_SUCCESS) return 1;
  *out_source = status.MPI_SOURCE;
  *out_tag = status.MPI_TAG;
  return MPI_Get_count(&status, MPI_CHAR, out_n) == MPI_SUCCESS ? 0 : 1;
}

/// As rcac_mpi_probe without waiting: *out_flag = 0 when no message is there. A blocking probe
/// spins on a core, which the dispatcher of rank 0 must leave to the closed loops.
int rcac_mpi_iprobe(int source, int* out_flag, int* out_source, int* out_tag, int* out_n) {
  MPI_Status status;
  if (MPI_Iprobe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, out_flag, &status) != MPI_SUCCESS) return 1;
  if (*out_flag == 0) return 0;
  *out_source = status.MPI_SOURCE;
  *out_tag = status.MPI_TAG;
  return MPI_Get_count(&status, MPI_CHAR, out_n) == MPI_SUCCESS ? 0 : 1;
}

/// Receives the message that rcac_mpi_probe reported into buf (n bytes).
int rcac_mpi_recv(int source, int tag, char* buf, int n) {
  return MPI_Recv(buf, n, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) == MPI_SUCCESS ? 0 : 1;
}

void rcac_mpi_finalize() { MPI_Finalize(); }

}  // extern "C"
