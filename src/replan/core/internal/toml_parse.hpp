#pragma once
// Parses the text of a TOML input file; a syntax error becomes one replan::Error naming the
// kind of file, the file and the line: "world file 'w.toml': line 5: ...". Every TOML reader
// (world files, experiment files, arm experiment files) starts here.
//
// Before toml++ sees the text, its shape is bounded (toml++ recurses once per dotted-key part
// and per table-header part, so a 100 KB key overflows the stack): a dotted key or table
// header of more than kMaxTomlKeyParts parts, arrays and inline tables nested deeper than
// kMaxTomlNesting, or a line longer than kMaxTomlLineBytes is an error naming the line.
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "replan/core/error.hpp"

namespace replan::detail {

inline constexpr std::size_t kMaxTomlKeyParts = 64;
inline constexpr std::size_t kMaxTomlNesting = 64;
inline constexpr std::size_t kMaxTomlLineBytes = std::size_t{1} << 20;  // 1 MiB

// Throws replan::Error when `text` exceeds the bounds above. A lexical scan only: comments and
// strings (basic, literal, multi-line) are skipped, keys are told from values by position
// (line start, table header, after '{' or ',' in an inline table), and anything the scan
// cannot place is left to toml++ to report.
inline void check_toml_shape(const std::string& text, const std::string& source, const std::string& kind) {
  std::size_t line = 1, line_start = 0;
  auto fail = [&](const std::string& problem) {
    std::ostringstream s;
    s << kind << " '" << printable(source, 1000) << "': line " << line << ": " << problem;
    throw Error(s.str());
  };
  auto newline_at = [&](std::size_t i) {  // text[i] == '\n'
    if (i - line_start > kMaxTomlLineBytes)
      fail("a line of " + std::to_string(i - line_start) + " bytes is longer than the " +
           std::to_string(kMaxTomlLineBytes) + " allowed");
    ++line;
    line_start = i + 1;
  };
  std::vector<char> nest;  // '[' array or '{' inline table, innermost last
  bool in_key = true;      // reading a key (or a table header) rather than a value
  bool in_header = false;
  std::size_t parts = 1;  // parts of the key being read
  const std::size_t n = text.size();
  auto key_start = [&] {
    in_key = true;
    parts = 1;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      newline_at(i);
      if (nest.empty()) {
        key_start();
        in_header = false;
      }
      continue;
    }
    if (c == '#') {  // a comment, to the end of the line
      while (i + 1 < n && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool basic = c == '"';
      if (i + 2 < n && text[i + 1] == c && text[i + 2] == c) {  // multi-line string
        i += 3;
        for (; i < n; ++i) {
          if (text[i] == '\n') {
            newline_at(i);
          } else if (basic && text[i] == '\\') {
            if (i + 1 < n && text[i + 1] == '\n') newline_at(i + 1);
            ++i;
          } else if (text[i] == c && i + 2 < n && text[i + 1] == c && text[i + 2] == c) {
            i += 2;
            // Up to two more quotes belong to the content: the closing delimiter is the last three.
            for (int extra = 0; extra < 2 && i + 1 < n && text[i + 1] == c; ++extra) ++i;
            break;
          }
        }
      } else {
        for (++i; i < n && text[i] != c && text[i] != '\n'; ++i)
          if (basic && text[i] == '\\' && i + 1 < n && text[i + 1] != '\n') ++i;
        if (i < n && text[i] == '\n') --i;  // unterminated: toml++ reports it; the newline is seen above
      }
      continue;
    }
    if (in_key) {
      if (c == '.') {
        if (++parts > kMaxTomlKeyParts)
          fail(std::string(in_header ? "a table header" : "a dotted key") + " of more than " +
               std::to_string(kMaxTomlKeyParts) + " parts");
      } else if (c == '=' && !in_header) {
        in_key = false;
      } else if (c == '[' && nest.empty() && !in_header) {
        in_header = true;  // [table] or [[array of tables]]
        parts = 1;
      } else if (c == ']' && in_header) {
        // The header's key ends here ("]]" or what follows is toml++'s to check).
      } else if (c == '}' && !nest.empty() && nest.back() == '{') {
        nest.pop_back();  // an empty inline table {}
        in_key = false;
      }
      continue;
    }
    // A value.
    if (c == '[' || c == '{') {
      nest.push_back(c);
      if (nest.size() > kMaxTomlNesting)
        fail("arrays and inline tables nested more than " + std::to_string(kMaxTomlNesting) + " deep");
      if (c == '{') key_start();
    } else if ((c == ']' || c == '}') && !nest.empty()) {
      nest.pop_back();
    } else if (c == ',' && !nest.empty() && nest.back() == '{') {
      key_start();
    }
  }
  if (n - line_start > kMaxTomlLineBytes)
    fail("a line of " + std::to_string(n - line_start) + " bytes is longer than the " +
         std::to_string(kMaxTomlLineBytes) + " allowed");
}

inline toml::table parse_toml(const std::string& text, const std::string& source, const std::string& kind) {
  check_toml_shape(text, source, kind);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << kind << " '" << printable(source, 1000) << "': line " << e.source().begin.line << ": "
      << printable(e.description(), 1000);
    throw Error(s.str());
  }
}

}  // namespace replan::detail
