// Regressions: accepted, in-range parameters that once made planners
// ignore their budget.
// - rrt-connect-smoothed smoothing_passes=64 overran a 1 ms budget by 44 ms: after the
//   deadline, every remaining corner-cutting pass still copied the (doubled) path, and without
//   a deadline the passes asked for 2^64 vertices.
// - eit-star initial_sparse_checks=1000000 overran by 149 ms: each sparse check of the reverse
//   search checked a million points without a look at the clock.
// Overruns are measured as in deadline_property_test.cpp (overrun_probe.hpp); the counts
// (checks after the deadline, vertices, points per check) are exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "exact_checker.hpp"
#include "overrun_probe.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/environments/sensed_view.hpp"
#include "replan/planners/eit_star.hpp"
#include "replan/planners/simplifier.hpp"

namespace replan {
namespace {

using testing_overrun::best_overrun;

constexpr double kBound =
    0.2e-3 * testing_overrun::kInstrumentationSlowdown;  // as deadline_property_test.cpp

// One box between start and goal: every planner finds a path at once, then keeps working
// (simplifying, improving) until the deadline.
const std::vector<Box2> kBox{{{-0.25, -0.5}, {0.25, 0.45}}};

SensedView view_of(const std::vector<Box2>& boxes) {
  SensedView v;
  v.sense(boxes, Disc{{0.0, 0.0}, 100.0});
  return v;
}

// A valid path around the box with two corners to cut.
Path<2> detour() { return {{-0.9, 0.0}, {-0.3, 0.5}, {0.3, 0.5}, {0.9, 0.0}}; }

// The view, counting motion checks; at the `stall_at`-th it waits for the deadline to pass,
// so the deadline passes during that check, at a known point of the work. Checks that begin
// after the deadline are counted apart. Motions longer than max_length are invalid (a
// stricter checker: every path it accepts the view accepts).
struct StallingChecker {
  const SensedView* view;
  const Deadline* deadline = nullptr;
  std::uint64_t stall_at = 0;
  double max_length = 1e9;
  mutable std::uint64_t motions = 0, after_deadline = 0;
  bool state_valid(const Vec2& p) const { return view->state_valid(p); }
  bool motion_valid(const Vec2& a, const Vec2& b) const {
    if (deadline->expired()) ++after_deadline;
    if (++motions == stall_at)
      while (!deadline->expired()) {
      }
    return distance(a, b) <= max_length && view->motion_valid(a, b);
  }
};

TEST(SimplifierDeadline, SixtyFourPassesStopAtTheVertexCap) {
  const SensedView view = view_of(kBox);
  Path<2> path = detour(), scratch;
  const double before = path_length(path);
  simplify_path(path, view, SimplifierParams{64, 0.25}, Deadline::never(), scratch);
  // Each pass doubles the corners (n -> 2n - 2): the passes stop short of the cap.
  EXPECT_LE(path.size(), kMaxSmoothedVertices);
  EXPECT_GT(path.size(), kMaxSmoothedVertices / 2);
  EXPECT_EQ(path.front(), detour().front());
  EXPECT_EQ(path.back(), detour().back());
  EXPECT_LT(path_length(path), before);
  EXPECT_FALSE(exact::path_hits_boxes(path, kBox));
}

// The deadline passes in the middle of the smoothing (at the 1,500th check, in the 10th
// pass of 64): the simplifier makes no check after it and returns within a copy of the path
// (running every remaining pass instead took 44 ms).
TEST(SimplifierDeadline, ReturnsAtTheDeadlineInTheMiddleOfTheSmoothing) {
  const SensedView view = view_of(kBox);
  Path<2> path, scratch;
  StallingChecker checker{&view};
  const auto o = best_overrun(0.05, kBound, [&](const Deadline& deadline) {
    path = detour();
    checker = StallingChecker{&view, &deadline, 1500};
    simplify_path(path, checker, SimplifierParams{64, 0.25}, deadline, scratch);
  });
  EXPECT_GE(checker.motions, 1500u);  // the deadline passed during the smoothing
  EXPECT_EQ(checker.after_deadline, 0u);
  EXPECT_LT(o.best(), kBound) << "wall " << o.wall * 1e3 << " ms, cpu bound " << o.cpu * 1e3 << " ms";
  EXPECT_EQ(path.front(), detour().front());
  EXPECT_EQ(path.back(), detour().back());
  EXPECT_FALSE(exact::path_hits_boxes(path, kBox));
}

// The deadline passes during shortcutting: the rest of the path is kept as it was, with no
// check after the deadline (scanning on instead went through the rest of the path from every
// vertex, reading the clock each time: O(n^2)).
TEST(SimplifierDeadline, ShortcuttingKeepsTheRestOfThePathAtTheDeadline) {
  const SensedView view = view_of(kBox);
  // A valid zigzag of 2001 vertices above the box, whose shortcuts (longer than 0.01) the
  // checker rejects: a shortcut is only found after ~2000 checks from each vertex.
  Path<2> zigzag;
  for (int i = 0; i <= 2000; ++i) zigzag.push_back({-0.9 + 1.8 * i / 2000, 0.6 + 0.002 * (i % 2)});
  Path<2> path;
  StallingChecker checker{&view};
  const auto o = best_overrun(0.05, kBound, [&](const Deadline& deadline) {
    path = zigzag;
    checker = StallingChecker{&view, &deadline, 3, 0.01};
    shortcut_path(path, checker, deadline);
  });
  EXPECT_EQ(checker.motions, 3u);
  EXPECT_EQ(checker.after_deadline, 0u);
  EXPECT_LT(o.best(), kBound) << "wall " << o.wall * 1e3 << " ms, cpu bound " << o.cpu * 1e3 << " ms";
  EXPECT_EQ(path, zigzag);  // three failed checks shorten nothing
}

// Those cases through the catalog, on a world where a path is found at once and
// the parameter's cost comes after it (smoothing) or with it (EIT*'s reverse search).
TEST(PlannerDeadline, ExtremeParametersKeepTheBudget) {
  const SensedView view = view_of(kBox);
  const Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.9, 0.0}, {0.9, 0.0}};
  const std::vector<std::pair<std::string, ParamValues>> cases{
      {"rrt-connect-smoothed", {{"smoothing_passes", 64}}},
      {"aorrtc", {{"smoothing_passes", 64}}},
      {"eit-star", {{"initial_sparse_checks", 1000000}}},
      {"eit-star", {{"initial_sparse_checks", 1000000}, {"effort_resolution", 1e-9}}},
      {"eit-star", {{"repair_factor", 100}, {"effort_resolution", 1e-9}}},
  };
  for (const auto& [name, params] : cases)
    for (const double budget : {1e-3, 1e-2}) {
      auto planner = make_planner(name, params);
      PlanResult<2> r;
      testing_overrun::Overrun o;
      // A query preempted before its first path (a loaded machine) is measured again.
      for (int attempt = 0; attempt < 5; ++attempt) {
        o = best_overrun(budget, kBound, [&](const Deadline& deadline) {
          Rng rng(3);
          r = planner->solve(problem, view, deadline, rng);
        });
        if (r.solved() || name == "eit-star") break;
      }
      const std::string what =
          name + " " + std::to_string(params.size()) + " params at " + std::to_string(budget * 1e3) + " ms";
      EXPECT_LT(o.best(), kBound) << what << ": wall " << o.wall * 1e3 << " ms, cpu bound " << o.cpu * 1e3
                                  << " ms";
      // The smoothing runs after a first path, which RRT-Connect finds here at once.
      if (name != "eit-star") {
        EXPECT_TRUE(r.solved()) << what;
      }
      if (r.solved()) {
        EXPECT_FALSE(exact::path_hits_boxes(r.path, kBox)) << what;
      }
    }
}

