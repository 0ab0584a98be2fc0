// Arm planning from files: a robot from its spherized URDF + SRDF, a MoveIt planning scene and
// a MoveIt motion request; RRT-Connect plans, the simplifier shortens, the path is printed.
//   arm_plan ROBOT.urdf ROBOT.srdf SCENE.yaml REQUEST.yaml
#include <cstdio>
#include <exception>

#include <replan/arm/arm_planners.hpp>
#include <replan/benchmarks/motion_request.hpp>
#include <replan/collision/scene_yaml.hpp>
#include <replan/planners/simplifier.hpp>

int main(int argc, char** argv) try {
  using namespace replan;
  if (argc != 5) {
    std::fprintf(stderr, "usage: arm_plan ROBOT.urdf ROBOT.srdf SCENE.yaml REQUEST.yaml\n");
    return 2;
  }
  const RobotModel robot = load_robot(argv[1], argv[2]);
  const ArmChecker<7> checker(robot, load_moveit_scene(argv[3]), arm_planning_checker_params());
  const MotionRequest request = load_motion_request(argv[4], robot);

  auto planner = make_arm_planner<7>("rrt-connect", {{"max_iterations", 100000}});
  Rng rng(1);
  PlanResult<7> r =
      planner->solve(arm_problem(checker, request.start, request.goal), checker, Deadline::in(5.0), rng);
  if (!r.solved()) return std::printf("%s\n", std::string(to_string(r.status)).c_str()), 1;
  Path<7> scratch;
  simplify_path(r.path, checker, SimplifierParams{}, Deadline::in(1.0), scratch);

  std::printf("%s: %zu waypoints, cost %.3f rad before simplifying, %.3f after\n", robot.name.c_str(),
              r.path.size(), r.cost, path_length(r.path));
  for (const Vec<7>& q : r.path) {
    for (int j = 0; j < 7; ++j) std::printf("%s%7.3f", j ? " " : "  ", q[j]);
    std::printf("\n");
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "arm_plan: %s\n", e.what());
  return 2;
}
