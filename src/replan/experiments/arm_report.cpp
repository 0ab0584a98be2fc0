// The arm experiment's Markdown report (arm_report_markdown in arm_experiment.hpp), rebuilt from
// the raw runs in the database: per scenario the planners side by side, then all scenarios.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "replan/core/error.hpp"
#include "replan/experiments/arm_experiment.hpp"
#include "replan/experiments/internal/markdown_text.hpp"
#include "replan/experiments/sqlite.hpp"
#include "replan/experiments/statistics.hpp"

namespace replan {

namespace {

using experiments::CheckedRow;
using experiments::Connection;
using experiments::Statement;

using experiments::detail::md_cell;
using experiments::detail::md_line;

struct RunRow {
  bool reached = false;
  long collisions = 0;
  double time_to_goal = 0, stopped = 0, length = 0, clearance = 0;
  std::vector<double> cycle_times, plan_times;
};

struct Group {  // one planner in one scenario (or in all)
  std::vector<RunRow> runs;
};

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// The rows of one table: a metric per row, a planner per column.
void table(std::ostringstream& out, const std::vector<std::string>& labels,
           const std::map<std::string, Group>& g) {
  out << "| |";
  for (const std::string& l : labels) out << " " << md_cell(l) << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < labels.size(); ++i) out << "---:|";
  out << "\n";
  auto row = [&](const std::string& name, auto cell) {
    out << "| " << name << " |";
    for (const std::string& l : labels) {
      const auto it = g.find(l);
      out << " " << (it == g.end() ? std::string("-") : cell(it->second.runs)) << " |";
    }
    out << "\n";
  };
  row("runs", [](const std::vector<RunRow>& r) { return std::to_string(r.size()); });
  row("reached the goal (95% CI)", [](const std::vector<RunRow>& r) {
    long k = 0;
    for (const RunRow& x : r) k += x.reached;
    const auto ci = experiments::clopper_pearson(k, static_cast<long>(r.size()));
    return fixed(100.0 * k / static_cast<double>(r.size()), 1) + "% (" + fixed(100 * ci.lo, 1) + "-" +
           fixed(100 * ci.hi, 1) + ")";
  });
  row("collisions (runs with any)", [](const std::vector<RunRow>& r) {
    long total = 0, runs = 0;
    for (const RunRow& x : r) total += x.collisions, runs += x.collisions > 0;
    return std::to_string(total) + " (" + std::to_string(runs) + ")";
  });
  auto median_of = [](double RunRow::*field, bool reached_only, int digits) {
    return [=](const std::vector<RunRow>& r) {
      std::vector<double> v;
      for (const RunRow& x : r)
        if (!reached_only || x.reached) v.push_back(x.*field);
      return fixed(quantile(v, 0.5), digits);
    };
  };
  row("time to goal, s (median of reached)", median_of(&RunRow::time_to_goal, true, 2));
  row("stopped time, s (mean)", [](const std::vector<RunRow>& r) {
    double s = 0;
    for (const RunRow& x : r) s += x.stopped;
    return fixed(s / static_cast<double>(r.size()), 3);
  });
  row("stopped time, s (median)", median_of(&RunRow::stopped, false, 3));
  row("path length, rad (median of reached)", median_of(&RunRow::length, true, 2));
  row("closest approach, mm (min)", [](const std::vector<RunRow>& r) {
    double m = INFINITY;
    for (const RunRow& x : r) m = std::min(m, x.clearance);
    return fixed(1e3 * m, 1);
  });
  auto pooled = [](std::vector<double> RunRow::*field, double p) {
    return [=](const std::vector<RunRow>& r) {
      std::vector<double> v;
      for (const RunRow& x : r) v.insert(v.end(), (x.*field).begin(), (x.*field).end());
      return fixed(1e3 * quantile(v, p), 2);
    };
  };
  row("planning, ms p50 (all cycles)", pooled(&RunRow::plan_times, 0.5));
  row("planning, ms p99", pooled(&RunRow::plan_times, 0.99));
  row("cycle (filter+CAPT+plan), ms p50", pooled(&RunRow::cycle_times, 0.5));
  row("cycle, ms p99", pooled(&RunRow::cycle_times, 0.99));
  row("cycle, ms max", pooled(&RunRow::cycle_times, 1.0));
  out << "\n";
}

}  // namespace

