#pragma once
// MotionBenchMaker problems: a MoveIt motion-plan request YAML (start joint state, joint-space
// goal) and its planning-scene YAML. Joints are matched to the robot model by name; gripper
// finger joints (names containing "finger") are ignored as MotionBenchMaker does (the model
// holds the fingers fixed). Errors name the file, the field and the problem.
#include <string>
#include <vector>

#include "replan/collision/primitives.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

struct MotionRequest {
  std::string source;         // file it was read from
  std::vector<double> start;  // one value per movable joint of the model, in model order
  std::vector<double> goal;
};

// Reads start_state.joint_state {name, position} and goal_constraints[0].joint_constraints
// [{joint_name, position}]. Every movable joint of `model` must be given in both; a name the
// model does not know is an error unless it is a finger joint (ignored).
MotionRequest parse_motion_request(const std::string& yaml, const std::string& source,
                                   const RobotModel& model);
MotionRequest load_motion_request(const std::string& path, const RobotModel& model);

// True for the joints a request may name that the planner ignores (gripper fingers).
bool ignored_request_joint(const std::string& name);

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
