#include "replan/incremental/report.hpp"

#include <cstdio>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"

namespace replan {

namespace {

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key))
    throw Error("summary file '" + file + "': field '" + key + "': missing");
  return j.at(key);
}

std::string number(const nlohmann::json& v, const char* fmt, double scale = 1.0) {
  if (v.is_null()) return "inf";
  if (!v.is_number()) return "?";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v.get<double>() * scale);
  return buf;
}

// One table row; throws on a missing field (replan::Error) or a wrong type (json exception).
std::string row(const nlohmann::json& s, const std::string& file) {
  const auto& c = field(s, "config", file);
  std::string world = field(c, "world_name", file).get<std::string>();
  if (field(c, "world_seed", file).get<std::uint64_t>() != 0)
    world += " #" + std::to_string(c.at("world_seed").get<std::uint64_t>());
  field(c, "replan_version", file);  // read by the caller: checked here for the message
  field(c, "seed", file);
  std::ostringstream r;
  r << "| " << world << " | " << field(c, "planner", file).get<std::string>() << " | "
    << number(field(c, "budget", file), "%g", 1e3) << " | " << field(s, "runs", file).get<int>()
    << " | " << number(field(s, "success_rate", file), "%.0f%%", 100.0) << " | "
    << number(field(s, "median_path_length", file), "%.3f") << " | "
    << number(field(s, "median_solution_time", file), "%.3g", 1e3) << " | "
    << number(field(s, "median_queries", file), "%g") << " | "
    << number(field(s, "median_query_time", file), "%.3g", 1e6) << " | "
    << number(field(s, "p99_overrun", file), "%.3g", 1e6) << " / "
    << number(field(s, "max_overrun", file), "%.3g", 1e6) << " |\n";
  return r.str();
}

}  // namespace

std::string markdown_report(const std::vector<std::string>& files) {
  std::ostringstream rows;
  std::set<std::string> versions, seeds;
  for (const auto& file : files) {
    nlohmann::json s;
    try {
      s = nlohmann::json::parse(read_file(file));
    } catch (const nlohmann::json::parse_error& e) {
      throw Error("summary file '" + file + "': not valid JSON: " + e.what());
    }
    try {
      rows << row(s, file);
      versions.insert(s.at("config").at("replan_version").get<std::string>());
      seeds.insert(std::to_string(s.at("config").at("seed").get<std::uint64_t>()));
    } catch (const nlohmann::json::exception& e) {
      throw Error("summary file '" + file + "': " + e.what());
    }
  }
  auto join = [](const std::set<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
  };
  std::ostringstream o;
  o << "# replan results\n\n"
    << "replan version " << join(versions) << "; master seed " << join(seeds) << ". "
    << "Failed runs count as infinite in the medians (shown as inf when the median falls on "
       "them). Every row is rebuilt from its summary file, which holds the exact configuration.\n\n"
    << "| world | planner | budget (ms) | runs | success | median global path length | "
       "median global solution time (ms) | median queries | median query time (us) | "
       "deadline overrun p99 / max (us) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n"
    << rows.str();
  return o.str();
}

}  // namespace replan
