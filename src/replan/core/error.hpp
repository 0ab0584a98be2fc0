#pragma once
// One exception type for every user-facing failure (bad file, bad field, bad option). The
// message names the file or option, the field and the problem; the CLI prints it on one line.
#include <stdexcept>
#include <string>

namespace replan {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace replan
