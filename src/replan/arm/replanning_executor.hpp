#pragma once
// The executor stage of the replanning loop (arm/replanning.hpp): the arm follows the timed
// path of the last plan at the control rate. A path of one knot is holding still, which is what
// the arm does when no path was found: nothing unchecked is ever executed. Each period the
// planner writes the motion for the next period into next(); advance() executes the current
// period and switches to it. Timed paths live in buffers reused across periods.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "replan/arm/motion_audit.hpp"

namespace replan {

// Knots in time; the configuration between two knots is the linear interpolation.
using TimedPath = std::vector<TimedConfig>;

// Joint values closer than this (rad) are the same configuration: the goal counts as reached
// when the timed path ends on it up to the rounding of timing and interpolation.
inline constexpr double kSameConfigTolerance = 1e-9;

bool same_config(const std::vector<double>& a, const std::vector<double>& b);

// The configuration of `path` at time t (its ends before and after), into q.
void config_at(const TimedPath& path, double t, std::vector<double>& q);

// Holding still at q from time t: a path of one knot.
void hold_at(double t, const std::vector<double>& q, TimedPath& out);

// The waypoints (anything indexable whose elements are indexable by joint, e.g. Path<D>) timed
// at the joint velocity limits from t0: each segment takes as long as its slowest joint; a
// repeated waypoint is dropped. Reuses out's knots.
template <class Waypoints>
void time_path(const Waypoints& path, double t0, const std::vector<double>& vmax, TimedPath& out) {
  std::size_t n = 0;
  double t = t0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      double dt = 0.0;
      for (std::size_t j = 0; j < vmax.size(); ++j) {
        const int jj = static_cast<int>(j);
        dt = std::max(dt, std::abs(path[i][jj] - path[i - 1][jj]) / vmax[j]);
      }
      if (dt <= 0.0) continue;  // a repeated waypoint
      t += dt;
    }
    if (n == out.size()) out.emplace_back();
    out[n].t = t;
    out[n].q.assign(path[i].x.begin(), path[i].x.end());
    ++n;
  }
  out.resize(n);
}

class ArmExecutor {
 public:
  // The arm at `start`, holding still (the first period is spent making the first plan).
  // The executed knots are appended to `executed`, starting with the start.
  ArmExecutor(const std::vector<double>& start, const std::vector<double>& goal,
              std::vector<TimedConfig>& executed);

  // The period [tk, tn] begins: where the arm is at both ends along the current path.
  void begin(double tk, double tn);
  const std::vector<double>& q_now() const { return q_now_; }    // q(t_k)
  const std::vector<double>& q_next() const { return q_next_; }  // q(t_{k+1}): where the next plan starts
  bool holding() const { return path_.size() == 1; }
  // The current path ends at the goal within this period.
  bool arrives() const { return arrives_; }

  const TimedPath& path() const { return path_; }  // the path being followed
  TimedPath& next() { return next_; }              // the next period's motion, from q(t_{k+1}) at t_{k+1}

  // Executes the period along the current path. Returns true when the arm arrives at the goal
  // in it (at arrival_time(); the run ends); otherwise the next period follows next().
  bool advance();
  double arrival_time() const { return path_.back().t; }

 private:
  const std::vector<double>& goal_;
  std::vector<TimedConfig>& executed_;
  TimedPath path_, next_;
  std::vector<double> q_now_, q_next_;
  double tk_ = 0.0, tn_ = 0.0;
  bool arrives_ = false;
};

}  // namespace replan
