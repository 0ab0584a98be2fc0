#pragma once
// What every fuzz target shares (docs/fuzzing.md). The property of a parser: on any input it
// returns a valid object or throws replan::Error. Anything else that escapes (another exception,
// a crash, a sanitizer report, a hang, a huge allocation) is a finding; so is a returned object
// that breaks what its header promises, reported through invalid() below.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "replan/core/error.hpp"

namespace replan::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `parse` on the input; replan::Error is a clean rejection. Returns whether it succeeded.
template <class F>
bool clean(F&& parse) {
  try {
    parse();
    return true;
  } catch (const replan::Error&) {
    return false;
  }
}

// A parsed object that breaks its promise: a finding (abort, so libFuzzer keeps the input).
[[noreturn]] inline void invalid(const std::string& what) {
  std::fprintf(stderr, "replan fuzz: invalid object: %s\n", what.c_str());
  std::abort();
}

// For the parsers that read a file: the input bytes written to one file per process, under
// $TMPDIR (default /tmp), rewritten for every input and removed at exit.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& suffix) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/replan-fuzz-" +
            std::to_string(::getpid()) + suffix;
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() { std::remove(path_.c_str()); }

  const std::string& write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
      std::perror(path_.c_str());
      std::abort();  // the harness, not the parser: stop rather than report nonsense
    }
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace replan::fuzz
