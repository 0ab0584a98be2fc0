#pragma once
// Parses the text of a TOML input file; a syntax error becomes one replan::Error naming the
// kind of file, the file and the line: "world file 'w.toml': line 5: ...". Every TOML reader
// (world files, experiment files, arm experiment files) starts here.
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "replan/core/error.hpp"

namespace replan::detail {

inline toml::table parse_toml(const std::string& text, const std::string& source, const std::string& kind) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << kind << " '" << source << "': line " << e.source().begin.line << ": " << e.description();
    throw Error(s.str());
  }
}

}  // namespace replan::detail
