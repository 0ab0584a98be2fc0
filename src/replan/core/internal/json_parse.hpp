#pragma once
// Parses the text of a JSON input file (a trace); every failure is one replan::Error naming the
// kind of file, the file, the line and the field: "trace file 't.json': line 3: field
// 'runs[0].path_length': number overflow parsing '1e999'". Nesting deeper than kMaxJsonNesting
// is refused while parsing (a deep document would overflow the stack when copied or printed).
// JsonFields then reads typed fields of the parsed document with errors in the same form.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/core/error.hpp"

namespace replan::detail {

inline constexpr std::size_t kMaxJsonNesting = 64;

namespace json_internal {

// nlohmann's DOM builder, with the path to the value being read and a nesting bound.
class Builder {
 public:
  using json = nlohmann::json;
  Builder(json& root, const std::string& text, std::string prefix)
      : dom_(root), text_(text), prefix_(std::move(prefix)) {}

  bool null() { return value() && dom_.null(); }
  bool boolean(bool v) { return value() && dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return value() && dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value() && dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    return value() && dom_.number_float(v, s);
  }
  bool string(json::string_t& v) { return value() && dom_.string(v); }
  bool binary(json::binary_t& v) { return value() && dom_.binary(v); }
  bool start_object(std::size_t n) { return open(false) && dom_.start_object(n); }
  bool key(json::string_t& k) {
    path_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() {
    path_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return open(true) && dom_.start_array(n); }
  bool end_array() {
    path_.pop_back();
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& /*token*/, const Exception& e) {
    fail(position, e.what());
    return false;
  }

 private:
  struct Level {
    bool array = false;
    std::size_t next = 0;  // arrays: the index of the next element
    std::string key;       // objects: the last key
  };

  // The field of the value being read: "runs[0].path_length".
  std::string field() const {
    std::string f;
    for (std::size_t i = 0; i < path_.size(); ++i) {
      const Level& l = path_[i];
      if (l.array) {
        // Inside an array, the element being read is the last one counted (or the next).
        const std::size_t index = l.next > 0 && i + 1 < path_.size() ? l.next - 1 : l.next;
        f += "[" + std::to_string(index) + "]";
      } else {
        f += (f.empty() ? "" : ".") + l.key;
      }
    }
    return f;
  }

  [[noreturn]] void fail(std::size_t position, std::string problem) const {
    // nlohmann's "[json.exception.parse_error.101] " says nothing to a user.
    if (problem.rfind("[json.exception.", 0) == 0 && problem.find("] ") != std::string::npos)
      problem.erase(0, problem.find("] ") + 2);
    std::size_t line = 1;
    for (std::size_t i = 0; i < position && i < text_.size(); ++i) line += text_[i] == '\n';
    std::string where = field();
    throw Error(prefix_ + ": line " + std::to_string(line) + ": " +
                (where.empty() ? std::string() : "field '" + printable(where) + "': ") +
                printable(problem, 1000));
  }

  bool value() {
    if (!path_.empty() && path_.back().array) ++path_.back().next;
    return true;
  }
  bool open(bool array) {
    if (path_.size() >= kMaxJsonNesting) {
      // No position here: the line is that of the first deep value, found by a scan.
      std::size_t depth = 0, i = 0;
      bool in_string = false;
      for (; i < text_.size(); ++i) {
        const char c = text_[i];
        if (in_string) {
          if (c == '\\')
            ++i;
          else if (c == '"')
            in_string = false;
        } else if (c == '"') {
          in_string = true;
        } else if ((c == '[' || c == '{') && ++depth > kMaxJsonNesting) {
          break;
        } else if (c == ']' || c == '}') {
          --depth;
        }
      }
      fail(i, "nested more than " + std::to_string(kMaxJsonNesting) + " deep");
    }
    value();
    path_.push_back({array, 0, {}});
    return true;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& text_;
  std::string prefix_;
  std::vector<Level> path_;
};

}  // namespace json_internal

// The document in `text`; `prefix` starts every error ("trace file 't.json'").
inline nlohmann::json parse_json(const std::string& text, const std::string& prefix) {
  nlohmann::json root;
  json_internal::Builder builder(root, text, prefix);
  nlohmann::json::sax_parse(text, &builder);
  return root;
}

// Typed reads of a parsed document: "<prefix>: field 'runs[0].queries': must be an integer in [0, 1000]".
struct JsonFields {
  std::string prefix;

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(prefix + ": field '" + printable(field) + "': " + problem);
  }
  const nlohmann::json& at(const nlohmann::json& object, const char* key, const std::string& field) const {
    if (!object.is_object()) fail(field.empty() ? "(top level)" : field, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(field + (field.empty() ? "" : ".") + key, "missing");
    return *it;
  }
  static std::string join(const std::string& field, const char* key) {
    return field.empty() ? std::string(key) : field + "." + key;
  }
  const nlohmann::json& object(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_object()) fail(field, "must be an object");
    return v;
  }
  const nlohmann::json& array(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, "must be an array");
    return v;
  }
  double number(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "must be a finite number");
    return d;
  }
  template <class T>
  T integer(const nlohmann::json& v, const std::string& field, T lo = std::numeric_limits<T>::min(),
            T hi = std::numeric_limits<T>::max()) const {
    auto checked = [&](auto x) {
      if (!std::in_range<T>(x) || std::cmp_less(x, lo) || std::cmp_greater(x, hi))
        fail(field, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return static_cast<T>(x);
    };
    if (v.is_number_unsigned()) return checked(v.get<std::uint64_t>());
    if (v.is_number_integer()) return checked(v.get<std::int64_t>());
    fail(field, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  std::string string(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "must be a string");
    return v.get<std::string>();
  }
  bool boolean(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_boolean()) fail(field, "must be true or false");
    return v.get<bool>();
  }
};

}  // namespace replan::detail
