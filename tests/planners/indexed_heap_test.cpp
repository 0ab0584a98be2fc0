// The indexed binary heap (planners/indexed_heap.hpp): against a brute-force reference under
// random pushes, key changes, removals and pops; the heap order and the id positions agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "replan/core/random.hpp"
#include "replan/planners/indexed_heap.hpp"

namespace replan {
namespace {

TEST(IndexedHeap, PopsInKeyOrder) {
  IndexedHeap<double> heap;
  const double keys[] = {5, 3, 8, 1, 9, 2};
  for (std::uint32_t i = 0; i < 6; ++i) {
    heap.add_id();
    heap.push_or_update(i, keys[i]);
  }
  EXPECT_EQ(heap.size(), 6u);
  EXPECT_EQ(heap.top(), 3u);
  EXPECT_EQ(heap.top_key(), 1.0);
  std::vector<std::uint32_t> order;
  while (!heap.empty()) order.push_back(heap.pop());
  EXPECT_EQ(order, (std::vector<std::uint32_t>{3, 5, 1, 0, 2, 4}));
  for (std::uint32_t i = 0; i < 6; ++i) EXPECT_FALSE(heap.contains(i));
}

TEST(IndexedHeap, UpdateAndRemove) {
  IndexedHeap<double> heap;
  for (std::uint32_t i = 0; i < 4; ++i) {
    heap.add_id();
    heap.push_or_update(i, 10.0 + i);
  }
  heap.push_or_update(3, 1.0);  // queued: its key changes
  EXPECT_EQ(heap.top(), 3u);
  heap.update(3, 20.0);
  EXPECT_EQ(heap.top(), 0u);
  heap.remove(0);
  heap.remove(0);  // not queued: nothing
  EXPECT_FALSE(heap.contains(0));
  EXPECT_EQ(heap.size(), 3u);
  EXPECT_EQ(heap.pop(), 1u);
  EXPECT_EQ(heap.pop(), 2u);
  EXPECT_EQ(heap.pop(), 3u);
  heap.clear();
  EXPECT_EQ(heap.ids(), 0u);
}

// A lexicographic key with its own order, as RRT^X queues (min(g, lmc), g).
struct Pair {
  double a, b;
};
struct PairLess {
  bool operator()(const Pair& x, const Pair& y) const { return x.a < y.a || (x.a == y.a && x.b < y.b); }
};

TEST(IndexedHeap, MatchesABruteForceReference) {
  IndexedHeap<Pair, PairLess> heap;
  std::map<std::uint32_t, Pair> ref;  // queued ids and keys
  constexpr std::uint32_t kIds = 200;
  for (std::uint32_t i = 0; i < kIds; ++i) heap.add_id();
  Rng rng(7);
  const auto random_key = [&] {  // few distinct values: ties in both components
    return Pair{std::floor(rng.uniform(0, 10)), std::floor(rng.uniform(0, 4))};
  };
  const auto least = [&] {
    return std::min_element(ref.begin(), ref.end(),
                            [](const auto& x, const auto& y) { return PairLess{}(x.second, y.second); })
        ->second;
  };
  for (int step = 0; step < 20000; ++step) {
    const auto id = static_cast<std::uint32_t>(rng.uniform(0, kIds));
    const double op = rng.uniform01();
    if (op < 0.5) {
      const Pair k = random_key();
      heap.push_or_update(id, k);
      ref[id] = k;
    } else if (op < 0.7) {
      heap.remove(id);
      ref.erase(id);
    } else if (!ref.empty()) {
      const Pair want = least();
      const Pair got = heap.top_key();
      ASSERT_FALSE(PairLess{}(got, want) || PairLess{}(want, got)) << "step " << step;
      const std::uint32_t popped = heap.pop();
      ASSERT_TRUE(ref.count(popped));
      ASSERT_FALSE(PairLess{}(ref[popped], want) || PairLess{}(want, ref[popped]));
      ref.erase(popped);
    }
    ASSERT_EQ(heap.size(), ref.size());
    for (std::uint32_t i = 0; i < kIds; i += 17) ASSERT_EQ(heap.contains(i), ref.count(i) == 1);
  }
}

}  // namespace
}  // namespace replan
