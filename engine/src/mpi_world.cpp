#include "mpi_world.hpp"

#include "rcac/engine/commands.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <dlfcn.h>
#include <filesystem>
#include <vector>

namespace rcac::engine {

namespace fs = std::filesystem;

struct MpiWorld::Plugin {
  void* handle = nullptr;
  int (*init)(int*, int*, char*, int) = nullptr;
  int (*send)(int, int, const char*, int) = nullptr;
  int (*probe)(int, int*, int*, int*) = nullptr;
  int (*iprobe)(int, int*, int*, int*, int*) = nullptr;
  int (*recv)(int, int, char*, int) = nullptr;
  void (*finalize)() = nullptr;
};

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

namespace {

/// Where the plugin may be: $RCAC_MPI_PLUGIN, beside the executable (build tree), ../lib/rcac (installed).
std::vector<std::string> plugin_candidates() {
  std::vector<std::string> c;
  if (const char* p = std::getenv("RCAC_MPI_PLUGIN")) c.emplace_back(p);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    c.push_back((exe.parent_path() / "librcac_mpi.so").string());
    c.push_back((exe.parent_path().parent_path() / "lib" / "rcac" / "librcac_mpi.so").string());
  }
  return c;
}

template <class F> void bind(void* handle, const char* name, F& f) {
  f = reinterpret_cast<F>(::dlsym(handle, name));
  if (f == nullptr) throw InputError("mpi", std::string("the MPI plugin lacks ") + name);
}

}  // namespace

MpiWorld::MpiWorld() {
  if (!launched_by_mpi()) return;
  std::string tried;
  void* handle = nullptr;
  for (const std::string& path : plugin_candidates()) {
    // RTLD_GLOBAL: OpenMPI dlopens its own components, which need libmpi's symbols.
    handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle != nullptr) break;
    const char* e = ::dlerror();
    tried += (tried.empty() ? " " : "; ") + path + ": " + (e ? e : "not loadable");
  }
  if (handle == nullptr)
    throw InputError("mpi", "started by an MPI launcher, but rcac was built without its MPI plugin, or it cannot be loaded "
                            "(install libopenmpi-dev and rebuild; or set RCAC_MPI_PLUGIN):" + tried);
  auto* p = new Plugin;
  p->handle = handle;
  try {
    bind(handle, "rcac_mpi_init", p->init);
    bind(handle, "rcac_mpi_send", p->send);
    bind(handle, "rcac_mpi_probe", p->probe);
    bind(handle, "rcac_mpi_iprobe", p->iprobe);
    bind(handle, "rcac_mpi_recv", p->recv);
    bind(handle, "rcac_mpi_finalize", p->finalize);
  } catch (...) {
    delete p;
    throw;
  }
  char err[256] = {0};
  if (p->init(&rank_, &size_, err, sizeof err) != 0) {
    delete p;
    throw InputError("mpi", err);
  }
  plugin_ = p;
}

MpiWorld::~MpiWorld() {
  if (plugin_ == nullptr) return;
  plugin_->finalize();
  delete plugin_;  // the library stays loaded: OpenMPI does not support unloading
}

void MpiWorld::send_locked(int to, int tag, const std::string& data) {
  if (plugin_->send(to, tag, data.data(), static_cast<int>(data.size())) != 0)
    throw std::runtime_error("MPI send to rank " + std::to_string(to) + " failed");
}

void MpiWorld::send(int to, int tag, const std::string& data) {
  std::lock_guard<std::mutex> g(mutex_);
  send_locked(to, tag, data);
}

MpiWorld::Message MpiWorld::receive_locked(int from) {
  Message m;
  int n = 0;
  if (plugin_->probe(from, &m.source, &m.tag, &n) != 0) throw std::runtime_error("MPI probe failed");
  m.data.resize(static_cast<size_t>(n));
  if (plugin_->recv(m.source, m.tag, m.data.data(), n) != 0)
    throw std::runtime_error("MPI receive from rank " + std::to_string(m.source) + " failed");
  return m;
}

MpiWorld::Message MpiWorld::receive(int from) {
  // Polled, with the mutex free between polls, so that the caller does not hold a core while it waits.
  for (;;) {
    {
      std::lock_guard<std::mutex> g(mutex_);
      int flag = 0, source = 0, tag = 0, n = 0;
      if (plugin_->iprobe(from, &flag, &source, &tag, &n) != 0) throw std::runtime_error("MPI probe failed");
      if (flag != 0) return receive_locked(source);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

MpiWorld::Message MpiWorld::exchange(int to, int tag, const std::string& data) {
  std::lock_guard<std::mutex> g(mutex_);
  send_locked(to, tag, data);
  return receive_locked(to);
}

}  // namespace rcac::engine
