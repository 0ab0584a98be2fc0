#pragma once
// MotionBenchMaker problems: a MoveIt motion-plan request YAML (start joint state, joint-space
// goal) and its planning-scene YAML. Joints are matched to the robot by name: a request names
// every joint of the robot (MotionBenchMaker), the planned group's and the others. Errors name
// the file, the field and the problem; warnings (one line each) what was accepted anyway.
#include <map>
#include <string>
#include <vector>

#include "replan/collision/primitives.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

struct MotionRequest {
  std::string source;         // file it was read from
  std::string group;          // the request's group_name ("" when it has none)
  std::vector<double> start;  // one value per joint of the group, in model order
  std::vector<double> goal;
  // Start values of the robot's movable joints outside the group: the held values of the model
  // for this problem (make_robot_model(robot, group, held)).
  std::map<std::string, double> held;
  std::vector<std::string> warnings;  // joints ignored, values clamped
};

// Reads start_state.joint_state {name, position} and goal_constraints[0].joint_constraints
// [{joint_name, position}]. Every joint of the group must be given in both; the robot's other
// movable joints are taken from the start state into `held` (ignored in the goal); fixed
// joints and names the robot lacks are ignored, with one warning listing them. Values outside
// a joint's limits by at most limit_tolerance are clamped silently, farther ones clamped with
// a warning; continuous joints wrap into [-pi, pi]; numbers must be finite.
// Against a model: its joints are the group, its held joints the others.
MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotModel& model, double limit_tolerance = kJointLimitTolerance);
MotionRequest load_motion_request(const std::string& path, const RobotModel& model,
                                  double limit_tolerance = kJointLimitTolerance);
// Against a description and one of its groups ("": every movable joint).
MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotDescription& robot, const std::string& group,
                                   double limit_tolerance = kJointLimitTolerance);
MotionRequest load_motion_request(const std::string& path, const RobotDescription& robot,
                                  const std::string& group, double limit_tolerance = kJointLimitTolerance);

// The request's group_name ("" when it has none); errors as load_motion_request's.
std::string load_request_group(const std::string& path);

// One MotionBenchMaker problem on disk: DIR/FAMILY/requestNNNN.yaml with sceneNNNN.yaml.
struct MbmProblemFiles {
  std::string family;
  std::string id;  // "0001"
  std::string request_file;
  std::string scene_file;
};

// The problems under `dir`: each subdirectory is a family; a directory that itself holds
// requestNNNN.yaml files is one family (named after the directory). Sorted by family and id.
// A request without its scene is an error naming both.
std::vector<MbmProblemFiles> list_mbm_problems(const std::string& dir);

}  // namespace replan
