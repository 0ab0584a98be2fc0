#pragma once
// A Euclidean state space of compile-time dimension D: a box of bounds, uniform sampling and
// the straight-line metric. States are Vec<D> values, never heap objects.
#include "replan/core/random.hpp"
#include "replan/geometry/box.hpp"

namespace replan {

template <int D>
class EuclideanSpace {
 public:
  using State = Vec<D>;
  static constexpr int dimension = D;

  explicit EuclideanSpace(Box<D> bounds) : bounds_(bounds) {}

  const Box<D>& bounds() const { return bounds_; }
  bool contains(const State& s) const { return bounds_.contains(s); }
  double distance(const State& a, const State& b) const { return replan::distance(a, b); }

  State sample_uniform(Rng& rng) const {
    State s;
    for (int i = 0; i < D; ++i) s[i] = rng.uniform(bounds_.lo[i], bounds_.hi[i]);
    return s;
  }

 private:
  Box<D> bounds_;
};

}  // namespace replan
