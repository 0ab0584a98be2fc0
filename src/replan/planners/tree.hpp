#pragma once
// A search tree stored contiguously: states and parent indices in flat arrays, reserved once
// and reused across queries (clear() keeps the capacity), so growing it allocates nothing in
// steady state. Nearest-neighbour search is an exact linear scan over the packed states,
// which beats a tree structure at the sizes a millisecond budget reaches in 2D.
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/planners/problem.hpp"

namespace replan {

template <int D>
class Tree {
 public:
  static constexpr std::uint32_t no_parent = std::numeric_limits<std::uint32_t>::max();

  void reserve(std::size_t n) {
    states_.reserve(n);
    parents_.reserve(n);
  }
  void clear() {
    states_.clear();
    parents_.clear();
  }
  std::uint32_t add(const Vec<D>& s, std::uint32_t parent) {
    states_.push_back(s);
    parents_.push_back(parent);
    return static_cast<std::uint32_t>(states_.size() - 1);
  }
  std::size_t size() const { return states_.size(); }
  const Vec<D>& state(std::uint32_t i) const { return states_[i]; }
  std::uint32_t parent(std::uint32_t i) const { return parents_[i]; }

  std::uint32_t nearest(const Vec<D>& q) const {
    std::uint32_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    const std::size_t n = states_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = squared_distance(states_[i], q);
      if (d < best_d) {
        best_d = d;
        best = static_cast<std::uint32_t>(i);
      }
    }
    return best;
  }

  // Appends the states from vertex i up to the root (i first).
  void append_path_to_root(std::uint32_t i, Path<D>& out) const {
    for (; i != no_parent; i = parents_[i]) out.push_back(states_[i]);
  }

 private:
  std::vector<Vec<D>> states_;
  std::vector<std::uint32_t> parents_;
};

}  // namespace replan
