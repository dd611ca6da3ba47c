// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/input_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>

#include "glidetrack/io/sha256.h"

namespace glidetrack {

namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::vector<InputFile>& registry() {
  static std::vector<InputFile> files;
  return files;
}
}  // namespace

int open_regular_file(const std::string& path, std::string& got) {
  got.clear();
  const char* kSpecial = "a special file (a device, a pipe or a socket), not a regular file";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    got = errno == ENOENT || errno == ENOTDIR ? "a path that does not exist"
                                              : std::string("a path that cannot be read (") + std::strerror(errno) + ")";
    return -1;
  }
  if (S_ISDIR(st.st_mode)) {
    got = "a directory";
    return -1;
  }
  if (!S_ISREG(st.st_mode)) {
    got = kSpecial;
    return -1;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    got = "a path that cannot be opened (permission denied?)";
    return -1;
  }
  // Checked again on what was opened: the path may have been replaced by a pipe meanwhile.
  const int flags = ::fcntl(fd, F_GETFL);
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    ::close(fd);
    got = kSpecial;
    return -1;
  }
  return fd;
}

InputRead read_regular_file(const std::string& path, std::size_t max_bytes, std::string& bytes, std::string& got) {
  bytes.clear();
  const int fd = open_regular_file(path, got);
  if (fd < 0) return InputRead::kRefused;
  struct stat st {};
  if (::fstat(fd, &st) != 0) st.st_size = 0;
  const std::size_t cap = max_bytes + 1;
  bytes.reserve(std::min<std::size_t>(cap, st.st_size > 0 ? static_cast<std::size_t>(st.st_size) + 1 : 4096));
  char buf[1 << 16];
  while (bytes.size() < cap) {
    const ssize_t n = ::read(fd, buf, std::min(sizeof buf, cap - bytes.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      bytes.clear();
      got = std::string("a read error (") + std::strerror(errno) + ")";
      return InputRead::kRefused;
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (bytes.size() > max_bytes) {
    bytes.clear();
    return InputRead::kTooLarge;
  }
  return InputRead::kOk;
}

void record_input_file(const std::string& path, const std::string& bytes) {
  InputFile f{path, sha256_hex(bytes), bytes.size()};
  const std::lock_guard<std::mutex> lock(registry_mutex());
  for (const InputFile& known : registry()) {
    if (known.path == f.path && known.sha256 == f.sha256) return;
  }
  registry().push_back(std::move(f));
}

std::vector<InputFile> recorded_input_files() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  return registry();
}

void clear_recorded_input_files() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  registry().clear();
}

}  // namespace glidetrack
