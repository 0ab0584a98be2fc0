#pragma once
// A small command-line reader: `--name value` options (each at most once unless repeatable),
// checked against the options a command accepts, with errors that name the option.
#include <charconv>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include "replan/core/error.hpp"
#include "replan/planners/param_table.hpp"

namespace replan::cli {

class Args {
 public:
  // `flags` take no value; `repeatable` may be given several times.
  Args(const std::string& command, const std::vector<std::string>& argv, const std::set<std::string>& options,
       const std::set<std::string>& flags = {}, const std::set<std::string>& repeatable = {});

  bool has(const std::string& name) const;
  std::optional<std::string> get(const std::string& name) const;
  std::string require(const std::string& name) const;
  std::vector<std::string> all(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

  // A number (inf is one; nan is not); `fallback` when the option is absent.
  double number(const std::string& name, double fallback) const;
  // The same in [lo, hi]; anything else throws "<command>: option '--name': must be in [lo, hi]".
  double number(const std::string& name, double fallback, double lo, double hi) const;
  // An integer of type T in [lo, hi] (by default every value of T), read as written: a sign
  // where T has none, a fraction, an exponent or a value out of range throws replan::Error
  // naming the option and the range, never wraps (--limit 4294967297 is not 1).
  template <class T>
  T integer(const std::string& name, T fallback, T lo = std::numeric_limits<T>::min(),
            T hi = std::numeric_limits<T>::max()) const;
  // Every `--name NAME=VALUE` of a repeatable option, by NAME (a later one wins); VALUE is a
  // number. The names and values are checked by whoever applies them (a parameter table).
  ParamValues assignments(const std::string& name) const;

 private:
  std::string command_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

// Parses a whole string as a double that is not NaN (inf allowed); throws replan::Error naming
// `what` otherwise.
double parse_number(const std::string& text, const std::string& what);

// Parses a whole string as an integer of type T in [lo, hi]; throws replan::Error naming `what`
// and the range otherwise.
template <class T>
T parse_integer(const std::string& text, const std::string& what, T lo = std::numeric_limits<T>::min(),
                T hi = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  T v{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
  if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi)
    throw Error(what + ": '" + printable(text) + "' is not an integer in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  return v;
}

template <class T>
T Args::integer(const std::string& name, T fallback, T lo, T hi) const {
  auto v = get(name);
  return v ? parse_integer<T>(*v, command_ + ": option '--" + name + "'", lo, hi) : fallback;
}

}  // namespace replan::cli
