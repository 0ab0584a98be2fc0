#pragma once
// A dynamic k-d tree over points of R^K, for the planners' neighbour queries: nearest (with an
// optional predicate), k nearest, all within a radius, and AORRTC's (state, cost) cone query.
// Points live in leaf buckets of up to kBucket points stored contiguously; a full bucket
// splits at the median of its widest axis. Queries descend to the query's bucket, scan it,
// then visit the other buckets whose cells may hold closer points, nearest first, on an
// explicit stack kept in the tree: neither insertion nor search allocates once the arrays have
// grown, and clear() keeps the capacity for the next query.
//
// Each point carries a caller id (the planner's vertex index), so the tree can index a subset
// of the planner's states and be rebuilt after pruning.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/geometry/vec.hpp"

namespace replan {

// A point found by a neighbour query: its squared distance to the query and its caller id.
struct IndexNeighbour {
  double squared_distance;
  std::uint32_t id;
  bool operator<(const IndexNeighbour& o) const { return squared_distance < o.squared_distance; }
};

template <int K>
class KdTree {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr int kBucket = 16;

  using Neighbour = IndexNeighbour;

  void clear() {
    nodes_.clear();
    buckets_.clear();
    size_ = 0;
  }
  void reserve(std::size_t n) {
    buckets_.reserve(n / (kBucket / 2) + 1);
    nodes_.reserve(2 * (n / (kBucket / 2)) + 1);
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  void insert(const Vec<K>& p, std::uint32_t id) {
    ++size_;
    if (nodes_.empty()) {
      nodes_.push_back(leaf_node(new_bucket()));
    }
    std::uint32_t at = 0;
    while (nodes_[at].axis >= 0) {
      nodes_[at].min_last = std::min(nodes_[at].min_last, p[K - 1]);
      at = p[nodes_[at].axis] < nodes_[at].split ? nodes_[at].left : nodes_[at].right;
    }
    nodes_[at].min_last = std::min(nodes_[at].min_last, p[K - 1]);
    Bucket& b = buckets_[nodes_[at].bucket];
    if (b.count < kBucket) {
      b.point[b.count] = p;
      b.id[b.count] = id;
      ++b.count;
      return;
    }
    split(at, p, id);
  }

  // The id of the nearest point for which accept(id, point) holds, or `none`.
  template <class Accept>
  std::uint32_t nearest_if(const Vec<K>& q, Accept&& accept) const {
    std::uint32_t best = none;
    double best_d = std::numeric_limits<double>::infinity();
    search(q, best_d, [&](const Bucket& b) {
      for (int i = 0; i < b.count; ++i) {
        const double d = squared_distance(b.point[i], q);
        if (d < best_d && accept(b.id[i], b.point[i])) {
          best_d = d;
          best = b.id[i];
        }
      }
    });
    return best;
  }
  std::uint32_t nearest(const Vec<K>& q) const {
    return nearest_if(q, [](std::uint32_t, const Vec<K>&) { return true; });
  }

  // The k nearest points, closest first, written to `out` (cleared first).
  void k_nearest(const Vec<K>& q, std::size_t k, std::vector<Neighbour>& out) const {
    out.clear();
    if (k == 0) return;
    double bound = std::numeric_limits<double>::infinity();
    // `out` stays sorted: a candidate is inserted from the back (cheaper than a heap for
    // the k of a few dozen the planners ask for).
    auto scan = [&](const Bucket& b) {
      for (int i = 0; i < b.count; ++i) {
        const double d = squared_distance(b.point[i], q);
        if (d >= bound) continue;
        if (out.size() < k)
          out.push_back({d, b.id[i]});
        else
          out.back() = {d, b.id[i]};
        for (std::size_t j = out.size() - 1; j > 0 && out[j].squared_distance < out[j - 1].squared_distance;
             --j)
          std::swap(out[j], out[j - 1]);
        if (out.size() == k) bound = out.back().squared_distance;
      }
    };
    // When k is a large part of the tree the walk visits most buckets anyway: scan them all
    // (RRT*'s k ~ 32.6 ln n is such a case up to n ~ 1000). For large k the insertion above
    // would cost O(n k) (4 ms for n = k = 4000, at RRT*'s rewire_factor 1000): every point is
    // taken and stably sorted instead, O(n log n), which keeps the same points in the same
    // order (ties in scan order).
    if (size_ <= 4 * k && k > kSortAllAbove) {
      for (const Bucket& b : buckets_)
        for (int i = 0; i < b.count; ++i) out.push_back({squared_distance(b.point[i], q), b.id[i]});
      keep_nearest(out, k);
    } else if (size_ <= 4 * k) {
      for (const Bucket& b : buckets_) scan(b);
    } else {
      search(q, bound, scan);
    }
  }

  // Beyond this k, a k-nearest query that reads every point sorts them (see k_nearest).
  static constexpr std::size_t kSortAllAbove = 32;
  // `all` (in scan order) becomes its k nearest, closest first, ties in scan order: what the
  // insertion in k_nearest keeps.
  static void keep_nearest(std::vector<Neighbour>& all, std::size_t k) {
    std::stable_sort(all.begin(), all.end());
    if (all.size() > k) all.resize(k);
  }

  // Every point within distance r (closed), in no particular order, written to `out`.
  void within(const Vec<K>& q, double r, std::vector<Neighbour>& out) const {
    out.clear();
    const double r2 = r * r;
    const double bound = std::nextafter(r2, std::numeric_limits<double>::infinity());
    search(q, bound, [&](const Bucket& b) {
      for (int i = 0; i < b.count; ++i) {
        const double d = squared_distance(b.point[i], q);
        if (d <= r2) out.push_back({d, b.id[i]});
      }
    });
  }

  // The nearest point p to q among those in the cone p[K-1] + |p - q|' <= q[K-1], where |.|'
  // is the distance over the first K-1 coordinates. With points (state, cost-to-come) this is
  // "the nearest vertex that can reach state q within cost q[K-1]" (AORRTC). Subtrees whose
  // least last coordinate plus their distance to q already exceeds q[K-1] are skipped, so the
  // cost bound prunes the search as much as the distance does.
  std::uint32_t nearest_in_cone(const Vec<K>& q) const {
    std::uint32_t best = none;
    double best_d = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    const double c = q[K - 1];
    cone_stack_.clear();
    cone_stack_.push_back({0.0, 0.0, 0});
    while (!cone_stack_.empty()) {
      const ConeEntry e = cone_stack_.back();
      cone_stack_.pop_back();
      const Node& n = nodes_[e.node];
      if (e.lower >= best_d || n.min_last + std::sqrt(e.lower_space) > c) continue;
      if (n.axis < 0) {
        const Bucket& b = buckets_[n.bucket];
        for (int i = 0; i < b.count; ++i) {
          const Vec<K>& p = b.point[i];
          double space = 0.0;
          for (int a = 0; a < K - 1; ++a) space += (p[a] - q[a]) * (p[a] - q[a]);
          const double d = space + (p[K - 1] - c) * (p[K - 1] - c);
          if (d < best_d && p[K - 1] + std::sqrt(space) <= c) {
            best_d = d;
            best = b.id[i];
          }
        }
        continue;
      }
      const double diff = q[n.axis] - n.split;
      const std::uint32_t near = diff < 0.0 ? n.left : n.right;
      const std::uint32_t far = diff < 0.0 ? n.right : n.left;
      const double lower = std::max(e.lower, diff * diff);
      const double lower_space = n.axis == K - 1 ? e.lower_space : std::max(e.lower_space, diff * diff);
      if (lower < best_d) cone_stack_.push_back({lower, lower_space, far});
      cone_stack_.push_back({e.lower, e.lower_space, near});
    }
    return best;
  }

 private:
  struct Bucket {
    std::array<Vec<K>, kBucket> point;
    std::array<std::uint32_t, kBucket> id;
    int count = 0;
  };
  // An inner node splits at `split` on `axis` (points below go left, the others right, so
  // left points are <= split and right points >= split); a leaf (axis -1) owns a bucket.
  struct Node {
    int axis;
    double split;
    std::uint32_t left, right, bucket;
    double min_last;  // least last coordinate in the subtree (the cone query's cost bound)
  };
  struct Entry {
    double lower;  // squared lower bound on the distance from q to the subtree
    std::uint32_t node;
  };
  struct ConeEntry {
    double lower, lower_space;  // squared lower bounds: all coordinates, the first K-1
    std::uint32_t node;
  };

  static Node leaf_node(std::uint32_t bucket) {
    return {-1, 0.0, none, none, bucket, std::numeric_limits<double>::infinity()};
  }
  std::uint32_t new_bucket() {
    buckets_.emplace_back();
    return static_cast<std::uint32_t>(buckets_.size() - 1);
  }

  // Splits the full leaf `at` (plus the point p) at the median of its widest axis.
  void split(std::uint32_t at, const Vec<K>& p, std::uint32_t id) {
    const std::uint32_t old = nodes_[at].bucket;
    std::array<Vec<K>, kBucket + 1> pts;
    std::array<std::uint32_t, kBucket + 1> ids;
    for (int i = 0; i < kBucket; ++i) {
      pts[i] = buckets_[old].point[i];
      ids[i] = buckets_[old].id[i];
    }
    pts[kBucket] = p;
    ids[kBucket] = id;
    int axis = 0;
    double widest = -1.0;
    for (int a = 0; a < K; ++a) {
      double lo = pts[0][a], hi = pts[0][a];
      for (const auto& x : pts) {
        lo = std::min(lo, x[a]);
        hi = std::max(hi, x[a]);
      }
      if (hi - lo > widest) {
        widest = hi - lo;
        axis = a;
      }
    }
    std::array<int, kBucket + 1> order;
    for (int i = 0; i <= kBucket; ++i) order[i] = i;
    constexpr int half = (kBucket + 1) / 2;
    std::nth_element(order.begin(), order.begin() + half, order.end(),
                     [&](int a, int b) { return pts[a][axis] < pts[b][axis]; });
    const double median = pts[order[half]][axis];
    const std::uint32_t right_bucket = new_bucket();
    Bucket& l = buckets_[old];
    Bucket& r = buckets_[right_bucket];
    l.count = 0;
    r.count = 0;
    double min_l = std::numeric_limits<double>::infinity(), min_r = min_l;
    for (int j = 0; j <= kBucket; ++j) {
      const int i = order[j];
      // Below the median goes left; a point equal to it goes where the order put it, which
      // keeps left <= median <= right.
      const bool left = j < half;
      Bucket& to = left ? l : r;
      to.point[to.count] = pts[i];
      to.id[to.count] = ids[i];
      ++to.count;
      (left ? min_l : min_r) = std::min(left ? min_l : min_r, pts[i][K - 1]);
    }
    const auto left_node = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(leaf_node(old));
    nodes_.back().min_last = min_l;
    nodes_.push_back(leaf_node(right_bucket));
    nodes_.back().min_last = min_r;
    Node& n = nodes_[at];
    n.axis = axis;
    n.split = median;
    n.left = left_node;
    n.right = left_node + 1;
  }

  // Calls scan(bucket) for every bucket whose cell may hold a point closer than `bound`
  // (which scan may shrink), nearer cells first.
  template <class Scan>
  void search(const Vec<K>& q, const double& bound, Scan&& scan) const {
    if (nodes_.empty()) return;
    stack_.clear();
    stack_.push_back({0.0, 0});
    while (!stack_.empty()) {
      const Entry e = stack_.back();
      stack_.pop_back();
      if (e.lower >= bound) continue;
      const Node* n = &nodes_[e.node];
      double lower = e.lower;
      // Walk down toward q, leaving the far sides on the stack.
      while (n->axis >= 0) {
        const double diff = q[n->axis] - n->split;
        const std::uint32_t near = diff < 0.0 ? n->left : n->right;
        const std::uint32_t far = diff < 0.0 ? n->right : n->left;
        const double far_lower = std::max(lower, diff * diff);
        if (far_lower < bound) stack_.push_back({far_lower, far});
        n = &nodes_[near];
      }
      scan(buckets_[n->bucket]);
    }
  }

  std::vector<Node> nodes_;
  std::vector<Bucket> buckets_;
  std::size_t size_ = 0;
  mutable std::vector<Entry> stack_;
  mutable std::vector<ConeEntry> cone_stack_;
};

}  // namespace replan
