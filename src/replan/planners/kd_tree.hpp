#pragma once
// A dynamic k-d tree over points of R^K, for the planners' neighbour queries: nearest (with an
// optional predicate), k nearest, and all within a radius. One node per point, stored in flat
// arrays; points are inserted one at a time (no rebalancing: planners insert states in random
// order, which keeps the expected depth logarithmic). Queries walk an explicit stack kept in
// the tree, so neither insertion nor search allocates once the arrays have grown; clear()
// keeps the capacity for the next query.
//
// Each point carries a caller id (the planner's vertex index), so the tree can index a subset
// of the planner's states and be rebuilt after pruning.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "replan/geometry/vec.hpp"

namespace replan {

template <int K>
class KdTree {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  struct Neighbour {
    double squared_distance;
    std::uint32_t id;
    bool operator<(const Neighbour& o) const { return squared_distance < o.squared_distance; }
  };

  void clear() {
    subtree_min_last_.clear();
    points_.clear();
    ids_.clear();
    left_.clear();
    right_.clear();
  }
  void reserve(std::size_t n) {
    points_.reserve(n);
    subtree_min_last_.reserve(n);
    ids_.reserve(n);
    left_.reserve(n);
    right_.reserve(n);
  }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }

  void insert(const Vec<K>& p, std::uint32_t id) {
    const auto node = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    subtree_min_last_.push_back(p[K - 1]);
    ids_.push_back(id);
    left_.push_back(none);
    right_.push_back(none);
    if (node == 0) return;
    std::uint32_t at = 0;
    for (int depth = 0;; ++depth) {
      subtree_min_last_[at] = std::min(subtree_min_last_[at], p[K - 1]);
      const int axis = depth % K;
      std::uint32_t& child = p[axis] < points_[at][axis] ? left_[at] : right_[at];
      if (child == none) {
        child = node;
        return;
      }
      at = child;
    }
  }

  // The id of the nearest point for which accept(id, point) holds, or `none`.
  template <class Accept>
  std::uint32_t nearest_if(const Vec<K>& q, Accept&& accept) const {
    std::uint32_t best = none;
    double best_d = std::numeric_limits<double>::infinity();
    search(q, best_d, [&](std::uint32_t node, double d) {
      if (d < best_d && accept(ids_[node], points_[node])) {
        best_d = d;
        best = ids_[node];
      }
    });
    return best;
  }
  std::uint32_t nearest(const Vec<K>& q) const {
    return nearest_if(q, [](std::uint32_t, const Vec<K>&) { return true; });
  }

  // The nearest point p to q among those in the cone p[K-1] + |p - q|' <= q[K-1], where |.|'
  // is the distance over the first K-1 coordinates. With points (state, cost-to-come) this is
  // "the nearest vertex that can reach state q within cost q[K-1]" (AORRTC). Subtrees whose
  // least last coordinate plus their distance to q already exceeds q[K-1] are skipped, so the
  // cost bound prunes the search as much as the distance does.
  std::uint32_t nearest_in_cone(const Vec<K>& q) const {
    if (points_.empty()) return none;
    std::uint32_t best = none;
    double best_d = std::numeric_limits<double>::infinity();
    const double c = q[K - 1];
    cone_stack_.clear();
    cone_stack_.push_back({0.0, 0.0, 0, 0});
    while (!cone_stack_.empty()) {
      const ConeEntry e = cone_stack_.back();
      cone_stack_.pop_back();
      if (e.lower >= best_d || subtree_min_last_[e.node] + std::sqrt(e.lower_space) > c) continue;
      const Vec<K>& p = points_[e.node];
      const double d = squared_distance(p, q);
      if (d < best_d) {
        double space = 0.0;
        for (int i = 0; i < K - 1; ++i) space += (p[i] - q[i]) * (p[i] - q[i]);
        if (p[K - 1] + std::sqrt(space) <= c) {
          best_d = d;
          best = ids_[e.node];
        }
      }
      const int axis = e.depth % K;
      const double diff = q[axis] - p[axis];
      const std::uint32_t near = diff < 0.0 ? left_[e.node] : right_[e.node];
      const std::uint32_t far = diff < 0.0 ? right_[e.node] : left_[e.node];
      if (far != none) {
        const double lower = std::max(e.lower, diff * diff);
        const double lower_space = axis == K - 1 ? e.lower_space : std::max(e.lower_space, diff * diff);
        if (lower < best_d) cone_stack_.push_back({lower, lower_space, far, e.depth + 1});
      }
      if (near != none) cone_stack_.push_back({e.lower, e.lower_space, near, e.depth + 1});
    }
    return best;
  }

