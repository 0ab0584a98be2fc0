#pragma once
// A set of undirected edges between vertex indices, as a flat open-addressing hash table:
// planners remember which edges they have proven valid or invalid without allocating per
// edge. clear() keeps the capacity.
#include <cstdint>
#include <utility>
#include <vector>

namespace replan {

class EdgeSet {
 public:
  EdgeSet() { slots_.assign(1024, kEmpty); }
  void clear() {
    if (count_ != 0) slots_.assign(slots_.size(), kEmpty);
    count_ = 0;
  }
  bool contains(std::uint32_t a, std::uint32_t b) const {
    const std::uint64_t key = make_key(a, b);
    for (std::size_t i = slot(key);; i = (i + 1) & mask()) {
      if (slots_[i] == key) return true;
      if (slots_[i] == kEmpty) return false;
    }
  }
  void insert(std::uint32_t a, std::uint32_t b) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    if (place(make_key(a, b))) ++count_;
  }
  std::size_t size() const { return count_; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static std::uint64_t make_key(std::uint32_t a, std::uint32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t{a} << 32) | b;
  }
  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> 20) & mask();
  }
  bool place(std::uint64_t key) {
    for (std::size_t i = slot(key);; i = (i + 1) & mask()) {
      if (slots_[i] == key) return false;
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        return true;
      }
    }
  }
  void grow() {
    std::vector<std::uint64_t> old(slots_.size() * 2, kEmpty);
    std::swap(old, slots_);
    for (std::uint64_t k : old)
      if (k != kEmpty) place(k);
  }

  std::vector<std::uint64_t> slots_;
  std::size_t count_ = 0;
};

}  // namespace replan
