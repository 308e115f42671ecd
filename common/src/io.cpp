#include "rcac/common/io.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace rcac {

std::string read_text_file(const std::string& path, const std::string& field) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(field, "cannot read " + path + ": " + std::strerror(errno));
  std::string out;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    out.append(buf, n);
    if (out.size() > max_input_file_bytes) {
      std::fclose(f);
      throw InputError(field, "cannot read " + path + ": longer than " + std::to_string(max_input_file_bytes >> 20) +
                                  " MiB, more than any input of rcac (a device such as /dev/zero?)");
    }
  }
  const int err = std::ferror(f) ? errno : 0;  // e.g. EISDIR: fopen succeeds on a directory
  std::fclose(f);
  if (err) throw InputError(field, "cannot read " + path + ": " + std::strerror(err));
  return out;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  auto failure = [&](int err) { return InputError("out", "cannot write " + path + ": " + std::strerror(err)); };
  // Same directory as path, so rename() is atomic (no cross-file-system move).
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    // Mode 0666 before the umask: the final file gets the usual permissions.
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) throw failure(errno);
  }
  if (fd < 0) throw failure(EEXIST);
  auto abandon = [&](int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    return failure(err);
  };
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw abandon(errno);
    }
    p += w;
    left -= static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0) throw abandon(errno);
  const int rc = ::close(fd);
  fd = -1;
  if (rc != 0) throw abandon(errno);
  if (std::rename(temp.c_str(), path.c_str()) != 0) throw abandon(errno);
}

}  // namespace rcac
