#include "replan/experiments/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/deadline.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/internal/markdown_text.hpp"

namespace replan::experiments {

namespace {

constexpr const char* kInfMd = "∞";

using detail::md_cell;
using detail::md_line;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Three significant digits without exponents for the magnitudes tables hold.
std::string sig3(double v) {
  if (std::isnan(v)) return "–";
  if (std::isinf(v)) return v > 0 ? kInfMd : "-∞";
  const double a = std::fabs(v);
  if (a >= 100) return fmt("%.0f", v);
  if (a >= 10) return fmt("%.1f", v);
  if (a >= 1) return fmt("%.2f", v);
  if (a >= 0.001 || a == 0.0) return fmt("%.3g", v);
  return fmt("%.2e", v);
}

std::string percent(double fraction) {
  const double p = 100.0 * fraction;
  if (std::fabs(p - std::round(p)) < 1e-9) return fmt("%.0f%%", p);
  return fmt("%.1f%%", p);
}
std::string percent_ci(const Interval& ci) {
  return "[" + fmt("%.1f", 100.0 * ci.lo) + ", " + fmt("%.1f", 100.0 * ci.hi) + "]";
}

struct TimeUnit {
  double scale;
  const char* name;
};
TimeUnit unit_for(double seconds) {
  if (!std::isfinite(seconds) || seconds >= 1.0) return {1.0, "s"};
  if (seconds >= 1e-3) return {1e3, "ms"};
  return {1e6, "us"};
}

std::string slug(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (std::isalnum(u))
      out += static_cast<char>(std::tolower(u));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "x" : out;
}

std::string budget_slug(double seconds) {
  std::string s = fmt("%g", seconds * 1e3);
  return s + "ms";
}

// One formatted cell: the value, its interval, and a number to compare for "best".
struct Cell {
  std::string value, ci;
  double key = NAN;  // compared for the bold best (lower is better unless `higher`)
};

struct Row {
  std::string metric;
  bool higher_is_better = false;
  std::vector<Cell> cells;
};
struct Group {
  std::string environment;
  std::vector<Row> rows;
};

Cell median_cell(const MedianEstimate& m) {
  Cell c;
  c.key = m.median;
  c.value = sig3(m.median);
  if (std::isfinite(m.median)) c.ci = "[" + sig3(m.ci.lo) + ", " + sig3(m.ci.hi) + "]";
  return c;
}
// Counts (queries): whole numbers as such, halves of even-n medians with one decimal.
std::string count_text(double v) {
  if (!std::isfinite(v)) return sig3(v);
  return std::fabs(v - std::round(v)) < 1e-9 ? fmt("%.0f", v) : fmt("%.1f", v);
}
Cell count_cell(const MedianEstimate& m) {
  Cell c;
  c.key = m.median;
  c.value = count_text(m.median);
  if (std::isfinite(m.median)) c.ci = "[" + count_text(m.ci.lo) + ", " + count_text(m.ci.hi) + "]";
  return c;
}
Cell time_cell(const MedianEstimate& m) {
  Cell c;
  c.key = m.median;
  if (!std::isfinite(m.median)) {
    c.value = sig3(m.median);
    return c;
  }
  const TimeUnit u = unit_for(m.median);
  c.value = sig3(m.median * u.scale) + " " + u.name;
  c.ci = "[" + sig3(m.ci.lo * u.scale) + ", " + sig3(m.ci.hi * u.scale) + "]";
  return c;
}

// The featured worlds of the main table: every world outside a set and each set's example.
std::vector<int> featured_worlds(const Results& r) {
  std::vector<int> out;
  for (std::size_t w = 0; w < r.worlds.size(); ++w)
    if (r.worlds[w].set.empty() || r.worlds[w].representative) out.push_back(static_cast<int>(w));
  return out;
}
std::vector<std::pair<std::string, std::vector<int>>> world_sets(const Results& r) {
  std::vector<std::pair<std::string, std::vector<int>>> sets;
  for (std::size_t w = 0; w < r.worlds.size(); ++w) {
    const std::string& s = r.worlds[w].set;
    if (s.empty()) continue;
    auto it = std::find_if(sets.begin(), sets.end(), [&](const auto& x) { return x.first == s; });
    if (it == sets.end()) sets.push_back({s, {}}), it = sets.end() - 1;
    it->second.push_back(static_cast<int>(w));
  }
  return sets;
}
std::string world_heading(const StoredWorld& w) {
  return w.representative ? w.label + " (example)" : w.label;
}

std::vector<Group> table_groups(const Results& r, int budget) {
  std::vector<Group> groups;
  const int np = static_cast<int>(r.planners.size());
  for (const int w : featured_worlds(r)) {
    Group g{world_heading(r.worlds[static_cast<std::size_t>(w)]), {}};
    Row succ{"Succ. Rate", true, {}}, len{"Path Len.", false, {}}, time{"Sol. Time", false, {}},
        q{"Queries", false, {}}, sub{"Subopt.", false, {}}, qsub{"Query subopt.", false, {}};
    bool any_sub = false, any_qsub = false;
    for (int p = 0; p < np; ++p) {
      const CellStats c = cell_stats(r, p, w, budget);
      Cell s;
      s.key = c.runs > 0 ? c.success_rate : NAN;
      s.value = c.runs > 0 ? percent(c.success_rate) : "–";
      if (c.runs > 0) s.ci = percent_ci(c.success_ci);
      succ.cells.push_back(s);
      len.cells.push_back(median_cell(c.path_length));
      time.cells.push_back(time_cell(c.solution_time));
      q.cells.push_back(count_cell(c.queries));
      sub.cells.push_back(c.suboptimality ? median_cell(*c.suboptimality) : Cell{"–", "", NAN});
      qsub.cells.push_back(c.query_suboptimality ? median_cell(*c.query_suboptimality) : Cell{"–", "", NAN});
      any_sub = any_sub || c.suboptimality.has_value();
      any_qsub = any_qsub || c.query_suboptimality.has_value();
    }
    g.rows = {succ, len, time, q};
    if (any_sub) g.rows.push_back(sub);
    if (any_qsub) g.rows.push_back(qsub);
    groups.push_back(std::move(g));
  }
  for (const auto& [name, ids] : world_sets(r)) {
    Group g{name + ", aggregate of " + std::to_string(ids.size()) + " worlds", {}};
    const auto stats = set_stats(r, ids, budget);
    Row total{"Total Succ.", true, {}}, med{"Med. Succ.", true, {}}, rank{"Med. Rank", false, {}};
    for (const auto& s : stats) {
      total.cells.push_back({percent(s.total_success), percent_ci(s.total_ci), s.total_success});
      med.cells.push_back(
          {std::isnan(s.median_success.median) ? "–" : percent(s.median_success.median),
           std::isnan(s.median_success.median)
               ? ""
               : percent_ci({std::max(0.0, s.median_success.ci.lo), std::min(1.0, s.median_success.ci.hi)}),
           s.median_success.median});
      // Rank cells: the three ranks joined; "best" is decided per component below.
      rank.cells.push_back(
          {count_text(s.rank_path) + "/" + count_text(s.rank_time) + "/" + count_text(s.rank_queries), "",
           NAN});
    }
    g.rows = {total, med, rank};
    groups.push_back(std::move(g));
  }
  return groups;
}

// Which cells of a row are best (ties all best; nothing when no finite value).
std::vector<bool> best_of(const Row& row) {
  std::vector<bool> best(row.cells.size(), false);
  double b = NAN;
  for (const auto& c : row.cells) {
    if (std::isnan(c.key) || (std::isinf(c.key) && !row.higher_is_better)) continue;
    if (std::isnan(b) || (row.higher_is_better ? c.key > b : c.key < b)) b = c.key;
  }
  if (std::isnan(b) || (row.higher_is_better && b <= 0.0)) return best;  // no 0% is "best"
  for (std::size_t i = 0; i < row.cells.size(); ++i) best[i] = row.cells[i].key == b;
  return best;
}

// Bold markers per component of "a/b/c" rank cells.
std::vector<std::vector<bool>> best_ranks(const Results& r, const std::vector<int>& ids, int budget) {
  const auto stats = set_stats(r, ids, budget);
  std::vector<std::vector<bool>> best(stats.size(), std::vector<bool>(3, false));
  for (int k = 0; k < 3; ++k) {
    double b = NAN;
    auto value = [&](const SetStats& s) {
      return k == 0 ? s.rank_path : k == 1 ? s.rank_time : s.rank_queries;
    };
    for (const auto& s : stats)
      if (!std::isnan(value(s)) && (std::isnan(b) || value(s) < b)) b = value(s);
    for (std::size_t p = 0; p < stats.size(); ++p)
      best[p][static_cast<std::size_t>(k)] = value(stats[p]) == b;
  }
  return best;
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (ch == '^') {  // RRT^X -> RRT\textsuperscript{X}
      std::string sup;
      while (i + 1 < s.size() && std::isalnum(static_cast<unsigned char>(s[i + 1]))) sup += s[++i];
      out += sup.empty() ? "\\textasciicircum{}" : "\\textsuperscript{" + sup + "}";
    } else if (ch == '%' || ch == '&' || ch == '#' || ch == '_' || ch == '$' || ch == '{' || ch == '}') {
      out += '\\';
      out += ch;
    } else if (ch == '~') {
      out += "\\textasciitilde{}";
    } else if (ch == '\\') {
      out += "\\textbackslash{}";
    } else if (ch == '\n' || ch == '\r') {  // a blank line would end the table's paragraph
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out;
}
// User text in a LaTeX comment: on one line, so that it cannot end the comment.
std::string latex_comment(const std::string& s) { return md_line(s); }
std::string latex_value(const std::string& v) {
  if (v == kInfMd) return "$\\infty$";
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v.compare(i, std::string(kInfMd).size(), kInfMd) == 0) {
      out += "$\\infty$";
      i += std::string(kInfMd).size() - 1;
    } else if (v.compare(i, 3, " us") == 0) {
      out += " $\\mu$s";
      i += 2;
    } else if (v[i] == '%') {
      out += "\\%";
    } else if (v.compare(i, 3, "–") == 0) {
      out += "--";
      i += 2;
    } else {
      out += v[i];
    }
  }
  return out;
}

nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
nlohmann::json points(const Path<2>& p) {
  auto a = nlohmann::json::array();
  for (const auto& x : p) a.push_back({x[0], x[1]});
  return a;
}

// The PNG inline, the other formats as links.
std::string figure_links(const std::string& title, const std::string& base,
                         const std::vector<std::string>& formats) {
  std::string alt;  // the title as link text: on one line, brackets escaped
  for (const char ch : md_line(title)) {
    if (ch == '[' || ch == ']' || ch == '\\') alt += '\\';
    alt += ch;
  }
  std::string s = "![" + alt + "](figures/" + base + ".png)\n";
  std::string others;
  for (const auto& f : formats)
    if (f != "png") {
      std::string upper = f;
      for (auto& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      others += (others.empty() ? "" : ", ") + ("[" + upper + "](figures/" + base + "." + f + ")");
    }
  return s + (others.empty() ? "" : "(" + others + ")\n") + "\n";
}

}  // namespace

std::string preemption_warning(const Results& r) {
  if (r.timed_queries == 0 || r.preempted_queries * 100 <= r.timed_queries) return "";
  std::ostringstream o;
  o << "> **Warning: the timing results are unreliable.** " << r.preempted_queries << " of "
    << r.timed_queries << " queries ("
    << percent(static_cast<double>(r.preempted_queries) / static_cast<double>(r.timed_queries))
    << ") were preempted: their wall time exceeded the planner thread's CPU time by more than half "
       "the budget, so the machine's load, not the planner, decided how long they took (and what "
       "they found within the budget). Re-run on an idle machine, or with `replan experiment run "
       "--realtime` (each job pinned to its own CPU, SCHED_FIFO, locked memory), and without more "
       "jobs than free cores.\n\n";
  return o.str();
}

std::string budget_text(double seconds) {
  if (seconds >= 1.0) return fmt("%g s", seconds);
  return fmt("%g ms", seconds * 1e3);
}

std::string table_markdown(const Results& r, int budget) {
  std::ostringstream o;
  o << "| Environment | Metric |";
  for (const auto& p : r.planners) o << " " << md_cell(p.label) << " |";
  o << "\n|---|---|";
  for (std::size_t i = 0; i < r.planners.size(); ++i) o << "---|";
  o << "\n";
  const auto sets = world_sets(r);
  std::size_t set_index = 0;
  for (const auto& g : table_groups(r, budget)) {
    const bool is_set = g.rows.size() == 3 && g.rows[0].metric == "Total Succ.";
    for (std::size_t ri = 0; ri < g.rows.size(); ++ri) {
      const Row& row = g.rows[ri];
      o << "| " << (ri == 0 ? "**" + md_cell(g.environment) + "**" : "") << " | " << row.metric << " |";
      const auto best = best_of(row);
      std::vector<std::vector<bool>> rank_best;
      if (is_set && row.metric == "Med. Rank") rank_best = best_ranks(r, sets[set_index].second, budget);
      for (std::size_t c = 0; c < row.cells.size(); ++c) {
        const Cell& cell = row.cells[c];
        std::string v = cell.value;
        if (!rank_best.empty()) {
          std::istringstream parts(cell.value);
          std::string part, joined;
          for (int k = 0; std::getline(parts, part, '/'); ++k)
            joined +=
                (k ? "/" : "") + (rank_best[c][static_cast<std::size_t>(k)] ? "**" + part + "**" : part);
          v = joined;
        } else if (best[c]) {
          v = "**" + v + "**";
        }
        o << " " << v << (cell.ci.empty() ? "" : " " + cell.ci) << " |";
      }
      o << "\n";
    }
    if (is_set) ++set_index;
  }
  return o.str();
}

std::string table_latex(const Results& r, int budget) {
  const std::size_t np = r.planners.size();
  std::ostringstream o;
  o << "% Table I layout: experiment '" << latex_comment(r.name) << "', planning budget "
    << budget_text(r.budgets[static_cast<std::size_t>(budget)]) << ".\n"
    << "% Needs \\usepackage{booktabs} and \\usepackage{multirow}. Written by replan from "
    << latex_comment(std::filesystem::path(r.db_path).filename().string()) << ".\n"
    << "\\begin{tabular}{ll" << std::string(np, 'c') << "}\n\\toprule\n"
    << "& & \\multicolumn{" << np << "}{c}{\\textbf{Planner}} \\\\\n"
    << "\\cmidrule(lr){3-" << np + 2 << "}\n\\textbf{Environment} & \\textbf{Metric}";
  for (const auto& p : r.planners) o << " & " << latex_escape(p.label);
  o << " \\\\\n";
  const auto sets = world_sets(r);
  std::size_t set_index = 0;
  for (const auto& g : table_groups(r, budget)) {
    const bool is_set = g.rows.size() == 3 && g.rows[0].metric == "Total Succ.";
    o << "\\midrule\n";
    for (std::size_t ri = 0; ri < g.rows.size(); ++ri) {
      const Row& row = g.rows[ri];
      if (ri == 0)
        o << "\\multirow{" << g.rows.size() << "}{*}{\\textbf{" << latex_escape(g.environment) << "}}";
      o << " & " << latex_escape(row.metric);
      const auto best = best_of(row);
      std::vector<std::vector<bool>> rank_best;
      if (is_set && row.metric == "Med. Rank") rank_best = best_ranks(r, sets[set_index].second, budget);
      for (std::size_t c = 0; c < row.cells.size(); ++c) {
        const Cell& cell = row.cells[c];
        std::string v = latex_value(cell.value);
        if (!rank_best.empty()) {
          std::istringstream parts(cell.value);
          std::string part, joined;
          for (int k = 0; std::getline(parts, part, '/'); ++k)
            joined += (k ? "/" : "") + (rank_best[c][static_cast<std::size_t>(k)]
                                            ? "\\textbf{" + latex_value(part) + "}"
                                            : latex_value(part));
          v = joined;
        } else if (best[c]) {
          v = "\\textbf{" + v + "}";
        }
        o << " & " << v;
        if (!cell.ci.empty()) o << " {\\scriptsize" << latex_value(cell.ci) << "}";
      }
      o << " \\\\\n";
    }
    if (is_set) ++set_index;
  }
  o << "\\bottomrule\n\\end{tabular}\n";
  return o.str();
}

namespace {

std::string timing_markdown(const Results& r, int budget) {
  std::ostringstream o;
  o << "| World | Metric |";
  for (const auto& p : r.planners) o << " " << md_cell(p.label) << " |";
  o << "\n|---|---|";
  for (std::size_t i = 0; i < r.planners.size(); ++i) o << "---|";
  o << "\n";
  for (const int w : featured_worlds(r)) {
    o << "| " << md_cell(r.worlds[static_cast<std::size_t>(w)].label)
      << " | query time p50 / overrun p99 / max |";
    for (std::size_t p = 0; p < r.planners.size(); ++p) {
      const CellStats c = cell_stats(r, static_cast<int>(p), w, budget);
      o << " " << sig3(c.median_query_time * 1e6) << " us / " << sig3(c.p99_overrun * 1e6) << " / "
        << sig3(c.max_overrun * 1e6) << " us |";
    }
    o << "\n| " << md_cell(r.worlds[static_cast<std::size_t>(w)].label) << " | preempted queries |";
    for (std::size_t p = 0; p < r.planners.size(); ++p) {
      const CellStats c = cell_stats(r, static_cast<int>(p), w, budget);
      const bool timed = std::any_of(c.run_positions.begin(), c.run_positions.end(),
                                     [&](std::size_t i) { return r.runs[i].preempted.has_value(); });
      if (c.runs > 0 && !timed)
        o << " n/a |";  // written before CPU times were recorded
      else
        o << " " << c.preempted_queries << " ("
          << percent(c.timed_queries > 0
                         ? static_cast<double>(c.preempted_queries) / static_cast<double>(c.timed_queries)
                         : 0.0)
          << ") |";
    }
    o << "\n";
  }
  return o.str();
}

// Every world of every set, one line each: success and median path length per planner.
std::string set_worlds_markdown(const Results& r, int budget) {
  std::ostringstream o;
  for (const auto& [name, ids] : world_sets(r)) {
    o << "\n**" << md_line(name) << "**: success, median path length, median queries per world\n\n| World |";
    for (const auto& p : r.planners) o << " " << md_cell(p.label) << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < r.planners.size(); ++i) o << "---|";
    o << "\n";
    for (const int w : ids) {
      o << "| " << md_cell(r.worlds[static_cast<std::size_t>(w)].label) << " |";
      for (std::size_t p = 0; p < r.planners.size(); ++p) {
        const CellStats c = cell_stats(r, static_cast<int>(p), w, budget);
        o << " " << (c.runs ? percent(c.success_rate) : "–") << " · " << sig3(c.path_length.median) << " · "
          << count_text(c.queries.median) << " |";
      }
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace

nlohmann::json figure_data(const Results& r) {
  nlohmann::json j;
  j["experiment"] = r.name;
  auto planners = nlohmann::json::array();
  for (const auto& p : r.planners) planners.push_back(p.label);
  j["planners"] = planners;
  auto worlds = nlohmann::json::array();
  for (const auto& w : r.worlds) {
    nlohmann::json wj;
    wj["label"] = w.label;
    wj["bounds"] = {w.world.bounds.lo[0], w.world.bounds.lo[1], w.world.bounds.hi[0], w.world.bounds.hi[1]};
    auto rects = nlohmann::json::array();
    for (const auto& o : w.world.obstacles)
      rects.push_back({o.box.lo[0], o.box.lo[1], o.box.hi[0], o.box.hi[1]});
    wj["rects"] = rects;
    wj["start"] = {w.world.start[0], w.world.start[1]};
    wj["goal"] = {w.world.goal[0], w.world.goal[1]};
    wj["sensor_range"] = w.sensor_range;
    wj["moving"] = !w.world.is_static();  // drawn at time 0
    worlds.push_back(wj);
  }
  j["worlds"] = worlds;

  ResultsDatabase db = ResultsDatabase::open_existing(r.db_path);
  auto global_path = db.connection().prepare("SELECT id, global_path FROM runs WHERE id = ?");
  auto query_rows = db.connection().prepare(
      "SELECT run_id, idx, start_x, start_y, first_sensed_query, planned_path, followed_path FROM queries "
      "WHERE run_id = ? ORDER BY idx");
  auto figures = nlohmann::json::array();
  const int path_runs = [&] {
    try {
      return nlohmann::json::parse(r.config_json).at("report").at("path_runs").get<int>();
    } catch (const std::exception&) {
      return 50;
    }
  }();
  const int snapshots = [&] {
    try {
      return nlohmann::json::parse(r.config_json).at("report").at("snapshot_queries").get<int>();
    } catch (const std::exception&) {
      return 4;
    }
  }();

  for (std::size_t b = 0; b < r.budgets.size(); ++b) {
    const std::string bs = budget_slug(r.budgets[b]);
    const std::string bt = budget_text(r.budgets[b]);
    for (const int w : featured_worlds(r)) {
      const std::string ws = slug(r.worlds[static_cast<std::size_t>(w)].label);
      const std::string wt = r.worlds[static_cast<std::size_t>(w)].label;
      std::vector<CellStats> cells;
      for (std::size_t p = 0; p < r.planners.size(); ++p)
        cells.push_back(cell_stats(r, static_cast<int>(p), w, static_cast<int>(b)));
      // (c) success rate at query n.
      nlohmann::json sq{{"kind", "success_vs_query"},
                        {"file", "success-" + ws + "-" + bs},
                        {"title", "Success rate at query n: " + wt + ", budget " + bt}};
      sq["series"] = nlohmann::json::array();
      for (std::size_t p = 0; p < cells.size(); ++p)
        sq["series"].push_back({{"planner", r.planners[p].label},
                                {"runs", cells[p].runs},
                                {"rate", cells[p].success_curve},
                                {"lo", cells[p].curve_lo},
                                {"hi", cells[p].curve_hi}});
      figures.push_back(sq);
      // (a) travelled paths of the first path_runs runs, one panel per planner.
      nlohmann::json pf{{"kind", "paths"},
                        {"file", "paths-" + ws + "-" + bs},
                        {"world", w},
                        {"title", "Paths travelled: " + wt + ", budget " + bt}};
      pf["panels"] = nlohmann::json::array();
      for (std::size_t p = 0; p < cells.size(); ++p) {
        nlohmann::json panel{{"planner", r.planners[p].label},
                             {"success_rate", cells[p].success_rate},
                             {"median_path_length", finite(cells[p].path_length.median)}};
        panel["runs"] = nlohmann::json::array();
        std::vector<std::size_t> pos = cells[p].run_positions;
        std::sort(pos.begin(), pos.end(),
                  [&](std::size_t a, std::size_t c) { return r.runs[a].run_index < r.runs[c].run_index; });
        for (std::size_t k = 0; k < pos.size() && static_cast<int>(k) < path_runs; ++k) {
          const StoredRun& run = r.runs[pos[k]];
          global_path.bind(1, run.id);
          Path<2> path;
          if (global_path.step()) path = unflatten(CheckedRow(global_path, "runs").path(1));
          global_path.reset();
          panel["runs"].push_back({{"run", run.run_index}, {"success", run.success}, {"path", points(path)}});
        }
        pf["panels"].push_back(panel);
      }
      figures.push_back(pf);
      // (b) intermediate paths of one run: the most successful planner's first successful run.
      std::size_t best = 0;
      for (std::size_t p = 1; p < cells.size(); ++p)
        if (cells[p].success_rate > cells[best].success_rate) best = p;
      if (cells.empty() || cells[best].run_positions.empty()) continue;
      std::size_t chosen = cells[best].run_positions.front();
      for (const std::size_t i : cells[best].run_positions)
        if (r.runs[i].success && (!r.runs[chosen].success || r.runs[i].run_index < r.runs[chosen].run_index))
          chosen = i;
      const StoredRun& run = r.runs[chosen];
      struct Q {
        Vec2 start;
        int first;
        Path<2> planned, followed;
      };
      std::vector<Q> qs;
      query_rows.bind(1, run.id);
      while (query_rows.step()) {
        // Checked: the snapshots index the run's queries by idx and first_sensed_query.
        const CheckedRow row(query_rows, "queries", 2);
        if (row.integer(1, 0, std::numeric_limits<int>::max()) != static_cast<std::int64_t>(qs.size()))
          row.fail(1, "the run's queries are not numbered 0, 1, 2, ... (query " + std::to_string(qs.size()) +
                          " is missing)");
        qs.push_back({{row.finite(2), row.finite(3)},
                      static_cast<int>(row.integer(4, 0, static_cast<std::int64_t>(qs.size()))),
                      unflatten(row.path(5)),
                      unflatten(row.path(6))});
      }
      query_rows.reset();
      if (qs.empty()) continue;
      nlohmann::json sf{
          {"kind", "snapshots"},
          {"file", "queries-" + ws + "-" + bs},
          {"world", w},
          {"title", "Intermediate paths: " + wt + ", " + r.planners[best].label + ", budget " + bt +
                        ", run " + std::to_string(run.run_index) + (run.success ? "" : " (failed)")},
          {"radius", r.worlds[static_cast<std::size_t>(w)].sensor_range}};
      sf["panels"] = nlohmann::json::array();
      const int n = static_cast<int>(qs.size());
      const int panels = std::min(n, snapshots);
      std::set<int> picked;
      for (int k = 0; k < panels; ++k)
        picked.insert(panels == 1
                          ? n - 1
                          : static_cast<int>(std::lround(static_cast<double>(k) * (n - 1) / (panels - 1))));
      Path<2> travelled{qs.front().start};
      for (int i = 0; i < n; ++i) {
        const Q& q = qs[static_cast<std::size_t>(i)];
        if (picked.count(i)) {
          auto discs = nlohmann::json::array();
          for (int d = q.first; d <= i; ++d)
            discs.push_back(
                {qs[static_cast<std::size_t>(d)].start[0], qs[static_cast<std::size_t>(d)].start[1]});
          sf["panels"].push_back({{"query", i + 1},
                                  {"start", {q.start[0], q.start[1]}},
                                  {"discs", discs},
                                  {"planned", points(q.planned)},
                                  {"travelled", points(travelled)}});
        }
        for (std::size_t k = 1; k < q.followed.size(); ++k) travelled.push_back(q.followed[k]);
      }
      figures.push_back(sf);
    }
  }
  // (d) total success against budget, per world set (or per featured world without sets).
  if (r.budgets.size() > 1) {
    auto groups = world_sets(r);
    if (groups.empty()) {
      std::vector<int> all;
      for (std::size_t w = 0; w < r.worlds.size(); ++w) all.push_back(static_cast<int>(w));
      groups.push_back({"all worlds", all});
    }
    std::vector<std::size_t> order(r.budgets.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t c) { return r.budgets[a] < r.budgets[c]; });
    for (const auto& [name, ids] : groups) {
      nlohmann::json f{{"kind", "success_vs_budget"},
                       {"file", "success-vs-budget-" + slug(name)},
                       {"title", "Total success against planning budget: " + name}};
      f["series"] = nlohmann::json::array();
      std::vector<std::vector<SetStats>> by_budget;  // in `order`
      for (const std::size_t b : order) by_budget.push_back(set_stats(r, ids, static_cast<int>(b)));
      for (std::size_t p = 0; p < r.planners.size(); ++p) {
        nlohmann::json s{{"planner", r.planners[p].label}};
        for (std::size_t bi = 0; bi < order.size(); ++bi) {
          const std::size_t b = order[bi];
          const auto& st = by_budget[bi];
          s["budgets"].push_back(r.budgets[b]);
          s["rate"].push_back(st[p].total_success);
          s["lo"].push_back(st[p].total_ci.lo);
          s["hi"].push_back(st[p].total_ci.hi);
          s["runs"].push_back(st[p].runs);
        }
        f["series"].push_back(s);
      }
      figures.push_back(f);
    }
  }
  j["figures"] = figures;
  return j;
}

ReportOutput write_report(const Results& r, const ReportRequest& req) {
  namespace fs = std::filesystem;
  ReportOutput out;
  std::error_code ec;
  fs::create_directories(req.out_dir, ec);
  if (ec) throw Error("report: cannot create '" + req.out_dir + "': " + ec.message());
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomically((fs::path(req.out_dir) / name).string(), text);
    out.files.push_back(name);
  };
  const Stopwatch watch;
  auto step = [&](const std::string& what) {
    if (req.progress)
      *req.progress << "report: " << what << " (elapsed " << fmt("%.1f", watch.seconds()) << " s)\n"
                    << std::flush;
  };

  // Figures first, so the report can say which exist.
  std::set<std::string> drawn;
  nlohmann::json figs;
  if (req.figures) {
    step("figure data");
    figs = figure_data(r);
    write("figures.json", figs.dump() + "\n");
    step("drawing " + std::to_string(figs["figures"].size()) + " figures");
    const fs::path fig_dir = fs::path(req.out_dir) / "figures";
    fs::create_directories(fig_dir, ec);
    if (!req.draw_figures)
      out.figures_problem = "no figure drawer was given (figure data in figures.json)";
    else
      out.figures_problem =
          req.draw_figures((fs::path(req.out_dir) / "figures.json").string(), fig_dir.string());
    for (const auto& f : figs["figures"]) {
      const std::string base = f["file"].get<std::string>();
      if (fs::exists(fig_dir / (base + ".png"))) {
        drawn.insert(base);
        for (const auto& fmt_name : req.formats) out.files.push_back("figures/" + base + "." + fmt_name);
      }
    }
  } else {
    out.figures_problem = "figures were turned off (--no-figures)";
  }

  step("tables of " + std::to_string(r.budgets.size()) + " budgets");
  std::ostringstream md;
  md << "# Experiment report: " << md_line(r.name) << "\n\n";
  md << preemption_warning(r);
  if (!r.description.empty()) md << r.description << "\n\n";
  const auto done = static_cast<std::int64_t>(r.runs.size());
  md << "- Results database: `" << md_line(r.db_path) << "`; experiment file `" << md_line(r.file_path)
     << "`; configuration hash `" << r.config_hash << "`; master seed " << r.master_seed
     << " (run k of every planner, world and budget uses seed derive_seed(master, k): `replan run "
        "--seed "
     << r.master_seed << "` reproduces it)\n";
  md << "- Runs: " << done << " of " << r.expected_runs;
  if (done < r.expected_runs)
    md << " — **incomplete**: re-run `replan experiment run` to finish (statistics below cover the finished "
          "runs)";
  md << "; " << r.total_queries << " queries\n";
  std::set<std::string> versions, machines;
  int max_jobs = 1;
  for (const auto& s : r.sessions) {
    versions.insert(s.replan_version);
    machines.insert(s.machine);
    max_jobs = std::max(max_jobs, s.jobs);
  }
  md << "- replan version:";
  for (const auto& v : versions) md << " `" << md_line(v) << "`";
  md << (versions.size() > 1 ? " (**several versions** wrote this database)" : "") << "\n- Machine:";
  for (const auto& m : machines) md << " " << md_line(m) << ";";
  std::set<std::string> realtimes;
  for (const auto& s : r.sessions) realtimes.insert(s.realtime.empty() ? "off" : s.realtime);
  md << "\n- --realtime:";
  for (const auto& x : realtimes) md << " " << md_line(x) << ";";
  if (r.timed_queries > 0)
    md << "\n- Preempted queries (wall time above CPU time by more than half the budget): "
       << r.preempted_queries << " of " << r.timed_queries;
  md << "\n- Sessions: " << r.sessions.size();
  if (max_jobs > 1)
    md << "; **some runs ran in parallel** (up to --jobs " << max_jobs
       << "): wall-clock budgets were shared with other runs";
  else
    md << "; runs executed one at a time";
  md << "\n\n";

  md << "Metrics, as in Sabbadini et al.'s Table I: success rate with its Clopper-Pearson 95% interval; "
        "median global path length, global solution time (sum of the planning times) and number "
        "of queries, where a failed run counts as infinite, with nonparametric 95% intervals from "
        "order statistics. Bold marks the best value of each row. Aggregate rows over a set of "
        "worlds: total success over all runs, the median of the per-world success rates, and the "
        "median rank of each planner's median path length / solution time / queries.";
  md << " Suboptimality (path length / optimal cost, with the optimum's lower bound) appears when "
        "an oracle filled the optimal costs.\n\n";

  for (std::size_t b = 0; b < r.budgets.size(); ++b) {
    const std::string bs = budget_slug(r.budgets[b]);
    md << "## Planning budget " << budget_text(r.budgets[b]) << "\n\n";
    const std::string table = table_markdown(r, static_cast<int>(b));
    write("table-" + bs + ".md", table);
    write("table-" + bs + ".tex", table_latex(r, static_cast<int>(b)));
    md << table << "\n(also as [Markdown](table-" << bs << ".md) and [LaTeX](table-" << bs << ".tex))\n\n";
    md << "Real-time behaviour (median planning time per query, 99th percentile and worst deadline "
          "overrun):\n\n"
       << timing_markdown(r, static_cast<int>(b));
    const std::string sw = set_worlds_markdown(r, static_cast<int>(b));
    if (!sw.empty()) md << sw;
    md << "\n";
    if (req.figures) {
      for (const auto& f : figs["figures"]) {
        const std::string base = f["file"].get<std::string>();
        if (f["kind"] == "success_vs_budget" || base.size() < bs.size() ||
            base.compare(base.size() - bs.size(), bs.size(), bs) != 0)
          continue;
        if (drawn.count(base)) md << figure_links(f["title"].get<std::string>(), base, req.formats);
      }
    }
  }
  if (req.figures) {
    bool any = false;
    for (const auto& f : figs["figures"]) {
      if (f["kind"] != "success_vs_budget") continue;
      const std::string base = f["file"].get<std::string>();
      if (!any) md << "## Success against planning budget\n\n";
      any = true;
      if (drawn.count(base)) md << figure_links(f["title"].get<std::string>(), base, req.formats);
    }
  }
  if (!out.figures_problem.empty()) md << "**Figures are missing**: " << out.figures_problem << "\n\n";
  md << "Figures: (a) `paths-*`: the paths travelled in the first runs, coloured by run order, one panel per "
        "planner; (b) `queries-*`: the intermediate paths of one run at chosen queries, sensed area "
        "white, unsensed grey, travelled path green, planned path blue; (c) `success-*`: success rate at "
        "query n with its 95% band (a failed run stays failed); (d) `success-vs-budget-*`: total success "
        "over a set of worlds against the planning budget.\n\n";

  md << "## Configuration\n\nPlanners:\n\n| label | planner | parameters |\n|---|---|---|\n";
  for (const auto& p : r.planners) {
    md << "| " << md_cell(p.label) << " | `" << md_cell(p.name) << "` (" << md_cell(p.display_name) << ") | ";
    for (std::size_t i = 0; i < p.params.size(); ++i)
      md << (i ? ", " : "") << md_cell(p.params[i].first) << " = " << fmt("%g", p.params[i].second);
    md << " |\n";
  }
  md << "\nWorlds: ";
  for (std::size_t w = 0; w < r.worlds.size(); ++w)
    md << (w ? ", " : "") << md_line(r.worlds[w].label) << " (" << r.worlds[w].runs << " runs)";
  md << ". Budgets:";
  for (const double b : r.budgets) md << " " << budget_text(b);
  md << ".\n\nResolved configuration (every default filled in; worlds in the database as world "
        "files):\n\n```json\n";
  try {
    nlohmann::json c = nlohmann::json::parse(r.config_json);
    for (auto& w : c["worlds"]) w.erase("world_toml");
    md << c.dump(1) << "\n";
  } catch (const std::exception&) {
    md << r.config_json << "\n";
  }
  md << "```\n\nThe experiment file `" << r.file_path << "`:\n\n```toml\n"
     << r.file_text << (r.file_text.empty() || r.file_text.back() == '\n' ? "" : "\n") << "```\n";
  write("report.md", md.str());
  out.report_md = (fs::path(req.out_dir) / "report.md").string();
  step("done");
  return out;
}

}  // namespace replan::experiments
