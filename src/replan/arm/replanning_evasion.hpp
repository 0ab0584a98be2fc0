#pragma once
// Evasion, the plan stage's answer when the arm finds itself inside the padded map (an obstacle
// came closer than the padding, e.g. one driving into an arm that holds still): planning to the
// goal from there is impossible, so the arm moves for one period to a sampled configuration
// within reach that restores the best clearance level it can (replanning_map.hpp), over a
// checked motion no closer than where it starts. Then it plans again.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "replan/arm/replanning_map.hpp"
#include "replan/core/random.hpp"

namespace replan {

// Samples are drawn within this fraction of one period's reach at the velocity limits, so that
// the evasion, timed at those limits, ends within its period.
inline constexpr double kEvasionReachFraction = 0.95;

template <int D>
class ArmEvasion {
 public:
  // `samples` configurations per evasion, each joint within kEvasionReachFraction * vmax * T.
  ArmEvasion(const std::vector<double>& vmax, double period, std::size_t samples) : samples_(samples) {
    for (double v : vmax) reach_.push_back(kEvasionReachFraction * v * period);
  }

  struct Result {
    bool found = false;
    Vec<D> target{};
  };

  // Among the samples around `from`, the first (in the order drawn) whose end keeps the best
  // clearance level that beats the start's, over a motion no closer than the start's level.
  // Not found: nothing within reach does better. Leaves the map at the planning padding.
  Result find(ArmMap<D>& map, const Vec<D>& from, Rng& rng) {
    Result r = search(map, from, rng);
    map.use_level(0);
    return r;
  }

 private:
  Result search(ArmMap<D>& map, const Vec<D>& from, Rng& rng) {
    const ArmChecker<D>& checker = map.checker();
    const std::size_t levels = map.levels().size();
    std::size_t start_level = levels;  // the best level `from` is valid at (none: levels)
    for (std::size_t i = 0; i < levels && start_level == levels; ++i) {
      map.use_level(i);
      if (checker.state_valid(from)) start_level = i;
    }
    if (start_level == 0) return {};
    const auto& robot = checker.robot();
    for (Vec<D>& q : samples_)
      for (int j = 0; j < D; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        q[j] = std::clamp(from[j] + rng.uniform(-reach_[jj], reach_[jj]),
                          static_cast<double>(robot.lower[jj]), static_cast<double>(robot.upper[jj]));
      }
    // A motion leaves a start that is valid at no level through colliding states: only the end counts.
    const bool check_motion = start_level < levels;
    for (std::size_t i = 0; i < start_level; ++i)
      for (const Vec<D>& q : samples_) {
        map.use_level(i);
        if (!checker.state_valid(q)) continue;
        if (check_motion) {
          map.use_level(start_level);
          if (!checker.motion_valid(from, q)) continue;
        }
        return {true, q};
      }
    return {};
  }

  std::vector<double> reach_;    // per joint
  std::vector<Vec<D>> samples_;  // reused across evasions
};

}  // namespace replan
