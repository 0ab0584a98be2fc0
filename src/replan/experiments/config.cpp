#include "replan/experiments/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <toml++/toml.h>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/toml_parse.hpp"
#include "replan/core/random.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/experiments/internal/toml_reader.hpp"

namespace replan::experiments {

namespace {

// Sabbadini et al.'s planners, by display name and the command-line name they will carry: a
// name from this list that the catalog lacks is "not available yet", not "unknown".
const std::vector<std::pair<std::string, std::string>>& paper_planners() {
  static const std::vector<std::pair<std::string, std::string>> names{
      {"RRT-Connect", "rrt-connect"},
      {"RRT-Connect (smoothed)", "rrt-connect-smoothed"},
      {"RRT*", "rrt-star"},
      {"EIT*", "eit-star"},
      {"AORRTC", "aorrtc"},
      {"RRT^X", "rrtx"},
      {"RRT^X (initial)", "rrtx-initial"},
      {"oracle", "oracle"}};
  return names;
}

std::string available_planners() {
  std::ostringstream s;
  bool first = true;
  for (const auto& p : planner_catalog()) {
    s << (first ? "" : ", ") << p.display_name << " (" << p.name << ")";
    first = false;
  }
  return s.str();
}

using Reader = TomlReader;

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string world_label(const std::string& builtin, std::uint64_t seed, const World& w,
                        const std::string& file) {
  if (builtin == "random-rectangles") return "random-rectangles #" + std::to_string(seed);
  if (!builtin.empty()) return builtin;
  if (!w.name.empty()) return w.name;
  return std::filesystem::path(file).stem().string();
}

// Labels already used, so that "listed twice" is found without comparing every pair; and the
// number of worlds the file may make.
struct Seen {
  std::set<std::string> planner_labels;
  std::set<std::string> world_labels;
  std::size_t max_worlds = kMaxWorlds;
};

void parse_planner(const Reader& r, const toml::table& t, const std::string& key, ExperimentConfig& c,
                   Seen& seen) {
  r.only_keys(t, {"name", "label", "params"}, key + ".");
  const toml::node* name = t.get("name");
  if (name == nullptr) r.fail(t, key + ".name", "missing");
  const std::string given = r.string(*name, key + ".name");
  const PlannerSpec* spec = nullptr;
  try {
    spec = &find_planner_by_any_name(given);
  } catch (const Error& e) {
    r.fail(*name, key + ".name", e.what());
  }
  PlannerConfig p;
  p.name = spec->name;
  p.label = spec->display_name;
  if (const toml::node* l = t.get("label")) p.label = r.string(*l, key + ".label");
  ParamValues overrides;
  if (const toml::node* params = t.get("params"))
    overrides = r.planner_params(*params, key + ".params", *spec);
  p.params = resolve_params(*spec, overrides);
  if (!seen.planner_labels.insert(p.label).second)
    r.fail(t, key + ".label",
           "two planners are labelled '" + printable(p.label) + "' (give one a different 'label')");
  c.planners.push_back(std::move(p));
}

void parse_world(const Reader& r, const toml::table& t, const std::string& key, const std::string& base_dir,
                 ExperimentConfig& c, Seen& seen) {
  r.only_keys(t, {"world", "seeds", "set", "representative", "runs"}, key + ".");
  const toml::node* wn = t.get("world");
  if (wn == nullptr) r.fail(t, key + ".world", "missing");
  const std::string spec = r.string(*wn, key + ".world");
  std::string builtin, file;
  if (is_builtin_world(spec)) {
    builtin = spec;
  } else {
    std::filesystem::path p(spec);
    if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
    std::error_code ec;  // a path too long to look up is "not found" too, not an exception
    if (!std::filesystem::exists(p, ec)) {
      std::string known;
      for (const auto& n : builtin_world_names()) known += (known.empty() ? "" : ", ") + n;
      r.fail(*wn, key + ".world",
             "unknown world '" + printable(spec) + "' (built-in: " + known +
                 "; or a world file, relative to the experiment file" +
                 (ec ? std::string(": ") + ec.message() : std::string()) + ")");
    }
    file = p.string();
  }
  std::vector<std::uint64_t> seeds;
  const toml::node* sn = t.get("seeds");
  if (sn != nullptr) {
    if (builtin != "random-rectangles")
      r.fail(*sn, key + ".seeds", "only a random-rectangles world takes seeds");
    if (const toml::array* a = sn->as_array()) {
      if (c.worlds.size() + a->size() > seen.max_worlds)
        r.fail(*sn, key + ".seeds",
               "more than " + std::to_string(seen.max_worlds) + " worlds in the experiment");
      for (std::size_t i = 0; i < a->size(); ++i)
        seeds.push_back(static_cast<std::uint64_t>(
            r.integer(*a->get(i), key + ".seeds[" + std::to_string(i) + "]", 1, INT64_MAX)));
    } else if (const toml::table* st = sn->as_table()) {
      r.only_keys(*st, {"first", "count"}, key + ".seeds.");
      const toml::node* f = st->get("first");
      const toml::node* n = st->get("count");
      if (f == nullptr) r.fail(*st, key + ".seeds.first", "missing");
      if (n == nullptr) r.fail(*st, key + ".seeds.count", "missing");
      const auto first = r.integer(*f, key + ".seeds.first", 1, INT64_MAX / 2);
      const auto count = r.integer(*n, key + ".seeds.count", 1, static_cast<std::int64_t>(seen.max_worlds));
      if (c.worlds.size() + static_cast<std::size_t>(count) > seen.max_worlds)
        r.fail(*n, key + ".seeds.count",
               "more than " + std::to_string(seen.max_worlds) + " worlds in the experiment");
      for (std::int64_t i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(first + i));
    } else {
      r.fail(*sn, key + ".seeds", "must be an array of seeds or a table { first, count }");
    }
    if (seeds.empty()) r.fail(*sn, key + ".seeds", "must name at least one seed");
  } else {
    seeds.push_back(builtin == "random-rectangles" ? 1 : 0);
    if (c.worlds.size() + 1 > seen.max_worlds)
      r.fail(*wn, key + ".world",
             "more than " + std::to_string(seen.max_worlds) + " worlds in the experiment");
  }
  int runs = c.runs;
  if (const toml::node* rn = t.get("runs"))
    runs = static_cast<int>(r.integer(*rn, key + ".runs", 1, 10000000));
  std::string set;
  if (const toml::node* s = t.get("set"))
    set = r.string(*s, key + ".set");
  else if (seeds.size() > 1)
    set = "random-rectangles #" + std::to_string(seeds.front()) + "-#" + std::to_string(seeds.back());
  std::uint64_t representative = seeds.front();
  if (const toml::node* rep = t.get("representative")) {
    representative = static_cast<std::uint64_t>(r.integer(*rep, key + ".representative", 1, INT64_MAX));
    bool found = false;
    for (auto s : seeds) found = found || s == representative;
    if (!found) r.fail(*rep, key + ".representative", "is not one of this entry's seeds");
  }
  for (const auto seed : seeds) {
    WorldConfig w;
    try {
      w.world = builtin.empty() ? load_world_file(file) : make_builtin_world(builtin, seed);
    } catch (const Error& e) {
      r.fail(*wn, key + ".world", e.what());
    }
    w.world_seed = builtin == "random-rectangles" ? seed : 0;
    w.source = builtin.empty() ? spec : builtin;
    w.label = world_label(builtin, seed, w.world, file);
    w.set = set;
    w.representative = !set.empty() && seed == representative;
    w.runs = runs;
    if (!seen.world_labels.insert(w.label).second)
      r.fail(*wn, key + ".world", "world '" + printable(w.label) + "' is listed twice");
    c.worlds.push_back(std::move(w));
  }
}

}  // namespace

const PlannerSpec& find_planner_by_any_name(const std::string& name) {
  for (const auto& s : planner_catalog())
    if (s.name == name || s.display_name == name) return s;
  // The paper's name of a planner whose catalog display name is spelled differently.
  for (const auto& [display, cli] : paper_planners())
    if (name == display || name == cli)
      for (const auto& s : planner_catalog())
        if (s.name == cli) return s;
  for (const auto& [display, cli] : paper_planners())
    if (name == display || name == cli)
      throw Error("planner '" + printable(name) +
                  "' is not available in this build yet (available: " + available_planners() + ")");
  throw Error("unknown planner '" + printable(name) + "' (available: " + available_planners() + ")");
}

ExperimentConfig parse_experiment_toml(const std::string& text, const std::string& source,
                                       const std::string& base_dir) {
  return parse_experiment_toml_with_world_limit(text, source, base_dir, kMaxWorlds);
}

ExperimentConfig parse_experiment_toml_with_world_limit(const std::string& text, const std::string& source,
                                                        const std::string& base_dir, std::size_t max_worlds) {
  Reader r{source};
  const toml::table root = detail::parse_toml(text, source, "experiment file");
  r.only_keys(root,
              {"name", "description", "seed", "runs", "budgets", "max_queries", "sensor_range", "tau",
               "robot_speed", "max_total_runs", "planners", "worlds", "report"},
              "");
  ExperimentConfig c;
  c.file_path = source;
  c.file_text = text;
  c.name = std::filesystem::path(source).stem().string();
  if (auto n = root.get("name")) c.name = r.string(*n, "name");
  if (auto n = root.get("description")) c.description = r.string(*n, "description");
  if (auto n = root.get("seed")) c.seed = static_cast<std::uint64_t>(r.integer(*n, "seed", 0, INT64_MAX));
  if (auto n = root.get("runs")) c.runs = static_cast<int>(r.integer(*n, "runs", 1, 10000000));
  if (auto n = root.get("budgets"))
    c.budgets = r.distinct_positives(*n, "budgets", "budget", kMaxBudgetSeconds, kMaxBudgets);
  if (auto n = root.get("max_queries"))
    c.options.max_queries = static_cast<int>(r.integer(*n, "max_queries", 1, 100000000));
  if (auto n = root.get("sensor_range")) {
    c.options.sensor_range = r.number(*n, "sensor_range");
    if (!(c.options.sensor_range >= kWorldMinSensorRange && c.options.sensor_range <= kWorldMaxSensorRange))
      r.fail(*n, "sensor_range",
             "must be in [" + number_text(kWorldMinSensorRange) + ", " + number_text(kWorldMaxSensorRange) +
                 "] (the sensor ranges a world may state)");
  }
  if (auto n = root.get("tau")) {
    c.options.tau = r.number(*n, "tau");
    if (!(c.options.tau > 0.0)) r.fail(*n, "tau", "must be positive (inf = no horizon)");
  }
  if (auto n = root.get("robot_speed")) {
    c.options.robot_speed = r.number(*n, "robot_speed");
    if (!(c.options.robot_speed >= kMinRobotSpeed && c.options.robot_speed <= kMaxRobotSpeed))
      r.fail(*n, "robot_speed",
             "must be in [" + number_text(kMinRobotSpeed) + ", " + number_text(kMaxRobotSpeed) + "]");
  }
  if (auto n = root.get("max_total_runs"))
    c.max_total_runs = r.integer(*n, "max_total_runs", 1, kMaxTotalRunsCeiling);
  if (auto n = root.get("report")) {
    const toml::table& t = r.table(*n, "report");
    r.only_keys(t, {"path_runs", "snapshot_queries"}, "report.");
    if (auto m = t.get("path_runs"))
      c.report.path_runs = static_cast<int>(r.integer(*m, "report.path_runs", 1, 100000));
    if (auto m = t.get("snapshot_queries"))
      c.report.snapshot_queries = static_cast<int>(r.integer(*m, "report.snapshot_queries", 1, 12));
  }

  const toml::node* planners = root.get("planners");
  if (planners == nullptr) r.fail(root.source(), "planners", "missing (add [[planners]] tables)");
  const toml::array* pa = planners->as_array();
  if (pa == nullptr || pa->empty())
    r.fail(*planners, "planners", "must be an array of tables ([[planners]])");
  if (pa->size() > kMaxPlanners)
    r.fail(*planners, "planners", "more than " + std::to_string(kMaxPlanners) + " planners");
  Seen seen;
  seen.max_worlds = std::min(max_worlds, kMaxWorlds);
  for (std::size_t i = 0; i < pa->size(); ++i) {
    const std::string key = "planners[" + std::to_string(i) + "]";
    parse_planner(r, r.table(*pa->get(i), key), key, c, seen);
  }
  const toml::node* worlds = root.get("worlds");
  if (worlds == nullptr) r.fail(root.source(), "worlds", "missing (add [[worlds]] tables)");
  const toml::array* wa = worlds->as_array();
  if (wa == nullptr || wa->empty()) r.fail(*worlds, "worlds", "must be an array of tables ([[worlds]])");
  for (std::size_t i = 0; i < wa->size(); ++i) {
    const std::string key = "worlds[" + std::to_string(i) + "]";
    parse_world(r, r.table(*wa->get(i), key), key, base_dir, c, seen);
  }
  validate(c.options);
  try {
    (void)total_runs(c);
  } catch (const Error& e) {
    const toml::node* limit = root.get("max_total_runs");
    r.fail(limit ? limit->source() : toml::source_region{}, "max_total_runs", e.what());
  }
  return c;
}

ExperimentConfig load_experiment_file(const std::string& path) {
  const std::string text = read_file(path);
  return parse_experiment_toml(text, path, std::filesystem::path(path).parent_path().string());
}

namespace {
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The part of the configuration that decides what runs produce: the hash covers this only,
// so a changed description or report option does not orphan a database.
nlohmann::json identity_json(const ExperimentConfig& c) {
  nlohmann::json j;
  j["name"] = c.name;
  j["seed"] = c.seed;
  j["runs"] = c.runs;
  j["budgets"] = c.budgets;
  j["options"] = {{"max_queries", c.options.max_queries},
                  {"tau", finite_or_null(c.options.tau)},
                  {"robot_speed", c.options.robot_speed},
                  {"sensor_range", c.options.sensor_range}};
  auto planners = nlohmann::json::array();
  for (const auto& p : c.planners)
    planners.push_back({{"name", p.name}, {"label", p.label}, {"params", p.params}});
  j["planners"] = planners;
  auto worlds = nlohmann::json::array();
  for (const auto& w : c.worlds)
    worlds.push_back({{"label", w.label},
                      {"source", w.source},
                      {"world_seed", w.world_seed},
                      {"set", w.set},
                      {"representative", w.representative},
                      {"runs", w.runs},
                      {"world_toml", world_to_toml(w.world)}});
  j["worlds"] = worlds;
  return j;
}
}  // namespace

nlohmann::json resolved_config_json(const ExperimentConfig& c) {
  nlohmann::json j = identity_json(c);
  j["description"] = c.description;
  j["report"] = {{"path_runs", c.report.path_runs}, {"snapshot_queries", c.report.snapshot_queries}};
  for (std::size_t i = 0; i < c.planners.size(); ++i)
    j["planners"][i]["display_name"] = find_planner(c.planners[i].name).display_name;
  j["config_hash"] = config_hash(c);
  return j;
}

std::string config_hash(const ExperimentConfig& c) { return fnv1a_hex(identity_json(c).dump()); }

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {
// a * b + c, or nullopt when it leaves int64.
std::optional<std::int64_t> mul_add(std::int64_t a, std::int64_t b, std::int64_t c) {
  std::int64_t out = 0;
  if (__builtin_mul_overflow(a, b, &out) || __builtin_add_overflow(out, c, &out)) return std::nullopt;
  return out;
}
}  // namespace

RunIndex::RunIndex(const ExperimentConfig& c)
    : seed_(c.seed), planners_(static_cast<std::int64_t>(c.planners.size())) {
  const std::string what = "the experiment has more runs than int64 can count";
  world_first_.reserve(c.worlds.size());
  for (const auto& w : c.worlds) {
    world_first_.push_back(per_budget_);
    const auto next = mul_add(static_cast<std::int64_t>(w.runs), planners_, per_budget_);
    if (!next || w.runs < 0) throw Error(what);
    per_budget_ = *next;
  }
  const auto total = mul_add(per_budget_, static_cast<std::int64_t>(c.budgets.size()), 0);
  if (!total) throw Error(what);
  total_ = *total;
  if (total_ > c.max_total_runs) {
    std::ostringstream s;
    s << "the experiment has " << total_ << " runs (" << c.budgets.size() << " budgets x " << c.worlds.size()
      << " worlds' runs x " << c.planners.size() << " planners), more than the limit of " << c.max_total_runs
      << (c.max_total_runs == kDefaultMaxTotalRuns ? " (the default)" : "") << ": if that is intended, state "
      << "max_total_runs = " << total_;
    throw Error(s.str());
  }
}

RunKey RunIndex::key(std::int64_t id) const {
  if (id < 0 || id >= total_)
    throw std::out_of_range("run id " + std::to_string(id) + " outside [0, " + std::to_string(total_) + ")");
  RunKey k;
  k.id = id;
  k.budget = static_cast<int>(id / per_budget_);
  const std::int64_t in_budget = id % per_budget_;
  // The last world whose first run is at or before in_budget (worlds with no runs share an offset).
  const auto it = std::upper_bound(world_first_.begin(), world_first_.end(), in_budget);
  k.world = static_cast<int>(it - world_first_.begin()) - 1;
  const std::int64_t in_world = in_budget - world_first_[static_cast<std::size_t>(k.world)];
  k.run = static_cast<int>(in_world / planners_);
  k.planner = static_cast<int>(in_world % planners_);
  k.seed = derive_seed(seed_, static_cast<std::uint64_t>(k.run));
  return k;
}

std::int64_t total_runs(const ExperimentConfig& c) { return RunIndex(c).size(); }

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&]() -> Error {
    return Error("option '--shard': '" + printable(text) + "' must be K/N with 1 <= K <= N (e.g. 3/10)");
  };
  if (slash == std::string::npos) throw bad();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 9 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(a) || !digits(b)) throw bad();
  Shard s{std::stoi(a), std::stoi(b)};
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw bad();
  return s;
}

bool in_shard(std::int64_t run_id, const Shard& shard) { return run_id % shard.count == shard.index - 1; }
bool in_shard(const RunKey& run, const Shard& shard) { return in_shard(run.id, shard); }

}  // namespace replan::experiments
