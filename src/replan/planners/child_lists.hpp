#pragma once
// Children of tree vertices as intrusive sibling lists over flat arrays: first_child[p] and
// next_sibling[v] (`none` ends a list). Moving a vertex to another parent costs a walk over
// its old siblings and allocates nothing. CostTree and RRT^X's shortest-path tree share this.
#include <cstdint>
#include <vector>

namespace replan {

// Makes v the first child of `parent`.
inline void link_child(std::vector<std::uint32_t>& first_child, std::vector<std::uint32_t>& next_sibling,
                       std::uint32_t v, std::uint32_t parent) {
  next_sibling[v] = first_child[parent];
  first_child[parent] = v;
}

// Removes v from the children of `parent` (v must be one of them).
inline void unlink_child(std::vector<std::uint32_t>& first_child, std::vector<std::uint32_t>& next_sibling,
                         std::uint32_t v, std::uint32_t parent, std::uint32_t none) {
  std::uint32_t* at = &first_child[parent];
  while (*at != v) at = &next_sibling[*at];
  *at = next_sibling[v];
  next_sibling[v] = none;
}

}  // namespace replan
