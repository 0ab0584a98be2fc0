#pragma once
// replan's Franka Research 3 model (robots/fr3/fr3.urdf and fr3.srdf), compiled into the
// library so that the arm commands run without data files.
#include "replan/robots/robot_model.hpp"

namespace replan {

RobotModel builtin_fr3();

}  // namespace replan
