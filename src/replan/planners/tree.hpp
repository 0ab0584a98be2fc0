#pragma once
// A search tree stored contiguously: states and parent indices in flat arrays, reserved once
// and reused across queries (clear() keeps the capacity), so growing it allocates nothing in
// steady state. Nearest-neighbour search is the Index policy (nearest_index.hpp).
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/planners/nearest_index.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

template <int D, class Index = NearestOnlyIndex<D>>
class Tree {
  static_assert(NearestIndex<Index, D>);

 public:
  static constexpr std::uint32_t no_parent = std::numeric_limits<std::uint32_t>::max();

  void reserve(std::size_t n) {
    states_.reserve(n);
    parents_.reserve(n);
    index_.reserve(n);
  }
  void clear() {
    states_.clear();
    parents_.clear();
    index_.clear();
  }
  std::uint32_t add(const Vec<D>& s, std::uint32_t parent) {
    const auto v = static_cast<std::uint32_t>(states_.size());
    states_.push_back(s);
    parents_.push_back(parent);
    index_.insert(s, v);
    return v;
  }
  std::size_t size() const { return states_.size(); }
  const Vec<D>& state(std::uint32_t i) const { return states_[i]; }
  std::uint32_t parent(std::uint32_t i) const { return parents_[i]; }

  // The nearest vertex to q (the tree is never empty when asked).
  std::uint32_t nearest(const Vec<D>& q) const { return index_.nearest(q); }

  // Appends the states from vertex i up to the root (i first).
  void append_path_to_root(std::uint32_t i, Path<D>& out) const {
    for (; i != no_parent; i = parents_[i]) out.push_back(states_[i]);
  }

 private:
  std::vector<Vec<D>> states_;
  std::vector<std::uint32_t> parents_;
  Index index_;
};

}  // namespace replan
