#include "replan/collision/arm_check_data.hpp"

#include <cmath>
#include <string>

#include "replan/core/error.hpp"

namespace replan {

namespace {

double checked_padding(double padding, const char* name) {
  if (!(padding >= 0.0) || !(padding < 1.0))
    throw Error(std::string("arm checker: parameter '") + name + "' must be in [0, 1) m");
  return padding;
}

const RobotModel& checked_dof(const RobotModel& model, int dof) {
  if (model.dof() != dof)
    throw Error("robot '" + model.name + "' has " + std::to_string(model.dof()) +
                " movable joints, the checker " + std::to_string(dof));
  return model;
}

}  // namespace

ArmCheckData::ArmCheckData(const RobotModel& model, const Scene& scene, const ArmCheckerParams& p, int dof)
    : robot(checked_dof(model, dof)),
      params(p),
      pad(static_cast<float>(checked_padding(p.padding, "padding"))),
      motion_pad(pad + static_cast<float>(checked_padding(p.motion_padding, "motion_padding"))),
      cloud_pad(static_cast<float>(checked_padding(p.cloud_padding, "cloud_padding"))) {
  if (!(p.resolution > 0.0) || !std::isfinite(p.resolution))
    throw Error("arm checker: parameter 'resolution' must be positive and finite");
  if (!(p.motion_padding_taper >= 1.0) || !std::isfinite(p.motion_padding_taper))
    throw Error("arm checker: parameter 'motion_padding_taper' must be at least 1");
  if (p.motion_padding_taper > 16)
    throw Error("arm checker: parameter 'motion_padding_taper' must be at most 16");
  if (p.end_refinement < 0 || p.end_refinement > 64)
    throw Error("arm checker: parameter 'end_refinement' must be in [0, 64]");
  inv_taper = static_cast<float>(1.0 / p.motion_padding_taper);
  zone_steps = static_cast<int>(std::ceil(p.motion_padding_taper - 1e-9));
  set_scene(scene);
}

void ArmCheckData::set_scene(const Scene& scene) {
  env =
      CollisionEnvironment(scene, robot.min_radius + params.padding + min_cloud_padding(),
                           robot.max_radius + params.padding + params.motion_padding + params.cloud_padding);
}

}  // namespace replan
