#pragma once
// Result files are written whole or not at all: write to a temporary name beside the target,
// flush, then rename (atomic on POSIX file systems).
#include <string>

namespace replan {

// Writes `contents` to `path` atomically; throws replan::Error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& contents);

// Reads a whole file; throws replan::Error naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace replan
