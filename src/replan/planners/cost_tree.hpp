#pragma once
// A tree whose vertices know their cost-to-come, for planners that rewire (RRT*, EIT*'s
// forward tree). Flat arrays; children kept as intrusive sibling lists so a rewire moves a
// subtree and updates its costs without allocation. clear() keeps the capacity.
#include <cstdint>
#include <limits>
#include <vector>

#include "replan/planners/child_lists.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

template <int D>
class CostTree {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  void clear() {
    states_.clear();
    cost_.clear();
    parent_.clear();
    first_child_.clear();
    next_sibling_.clear();
  }
  void reserve(std::size_t n) {
    states_.reserve(n);
    cost_.reserve(n);
    parent_.reserve(n);
    first_child_.reserve(n);
    next_sibling_.reserve(n);
  }
  std::size_t size() const { return states_.size(); }
  const Vec<D>& state(std::uint32_t v) const { return states_[v]; }
  double cost(std::uint32_t v) const { return cost_[v]; }
  std::uint32_t parent(std::uint32_t v) const { return parent_[v]; }

  std::uint32_t add_root(const Vec<D>& s) { return push(s, 0.0, none); }
  std::uint32_t add(const Vec<D>& s, std::uint32_t parent) {
    const std::uint32_t v = push(s, cost_[parent] + distance(states_[parent], s), parent);
    link(v, parent);
    return v;
  }

  // Makes `parent` the parent of v and shifts the costs of v's whole subtree to match.
  void rewire(std::uint32_t v, std::uint32_t parent) {
    unlink(v);
    link(v, parent);
    parent_[v] = parent;
    const double delta = cost_[parent] + distance(states_[parent], states_[v]) - cost_[v];
    stack_.clear();
    stack_.push_back(v);
    while (!stack_.empty()) {
      const std::uint32_t u = stack_.back();
      stack_.pop_back();
      cost_[u] += delta;
      for (std::uint32_t c = first_child_[u]; c != none; c = next_sibling_[c]) stack_.push_back(c);
    }
  }

  // Whether `ancestor` lies on the path from v to the root (v counts as its own ancestor).
  bool has_ancestor(std::uint32_t v, std::uint32_t ancestor) const {
    for (; v != none; v = parent_[v])
      if (v == ancestor) return true;
    return false;
  }

  // root ... v
  void path_to(std::uint32_t v, Path<D>& out) const {
    out.clear();
    for (; v != none; v = parent_[v]) out.push_back(states_[v]);
    for (std::size_t i = 0, j = out.size() - 1; i < j; ++i, --j) std::swap(out[i], out[j]);
  }

 private:
  std::uint32_t push(const Vec<D>& s, double c, std::uint32_t parent) {
    states_.push_back(s);
    cost_.push_back(c);
    parent_.push_back(parent);
    first_child_.push_back(none);
    next_sibling_.push_back(none);
    return static_cast<std::uint32_t>(states_.size() - 1);
  }
  void link(std::uint32_t v, std::uint32_t parent) { link_child(first_child_, next_sibling_, v, parent); }
  void unlink(std::uint32_t v) {
    if (parent_[v] != none) unlink_child(first_child_, next_sibling_, v, parent_[v], none);
  }

  std::vector<Vec<D>> states_;
  std::vector<double> cost_;
  std::vector<std::uint32_t> parent_, first_child_, next_sibling_;
  std::vector<std::uint32_t> stack_;
};

}  // namespace replan
