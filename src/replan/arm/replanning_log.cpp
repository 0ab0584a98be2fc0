#include "replan/arm/replanning_log.hpp"

#include <algorithm>
#include <cmath>

namespace replan {

ArmRunLog::ArmRunLog(const RobotModel& robot, bool record_cloud)
    : model_(robot), record_cloud_(record_cloud), frames_(static_cast<std::size_t>(robot.bodies())) {
  hand_link_ = -1;
  for (const char* name : kHandLinkNames)
    if (hand_link_ < 0) hand_link_ = robot.link_index(name);
  if (hand_link_ < 0) hand_link_ = static_cast<int>(robot.links.size()) - 1;
}

Vec3 ArmRunLog::hand_at(const std::vector<double>& q) {
  model_.body_frames(q.data(), frames_.data());
  const RobotLink& l = model_.links[static_cast<std::size_t>(hand_link_)];
  return (frames_[static_cast<std::size_t>(l.body)] * l.pose).translation;
}

void ArmRunLog::hand_path(const TimedPath& path, double from, std::vector<Vec3>& out) {
  config_at(path, from, prev_);
  q_.resize(prev_.size());
  out.clear();
  out.push_back(hand_at(prev_));
  for (const TimedConfig& knot : path) {
    if (knot.t <= from) continue;
    double d = 0.0;
    for (std::size_t j = 0; j < q_.size(); ++j) d += (knot.q[j] - prev_[j]) * (knot.q[j] - prev_[j]);
    const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(d) / kHandPathStep)));
    for (int s = 1; s <= n; ++s) {
      const double u = static_cast<double>(s) / n;
      for (std::size_t j = 0; j < q_.size(); ++j) q_[j] = prev_[j] + u * (knot.q[j] - prev_[j]);
      out.push_back(hand_at(q_));
    }
    prev_ = knot.q;
  }
}

void ArmRunLog::cycle(const ArmCycle& c, const std::vector<double>& q, const TimedPath& path,
                      const std::vector<Vec3>& cloud) {
  record_.cycle_log.push_back(c);
  ArmFrame& f = record_.frames.emplace_back();
  f.t = c.t;
  f.q = q;
  f.status = c.holding ? ArmStatus::holding : ArmStatus::moving;
  hand_path(path, c.t, f.plan_ee);
  if (record_cloud_) f.cloud = cloud;
}

void ArmRunLog::arrival(double t, const std::vector<double>& q) {
  ArmFrame& f = record_.frames.emplace_back();
  f.t = t;
  f.q = q;
  f.status = ArmStatus::reached;
}

}  // namespace replan
