#pragma once
// AORRTC (Wilson et al., RA-L 2025): RRT-Connect made almost-surely asymptotically optimal.
//  1. RRT-Connect finds a first path; it is simplified and its cost is the bound c_best.
//  2. Repeatedly, from empty trees, a cost-bounded bidirectional search runs in the space
//     augmented with cost-to-come: a sample x from the informed set of c_best gets a cost c
//     drawn uniformly from [|x - root|, c_best - |x - other root|]; the tree extends from
//     its nearest vertex in (state, cost) space among those that can reach x within c
//     (cost + |dx| <= c), then "cost resampling" retries cheaper parents (a randomized
//     choose-parent, up to `cost_resamples` times, stopping at the first failure); the other
//     tree connects greedily under the same bound. Only connections that beat c_best are
//     accepted; each is simplified and tightens c_best, and the search restarts.
//  3. It stops at the deadline, or when c_best is the straight-line cost.
// Nearest neighbours in (state, cost) space use a (D+1)-d index (by default the k-d tree) with
// the cost bound as a predicate, so the search is sublinear (VAMP's linear scan takes 85% of
// its time).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/planners/extend.hpp"
#include "replan/planners/nearest_index.hpp"
#include "replan/planners/query_checks.hpp"
#include "replan/planners/rrt_connect.hpp"
#include "replan/planners/termination.hpp"
#include "replan/spaces/informed_sampler.hpp"

namespace replan {

struct AorrtcParams {
  double range = 0.3;                    // longest edge added by one extension step
  double balance_ratio = 2.0;            // grow the smaller tree while sizes differ by more
  int cost_resamples = 1000;             // most cheaper-parent retries after each extension
  SimplifierParams simplifier{2, 0.25};  // applied to every accepted solution
  std::uint64_t max_iterations = 0;      // 0 = only the deadline (counts both phases' samples)
};

// Index: the (state, cost) index of the cost-bounded phase; the first phase is RrtConnect's
// default.
template <int D, MotionValidator<D> Checker, template <int> class Index = NeighbourhoodIndex>
class Aorrtc {
 public:
  explicit Aorrtc(AorrtcParams params = {})
      : params_(params),
        connect_(RrtConnectParams{.range = params.range,
                                  .balance_ratio = params.balance_ratio,
                                  .simplify = true,
                                  .simplifier = params.simplifier,
                                  .max_iterations = params.max_iterations}) {}
  const AorrtcParams& params() const { return params_; }

  PlanResult<D> solve(const Problem<D>& problem, const Checker& checker, const Deadline& deadline, Rng& rng) {
    const Stopwatch clock;
    PlanResult<D> result = connect_.solve(problem, checker, deadline, rng);
    if (!result.solved()) return result;
    // The first phase's samples count toward the same cap.
    const Termination termination = Termination::for_problem(problem, deadline, params_.max_iterations);
    const InformedSampler<D> sampler(problem.space, problem.start, problem.goal);
    const Vec<D>* roots[2] = {&problem.start, &problem.goal};

    while (!termination.reached(result.cost) && !termination.expired() &&
           !termination.capped(result.iterations)) {
      const double c_best = result.cost;
      trees_[0].reset(problem.start);
      trees_[1].reset(problem.goal);
      int grow = 0;
      bool improved = false;
      while (!improved && !termination.expired() && !termination.capped(result.iterations)) {
        ++result.iterations;
        Side& a = trees_[grow];
        Side& b = trees_[1 - grow];
        const Vec<D>& root_a = *roots[grow];
        const Vec<D>& root_b = *roots[1 - grow];
        const Vec<D> x = sampler.sample(rng, c_best);
        const std::uint32_t v = extend(a, root_a, root_b, x, c_best, checker, termination, rng);
        if (v != Side::none) {
          const std::uint32_t w =
              connect(b, root_b, a.states[v], c_best - a.costs[v], checker, termination, rng);
          if (w != Side::none) {
            if (grow == 0)
              join_trees<D>(a, v, b, w, candidate_);
            else
              join_trees<D>(b, w, a, v, candidate_);
            simplify_path(candidate_, checker, params_.simplifier, termination.deadline(), scratch_);
            if (path_length(candidate_) < c_best) {
              std::swap(result.path, candidate_);
              record_improvement(result, clock);
              improved = true;
            }
          }
        }
        grow = next_tree(trees_[0].states.size(), trees_[1].states.size(), params_.balance_ratio, grow);
      }
    }
    result.status = PlanStatus::solved;
    return result;
  }

