#include "replan/arm/replanning_executor.hpp"

namespace replan {

bool same_config(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t j = 0; j < a.size(); ++j)
    if (std::abs(a[j] - b[j]) > kSameConfigTolerance) return false;
  return true;
}

void config_at(const TimedPath& k, double t, std::vector<double>& q) {
  if (t <= k.front().t) {
    q = k.front().q;
    return;
  }
  if (t >= k.back().t) {
    q = k.back().q;
    return;
  }
  std::size_t i = 1;
  while (k[i].t < t) ++i;
  const double u = (t - k[i - 1].t) / (k[i].t - k[i - 1].t);
  q.resize(k[i].q.size());
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = k[i - 1].q[j] + u * (k[i].q[j] - k[i - 1].q[j]);
}

void hold_at(double t, const std::vector<double>& q, TimedPath& out) {
  out.resize(1);
  out[0].t = t;
  out[0].q = q;
}

ArmExecutor::ArmExecutor(const std::vector<double>& start, const std::vector<double>& goal,
                         std::vector<TimedConfig>& executed)
    : goal_(goal), executed_(executed) {
  hold_at(0.0, start, path_);
  executed_.push_back(path_.front());
}

void ArmExecutor::begin(double tk, double tn) {
  tk_ = tk;
  tn_ = tn;
  config_at(path_, tk, q_now_);
  config_at(path_, tn, q_next_);
  arrives_ = !holding() && path_.back().t <= tn && same_config(path_.back().q, goal_);
}

bool ArmExecutor::advance() {
  for (const TimedConfig& knot : path_)
    if (knot.t > tk_ && knot.t < tn_) executed_.push_back(knot);
  if (arrives_) {
    if (executed_.back().t < path_.back().t) executed_.push_back(path_.back());
    return true;
  }
  executed_.push_back({tn_, q_next_});
  std::swap(path_, next_);  // next_ keeps the old knots' storage for the next plan
  return false;
}

}  // namespace replan
