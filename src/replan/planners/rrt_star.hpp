#pragma once
// RRT* (Karaman & Frazzoli, 2011): RRT with choose-parent and rewiring over the k nearest
// vertices, k = ceil(f * k_rrt * ln n) with k_rrt = 2^(d+1) e (1 + 1/d) (about 32.6 f ln n in
// 2D; f is the rewire factor, 1.001 in Sabbadini et al.). A fraction `goal_bias` of the samples
// is the goal itself; the goal joins the tree as an ordinary vertex once a steer reaches it,
// and rewiring then keeps lowering its cost. With `informed`, samples come from the informed
// set of the best solution (Gammell et al.) and samples that cannot improve it are skipped.
//
// Anytime: runs until the deadline (or the straight-line cost) and returns the best path;
// every improvement is recorded with its time. The straight start-goal motion is tried first.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/cost_tree.hpp"
#include "replan/planners/nearest_index.hpp"
#include "replan/planners/query_checks.hpp"
#include "replan/planners/termination.hpp"
#include "replan/spaces/informed_sampler.hpp"

namespace replan {

struct RrtStarParams {
  double range = 0.3;                // longest edge added by one extension
  double rewire_factor = 1.001;      // f in k = ceil(f * k_rrt * ln n)
  double goal_bias = 0.05;           // probability that a sample is the goal
  bool informed = false;             // informed sampling once a solution exists
  std::uint64_t max_iterations = 0;  // 0 = only the deadline
};

// k_rrt = 2^(d+1) e (1 + 1/d): the RRT* k-nearest constant.
constexpr double rrt_star_k_constant(int d) {
  return static_cast<double>(1 << (d + 1)) * std::numbers::e * (1.0 + 1.0 / d);
}

template <int D, MotionValidator<D> Checker, template <int> class Index = NeighbourhoodIndex>
class RrtStar {
 public:
  explicit RrtStar(RrtStarParams params = {}) : params_(params) {
    tree_.reserve(4096);
    index_.reserve(4096);
  }
  const RrtStarParams& params() const { return params_; }

  PlanResult<D> solve(const Problem<D>& problem, const Checker& checker, const Deadline& deadline, Rng& rng) {
    const Stopwatch clock;
    const Termination termination = Termination::for_problem(problem, deadline, params_.max_iterations);
    PlanResult<D> result;
    if (answered_without_search(problem, checker, result, clock)) return result;
    tree_.clear();
    index_.clear();
    index_.insert(problem.start, tree_.add_root(problem.start));
    const InformedSampler<D> sampler(problem.space, problem.start, problem.goal);
    std::uint32_t goal_vertex = CostTree<D>::none;
    double best = std::numeric_limits<double>::infinity();
    const double k_constant = params_.rewire_factor * rrt_star_k_constant(D);

    for (;;) {
      if (termination.expired()) break;
      if (termination.capped(result.iterations)) {
        if (goal_vertex == CostTree<D>::none) result.status = PlanStatus::iteration_cap;
        break;
      }
      ++result.iterations;
      const bool to_goal = rng.uniform01() < params_.goal_bias;
      const double bound = params_.informed ? best : std::numeric_limits<double>::infinity();
      const Vec<D> sample = to_goal ? problem.goal : sampler.sample(rng, bound);

      const std::uint32_t near = index_.nearest(sample);
      const Vec<D>& from = tree_.state(near);
      const double d = distance(from, sample);
      if (d == 0.0) continue;  // the sample is a vertex already (the goal, sampled again)
      const Vec<D> x = d <= params_.range ? sample : lerp(from, sample, params_.range / d);
      if (params_.informed && !sampler.can_improve(x, best)) continue;
      if (!checker.motion_valid(from, x)) continue;

      // Choose parent: candidates in order of the cost they would give x; the first with a
      // valid motion wins (the nearest vertex is known to be valid).
      const auto n = static_cast<double>(tree_.size() + 1);
      const auto k = static_cast<std::size_t>(std::ceil(k_constant * std::log(n)));
      index_.k_nearest(x, k, neighbours_);
      candidates_.clear();
      for (const auto& nb : neighbours_)
        candidates_.push_back({tree_.cost(nb.id) + std::sqrt(nb.squared_distance), nb.id});
      std::sort(candidates_.begin(), candidates_.end());
      // With a large rewire factor k is every vertex: both loops poll the deadline every 16
      // checks. Past it, x keeps the best parent found so far (the nearest vertex, whose motion
      // is valid, at worst) and rewiring stops: the tree stays valid.
      std::uint32_t parent = near;
      std::uint64_t checks = 0;
      for (const auto& c : candidates_) {
        if (c.id == near) break;
        if (termination.expired_every(++checks, 16)) break;
        if (checker.motion_valid(tree_.state(c.id), x)) {
          parent = c.id;
          break;
        }
      }
      const std::uint32_t v = tree_.add(x, parent);
      index_.insert(x, v);

      // Rewire: neighbours reached more cheaply through v take v as their parent.
      for (const auto& nb : neighbours_) {
        const std::uint32_t u = nb.id;
        if (u == parent) continue;
        const double via = tree_.cost(v) + std::sqrt(nb.squared_distance);
        if (via >= tree_.cost(u)) continue;
        if (termination.expired_every(++checks, 16)) break;
        if (checker.motion_valid(x, tree_.state(u))) tree_.rewire(u, v);
      }
      if (goal_vertex == CostTree<D>::none && x == problem.goal) goal_vertex = v;
      if (goal_vertex != CostTree<D>::none && tree_.cost(goal_vertex) < best) {
        best = tree_.cost(goal_vertex);
        tree_.path_to(goal_vertex, result.path);
        record_improvement(result, clock);
        if (termination.reached(best)) break;
      }
    }
    if (goal_vertex != CostTree<D>::none) {
      tree_.path_to(goal_vertex, result.path);  // rewiring after the last record may have helped
      result.cost = path_length(result.path);
      result.status = PlanStatus::solved;
    } else if (result.status != PlanStatus::iteration_cap) {
      result.status = PlanStatus::timeout;
    }
    return result;
  }

 private:
  struct Candidate {
    double cost;
    std::uint32_t id;
    bool operator<(const Candidate& o) const { return cost < o.cost; }
  };

  RrtStarParams params_;
  CostTree<D> tree_;
  Index<D> index_;
  std::vector<IndexNeighbour> neighbours_;
  std::vector<Candidate> candidates_;
};

}  // namespace replan
