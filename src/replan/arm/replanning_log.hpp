#pragma once
// The log stage of the replanning loop (arm/replanning.hpp): the raw record of every cycle and
// the trace frame at t_k (the arm, the hand along the path it follows, optionally the cloud).
// It computes no statistic; summarize() derives them from the record afterwards.
#include <string>
#include <vector>

#include "replan/arm/replanning.hpp"
#include "replan/arm/replanning_executor.hpp"

namespace replan {

// The hand's position: the tool centre point link (these names), else the robot's last link.
inline constexpr const char* kHandLinkNames[] = {"fr3_hand_tcp", "panda_hand_tcp"};
// The trace draws the hand's path with a point every this many rad of configuration motion.
inline constexpr double kHandPathStep = 0.1;

class ArmRunLog {
 public:
  ArmRunLog(const RobotModel& robot, bool record_cloud);

  // Cycle c's record and its frame: the arm at q(t_k) following `path`; `cloud` is the map's.
  void cycle(const ArmCycle& c, const std::vector<double>& q, const TimedPath& path,
             const std::vector<Vec3>& cloud);
  // The arm arrived at the goal q at time t: the last frame.
  void arrival(double t, const std::vector<double>& q);

  ArmRunRecord& record() { return record_; }

  // The hand's position at q, and along `path` from time `from` (a point every kHandPathStep).
  Vec3 hand_at(const std::vector<double>& q);
  void hand_path(const TimedPath& path, double from, std::vector<Vec3>& out);

 private:
  const RobotModel& model_;
  bool record_cloud_;
  int hand_link_ = 0;
  std::vector<RigidTransform> frames_;
  std::vector<double> prev_, q_;  // hand_path's, reused
  ArmRunRecord record_;
};

}  // namespace replan
