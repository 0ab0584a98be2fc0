#pragma once
// Informed sampling (Gammell et al., 2014/2018). Once a solution of cost c exists, only states
// x with |x - start| + |x - goal| <= c can improve it: a prolate hyperspheroid with foci start
// and goal. This samples that set intersected with the space's bounds uniformly: directly
// (uniform in the unit ball, stretched and rotated onto the spheroid, rejecting what leaves the
// bounds) while the spheroid is smaller than its axis-aligned bounding box clipped to the
// bounds, by rejection from that clipped box otherwise (in 7-D joint space the spheroid often
// reaches past several joint limits, where direct sampling would reject almost everything).
// Both are uniform on the intersection; the choice keeps the acceptance rate the higher.
#include <cmath>
#include <limits>
#include <numbers>

#include "replan/spaces/euclidean_space.hpp"

namespace replan {

template <int D>
class InformedSampler {
 public:
  InformedSampler(const EuclideanSpace<D>& space, const Vec<D>& start, const Vec<D>& goal)
      : space_(space),
        start_(start),
        goal_(goal),
        centre_(lerp(start, goal, 0.5)),
        focal_(distance(start, goal)) {
    // Householder reflection H taking e1 to the unit start-goal direction a: H = I - 2vv^T/v^Tv
    // with v = e1 - a. A reflection is orthogonal, so it maps the uniform ball to itself.
    Vec<D> a{};
    if (focal_ > 0.0)
      a = (goal - start) * (1.0 / focal_);
    else
      a[0] = 1.0;
    v_ = a * -1.0;
    v_[0] += 1.0;
    const double vv = squared_norm(v_);
    two_over_vv_ = vv > 1e-30 ? 2.0 / vv : 0.0;
  }

  double min_cost() const { return focal_; }
  bool can_improve(const Vec<D>& x, double cost) const {
    return distance(x, start_) + distance(x, goal_) <= cost;
  }

  // A state of the bounds uniformly distributed in {x : |x-start| + |x-goal| <= cost};
  // uniform over the bounds when cost is infinite.
  Vec<D> sample(Rng& rng, double cost) const {
    if (!std::isfinite(cost)) return space_.sample_uniform(rng);
    const double r1 = 0.5 * cost;
    const double rk = 0.5 * std::sqrt(std::max(0.0, cost * cost - focal_ * focal_));
    if (cost != cached_cost_) choose_method(cost, r1, rk);
    if (use_box_) {
      for (;;) {
        Vec<D> x;
        for (int i = 0; i < D; ++i) x[i] = rng.uniform(box_.lo[i], box_.hi[i]);
        if (can_improve(x, cost)) return x;
      }
    }
    for (;;) {
      Vec<D> u = unit_ball(rng);
      u[0] *= r1;
      for (int i = 1; i < D; ++i) u[i] *= rk;
      const double s = dot(v_, u) * two_over_vv_;
      const Vec<D> x = centre_ + (u - v_ * s);
      if (space_.contains(x)) return x;
    }
  }

 private:
  // The spheroid's axis-aligned bounding box (half extent along axis i: sqrt(r1^2 a_i^2 +
  // rk^2 (1 - a_i^2)), a the unit major axis) clipped to the bounds, and which method to use.
  void choose_method(double cost, double r1, double rk) const {
    cached_cost_ = cost;
    Vec<D> a{};
    if (focal_ > 0.0)
      a = (goal_ - start_) * (1.0 / focal_);
    else
      a[0] = 1.0;
    double volume = 1.0;
    for (int i = 0; i < D; ++i) {
      const double h = std::sqrt(r1 * r1 * a[i] * a[i] + rk * rk * (1.0 - a[i] * a[i]));
      box_.lo[i] = std::max(space_.bounds().lo[i], centre_[i] - h);
      box_.hi[i] = std::min(space_.bounds().hi[i], centre_[i] + h);
      volume *= std::max(0.0, box_.hi[i] - box_.lo[i]);
    }
    use_box_ = volume < spheroid_volume(cost);
  }

  double spheroid_volume(double cost) const {
    const double r1 = 0.5 * cost;
    const double rk = 0.5 * std::sqrt(std::max(0.0, cost * cost - focal_ * focal_));
    // Volume of the unit D-ball: pi^(D/2) / Gamma(D/2 + 1).
    const double unit = std::pow(std::numbers::pi, 0.5 * D) / std::tgamma(0.5 * D + 1.0);
    return unit * r1 * std::pow(rk, D - 1);
  }

  static Vec<D> unit_ball(Rng& rng) {
    Vec<D> u;
    if constexpr (D <= 3) {
      for (;;) {  // rejection from the cube: acceptance pi/4 in 2D, pi/6 in 3D
        for (int i = 0; i < D; ++i) u[i] = rng.uniform(-1.0, 1.0);
        if (squared_norm(u) <= 1.0) return u;
      }
    } else {
      // Gaussian direction (Box-Muller), radius U^(1/D).
      for (int i = 0; i < D; i += 2) {
        const double r = std::sqrt(-2.0 * std::log(1.0 - rng.uniform01()));
        const double t = 2.0 * std::numbers::pi * rng.uniform01();
        u[i] = r * std::cos(t);
        if (i + 1 < D) u[i + 1] = r * std::sin(t);
      }
      const double n = std::sqrt(squared_norm(u));
      const double radius = std::pow(rng.uniform01(), 1.0 / D);
      return n > 0.0 ? u * (radius / n) : u;
    }
  }

  EuclideanSpace<D> space_;
  Vec<D> start_, goal_, centre_, v_;
  double focal_;
  double two_over_vv_;
  mutable double cached_cost_ = std::numeric_limits<double>::quiet_NaN();
  mutable Box<D> box_{};
  mutable bool use_box_ = false;
};

}  // namespace replan
