#include "replan/arm/replanning_cloud_filter.hpp"

#include <cmath>

namespace replan {

CloudFilter::CloudFilter(const ArmReplanningParams& params, const Scene& known, const Vec3& viewpoint)
    : known_(known),
      viewpoint_(viewpoint),
      self_margin_(params.self_filter_margin),
      static_margin_(params.static_filter_margin),
      shadow_spacing_(params.shadow_spacing),
      shadows_(params.shadow_depth > 0.0),
      shadow_points_(shadows_ ? static_cast<int>(std::floor(params.shadow_depth / params.shadow_spacing))
                              : 0) {
  spacing_.min_spacing = params.cloud_spacing;
  spacing_.origin = viewpoint;
}

void CloudFilter::remove_known(std::vector<Vec3>& points, const RobotSpheres& robot) const {
  remove_points_near_spheres(points, robot.centres, robot.radii, robot.count, self_margin_);
  remove_points_near_scene(points, known_, static_margin_);
}

void CloudFilter::apply(std::vector<Vec3>& raw, const RobotSpheres& robot, std::vector<Vec3>& out) const {
  remove_known(raw, robot);
  out = filter_point_cloud(raw, spacing_);
  if (!shadows_) return;
  raw.clear();
  for (const Vec3& p : out) {
    const Vec3 ray = p - viewpoint_;
    const Vec3 dir = (1.0 / norm(ray)) * ray;
    for (int i = 1; i <= shadow_points_; ++i) raw.push_back(p + (i * shadow_spacing_) * dir);
  }
  remove_known(raw, robot);
  raw.insert(raw.end(), out.begin(), out.end());
  out = filter_point_cloud(raw, spacing_);
}

}  // namespace replan
