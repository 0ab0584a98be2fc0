#pragma once
// What an arm check needs, with one layout for every instruction set: the robot compiled for
// checking, the obstacles, the parameters and the paddings derived from them. ArmChecker
// (arm_checker.hpp) owns one; the SIMD kernels (arm_checker_kernel.hpp) read it.
#include <algorithm>

#include "replan/collision/environment.hpp"
#include "replan/robots/robot_model.hpp"
#include "replan/robots/sphere_robot.hpp"

namespace replan {

struct ArmCheckerParams {
  double resolution = 32.0;    // motion checks per unit of configuration-space distance
  bool self_collision = true;  // check the robot's self-collision pairs
  // Metres added to every robot sphere (and link bound, and the CAPT radius range) when it is
  // checked against obstacles (never for self collision), at every state and rake point:
  // what point-cloud planning needs to cover the gaps between the cloud's points.
  double padding = 0.0;
  // Metres added on top for motions only, a margin for the motion between rake points: at
  // every rake point, or (when that fails near an end) tapered to 0 at the motion's ends, so a
  // start or goal near contact stays reachable (see ArmCheckerKernel::motion_free). States
  // never carry it.
  double motion_padding = 0.0;
  // Metres added on top for the point cloud only (states and motions): covers the cloud's gaps
  // and, when replanning around moving obstacles, how far they can move before the motion
  // ends, without inflating known primitives (the table) as well.
  double cloud_padding = 0.0;
  // The smallest cloud padding set_cloud_padding may choose later (CAPT is built for it);
  // < 0: cloud_padding, fixed.
  double cloud_padding_min = -1.0;
  double motion_padding_taper = 4.0;  // rake steps over which motion_padding grows from 0 (<= 16)
  int end_refinement = 4;             // with motion_padding: those steps are split this finely
};

struct ArmCheckData {
  // Checks the parameters (replan::Error naming the one that is wrong) and builds the
  // environment; the robot must have `dof` movable joints.
  ArmCheckData(const RobotModel& model, const Scene& scene, const ArmCheckerParams& params, int dof);

  // New obstacles (a new cloud each control cycle): the robot and parameters stay.
  void set_scene(const Scene& scene);
  double min_cloud_padding() const {
    return params.cloud_padding_min < 0.0 ? params.cloud_padding
                                          : std::min(params.cloud_padding_min, params.cloud_padding);
  }

  SphereRobot robot;
  CollisionEnvironment env;
  ArmCheckerParams params;
  float pad = 0.0f;         // params.padding
  float motion_pad = 0.0f;  // params.padding + params.motion_padding
  float cloud_pad = 0.0f;   // the cloud padding in force (set_cloud_padding)
  float inv_taper = 0.25f;
  int zone_steps = 4;  // ceil(motion_padding_taper): rake steps refined at each end
};

}  // namespace replan
