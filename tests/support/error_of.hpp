#pragma once
// The message of the replan::Error that f throws, or "(no error)" when it throws none: tests
// then match the message (what the user sees) with HasSubstr.
#include <functional>
#include <string>

#include "replan/core/error.hpp"

namespace replan::test {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace replan::test
