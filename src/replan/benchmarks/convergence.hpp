#pragma once
// The single-query convergence benchmark behind `replan bench convergence`: every planner on
// the same queries (Wall Gap, Double Enclosure and random worlds; fully known and as sensed in
// an incremental run), reporting time to a first solution, cost at fixed times and time to
// reach 1.01x the best known cost. Costs come from each planner's anytime improvement record,
// so one solve with the longest budget gives every cost-at-time figure.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/environments/world.hpp"

namespace replan {

struct ConvergenceQuery {
  std::string world;      // world name, e.g. "wall-gap" or "random-rectangles #3"
  std::string group;      // what the report aggregates over: "wall-gap", "random (10 worlds)"
  std::string knowledge;  // "full" or "sensed"
  SensedView view;
  Problem<2> problem;
  double best_known = 0.0;  // reference cost: see ConvergenceOptions::reference
};

struct ConvergenceOptions {
  std::vector<std::string> planners{"rrt-connect", "rrt-connect-smoothed", "rrt-star", "eit-star", "aorrtc"};
  std::vector<double> checkpoints{1e-4, 1e-3, 1e-2};  // report the cost at these times (s)
  double budget = 0.01;     // each solve runs this long (or until it stops by itself)
  int seeds = 20;           // solves per planner and query
  std::uint64_t seed = 1;   // master seed
  int random_worlds = 10;   // random-rectangles worlds 1..N
  double tolerance = 1.01;  // "time to tolerance x best known cost"
  // The best known cost of a query. Default (empty): the exact optimum from the oracle (its
  // upper bound, the length of a valid path within 1e-4 of optimal), or, should the oracle
  // not resolve a query, the best cost any planner reached on it.
  std::function<double(const ConvergenceQuery&)> reference;
};

// The queries: each world fully known, and the sensed views of up to `per_world` queries
// (straight line blocked) of an incremental RRT-Connect (smoothed) run.
std::vector<ConvergenceQuery> convergence_queries(const ConvergenceOptions& options,
                                                  int sensed_per_world = 2);

struct ConvergenceCell {
  std::string group, knowledge, planner;
  int solves = 0;
  double success = 0.0;                 // fraction solved within the budget
  double median_first_time = 0.0;       // s; inf when most did not solve
  std::vector<double> median_ratio_at;  // median cost / best known at each checkpoint (inf: none)
  double median_time_to_tolerance = 0.0;
  double invalid = 0;  // paths the caller's check rejected (should be 0)
};

// The check both bench commands pass to run_convergence: every segment of the path valid in
// the query's view, from its start to its goal.
bool path_valid_in_query(const ConvergenceQuery& query, const Path<2>& path);

// Runs the benchmark; `valid` re-checks every returned path (true = valid). `progress` is
// called after each planner x query.
std::vector<ConvergenceCell> run_convergence(
    std::vector<ConvergenceQuery>& queries, const ConvergenceOptions& options,
    const std::function<bool(const ConvergenceQuery&, const Path<2>&)>& valid,
    const std::function<void(const std::string&)>& progress = {});

// Seconds as a table cell: "12.3 us" below 1 ms, else "4.56 ms"; "-" when not finite.
std::string format_duration(double seconds);

std::string convergence_markdown(const std::vector<ConvergenceCell>& cells,
                                 const ConvergenceOptions& options);

}  // namespace replan
