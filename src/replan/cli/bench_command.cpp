// `replan bench convergence`: single-query convergence of every planner (see
// benchmarks/convergence.hpp).
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "replan/benchmarks/convergence.hpp"
#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/incremental/records_json.hpp"

namespace replan::cli {

namespace {

constexpr const char* kConvergenceHelp =
    "usage: replan bench convergence [options]\n\n"
    "Single queries of every planner on Wall Gap, Double Enclosure and random worlds, fully\n"
    "known and as sensed during an incremental run: time to a first solution, cost / best\n"
    "known cost at 0.1, 1 and 10 ms, and time to reach 1.01x the best known cost (medians).\n"
    "The best known cost is the oracle's exact optimum (within 1e-4).\n\n"
    "options:\n"
    "  --planners A,B,...  planners (default rrt-connect,rrt-connect-smoothed,rrt-star,\n"
    "                      eit-star,aorrtc)\n"
    "  --seeds N           solves per planner and query (default 20)\n"
    "  --budget SECONDS    each solve's budget (default 0.01)\n"
    "  --random-worlds N   random-rectangles worlds 1..N (default 10)\n"
    "  --sensed N          sensed queries per world (default 2)\n"
    "  --seed S            master seed (default 1)\n"
    "  --json FILE         write every cell as JSON\n"
    "  --markdown FILE     write the table as Markdown\n"
    "  --quiet             no progress lines\n";

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

int convergence(const std::vector<std::string>& argv) {
  Args a("bench convergence", argv,
         {"planners", "seeds", "budget", "random-worlds", "sensed", "seed", "json", "markdown"},
         {"help", "quiet"});
  if (a.has("help")) {
    std::cout << kConvergenceHelp;
    return 0;
  }
  if (!a.positional().empty())
    throw Error("bench convergence: unexpected argument '" + printable(a.positional()[0]) + "'");
  ConvergenceOptions o;
  if (auto p = a.get("planners")) o.planners = split_list(*p);
  for (const auto& name : o.planners) find_planner(name);  // unknown names fail here
  o.seeds = a.integer<int>("seeds", 20, 1, 100000);
  o.budget = a.number("budget", 0.01);
  if (!(o.budget > 0.0) || o.budget > 3600)
    throw Error("bench convergence: option '--budget': must be in (0, 3600]");
  o.random_worlds = a.integer<int>("random-worlds", 10, 0, 1000);
  o.seed = a.integer<std::uint64_t>("seed", 1);
  const int sensed = a.integer<int>("sensed", 2, 0, 1000);
  const bool quiet = a.has("quiet");

  std::vector<ConvergenceQuery> queries = convergence_queries(o, sensed);
  auto progress = [&](const std::string& what) {
    if (!quiet) std::cerr << "  " << what << "\n";
  };
  const std::vector<ConvergenceCell> cells = run_convergence(queries, o, path_valid_in_query, progress);
  const std::string table = convergence_markdown(cells, o);
  std::cout << table;
  for (const auto& c : cells)
    if (c.invalid > 0) std::cout << "INVALID paths from " << c.planner << ": " << c.invalid << "\n";
  if (auto f = a.get("markdown")) write_file_atomically(*f, table);
  if (auto f = a.get("json")) {
    nlohmann::json j;
    j["version"] = replan_version();
    j["options"] = {{"planners", o.planners},           {"seeds", o.seeds},           {"budget", o.budget},
                    {"random_worlds", o.random_worlds}, {"sensed_per_world", sensed}, {"seed", o.seed},
                    {"checkpoints", o.checkpoints},     {"tolerance", o.tolerance}};
    for (const auto& q : queries)
      j["queries"].push_back({{"world", q.world},
                              {"knowledge", q.knowledge},
                              {"best_known", q.best_known},
                              {"pieces", q.view.piece_count()}});
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    for (const auto& c : cells) {
      nlohmann::json at = nlohmann::json::array();
      for (double r : c.median_ratio_at) at.push_back(num(r));
      j["cells"].push_back({{"group", c.group},
                            {"knowledge", c.knowledge},
                            {"planner", c.planner},
                            {"solves", c.solves},
                            {"success", c.success},
                            {"median_first_time", num(c.median_first_time)},
                            {"median_ratio_at", at},
                            {"median_time_to_tolerance", num(c.median_time_to_tolerance)},
                            {"invalid", c.invalid}});
    }
    write_file_atomically(*f, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

int bench_command(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    std::cout << "usage: replan bench convergence [options]   (replan bench convergence --help)\n";
    std::cout << "       replan bench vs-ompl [options]       (replan bench vs-ompl --help)\n";
    std::cout << "       replan bench mbm [options]           (replan bench mbm --help)\n";
    return argv.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "convergence") return convergence(rest);
  if (argv[0] == "vs-ompl") return bench_vs_ompl_command(rest);
  if (argv[0] == "mbm") return bench_mbm_command(rest);
  throw Error("bench: unknown benchmark '" + printable(argv[0]) + "' (convergence, vs-ompl, mbm)");
}

}  // namespace replan::cli
