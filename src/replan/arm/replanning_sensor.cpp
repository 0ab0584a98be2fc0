#include "replan/arm/replanning_sensor.hpp"

namespace replan {

ArmSensor::ArmSensor(const RobotModel& robot, const DepthCameraParams& camera, std::uint64_t noise_seed)
    : robot_(robot), camera_(camera), noise_(noise_seed), centres_(robot.spheres.size()) {
  for (const RobotSphere& s : robot.spheres) radii_.push_back(s.radius);
}

std::vector<Vec3>& ArmSensor::capture(const Scene& world, const std::vector<double>& q) {
  robot_.sphere_centres(q.data(), centres_.data());
  camera_.capture(world, centres_.data(), radii_.data(), centres_.size(), noise_, cloud_);
  return cloud_;
}

}  // namespace replan