// The view, counting state checks and the points of each sparse check it is asked for.
template <bool kOffersSparse>
struct CountingChecker {
  const SensedView* view;
  mutable std::uint64_t states = 0, sparse_calls = 0;
  mutable int most_points = 0;
  bool state_valid(const Vec2& p) const {
    ++states;
    return view->state_valid(p);
  }
  bool motion_valid(const Vec2& a, const Vec2& b) const { return view->motion_valid(a, b); }
  bool motion_valid_at(const Vec2& a, const Vec2& b, int k) const requires kOffersSparse {
    ++sparse_calls;
    most_points = std::max(most_points, k);
    for (int i = 1; i <= k; ++i)
      if (!state_valid(lerp(a, b, static_cast<double>(i) / (k + 1)))) return false;
    return true;
  }
};

// A sparse check no cheaper than the full one is the full one: a million points per edge
// cost a million state checks per reverse edge before; now at most an edge's effort.
TEST(EitStarSparseChecks, NeverDearerThanAFullCheck) {
  const SensedView view = view_of(kBox);
  const Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.9, 0.0}, {0.9, 0.0}};
  CountingChecker<false> checker{&view};
  EitStarParams p;
  p.initial_sparse_checks = 1000000;
  p.max_iterations = 400;
  EitStar<2, CountingChecker<false>> planner(p);
  Rng rng(1);
  const PlanResult<2> r = planner.solve(problem, checker, Deadline::never(), rng);
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(exact::path_hits_boxes(r.path, kBox));
  // The 400 samples' state checks: every sparse check became a full motion check.
  EXPECT_LT(checker.states, 1000u);
}

// Sparse checks that are cheaper than the full one but long (effort_resolution 1e-9 makes a
// full check cost ~1e8) go in chunks of at most 64 points, each a sub-motion, between which
// the deadline is polled.
TEST(EitStarSparseChecks, LongSparseChecksGoInChunksAndKeepTheBudget) {
  const SensedView view = view_of(kBox);
  const Problem<2> problem{EuclideanSpace<2>(view.bounds()), {-0.9, 0.0}, {0.9, 0.0}};
  EitStarParams p;
  p.initial_sparse_checks = 1000000;
  p.effort_resolution = 1e-9;
  std::uint64_t sparse_calls = 0;  // over both budgets: instrumented builds may reach none in 1 ms
  for (const double budget : {1e-3, 1e-2}) {
    CountingChecker<true> checker{&view};
    EitStar<2, CountingChecker<true>> planner(p);
    const auto o = best_overrun(budget, kBound, [&](const Deadline& deadline) {
      Rng rng(2);
      planner.solve(problem, checker, deadline, rng);
    });
    sparse_calls += checker.sparse_calls;
    EXPECT_LE(checker.most_points, 64);
    EXPECT_LT(o.best(), kBound) << budget << " s: wall " << o.wall * 1e3 << " ms, cpu bound " << o.cpu * 1e3
                                << " ms";
  }
  EXPECT_GT(sparse_calls, 0u);
}

}  // namespace
}  // namespace replan
