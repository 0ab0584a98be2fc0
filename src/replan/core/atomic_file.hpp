#pragma once
// Files in and out. Result files are written whole or not at all: write to a temporary name
// beside the target, flush, then rename (atomic on POSIX file systems). Input files are read
// with limits, so that no input can hang a reader or exhaust memory.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "replan/core/error.hpp"

namespace replan {

// Input files are regular files of at most this size: a device (/dev/zero), a FIFO or a
// directory is refused before it is read, so no read can run forever or fill memory.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64ull << 20;  // 64 MiB

// Writes `contents` to `path` whole or not at all; throws replan::Error naming the path on
// failure. A regular file (or a new one) is written to a temporary name beside it and renamed
// onto it. A path that names something else that can be written (/dev/null, a FIFO, a
// terminal) is written directly, never replaced; a directory is refused.
inline void write_file_atomically(const std::string& path, const std::string& contents) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw Error("cannot write '" + path + "': it is a directory");
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) throw Error("cannot write '" + path + "': " + std::strerror(errno));
    const bool ok =
        std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0;
    if (std::fclose(f) != 0 || !ok) throw Error("cannot write '" + path + "': " + std::strerror(errno));
    return;
  }
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw Error("cannot write '" + path + "': " + std::strerror(errno));
  const bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() &&
                  std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error("cannot write '" + path + "': " + why);
  }
}

// Reads a whole input file; throws replan::Error naming the path when it cannot be read, is
// not a regular file, or is larger than kMaxInputFileBytes. Every reader of user files (world,
// experiment, robot, scene, request, scenario, trace) reads through it.
inline std::string read_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw Error("cannot read '" + path + "': " + why);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error("cannot read '" + path + "': not a regular file" +
                (S_ISDIR(st.st_mode) ? std::string(" (a directory)") : std::string()));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxInputFileBytes) {
    ::close(fd);
    throw Error("cannot read '" + path + "': " + std::to_string(st.st_size) + " bytes is more than the " +
                std::to_string(kMaxInputFileBytes >> 20) + " MiB an input file may have");
  }
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  while (got < text.size()) {
    const ::ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw Error("cannot read '" + path + "': " + why);
    }
    if (n == 0) break;  // the file shrank while being read: what is there
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(got);
  return text;
}

}  // namespace replan
