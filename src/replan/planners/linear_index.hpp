#pragma once
// An exact nearest-neighbour index by linear scan over packed points, with the query interface
// of KdTree (nearest, nearest_if, k_nearest, within, nearest_in_cone), so planners take either
// as their index policy (planners/nearest_index.hpp). Insertion is an append; a scan reads the
// points in insertion order and keeps the first of equally near points.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/geometry/vec.hpp"
#include "replan/planners/kd_tree.hpp"

namespace replan {

template <int K>
class LinearIndex {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  using Neighbour = IndexNeighbour;

  void clear() {
    points_.clear();
    ids_.clear();
  }
  void reserve(std::size_t n) {
    points_.reserve(n);
    ids_.reserve(n);
  }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }

  void insert(const Vec<K>& p, std::uint32_t id) {
    points_.push_back(p);
    ids_.push_back(id);
  }

  template <class Accept>
  std::uint32_t nearest_if(const Vec<K>& q, Accept&& accept) const {
    std::uint32_t best = none;
    double best_d = std::numeric_limits<double>::infinity();
    const std::size_t n = points_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = squared_distance(points_[i], q);
      if (d < best_d && accept(ids_[i], points_[i])) {
        best_d = d;
        best = ids_[i];
      }
    }
    return best;
  }
  std::uint32_t nearest(const Vec<K>& q) const {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    const std::size_t n = points_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = squared_distance(points_[i], q);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return n == 0 ? none : ids_[best];
  }

  // The k nearest points, closest first, written to `out` (cleared first).
  void k_nearest(const Vec<K>& q, std::size_t k, std::vector<Neighbour>& out) const {
    out.clear();
    if (k == 0) return;
    if (k > KdTree<K>::kSortAllAbove) {  // O(n log n), not O(n k): as KdTree::k_nearest
      for (std::size_t i = 0; i < points_.size(); ++i)
        out.push_back({squared_distance(points_[i], q), ids_[i]});
      KdTree<K>::keep_nearest(out, k);
      return;
    }
    double bound = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d = squared_distance(points_[i], q);
      if (d >= bound) continue;
      if (out.size() < k)
        out.push_back({d, ids_[i]});
      else
        out.back() = {d, ids_[i]};
      for (std::size_t j = out.size() - 1; j > 0 && out[j].squared_distance < out[j - 1].squared_distance;
           --j)
        std::swap(out[j], out[j - 1]);
      if (out.size() == k) bound = out.back().squared_distance;
    }
  }

  // Every point within distance r (closed), in insertion order, written to `out`.
  void within(const Vec<K>& q, double r, std::vector<Neighbour>& out) const {
    out.clear();
    const double r2 = r * r;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d = squared_distance(points_[i], q);
      if (d <= r2) out.push_back({d, ids_[i]});
    }
  }

  // As KdTree::nearest_in_cone: the nearest p with p[K-1] + |p - q|' <= q[K-1].
  std::uint32_t nearest_in_cone(const Vec<K>& q) const {
    std::uint32_t best = none;
    double best_d = std::numeric_limits<double>::infinity();
    const double c = q[K - 1];
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const Vec<K>& p = points_[i];
      double space = 0.0;
      for (int a = 0; a < K - 1; ++a) space += (p[a] - q[a]) * (p[a] - q[a]);
      const double d = space + (p[K - 1] - c) * (p[K - 1] - c);
      if (d < best_d && p[K - 1] + std::sqrt(space) <= c) {
        best_d = d;
        best = ids_[i];
      }
    }
    return best;
  }

 private:
  std::vector<Vec<K>> points_;
  std::vector<std::uint32_t> ids_;
};

}  // namespace replan
