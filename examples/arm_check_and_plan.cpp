// Using replan's arm checking from a program built with its own compiler flags (no -march): the
// bundled FR3, a box in front of it, a block of 8 configurations checked two ways (through the
// checker's run-time kernel and through a kernel template compiled here), and one planned query.
#include <cstdio>

#include <replan/arm/arm_planners.hpp>
#include <replan/collision/arm_checker.hpp>
#include <replan/collision/arm_checker_kernel.hpp>
#include <replan/core/random.hpp>
#include <replan/robots/fr3_model.hpp>

int main() {
  using namespace replan;
  const RobotModel robot = builtin_fr3();
  Scene scene;
  scene.boxes.push_back(BoxObstacle{Vec3{{0.5, 0.0, 0.45}}, Mat3{}, Vec3{{0.05, 0.3, 0.2}}});
  const ArmChecker<7> checker(robot, scene, arm_planning_checker_params());
  std::printf("%s\n", simd_kernel_summary().c_str());

  // A block of 8 random configurations: the library's kernel and this program's own 8-lane
  // template must agree (their layouts and symbols are independent of the flags).
  Rng rng(7);
  double qs[8 * 7];
  ArmCheckerKernel<7, 8>::Block block;
  for (int lane = 0; lane < 8; ++lane) {
    Vec<7> q;
    for (int j = 0; j < 7; ++j)
      q[j] = qs[7 * lane + j] = rng.uniform(robot.joints[j].lower, robot.joints[j].upper);
    ArmCheckerKernel<7, 8>::set_lane(block, lane, q);
  }
  bool free[8];
  checker.states_free(qs, 8, free);
  const std::uint32_t hits = ArmCheckerKernel<7, 8>(checker.data()).block_collision_mask(block);
  int disagree = 0;
  for (int lane = 0; lane < 8; ++lane) disagree += free[lane] == (((hits >> lane) & 1u) != 0);
  std::printf("block of 8: %d free, %d disagreements\n", 8 - __builtin_popcount(hits), disagree);

  // One query around the box: RRT-Connect, then every edge re-checked.
  const std::vector<double> start{-1.0, 0.3, 0.0, -1.8, 0.0, 2.1, 0.8},
      goal{1.0, 0.3, 0.0, -1.8, 0.0, 2.1, 0.8};
  auto planner = make_arm_planner<7>("rrt-connect", {{"max_iterations", 200000}});
  const PlanResult<7> r = planner->solve(arm_problem(checker, start, goal), checker, Deadline::in(5.0), rng);
  bool valid = r.solved();
  for (std::size_t i = 1; valid && i < r.path.size(); ++i)
    valid = checker.motion_valid(r.path[i - 1], r.path[i]);
  std::printf("query: %s, %zu waypoints, cost %.3f rad, path valid: %s\n",
              std::string(to_string(r.status)).c_str(), r.path.size(), r.cost, valid ? "yes" : "no");
  return disagree == 0 && valid ? 0 : 1;
}
