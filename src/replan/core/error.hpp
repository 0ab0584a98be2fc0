#pragma once
// One exception type for every user-facing failure (bad file, bad field, bad option). The
// message names the file or option, the field and the problem; the CLI prints it on one line.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace replan {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// `text` for an error message, on one line: control characters (a newline in a key, say)
// become escapes such as \n or \x01, and a text longer than `max_chars` is cut with "...".
inline std::string printable(std::string_view text, std::size_t max_chars = 200) {
  std::string out;
  for (const char ch : text) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace replan