 private:
  // One tree of the cost-bounded search: states with their cost-to-come from the root, and
  // a (D+1)-d index over (state, cost).
  struct Side {
    static constexpr std::uint32_t none = Index<D + 1>::none;
    std::vector<Vec<D>> states;
    std::vector<double> costs;
    std::vector<std::uint32_t> parents;
    Index<D + 1> index;

    void reset(const Vec<D>& root) {
      states.clear();
      costs.clear();
      parents.clear();
      index.clear();
      add(root, 0.0, none);
    }
    std::uint32_t add(const Vec<D>& x, double cost, std::uint32_t parent) {
      const auto v = static_cast<std::uint32_t>(states.size());
      states.push_back(x);
      costs.push_back(cost);
      parents.push_back(parent);
      index.insert(augment(x, cost), v);
      return v;
    }
    // Nearest vertex to (x, c) in (state, cost) space among those u with
    // cost(u) + |u - x| <= c.
    std::uint32_t nearest_within(const Vec<D>& x, double c) const {
      return index.nearest_in_cone(augment(x, c));
    }
    std::uint32_t parent(std::uint32_t v) const { return parents[v]; }
    void append_path_to_root(std::uint32_t v, Path<D>& out) const {
      for (; v != none; v = parents[v]) out.push_back(states[v]);
    }
    static Vec<D + 1> augment(const Vec<D>& x, double c) {
      Vec<D + 1> p;
      for (int i = 0; i < D; ++i) p[i] = x[i];
      p[D] = c;
      return p;
    }
  };

  // Extends `a` toward x under a sampled cost; returns the new vertex or none.
  std::uint32_t extend(Side& a, const Vec<D>& root_a, const Vec<D>& root_b, const Vec<D>& x, double c_best,
                       const Checker& checker, const Termination& termination, Rng& rng) {
    const double lo = distance(x, root_a);
    const double hi = c_best - distance(x, root_b);
    if (lo >= hi) return Side::none;
    const std::uint32_t near = a.nearest_within(x, rng.uniform(lo, hi));
    if (near == Side::none) return Side::none;
    const Vec<D>& from = a.states[near];
    const Steer<D> s = steer(from, x, params_.range);
    if (s.distance == 0.0) return Side::none;
    const Vec<D>& to = s.to;
    double cost = a.costs[near] + distance(from, to);
    if (cost + distance(to, root_b) >= c_best) return Side::none;
    if (!checker.motion_valid(from, to)) return Side::none;
    std::uint32_t parent = near;
    cost_resample(a, root_a, to, parent, cost, checker, termination, rng);
    return a.add(to, cost, parent);
  }

  // Randomized choose-parent: asks for a parent at a random lower cost until none is found or
  // the cheaper edge collides. Polls the deadline: with costly motion checks (the arm's) a
  // thousand retries would overrun a millisecond budget.
  void cost_resample(const Side& a, const Vec<D>& root_a, const Vec<D>& x, std::uint32_t& parent,
                     double& cost, const Checker& checker, const Termination& termination, Rng& rng) {
    const double lo = distance(x, root_a);
    for (int i = 0; i < params_.cost_resamples && cost > lo && !termination.expired(); ++i) {
      const double target = rng.uniform(lo, cost);
      const std::uint32_t u = a.nearest_within(x, target);
      if (u == Side::none || u == parent) break;
      const double via = a.costs[u] + distance(a.states[u], x);
      if (via >= cost || !checker.motion_valid(a.states[u], x)) break;
      parent = u;
      cost = via;
    }
  }

  // Greedily extends `b` toward q while the total cost stays below the bound; `budget` is
  // what b's side of a solution through q may cost. Returns the vertex at q or none.
  std::uint32_t connect(Side& b, const Vec<D>& root_b, const Vec<D>& q, double budget, const Checker& checker,
                        const Termination& termination, Rng& rng) {
    const double lo = distance(q, root_b);
    if (lo >= budget) return Side::none;
    std::uint32_t at = b.nearest_within(q, rng.uniform(lo, budget));
    if (at == Side::none) return Side::none;
    const auto step = [&] {
      const Vec<D> from = b.states[at];  // a copy: add() may move the states
      return extend_step(from, q, params_.range, checker,
                         [&](const Vec<D>& to) { at = b.add(to, b.costs[at] + distance(from, to), at); });
    };
    return connect_greedily(step, termination) ? at : Side::none;
  }

  AorrtcParams params_;
  RrtConnect<D, Checker> connect_;
  Side trees_[2];
  Path<D> candidate_, scratch_;
};

}  // namespace replan
