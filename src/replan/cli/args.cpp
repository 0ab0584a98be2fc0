#include "replan/cli/args.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "replan/core/error.hpp"

namespace replan::cli {

Args::Args(const std::string& command, const std::vector<std::string>& argv,
           const std::set<std::string>& options, const std::set<std::string>& flags,
           const std::set<std::string>& repeatable)
    : command_(command) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const bool is_flag = flags.count(name) > 0;
    if (!is_flag && !options.count(name))
      throw Error(command_ + ": unknown option '--" + printable(name) + "' (see 'replan " + command_ +
                  " --help')");
    if (is_flag) {
      if (inline_value) throw Error(command_ + ": option '--" + name + "' takes no value");
      value = "1";
    } else if (!inline_value) {
      if (i + 1 >= argv.size()) throw Error(command_ + ": option '--" + name + "' needs a value");
      value = argv[++i];
    }
    auto& slot = values_[name];
    if (!slot.empty() && !repeatable.count(name))
      throw Error(command_ + ": option '--" + name + "' given more than once");
    slot.push_back(value);
  }
}

bool Args::has(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();
}

std::string Args::require(const std::string& name) const {
  auto v = get(name);
  if (!v) throw Error(command_ + ": option '--" + name + "' is required");
  return *v;
}

std::vector<std::string> Args::all(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::number(const std::string& name, double fallback) const {
  auto v = get(name);
  return v ? parse_number(*v, "option '--" + name + "'") : fallback;
}

double Args::number(const std::string& name, double fallback, double lo, double hi) const {
  const auto text = get(name);
  if (!text) return fallback;
  const double v = parse_number(*text, command_ + ": option '--" + name + "'");
  if (!(v >= lo && v <= hi)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "must be in [%g, %g]", lo, hi);
    throw Error(command_ + ": option '--" + name + "': " + buf + " (got " + printable(*text) + ")");
  }
  return v;
}

ParamValues Args::assignments(const std::string& name) const {
  ParamValues v;
  for (const std::string& item : all(name)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(command_ + ": option '--" + name + "': '" + printable(item) + "' is not NAME=VALUE");
    const std::string key = item.substr(0, eq);
    v[key] = parse_number(item.substr(eq + 1), "option '--" + name + " " + printable(key) + "'");
  }
  return v;
}

double parse_number(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  // strtod skips leading white space; a value is its whole text.
  const bool spaced = !text.empty() && std::isspace(static_cast<unsigned char>(text.front()));
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || spaced || end != text.c_str() + text.size() || errno == ERANGE || std::isnan(v))
    throw Error(what + ": '" + printable(text) + "' is not a number");
  return v;
}

}  // namespace replan::cli
