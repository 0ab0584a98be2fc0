#pragma once
// A small command-line reader: `--name value` options (each at most once unless repeatable),
// checked against the options a command accepts, with errors that name the option.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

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

  double number(const std::string& name, double fallback) const;
  std::uint64_t unsigned_integer(const std::string& name, std::uint64_t fallback) const;
  // Every `--name NAME=VALUE` of a repeatable option, by NAME (a later one wins); VALUE is a
  // number. The names and values are checked by whoever applies them (a parameter table).
  ParamValues assignments(const std::string& name) const;

 private:
  std::string command_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

// Parses a whole string as a finite double or an unsigned integer; throws replan::Error
// naming `what` otherwise.
double parse_number(const std::string& text, const std::string& what);
std::uint64_t parse_unsigned(const std::string& text, const std::string& what);

}  // namespace replan::cli
