#pragma once
// The cloud filter stage of the replanning loop (arm/replanning.hpp): what CAPT is built over.
// It drops the points on the robot (self filter) and on the known static geometry (the map
// already has it), thins the cloud to the spacing (CAPT's build time grows with the points),
// then adds shadow points behind what is seen (the camera cannot see an object's far side),
// filters those like the cloud, and thins again. Shadows start from the thinned points: the
// spacing is part of the sensor padding.
#include <vector>

#include "replan/arm/replanning.hpp"
#include "replan/arm/replanning_sensor.hpp"
#include "replan/collision/point_cloud.hpp"

namespace replan {

class CloudFilter {
 public:
  // The margins, spacing and shadows of `params`; `known` is the static geometry, `viewpoint`
  // the camera's position (shadows extend its rays). Keeps a copy of `known`.
  CloudFilter(const ArmReplanningParams& params, const Scene& known, const Vec3& viewpoint);

  // The filtered cloud of `raw` (a capture with the robot at `robot`) into `out`. `raw` is
  // scratch: its contents are lost.
  void apply(std::vector<Vec3>& raw, const RobotSpheres& robot, std::vector<Vec3>& out) const;

 private:
  void remove_known(std::vector<Vec3>& points, const RobotSpheres& robot) const;

  Scene known_;
  Vec3 viewpoint_;
  double self_margin_, static_margin_;
  double shadow_spacing_;
  bool shadows_;       // shadow_depth > 0
  int shadow_points_;  // per seen point
  PointCloudFilter spacing_;
};

}  // namespace replan
