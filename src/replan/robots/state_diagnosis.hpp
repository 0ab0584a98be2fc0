#pragma once
// Why a robot state is invalid, in words: double precision, independent of the SIMD checker.
#include <string>
#include <vector>

#include "replan/collision/primitives.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

// "" when q (model.dof() values) is within the joint limits, free of self collision (the
// model's self_pairs) and of the scene (touching counts as a collision, as in the checker);
// else the first reason found, in that order: the joint, its value and limits; the two links
// in collision; the link and the scene object (its kind and index, e.g. "box 3", or the point
// of the cloud). Throws replan::Error when q does not hold model.dof() values.
std::string explain_invalid_state(const RobotModel& model, const Scene& scene, const std::vector<double>& q);

}  // namespace replan