std::string arm_report_markdown(const std::string& db_path) {
  Connection db(db_path, Connection::Mode::read_only);  // never writes beside the file
  db.check_integrity();
  db.check_foreign_keys();
  std::ostringstream out;
  {
    Statement q(
        db, "SELECT name, description, file_path, config_hash, config_json FROM arm_experiment WHERE id = 1");
    if (!q.step()) throw Error("results database '" + printable(db_path) + "' holds no arm experiment");
    const CheckedRow row(q, "arm_experiment", 0);
    out << "# Arm replanning: " << md_line(row.text(0)) << "\n\n";
    if (!row.text(1).empty()) out << row.text(1) << "\n\n";
    out << "From `" << md_line(row.text(2)) << "` (configuration hash " << md_line(row.text(3))
        << "); database `" << md_line(db_path) << "`.\n\n";
  }
  {
    Statement q(db, "SELECT DISTINCT replan_version FROM sessions ORDER BY id");
    out << "replan versions:";
    while (q.step()) out << " " << md_line(q.text(0));
    out << ". Every run's seed is its variation of the scenario; the runs' raw metrics are in table "
           "arm_runs.\n\n";
  }
  struct Keyed {
    std::string scenario, label;
    double budget;
    RunRow row;
  };
  std::vector<Keyed> rows;
  std::set<double> budgets;
  Statement q(
      db,
      "SELECT id, scenario, label, reached_goal, collisions, time_to_goal, stopped_time, path_length, "
      "min_clearance, cycle_times, plan_times, budget FROM arm_runs ORDER BY id");
  while (q.step()) {
    // Every value checked: a bad one is an error naming the table, the run and the column.
    const CheckedRow row(q, "arm_runs");
    RunRow r;
    r.reached = row.boolean(3);
    r.collisions = static_cast<long>(row.integer(4, 0, std::numeric_limits<std::int64_t>::max()));
    r.time_to_goal = row.number(5);
    r.stopped = row.number(6);
    r.length = row.number(7);
    r.clearance = row.number(8);
    r.cycle_times = row.doubles(9);
    r.plan_times = row.doubles(10);
    const double budget = row.finite(11);
    if (!(budget > 0.0)) row.fail(11, "a planning budget must be positive");
    rows.push_back({row.text(1), row.text(2), budget, std::move(r)});
    budgets.insert(rows.back().budget);
  }
  std::vector<std::string> scenarios, labels;
  std::map<std::string, std::map<std::string, Group>> by_scenario;
  std::map<std::string, Group> all;
  for (Keyed& k : rows) {
    // One column per planner, and per budget when the experiment has several.
    const std::string label = budgets.size() > 1 ? k.label + " " + fixed(1e3 * k.budget, 2) + " ms" : k.label;
    if (std::find(scenarios.begin(), scenarios.end(), k.scenario) == scenarios.end())
      scenarios.push_back(k.scenario);
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    by_scenario[k.scenario][label].runs.push_back(k.row);
    all[label].runs.push_back(std::move(k.row));
  }
  if (budgets.size() == 1)
    out << "Planning budget " << fixed(1e3 * *budgets.begin(), 2) << " ms per cycle.\n\n";
  if (scenarios.empty()) {
    out << "No finished runs yet.\n";
    return out.str();
  }
  for (const std::string& s : scenarios) {
    out << "## " << md_line(s) << "\n\n";
    table(out, labels, by_scenario[s]);
  }
  if (scenarios.size() > 1) {
    out << "## All scenarios\n\n";
    table(out, labels, all);
  }
  long collisions = 0;
  for (const auto& [l, g] : all)
    for (const RunRow& r : g.runs) collisions += r.collisions;
  out << "Collisions over all runs (independent fine-time audit against the true obstacles): " << collisions
      << ".\n";
  return out.str();
}

}  // namespace replan
