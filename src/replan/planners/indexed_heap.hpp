#pragma once
// A binary min-heap of ids with their keys that knows where each id sits, so an id's key can be
// changed or the id removed in O(log n) (RRT^X's inconsistency queue). Ids are 0, 1, ... in the
// order add_id() makes room for them; positions live in one array, entries in another, and
// neither allocates once grown (clear() keeps the capacity).
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace replan {

template <class Key, class Less = std::less<Key>>
class IndexedHeap {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  // Forgets every id and entry.
  void clear() {
    heap_.clear();
    pos_.clear();
  }
  // Room for the next id (not queued).
  void add_id() { pos_.push_back(none); }
  std::size_t ids() const { return pos_.size(); }

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(std::uint32_t id) const { return pos_[id] != none; }
  std::uint32_t top() const { return heap_.front().id; }
  const Key& top_key() const { return heap_.front().key; }

  // Queues id with `key`, or changes its key if it is queued.
  void push_or_update(std::uint32_t id, const Key& key) {
    if (pos_[id] != none) return update(id, key);
    pos_[id] = static_cast<std::uint32_t>(heap_.size());
    heap_.push_back({key, id});
    sift_up(heap_.size() - 1);
  }
  // Changes the key of a queued id.
  void update(std::uint32_t id, const Key& key) {
    const std::size_t i = pos_[id];
    heap_[i].key = key;
    sift_up(i);
    sift_down(pos_[id]);
  }
  // Takes id out of the queue (nothing if it is not queued).
  void remove(std::uint32_t id) {
    const std::size_t i = pos_[id];
    if (i == none) return;
    const std::size_t last = heap_.size() - 1;
    if (i != last) swap_entries(i, last);
    heap_.pop_back();
    pos_[id] = none;
    if (i != last) {  // the entry moved into slot i may belong higher or lower
      const std::uint32_t moved = heap_[i].id;
      sift_up(i);
      sift_down(pos_[moved]);
    }
  }
  // Removes and returns the id with the least key.
  std::uint32_t pop() {
    const std::uint32_t id = heap_.front().id;
    remove(id);
    return id;
  }

 private:
  struct Entry {
    Key key;
    std::uint32_t id;
  };
  bool less(std::size_t i, std::size_t j) const { return Less{}(heap_[i].key, heap_[j].key); }
  void swap_entries(std::size_t i, std::size_t j) {
    std::swap(heap_[i], heap_[j]);
    pos_[heap_[i].id] = static_cast<std::uint32_t>(i);
    pos_[heap_[j].id] = static_cast<std::uint32_t>(j);
  }
  void sift_up(std::size_t i) {
    while (i > 0 && less(i, (i - 1) / 2)) {
      swap_entries(i, (i - 1) / 2);
      i = (i - 1) / 2;
    }
  }
  void sift_down(std::size_t i) {
    for (;;) {
      std::size_t m = i;
      const std::size_t l = 2 * i + 1, r = l + 1;
      if (l < heap_.size() && less(l, m)) m = l;
      if (r < heap_.size() && less(r, m)) m = r;
      if (m == i) return;
      swap_entries(i, m);
      i = m;
    }
  }

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> pos_;  // per id: its slot in heap_, or none
};

}  // namespace replan
