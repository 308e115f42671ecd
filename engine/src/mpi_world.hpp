// The processes of an MPI launch (`mpirun -n N rcac sweep …`), through the plugin librcac_mpi.so
// (engine/mpi), loaded only when an MPI launcher started this process. Without one, the world is this
// process alone and nothing is loaded.
#pragma once

#include <mutex>
#include <string>

namespace rcac::engine {

class MpiWorld {
 public:
  /// Joins the MPI job if this process was started by an MPI launcher; else a world of one.
  /// Throws InputError("mpi", …) when launched by MPI but the plugin cannot be loaded or initialised.
  MpiWorld();
  ~MpiWorld();  // MPI_Finalize, on every rank, error or not
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  struct Message {
    int source = 0;
    int tag = 0;
    std::string data;
  };
  /// Blocking send and receive of byte strings; `from` = -1 receives from any rank.
  /// Calls are serialised by a mutex, so any thread may use them (MPI_THREAD_SERIALIZED).
  void send(int to, int tag, const std::string& data);
  Message receive(int from);
  /// One request and its reply, atomically with respect to this process's other threads.
  Message exchange(int to, int tag, const std::string& data);

 private:
  struct Plugin;
  Plugin* plugin_ = nullptr;
  int rank_ = 0, size_ = 1;
  std::mutex mutex_;
  void send_locked(int to, int tag, const std::string& data);
  Message receive_locked(int from);
};

}  // namespace rcac::engine
