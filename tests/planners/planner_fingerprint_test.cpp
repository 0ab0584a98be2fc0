// Every catalog planner (2D and arm) on fixed worlds and seeds with an iteration cap: status,
// iterations, cost and a checksum of the path, a fingerprint of its behaviour. The same seeds
// must give the same fingerprints bit for bit; REPLAN_PRINT_FINGERPRINTS=1 prints them, to
// compare two builds of the planners' shared toolkit (termination, extend/connect,
// nearest-neighbour indices, adapters).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "arm_reference.hpp"
#include "replan/arm/arm_planners.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/sensed_view.hpp"

namespace replan {
namespace {

template <int D>
std::string fingerprint(const std::string& what, const PlanResult<D>& r) {
  double sum = 0.0;
  for (std::size_t i = 0; i < r.path.size(); ++i)
    for (int j = 0; j < D; ++j) sum += r.path[i][j] * static_cast<double>((i % 7) + j + 1);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %s it=%llu cost=%.17g n=%zu sum=%.17g", what.c_str(),
                std::string(to_string(r.status)).c_str(), static_cast<unsigned long long>(r.iterations),
                r.cost, r.path.size(), sum);
  return buf;
}

std::uint64_t cap_2d(const std::string& name) {
  if (name == "rrt-star" || name == "eit-star") return 1500;
  if (name == "aorrtc") return 600;
  if (name == "rrtx" || name == "rrtx-initial") return 800;
  return 100000;
}

std::vector<std::string> fingerprints_2d() {
  std::vector<std::string> out;
  for (const PlannerSpec& spec : planner_catalog()) {
    if (spec.name.rfind("ompl:", 0) == 0) continue;  // OMPL has no iteration cap: wall-clock bound
    ParamValues v;
    if (spec.name != "oracle") v["max_iterations"] = static_cast<double>(cap_2d(spec.name));
    auto planner = make_planner(spec.name, v);
    for (std::uint64_t world_seed = 1; world_seed <= 3; ++world_seed) {
      const World world = random_rectangles(world_seed);
      const std::vector<Box2> rects = world.boxes_at(0.0);
      const Vec2 start{-0.9, -0.9}, goal{0.9, 0.9};
      const Problem<2> problem{EuclideanSpace<2>(world.bounds), start, goal};
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        planner->begin_run();
        Rng rng(seed * 1000 + world_seed);
        // Three queries of one run, the view growing between them (RRT^X repairs its graph).
        SensedView view(world.bounds);
        Vec2 at = start;
        for (int q = 0; q < 3; ++q) {
          view.sense(rects, Disc{at, 0.5 + 0.4 * q});
          const Problem<2> query{problem.space, at, goal};
          const PlanResult<2> r = planner->solve(query, view, Deadline::never(), rng);
          out.push_back(fingerprint(spec.name + " w" + std::to_string(world_seed) + " s" +
                                        std::to_string(seed) + " q" + std::to_string(q),
                                    r));
          if (r.solved() && r.path.size() >= 2) at = lerp(r.path[0], r.path[1], 0.5);
        }
      }
    }
  }
  return out;
}

Vec<7> vec7(std::initializer_list<double> v) {
  Vec<7> q{};
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

std::vector<std::string> fingerprints_arm() {
  const RobotModel model = load_robot(test::fr3_urdf(), test::fr3_srdf());
  const ArmChecker<7> checker(model, test::table_post_ball_scene(), arm_planning_checker_params());
  const Vec<7> start = vec7({-1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8});
  const Vec<7> goal = vec7({1.2, 0.5, 0.0, -1.6, 0.0, 2.2, 0.8});
  const Problem<7> problem =
      arm_problem(checker, {start.x.begin(), start.x.end()}, {goal.x.begin(), goal.x.end()});
  std::vector<std::string> out;
  for (const PlannerSpec& spec : arm_planner_catalog()) {
    const double cap = spec.name == "aorrtc" ? 300 : spec.name.rfind("rrt-connect", 0) == 0 ? 100000 : 800;
    auto planner = make_arm_planner<7>(spec.name, {{"max_iterations", cap}});
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      Rng rng(seed);
      const PlanResult<7> r = planner->solve(problem, checker, Deadline::never(), rng);
      out.push_back(fingerprint("arm " + spec.name + " s" + std::to_string(seed), r));
    }
  }
  return out;
}

// REPLAN_PRINT_FINGERPRINTS=1 prints the table: diff it between two commits built alike to
// see that a change of the toolkit leaves every planner's behaviour as it was. The values
// themselves depend on the build (FMA contraction, vectorization), so no table is stored here.
void print_if_asked(const std::vector<std::string>& table) {
  if (std::getenv("REPLAN_PRINT_FINGERPRINTS") == nullptr) return;
  for (const auto& s : table) std::printf("%s\n", s.c_str());
}

// Every planner solves some of its queries: a fingerprint of only failures would compare equal
// however broken the planner is.
void expect_each_planner_solves(const std::vector<std::string>& table,
                                const std::vector<PlannerSpec>& specs) {
  for (const PlannerSpec& spec : specs) {
    if (spec.name.rfind("ompl:", 0) == 0) continue;
    int solved = 0;
    for (const auto& s : table)
      if (s.rfind(spec.name + " ", 0) == 0 || s.rfind("arm " + spec.name + " ", 0) == 0)
        solved += s.find(" solved ") != std::string::npos;
    EXPECT_GT(solved, 0) << spec.name;
  }
}

// The same seeds give the same status, iterations, cost and path, bit for bit, whether the
// planner object is fresh or has planned before (each call makes new planners; within a call
// one planner serves every world and seed in turn).
TEST(PlannerFingerprints, Catalog2dRepeatsBitForBit) {
  const std::vector<std::string> first = fingerprints_2d();
  print_if_asked(first);
  EXPECT_EQ(fingerprints_2d(), first);
  expect_each_planner_solves(first, planner_catalog());
}

TEST(PlannerFingerprints, ArmRepeatsBitForBit) {
  const std::vector<std::string> first = fingerprints_arm();
  print_if_asked(first);
  EXPECT_EQ(fingerprints_arm(), first);
  expect_each_planner_solves(first, arm_planner_catalog());
}

}  // namespace
}  // namespace replan
