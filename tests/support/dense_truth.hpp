#pragma once
// An arm checker independent of replan's: double precision forward kinematics
// (RobotModel::sphere_centres) and exact distances to the scene's primitives, with self
// collision over the model's link pairs. Tests re-check what replan's checkers accept with it.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "replan/collision/primitives.hpp"
#include "replan/robots/robot_model.hpp"

namespace replan::test {

// Double precision FK (RobotModel::sphere_centres) and exact distances
// to the primitives; self collision over the model's link pairs. Clearance <= 0 is a collision.
class DenseTruth {
 public:
  DenseTruth(const RobotModel& m, const Scene& scene) : m_(m), scene_(scene), centres_(m.spheres.size()) {
    for (const auto& [la, lb] : m.self_pairs) {
      const RobotLink& a = m.links[static_cast<std::size_t>(la)];
      const RobotLink& b = m.links[static_cast<std::size_t>(lb)];
      for (int i = a.first_sphere; i < a.first_sphere + a.sphere_count; ++i)
        for (int k = b.first_sphere; k < b.first_sphere + b.sphere_count; ++k) pairs_.emplace_back(i, k);
    }
  }

  double clearance(const std::vector<double>& q) const {
    m_.sphere_centres(q.data(), centres_.data());
    double best = 1e300;
    for (std::size_t i = 0; i < centres_.size(); ++i) {
      const Vec3& p = centres_[i];
      const double r = m_.spheres[i].radius;
      auto consider = [&](double sq) { best = std::min(best, std::sqrt(sq) - r); };
      for (const auto& o : scene_.spheres) consider(squared_distance(p, o));
      for (const auto& o : scene_.capsules) consider(squared_distance(p, o));
      for (const auto& o : scene_.cylinders) consider(squared_distance(p, o));
      for (const auto& o : scene_.boxes) consider(squared_distance(p, o));
    }
    for (const auto& [i, k] : pairs_)
      best = std::min(best,
                      distance(centres_[static_cast<std::size_t>(i)], centres_[static_cast<std::size_t>(k)]) -
                          m_.spheres[static_cast<std::size_t>(i)].radius -
                          m_.spheres[static_cast<std::size_t>(k)].radius);
    return best;
  }

  // The smallest clearance along a-b: sampled at 64 x 32 points per unit of joint-space
  // distance, then 64 times finer around the closest sample.
  double edge_clearance(const std::vector<double>& a, const std::vector<double>& b,
                        double* at = nullptr) const {
    double len = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) len += (b[j] - a[j]) * (b[j] - a[j]);
    const int n = std::max(2, static_cast<int>(std::ceil(64.0 * 32.0 * std::sqrt(len))));
    std::vector<double> q(a.size());
    auto at_t = [&](double t) {
      for (std::size_t j = 0; j < a.size(); ++j) q[j] = a[j] + t * (b[j] - a[j]);
      return clearance(q);
    };
    double best = 1e300, best_t = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double c = at_t(static_cast<double>(i) / n);
      if (c < best) best = c, best_t = static_cast<double>(i) / n;
    }
    const double lo = std::max(0.0, best_t - 1.0 / n), hi = std::min(1.0, best_t + 1.0 / n);
    for (int i = 0; i <= 128; ++i) {
      const double t = lo + (hi - lo) * i / 128.0;
      const double c = at_t(t);
      if (c < best) best = c, best_t = t;
    }
    if (at != nullptr) *at = best_t;
    return best;
  }

 private:
  const RobotModel& m_;
  const Scene& scene_;
  mutable std::vector<Vec3> centres_;
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace replan::test
