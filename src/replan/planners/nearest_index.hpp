#pragma once
// Nearest-neighbour search as a policy of the planners: each planner takes its index as a
// template `template <int K> class Index` (K = the dimension it indexes), either
// - LinearIndex (linear_index.hpp): an exact scan over packed points, no structure to maintain;
// - KdTree (kd_tree.hpp): bucketed k-d tree, sublinear queries, a little work per insertion.
// Both answer the same queries (nearest, nearest_if, k_nearest, within, nearest_in_cone).
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "replan/planners/kd_tree.hpp"
#include "replan/planners/linear_index.hpp"

namespace replan {

template <class I, int K>
concept NearestIndex = requires(I& index, const I& c, const Vec<K>& p, std::uint32_t id,
                                std::vector<IndexNeighbour>& out) {
  index.clear();
  index.reserve(std::size_t{1});
  index.insert(p, id);
  { c.size() } -> std::convertible_to<std::size_t>;
  { c.nearest(p) } -> std::same_as<std::uint32_t>;
  c.k_nearest(p, std::size_t{1}, out);
  c.within(p, 1.0, out);
};

// Trees that only ask for the single nearest vertex (once per extension step) use the linear
// scan up to this dimension and the k-d tree above. Measured (bench/nearest_bench.cpp, one
// insertion and one query per vertex while a tree grows to n): the scan is cheaper below about
// 150 vertices in 2D and 300 in 7-D, the k-d tree above (in 2D 4x cheaper at 1000 vertices, 13x
// at 10000; in 7-D 1.3x at 1000, 3.4x at 10000).
// - 2D: the simulator's RRT-Connect queries build tens of vertices and a motion check costs
//   about as much as a scan, so the scan saves 7-10% of a whole query: linear.
// - 7-D (the arm): a motion check costs ~1.5 us, which hides the scan's gain on small trees,
//   while hard problems grow trees of thousands of vertices where the scan costs 1.3-3.4x the
//   k-d tree: k-d tree. Dimensions 3-6 were not measured and take the k-d tree, which is at
//   worst 1.5x slower on small trees and far faster on large ones.
inline constexpr int kLinearScanMaxDimension = 2;

// The index of trees that only ask for the nearest vertex (RRT-Connect, AORRTC's first phase).
template <int K>
using NearestOnlyIndex = std::conditional_t<(K <= kLinearScanMaxDimension), LinearIndex<K>, KdTree<K>>;

// The index of planners that ask for k nearest, radius and cone neighbours over graphs of many
// thousand vertices (RRT*, EIT*, RRT^X, AORRTC's cost-bounded phase): the k-d tree in every
// dimension, since those queries visit only a few buckets where a scan visits every vertex.
template <int K>
using NeighbourhoodIndex = KdTree<K>;

}  // namespace replan
