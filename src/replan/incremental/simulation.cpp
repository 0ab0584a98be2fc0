#include "replan/incremental/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "replan/core/error.hpp"
#include "replan/geometry/segment.hpp"

namespace replan {

void validate(const SimulationOptions& o) {
  if (!(o.budget > 0.0) || !std::isfinite(o.budget))
    throw Error("option 'budget': must be a positive number of seconds (got " + std::to_string(o.budget) +
                ")");
  if (o.max_queries < 1) throw Error("option 'max_queries': must be at least 1");
  if (!(o.tau > 0.0)) throw Error("option 'tau': must be positive (or infinite)");
  if (!(o.robot_speed > 0.0) || !std::isfinite(o.robot_speed))
    throw Error("option 'robot_speed': must be a positive number");
  if (!(o.sensor_range >= 0.0) || !std::isfinite(o.sensor_range))
    throw Error("option 'sensor_range': must be positive (0 = the world's)");
}

bool follow_until_exit(const Path<2>& path, const Disc& disc, Path<2>& followed) {
  followed.clear();
  if (path.empty()) return false;
  followed.push_back(path.front());
  const double r2 = disc.radius * disc.radius;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2& a = path[k - 1];
    const Vec2& b = path[k];
    if (squared_distance(b, disc.center) <= r2) {
      followed.push_back(b);
      continue;
    }
    // a is inside (or on) the disc and b outside: the segment leaves at the larger root of
    // |a + t d - c|^2 = r^2 (the disc is convex, so it cannot leave earlier and come back).
    const Vec2 d = b - a, ac = a - disc.center;
    const double dd = squared_norm(d), bh = dot(ac, d), c = squared_norm(ac) - r2;
    const double t = std::clamp((-bh + std::sqrt(std::max(0.0, bh * bh - dd * c))) / dd, 0.0, 1.0);
    followed.push_back(lerp(a, b, t));
    return false;
  }
  return true;
}

namespace {

// Does the robot, moving straight from p0 at time t0 to p1 at time t1, touch the obstacle?
// In the obstacle's frame the relative motion is a straight segment against a fixed box.
bool motion_hits(const Obstacle& o, const Vec2& p0, double t0, const Vec2& p1, double t1) {
  return segment_meets_box(p0 - o.velocity * t0, p1 - o.velocity * t1, o.box);
}

}  // namespace

RunRecord simulate_run(const World& world, QueryPlanner2D& planner, const SimulationOptions& options,
                       std::uint64_t seed) {
  validate(options);
  RunRecord run;
  run.seed = seed;
  run.sensor_range = options.sensor_range > 0.0 ? options.sensor_range : world.sensor_range;
  Rng rng(seed);
  planner.begin_run();
  SensedView view(world.bounds);
  Problem<2> problem{EuclideanSpace<2>(world.bounds), world.start, world.goal};

  std::vector<Vec2> centres;  // x_0, x_1, ...: where the robot sensed
  std::vector<double> times;  // robot time of each sensing
  Vec2 x = world.start;
  double robot_time = 0.0;
  run.global_path.push_back(x);
  Path<2> followed;
  const bool static_world = world.is_static();
  int view_first = -1;  // first sensed query the view currently holds

  for (int i = 0;; ++i) {
    if (x == world.goal) {
      run.outcome = RunOutcome::reached_goal;
      break;
    }
    if (i >= options.max_queries) {
      run.outcome = RunOutcome::query_cap;
      break;
    }
    centres.push_back(x);
    times.push_back(robot_time);
    // Known obstacles: every disc sensed within tau, with the obstacles where they were then.
    int first = i;
    while (first > 0 && times[static_cast<std::size_t>(first - 1)] >= robot_time - options.tau) --first;
    // Static obstacles and an unchanged horizon start: only the newest disc adds knowledge.
    const int rebuild_from = (static_world && first == view_first) ? i : first;
    if (rebuild_from == first) view.clear();
    view_first = first;
    for (int j = rebuild_from; j <= i; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const Disc disc{centres[jj], run.sensor_range};
      for (const auto& o : world.obstacles) view.add(o.at(times[jj]), disc);
    }

    problem.start = x;
    const double cpu_start = thread_cpu_seconds();
    const Stopwatch watch;  // before the deadline, so a timed-out query measures >= budget
    const Deadline deadline = Deadline::in(options.budget);
    PlanResult<2> result = planner.solve(problem, view, deadline, rng);
    const double elapsed = watch.seconds() - result.uncounted_seconds;
    // The uncounted part is measured in wall time; it is computation, so it comes off both.
    const double cpu = std::max(0.0, thread_cpu_seconds() - cpu_start - result.uncounted_seconds);

    QueryRecord q;
    q.index = i;
    q.start = x;
    q.robot_time = robot_time;
    q.first_sensed_query = first;
    q.sensed_pieces = view.piece_count();
    q.planning_time = elapsed;
    q.uncounted_time = result.uncounted_seconds;
    q.setup_time = result.setup_seconds;
    q.overrun = std::max(0.0, elapsed - options.budget);
    q.cpu_time = cpu;
    q.status = result.status;
    q.iterations = result.iterations;
    run.queries = i + 1;
    run.solution_time += elapsed;
    run.max_overrun = std::max(run.max_overrun, q.overrun);
    if (is_preempted(elapsed, cpu, options.budget)) ++run.preempted;

    bool crashed = false;
    if (result.solved()) {
      const bool at_goal = follow_until_exit(result.path, {x, run.sensor_range}, followed);
      // Execute, checking the true (possibly moving) obstacles along the way.
      for (std::size_t k = 1; k < followed.size() && !crashed; ++k) {
        const double len = distance(followed[k - 1], followed[k]);
        const double t1 = robot_time + len / options.robot_speed;
        for (const auto& o : world.obstacles)
          if (motion_hits(o, followed[k - 1], robot_time, followed[k], t1)) crashed = true;
        robot_time = t1;
        q.followed_length += len;
        run.global_path.push_back(followed[k]);
      }
      run.path_length += q.followed_length;
      x = at_goal ? world.goal : followed.back();
      if (options.record_queries) {
        q.planned = std::move(result.path);
        q.followed = followed;
      }
    }
    if (options.record_queries) run.query_records.push_back(std::move(q));
    if (!result.solved()) {
      run.outcome = RunOutcome::planning_failed;
      break;
    }
    if (crashed) {
      run.outcome = RunOutcome::collision;
      break;
    }
  }
  run.success = run.outcome == RunOutcome::reached_goal;
  return run;
}

}  // namespace replan
