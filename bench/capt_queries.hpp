#pragma once
// The CAPT query benchmark loop, shared by the arm and the large-cloud benchmarks: random
// spheres in a box around the cloud (its bounding box grown by 10 cm), drawn once, then one
// query per iteration, cycling through them.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "replan/collision/capt.hpp"
#include "replan/core/random.hpp"
#include "replan/geometry/rigid_transform.hpp"

namespace replan::bench {

// `count` (a power of two) spheres (x, y, z, r) in [lo - 0.1, hi + 0.1], r in [r_min, r_max].
inline std::vector<std::array<float, 4>> spheres_around(const Vec3& lo, const Vec3& hi, double r_min,
                                                        double r_max, std::size_t count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::array<float, 4>> q(count);
  for (auto& s : q)
    s = {static_cast<float>(rng.uniform(lo[0] - 0.1, hi[0] + 0.1)),
         static_cast<float>(rng.uniform(lo[1] - 0.1, hi[1] + 0.1)),
         static_cast<float>(rng.uniform(lo[2] - 0.1, hi[2] + 0.1)),
         static_cast<float>(rng.uniform(r_min, r_max))};
  return q;
}

// One query per iteration; sets the counter hit_fraction.
inline void time_capt_queries(benchmark::State& state, const Capt& capt,
                              const std::vector<std::array<float, 4>>& q) {
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& s = q[i];
    const bool c = capt.collides(s[0], s[1], s[2], s[3]);
    hits += c;
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (q.size() - 1);
  }
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

}  // namespace replan::bench
