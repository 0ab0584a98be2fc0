#pragma once
// Files in and out. Result files are written whole or not at all: write to a temporary name
// beside the target, flush, then rename (atomic on POSIX file systems). Input files are read
// with limits, so that no input can hang a reader or exhaust memory.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>

#include "replan/core/error.hpp"

namespace replan {

// Input files are regular files of at most this size: a device (/dev/zero), a FIFO or a
// directory is refused before it is read, so no read can run forever or fill memory.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64ull << 20;  // 64 MiB

// A result file written piece by piece, whole or not at all: the pieces go to a temporary file
// beside `path` (a name of its own, so that two writers of the same path cannot clash), and
// commit() flushes it and renames it onto `path`; a writer destroyed before commit() removes
// it. A path that names something else that can be written (/dev/null, a FIFO, a terminal) is
// written directly, never replaced, and a directory is refused. Errors are replan::Error naming
// the path.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path) : path_(std::move(path)) {
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      if (S_ISDIR(st.st_mode)) throw Error("cannot write '" + path_ + "': it is a directory");
      f_ = std::fopen(path_.c_str(), "wb");
      if (f_ == nullptr) fail();
      return;
    }
    // Created like fopen's files (0666 less the umask), unlike mkstemp's 0600.
    static std::atomic<unsigned> serial{0};
    int fd = -1;
    do {
      tmp_ = path_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial.fetch_add(1));
      fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    } while (fd < 0 && errno == EEXIST);
    if (fd < 0) {
      tmp_.clear();
      fail();
    }
    f_ = ::fdopen(fd, "wb");
    if (f_ == nullptr) {
      const int e = errno;
      ::close(fd);
      std::remove(tmp_.c_str());
      errno = e;
      fail();
    }
  }
  ~AtomicFileWriter() {
    if (f_ != nullptr) std::fclose(f_);
    if (!tmp_.empty()) std::remove(tmp_.c_str());
  }
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view text) {
    if (f_ == nullptr) throw Error("cannot write '" + path_ + "': already committed");
    if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) fail();
  }
  void commit() {
    if (f_ == nullptr) throw Error("cannot write '" + path_ + "': already committed");
    const bool ok = std::fflush(f_) == 0 && (tmp_.empty() || ::fsync(::fileno(f_)) == 0);
    const int e = errno;
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (!ok || !closed) {
      if (!ok) errno = e;
      fail();
    }
    if (tmp_.empty()) return;
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail();
    tmp_.clear();
  }

 private:
  [[noreturn]] void fail() const { throw Error("cannot write '" + path_ + "': " + std::strerror(errno)); }
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

// Writes `contents` to `path` whole or not at all; throws replan::Error naming the path on
// failure. A regular file (or a new one) is written to a temporary name beside it and renamed
// onto it. A path that names something else that can be written (/dev/null, a FIFO, a
// terminal) is written directly, never replaced; a directory is refused.
inline void write_file_atomically(const std::string& path, const std::string& contents) {
  AtomicFileWriter w(path);
  w.write(contents);
  w.commit();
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