  // The k nearest points, closest first, written to `out` (cleared first).
  void k_nearest(const Vec<K>& q, std::size_t k, std::vector<Neighbour>& out) const {
    out.clear();
    if (k == 0) return;
    double bound = std::numeric_limits<double>::infinity();
    // When k is a large part of the tree the walk visits most nodes anyway: a scan of the
    // contiguous points is cheaper (RRT*'s k ~ 32.6 ln n is such a case up to n ~ 1000).
    const auto visit_all = [&](auto&& visit) {
      for (std::uint32_t i = 0; i < points_.size(); ++i) {
        const double d = squared_distance(points_[i], q);
        if (d < bound) visit(i, d);
      }
    };
    auto visit = [&](std::uint32_t node, double d) {
      if (out.size() < k) {
        out.push_back({d, ids_[node]});
        std::push_heap(out.begin(), out.end());
        if (out.size() == k) bound = out.front().squared_distance;
      } else if (d < out.front().squared_distance) {
        std::pop_heap(out.begin(), out.end());
        out.back() = {d, ids_[node]};
        std::push_heap(out.begin(), out.end());
        bound = out.front().squared_distance;
      }
    };
    if (points_.size() <= 4 * k) visit_all(visit);
    else search(q, bound, visit);
    std::sort_heap(out.begin(), out.end());
  }

  // Every point within distance r (closed), in no particular order, written to `out`.
  void within(const Vec<K>& q, double r, std::vector<Neighbour>& out) const {
    out.clear();
    double bound = std::nextafter(r * r, std::numeric_limits<double>::infinity());
    search(q, bound, [&](std::uint32_t node, double d) {
      if (d <= r * r) out.push_back({d, ids_[node]});
    });
  }

 private:
  // Visits every node whose cell may hold a point closer than `bound` (which the visitor may
  // shrink), nearer subtrees first. A node's key is a lower bound on the squared distance
  // from q to its subtree, from the splitting planes crossed on the way down.
  template <class Visit>
  void search(const Vec<K>& q, const double& bound, Visit&& visit) const {
    if (points_.empty()) return;
    stack_.clear();
    stack_.push_back({0.0, 0, 0});
    while (!stack_.empty()) {
      const Entry e = stack_.back();
      stack_.pop_back();
      if (e.lower >= bound) continue;
      const Vec<K>& p = points_[e.node];
      visit(e.node, squared_distance(p, q));
      const int axis = e.depth % K;
      const double diff = q[axis] - p[axis];
      const std::uint32_t near = diff < 0.0 ? left_[e.node] : right_[e.node];
      const std::uint32_t far = diff < 0.0 ? right_[e.node] : left_[e.node];
      const double far_lower = std::max(e.lower, diff * diff);
      if (far != none && far_lower < bound) stack_.push_back({far_lower, far, e.depth + 1});
      if (near != none) stack_.push_back({e.lower, near, e.depth + 1});
    }
  }

  struct Entry {
    double lower;
    std::uint32_t node;
    int depth;
  };

  struct ConeEntry {
    double lower, lower_space;  // squared lower bounds: all coordinates, the first K-1
    std::uint32_t node;
    int depth;
  };

  std::vector<Vec<K>> points_;
  std::vector<double> subtree_min_last_;  // least last coordinate in each node's subtree
  std::vector<std::uint32_t> ids_, left_, right_;
  mutable std::vector<Entry> stack_;
  mutable std::vector<ConeEntry> cone_stack_;
};

}  // namespace replan
