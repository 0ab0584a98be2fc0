#pragma once
// Typed reads from a parsed experiment file (toml++) whose errors name the file, the line and
// the key: "experiment file 'F': line 3: key 'planners[1].name': problem". Shared by the 2D
// experiment files (experiments/config.hpp) and the arm experiment files (experiments/arm_experiment.hpp).
// Every message is one line: the file name, the key and the problem go through printable(), so
// a quoted key holding a newline is echoed as "a\nb".
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "replan/core/error.hpp"
#include "replan/planners/planner_spec.hpp"

namespace replan::experiments {

struct TomlReader {
  std::string source;

  [[noreturn]] void fail(const toml::source_region& where, const std::string& key,
                         const std::string& problem) const {
    std::ostringstream s;
    s << "experiment file '" << printable(source, 1000) << "': ";
    if (where.begin.line > 0) s << "line " << where.begin.line << ": ";
    s << "key '" << printable(key) << "': " << printable(problem, 4000);
    throw Error(s.str());
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& problem) const {
    fail(n.source(), key, problem);
  }

  void only_keys(const toml::table& t, const std::set<std::string>& allowed,
                 const std::string& prefix) const {
    for (const auto& [k, v] : t) {
      (void)v;
      const std::string name(k.str());
      if (allowed.count(name)) continue;
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      fail(k.source(), prefix + name, "unknown key (known: " + known + ")");
    }
  }

  double number(const toml::node& n, const std::string& key) const {
    if (auto v = n.value<double>()) {
      if (std::isnan(*v)) fail(n, key, "must be a number");
      return *v;
    }
    fail(n, key, "must be a number");
  }
  double positive(const toml::node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0) || !std::isfinite(v)) fail(n, key, "must be a positive number");
    return v;
  }
  std::int64_t integer(const toml::node& n, const std::string& key, std::int64_t lo, std::int64_t hi) const {
    const auto v = n.value_exact<std::int64_t>();
    if (!v) fail(n, key, "must be an integer");
    if (*v < lo || *v > hi)
      fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return *v;
  }
  std::string string(const toml::node& n, const std::string& key) const {
    const auto v = n.value_exact<std::string>();
    if (!v) fail(n, key, "must be a string");
    return *v;
  }
  const toml::table& table(const toml::node& n, const std::string& key) const {
    const toml::table* t = n.as_table();
    if (t == nullptr) fail(n, key, "must be a table");
    return *t;
  }
  const toml::array& array(const toml::node& n, const std::string& key) const {
    const toml::array* a = n.as_array();
    if (a == nullptr) fail(n, key, "must be an array");
    return *a;
  }
  // The table of a planner's parameter overrides, each checked against `spec` where it is written.
  ParamValues planner_params(const toml::node& n, const std::string& key, const PlannerSpec& spec) const {
    ParamValues overrides;
    for (const auto& [k, v] : table(n, key)) {
      const std::string name(k.str());
      const double value = number(v, key + "." + name);
      try {
        resolve_params(spec, {{name, value}});
      } catch (const Error& e) {
        fail(k.source(), key + "." + name, e.what());
      }
      overrides[name] = value;
    }
    return overrides;
  }
  // A non-empty array of at most `max_count` distinct positive numbers of at most `max_value`
  // (planning budgets).
  std::vector<double> distinct_positives(const toml::node& n, const std::string& key, const std::string& what,
                                         double max_value, std::size_t max_count) const {
    const toml::array& a = array(n, key);
    if (a.empty()) fail(n, key, "must list at least one " + what);
    if (a.size() > max_count) fail(n, key, "more than " + std::to_string(max_count) + " " + what + "s");
    std::vector<double> out;
    std::set<double> seen;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const double v = positive(*a.get(i), k);
      if (v > max_value) {
        std::ostringstream s;
        s << "must be at most " << max_value;
        fail(*a.get(i), k, s.str());
      }
      if (!seen.insert(v).second) fail(*a.get(i), k, "listed twice");
      out.push_back(v);
    }
    return out;
  }
};

}  // namespace replan::experiments
