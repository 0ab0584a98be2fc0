// Microbenchmarks of the exact-optimum oracle: one sensed query (20 rectangles, 100 sensor
// discs: a large sensed query) and the full-knowledge optimum of a world. The oracle
// object (its buffers) is reused across iterations, but it builds every union from scratch:
// one iteration costs what a query with no earlier ones to build on does.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "replan/core/random.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/oracle/oracle.hpp"

namespace replan {
namespace {

struct SensedQuery {
  SensedView view;
  Vec2 start, goal;
};

// random_rectangles(seed) sensed by 100 discs of radius `radius` (0.1 is the world's sensor
// range), centred at free points drawn uniformly in X: most rectangles are known only in
// part, so the optimal path bends at arcs.
SensedQuery sensed_random_world(std::uint64_t seed, double radius) {
  const World w = random_rectangles(seed);
  SensedQuery q{SensedView(w.bounds), w.start, w.goal};
  const auto boxes = w.boxes_at(0.0);
  Rng rng(seed + 100);
  for (int k = 0; k < 100;) {
    const Vec2 c{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    bool free = true;
    for (const auto& b : boxes) free = free && !b.contains(c);
    if (!free) continue;
    q.view.sense(boxes, {c, radius});
    ++k;
  }
  if (!q.view.state_valid(q.start) || !q.view.state_valid(q.goal)) {
    std::fprintf(stderr, "benchmark setup invalid: start or goal sensed in an obstacle\n");
    std::abort();
  }
  return q;
}

OracleOptions from_scratch() {
  OracleOptions o;
  o.incremental = false;
  return o;
}

void report(benchmark::State& state, const OracleResult& r, std::size_t pieces) {
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["vertices"] = static_cast<double>(r.vertices);
  state.counters["refinements"] = r.refinements;
  state.counters["cost"] = r.upper;
  state.counters["gap"] = r.relative_gap();
}

// state.range(0): the Random Rectangles world seed; state.range(1): disc radius in thousandths.
void BM_OracleSensedQuery(benchmark::State& state) {
  const SensedQuery q = sensed_random_world(static_cast<std::uint64_t>(state.range(0)),
                                            static_cast<double>(state.range(1)) * 1e-3);
  // From scratch: reusing the unions would make every iteration after the first a cache hit.
  Oracle oracle(from_scratch());
  OracleResult r;
  for (auto _ : state) {
    r = oracle.solve(q.view, q.start, q.goal);
    if (r.status != OracleStatus::solved) {
      state.SkipWithError("oracle did not solve the query within the tolerance");
      break;
    }
    benchmark::DoNotOptimize(r.path.data());
  }
  report(state, r, q.view.piece_count());
}
BENCHMARK(BM_OracleSensedQuery)->ArgsProduct({{1, 2, 3, 4}, {100, 250}})->Unit(benchmark::kMillisecond);

// state.range(0): 0 = Random Rectangles world 1, 1 = Double Enclosure, 2 = Wall Gap.
void BM_OracleFullKnowledge(benchmark::State& state) {
  const World w = state.range(0) == 0   ? random_rectangles(1)
                  : state.range(0) == 1 ? double_enclosure()
                                        : wall_gap();
  const SensedView view = full_knowledge_view(w);
  Oracle oracle(from_scratch());
  OracleResult r;
  for (auto _ : state) {
    r = oracle.solve(view, w.start, w.goal);
    benchmark::DoNotOptimize(r.path.data());
  }
  report(state, r, view.piece_count());
  state.SetLabel(w.name);
}
BENCHMARK(BM_OracleFullKnowledge)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace replan
