#pragma once
// The map stage of the replanning loop (arm/replanning.hpp): the known static geometry plus the
// filtered cloud, with CAPT built over the cloud each cycle (ArmChecker<D>::set_scene). The
// checker pads the cloud by the planning padding (sensor + speed padding); the same CAPT also
// answers at the lower clearance levels evasion falls back to, so one build serves both.
#include <array>
#include <vector>

#include "replan/collision/arm_checker.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan {

// Clearance levels for evasion, best first, as fractions of the sensor and speed paddings:
// the full planning padding, then half the speed padding (an obstacle that keeps coming for
// one more period), then the sensor padding alone, half of it, and the bare cloud (the lowest
// level, which is where the checker's range of paddings ends).
struct ClearanceLevel {
  double sensor, speed;  // fractions of the sensor and of the speed padding
};
inline constexpr std::array<ClearanceLevel, 5> kClearanceLevels{
    {{1.0, 1.0}, {1.0, 0.5}, {1.0, 0.0}, {0.5, 0.0}, {0.0, 0.0}}};

template <int D>
class ArmMap {
 public:
  // `known` is the static geometry; `checker` the planner's checker parameters (its own
  // cloud padding is replaced by the planning padding, sensor_padding + speed_padding).
  ArmMap(const RobotModel& robot, const Scene& known, const ArmCheckerParams& checker, double sensor_padding,
         double speed_padding)
      : scene_(known), checker_(robot, known, padded(checker, sensor_padding, speed_padding)) {
    for (const ClearanceLevel& l : kClearanceLevels)
      levels_.push_back(l.sensor * sensor_padding + l.speed * speed_padding);
  }

  // The cloud of the next build (the filter writes it here).
  std::vector<Vec3>& points() { return scene_.points; }
  const std::vector<Vec3>& points() const { return scene_.points; }

  // CAPT over points(); checks pad at the planning padding afterwards too.
  void build() { checker_.set_scene(scene_); }

  // Paddings of the clearance levels in metres, best (the planning padding) first.
  const std::vector<double>& levels() const { return levels_; }
  void use_level(std::size_t i) { checker_.set_cloud_padding(levels_[i]); }

  ArmChecker<D>& checker() { return checker_; }
  const ArmChecker<D>& checker() const { return checker_; }

 private:
  static ArmCheckerParams padded(ArmCheckerParams p, double sensor_padding, double speed_padding) {
    const ClearanceLevel best = kClearanceLevels.front(), least = kClearanceLevels.back();
    p.cloud_padding = best.sensor * sensor_padding + best.speed * speed_padding;
    p.cloud_padding_min = least.sensor * sensor_padding + least.speed * speed_padding;
    return p;
  }

  Scene scene_;
  ArmChecker<D> checker_;
  std::vector<double> levels_;
};

}  // namespace replan
