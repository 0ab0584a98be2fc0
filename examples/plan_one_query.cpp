// Using replan as a library: plan one query in a sensed view with RRT-Connect, then simulate
// whole incremental runs. Build it against an installed replan (see README: Using the library).
#include <cstdio>

#include <replan/catalog/planner_catalog.hpp>
#include <replan/environments/builtin_worlds.hpp>
#include <replan/environments/sensed_view.hpp>
#include <replan/incremental/simulation.hpp>
#include <replan/incremental/summary.hpp>
#include <replan/planners/rrt_connect.hpp>

int main() {
  using namespace replan;
  const World world = wall_gap();

  // One query: the robot has sensed the wall from two points on its way toward it.
  SensedView view(world.bounds);
  for (const Vec2 c : {world.start, Vec2{world.start[0] + 0.075, world.start[1]}})
    view.sense(world.boxes_at(0.0), {c, world.sensor_range});
  RrtConnect<2, SensedView> planner;  // the template: any dimension, any MotionValidator
  Rng rng(1);
  const Problem<2> problem{EuclideanSpace<2>(world.bounds), world.start, world.goal};
  // RRT-Connect returns at its first path; the generous deadline only guards against a loaded
  // machine.
  const PlanResult<2> result = planner.solve(problem, view, Deadline::in(1.0), rng);
  std::printf("query: %s, %zu waypoints, cost %.3f, %llu samples\n",
              std::string(to_string(result.status)).c_str(), result.path.size(), result.cost,
              static_cast<unsigned long long>(result.iterations));

  // Whole incremental runs through the planner catalog.
  // Iteration-capped with a generous budget, so every machine computes the same runs.
  auto smoothed = make_planner("rrt-connect-smoothed", {{"max_iterations", 100000}});
  SimulationOptions options;
  options.budget = 1.0;
  std::vector<RunRecord> runs;
  for (int k = 0; k < 20; ++k) runs.push_back(simulate_run(world, *smoothed, options, derive_seed(1, k)));
  const Summary s = summarize(runs);
  std::printf("runs: %d, success %.0f%%, median global path length %.3f\n", s.runs, 100 * s.success_rate,
              s.median_path_length);
  return result.solved() && s.successes == s.runs ? 0 : 1;
}
