#pragma once
// The sensor stage of the replanning loop (arm/replanning.hpp): the depth camera's cloud of
// the true world with the robot where it is. The robot's spheres occlude and are seen, so the
// sensor also reports where they were (the cloud filter removes the robot from the cloud). It
// owns the camera's noise stream, so a seed gives the same clouds whatever the other stages do.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "replan/arm/depth_camera.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

// The robot's collision spheres at the moment of a capture.
struct RobotSpheres {
  const Vec3* centres = nullptr;
  const double* radii = nullptr;
  std::size_t count = 0;
};

class ArmSensor {
 public:
  // Throws replan::Error for invalid camera parameters (DepthCamera).
  ArmSensor(const RobotModel& robot, const DepthCameraParams& camera, std::uint64_t noise_seed);

  // The cloud of `world` with the robot at q (robot.dof() values). The returned buffer is the
  // sensor's own, reused by the next capture; the filter may use it as scratch.
  std::vector<Vec3>& capture(const Scene& world, const std::vector<double>& q);
  RobotSpheres robot_spheres() const { return {centres_.data(), radii_.data(), centres_.size()}; }
  const DepthCameraParams& camera() const { return camera_.params(); }

 private:
  const RobotModel& robot_;
  DepthCamera camera_;
  Rng noise_;
  std::vector<Vec3> centres_, cloud_;
  std::vector<double> radii_;
};

}  // namespace replan
