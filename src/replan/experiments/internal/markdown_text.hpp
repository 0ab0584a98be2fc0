#pragma once
// User text (planner labels, world and scenario names from experiment files) in the reports'
// Markdown: escaped so that it cannot break a table or a line.
#include <cstddef>
#include <string>

namespace replan::experiments::detail {

// In a table cell: a '|' would end the cell and a newline the row, and a backslash could
// escape the '|' that ends the cell.
inline std::string md_cell(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (ch == '|' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\r' || ch == '\n') {
      if (ch == '\r' && i + 1 < s.size() && s[i + 1] == '\n') ++i;
      out += "<br>";
    } else {
      out += ch;
    }
  }
  return out;
}

// On one Markdown line outside tables (headings, list items): newlines become spaces.
inline std::string md_line(std::string s) {
  for (char& ch : s)
    if (ch == '\r' || ch == '\n') ch = ' ';
  return s;
}

}  // namespace replan::experiments::detail
