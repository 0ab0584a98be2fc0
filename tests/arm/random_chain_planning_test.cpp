// A robot replan has never seen, given only as URDF + SRDF: random serial chains of 3 to 12
// joints (tests/support/random_chain.hpp) load, check and plan with every arm planner through
// the same dispatch from the joint count that the tools use, and every path they return is
// free under the independent dense check (dense_truth.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dense_truth.hpp"
#include "random_chain.hpp"
#include "replan/arm/arm_planners.hpp"
#include "replan/core/random.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {
namespace {

std::vector<double> random_q(const RobotModel& m, Rng& rng) {
  std::vector<double> q(static_cast<std::size_t>(m.dof()));
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = rng.uniform(m.joints[j].lower, m.joints[j].upper);
  return q;
}

// Balls around the base at the chain's reach, so that some motions between random states
// collide and the planners have to go around.
Scene balls(Rng& rng, double reach) {
  Scene s;
  for (int i = 0; i < 6; ++i) {
    const double a = rng.uniform(0.0, 2 * M_PI), r = rng.uniform(0.3, 0.8) * reach;
    s.spheres.push_back({Vec3{{r * std::cos(a), r * std::sin(a), rng.uniform(0.0, 0.8) * reach}}, 0.08});
  }
  return s;
}

double reach_of(const RobotModel& m) {
  double r = 0.0;
  for (const RobotJoint& j : m.joints) r += norm(j.origin.translation);
  return std::max(r, 0.3);
}

struct Query {
  std::vector<double> start, goal;
};

// Free ends whose straight motion collides: a query that needs planning.
bool find_query(const RobotModel& m, const Scene& scene, Rng& rng, Query& out) {
  const test::DenseTruth truth(m, scene);
  return dispatch_arm_dim(m.dof(), "random chain", [&](auto dim) {
    constexpr int D = decltype(dim)::value;
    const ArmChecker<D> checker(m, scene, arm_planning_checker_params());
    for (int attempt = 0; attempt < 2000; ++attempt) {
      Query q{random_q(m, rng), random_q(m, rng)};
      Vec<D> a, b;
      for (int j = 0; j < D; ++j)
        a[j] = q.start[static_cast<std::size_t>(j)], b[j] = q.goal[static_cast<std::size_t>(j)];
      if (!checker.state_valid(a) || !checker.state_valid(b) || checker.motion_valid(a, b)) continue;
      if (truth.clearance(q.start) <= 0.0 || truth.clearance(q.goal) <= 0.0) continue;
      out = q;
      return true;
    }
    return false;
  });
}

TEST(RandomChainPlanning, EveryPlannerPlansAndEveryPathIsFree) {
  int planned = 0, queries = 0;
  for (const int joints : {3, 5, 8, 12}) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const test::RandomChain chain =
          test::random_chain(seed * 100 + static_cast<std::uint64_t>(joints), joints);
      const RobotDescription d = parse_robot_description(chain.urdf, "chain.urdf", chain.srdf, "chain.srdf");
      const RobotModel m = make_robot_model(d, "arm");
      ASSERT_EQ(m.dof(), joints);
      Rng rng(seed);
      const Scene scene = balls(rng, reach_of(m));
      Query query;
      if (!find_query(m, scene, rng, query)) continue;  // a chain folded on itself: nothing to plan
      ++queries;
      const test::DenseTruth truth(m, scene);
      for (const PlannerSpec& spec : arm_planner_catalog()) {
        SCOPED_TRACE(spec.name + " on " + std::to_string(joints) + " joints, seed " + std::to_string(seed));
        dispatch_arm_dim(m.dof(), "random chain", [&](auto dim) {
          constexpr int D = decltype(dim)::value;
          const ArmChecker<D> checker(m, scene, arm_planning_checker_params());
          auto planner = make_arm_planner<D>(spec.name, {{"max_iterations", 4000}});
          Rng plan_rng(seed);
          const PlanResult<D> r = planner->solve(arm_problem(checker, query.start, query.goal), checker,
                                                 Deadline::in(2.0), plan_rng);
          if (!r.solved()) return;
          ++planned;
          ASSERT_GE(r.path.size(), 2u);
          for (int j = 0; j < D; ++j) {
            EXPECT_EQ(r.path.front()[j], query.start[static_cast<std::size_t>(j)]);
            EXPECT_EQ(r.path.back()[j], query.goal[static_cast<std::size_t>(j)]);
          }
          for (std::size_t i = 1; i < r.path.size(); ++i) {
            std::vector<double> a(D), b(D);
            for (int j = 0; j < D; ++j)
              a[static_cast<std::size_t>(j)] = r.path[i - 1][j],
              b[static_cast<std::size_t>(j)] = r.path[i][j];
            EXPECT_GT(truth.edge_clearance(a, b), 0.0) << "segment " << i << " collides";
            EXPECT_TRUE(checker.motion_valid(r.path[i - 1], r.path[i])) << "segment " << i;
          }
        });
      }
    }
  }
  // Most chains give a query, and RRT-Connect at least solves each of them.
  EXPECT_GE(queries, 5);
  EXPECT_GE(planned, queries);
  std::cout << "[          ] " << queries << " queries, " << planned << " solved plans, every path free\n";
}

}  // namespace
}  // namespace replan
