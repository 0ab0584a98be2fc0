// `replan bench vs-ompl`: replan's planners against OMPL's nearest counterparts on the same
// single queries (benchmarks/vs_ompl.hpp, on the convergence benchmark's machinery).
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "replan/benchmarks/vs_ompl.hpp"
#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/incremental/records_json.hpp"

namespace replan::cli {

namespace {

constexpr const char* kHelp =
    "usage: replan bench vs-ompl [options]\n\n"
    "replan's planners against their nearest OMPL 1.5.2 counterparts (the ompl:* planners of\n"
    "the OMPL bridge) on the same single queries: Wall Gap, Double Enclosure and random worlds,\n"
    "fully known and as sensed during an incremental run. Per pair: success, median cost over\n"
    "the exact optimum (oracle) at the end of the budget, median time to a first solution and\n"
    "to 1.01x the optimum, and the replan / OMPL ratio of each. OMPL's times include its\n"
    "set-up. Every returned path is re-checked; invalid ones count as failures.\n\n"
    "pairs: rrt-connect/ompl:RRTConnect, rrt-star/ompl:RRTstar, rrt-star/ompl:InformedRRTstar,\n"
    "       eit-star/ompl:AITstar, eit-star/ompl:BITstar, aorrtc/ompl:ABITstar\n\n"
    "options:\n"
    "  --pairs A/B,...     replan/OMPL planner pairs instead of the default ones\n"
    "  --seeds N           solves per planner and query (default 10)\n"
    "  --budget SECONDS    each solve's budget (default 0.02)\n"
    "  --random-worlds N   random-rectangles worlds 1..N (default 5)\n"
    "  --sensed N          sensed queries per world (default 1)\n"
    "  --per-world         one row per world group and knowledge (default: all queries)\n"
    "  --seed S            master seed (default 1)\n"
    "  --json FILE         write every row as JSON\n"
    "  --markdown FILE     write the table as Markdown\n"
    "  --quiet             no progress lines\n";

std::vector<VsOmplPair> parse_pairs(const std::string& text) {
  std::vector<VsOmplPair> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto slash = item.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == item.size())
      throw Error("bench vs-ompl: option '--pairs': '" + printable(item) +
                  "' is not REPLAN/OMPL (e.g. rrt-star/ompl:RRTstar)");
    out.push_back({item.substr(0, slash), item.substr(slash + 1), ""});
  }
  if (out.empty()) throw Error("bench vs-ompl: option '--pairs': no pairs given");
  return out;
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json cell_json(const ConvergenceCell& c) {
  return {{"planner", c.planner},
          {"solves", c.solves},
          {"success", c.success},
          {"median_cost_over_optimum", num(c.median_ratio_at.back())},
          {"median_first_time", num(c.median_first_time)},
          {"median_time_to_tolerance", num(c.median_time_to_tolerance)},
          {"invalid", c.invalid}};
}

}  // namespace

int bench_vs_ompl_command(const std::vector<std::string>& argv) {
  Args a("bench vs-ompl", argv,
         {"pairs", "seeds", "budget", "random-worlds", "sensed", "seed", "json", "markdown"},
         {"help", "quiet", "per-world"});
  if (a.has("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (!a.positional().empty())
    throw Error("bench vs-ompl: unexpected argument '" + printable(a.positional()[0]) + "'");
  const std::vector<VsOmplPair> pairs =
      a.get("pairs") ? parse_pairs(*a.get("pairs")) : vs_ompl_default_pairs();
  ConvergenceOptions o;
  o.planners = vs_ompl_planners(pairs);
  for (const auto& name : o.planners) find_planner(name);  // unknown names (or no OMPL) fail here
  o.seeds = a.integer<int>("seeds", 10, 1, 100000);
  o.budget = a.number("budget", 0.02);
  if (!(o.budget > 0.0) || o.budget > 3600)
    throw Error("bench vs-ompl: option '--budget': must be in (0, 3600]");
  o.random_worlds = a.integer<int>("random-worlds", 5, 0, 1000);
  o.seed = a.integer<std::uint64_t>("seed", 1);
  // The final cost: the best found by the end of the solve (a planner may return just after
  // its deadline).
  o.checkpoints = {std::numeric_limits<double>::infinity()};
  const int sensed = a.integer<int>("sensed", 1, 0, 1000);
  const bool quiet = a.has("quiet");

  std::vector<ConvergenceQuery> queries = convergence_queries(o, sensed);
  if (!a.has("per-world"))
    for (auto& q : queries) {
      q.group = "all " + std::to_string(queries.size()) + " queries";
      q.knowledge = "full and sensed";
    }
  auto progress = [&](const std::string& what) {
    if (!quiet) std::cerr << "  " << what << "\n";
  };
  const std::vector<ConvergenceCell> cells = run_convergence(queries, o, path_valid_in_query, progress);
  const std::vector<VsOmplRow> rows = vs_ompl_rows(cells, pairs);
  const std::string table = vs_ompl_markdown(rows, o);
  std::cout << table;
  if (auto f = a.get("markdown")) write_file_atomically(*f, table);
  if (auto f = a.get("json")) {
    nlohmann::json j;
    j["version"] = replan_version();
    j["options"] = {{"seeds", o.seeds},
                    {"budget", o.budget},
                    {"random_worlds", o.random_worlds},
                    {"sensed_per_world", sensed},
                    {"seed", o.seed},
                    {"tolerance", o.tolerance},
                    {"per_world", a.has("per-world")}};
    for (const auto& q : queries)
      j["queries"].push_back({{"world", q.world},
                              {"knowledge", q.knowledge},
                              {"best_known", q.best_known},
                              {"pieces", q.view.piece_count()}});
    j["rows"] = nlohmann::json::array();
    for (const auto& r : rows) {
      const double ca = r.replan.median_ratio_at.back(), cb = r.ompl.median_ratio_at.back();
      j["rows"].push_back(
          {{"group", r.group},
           {"knowledge", r.knowledge},
           {"note", r.pair.note},
           {"replan", cell_json(r.replan)},
           {"ompl", cell_json(r.ompl)},
           {"ratio",
            {{"success", num(vs_ompl_ratio(r.replan.success, r.ompl.success))},
             {"median_cost_over_optimum", num(vs_ompl_ratio(ca, cb))},
             {"median_first_time", num(vs_ompl_ratio(r.replan.median_first_time, r.ompl.median_first_time))},
             {"median_time_to_tolerance",
              num(vs_ompl_ratio(r.replan.median_time_to_tolerance, r.ompl.median_time_to_tolerance))}}}});
    }
    write_file_atomically(*f, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace replan::cli
