#pragma once
// The independent check of what the arm actually did: the executed motion, sampled
// finely in time, against the TRUE obstacle geometry at its true positions. It shares nothing
// with the planner's checker: double-precision forward kinematics (RobotModel), the exact
// sphere-primitive distances of collision/primitives.hpp, no cloud, no padding, no SIMD.
#include <cstddef>
#include <string>
#include <vector>

#include "replan/arm/scenario.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

// One knot of a piecewise-linear joint trajectory.
struct TimedConfig {
  double t = 0.0;
  std::vector<double> q;
};

struct MotionAudit {
  int collisions = 0;           // contact events: maximal runs of colliding samples
  double colliding_time = 0.0;  // s spent in contact (sample spacing times colliding samples)
  double first_collision_time = -1.0;
  std::string first_collision;   // "link 'fr3_link5' with 'carried box'"
  double min_clearance = 1e300;  // m: the smallest sphere-obstacle distance seen (< 0 inside)
  std::size_t samples = 0;
};

// Samples every knot interval so that between two samples no robot sphere and no obstacle
// centre moves more than max_step metres (a bound from the joint offsets, not a guess), and
// reports contacts (touching counts).
MotionAudit audit_motion(const RobotModel& model, const ArmScenario& scenario,
                         const std::vector<TimedConfig>& knots, double max_step = 0.001);

}  // namespace replan
