#pragma once
// RRT^X (Otte & Frazzoli, WAFR 2014 / IJRR 2016): asymptotically optimal replanning with plan
// reuse. The graph is rooted at the goal and its state persists across the queries of a run:
//
// - Every vertex v has a cost-to-goal g(v), a look-ahead cost lmc(v) (one step through its
//   best out-neighbour), a parent and children (the shortest-path tree). Its neighbour sets are
//   the original ones (the valid edges to its neighbours when it was inserted; never culled)
//   and the running ones (edges made later, by vertices inserted near it). Running
//   out-neighbours farther than the current neighbourhood radius are culled; in-neighbours are
//   kept. Every edge is stored once, with both directions (the motion is symmetric).
// - A vertex is inconsistent when g(v) - lmc(v) > epsilon; inconsistent vertices wait in a
//   binary heap keyed by (min(g, lmc), g). reduce_inconsistency pops them, lets each take its
//   best out-neighbour as parent and offer itself to its in-neighbours (rewiring), until the
//   robot vertex is consistent and no queued key is smaller than its own.
// - Each query first finds what changed in the known obstacles since the last query (for a
//   SensedView: the pieces added and removed; any other checker: everything), rechecks the
//   edges near those regions, and marks the edges that now collide (their length becomes
//   infinite) or that are free again. Vertices whose parent edge collides are orphaned with
//   their whole subtree (g = lmc = inf), their remaining out-neighbours are queued with
//   g = inf (so they offer themselves again), and freed edges lower the lmc of their ends.
// - The robot vertex then moves to the query's start: a new vertex there joined to its
//   neighbours (or the vertex already at that state).
// - Then the usual RRT^X iteration until the budget ends: sample (with probability goal_bias
//   the robot's state, steered from the nearest vertex with a path: the tree grows from the
//   goal, so this is the goal bias of a start-rooted tree), steer to at most `range` from the
//   nearest vertex, insert with the best parent among its neighbours and every valid edge,
//   rewire its in-neighbours, and reduce inconsistency. With stop_at_first_solution
//   ("RRT^X (initial)") a query returns as soon as the robot vertex has a path.
//
// Neighbourhoods (the RRT^X rules, k-nearest form): the k(n) = ceil(f * 2^(d+1) e (1 + 1/d)
// ln n) nearest vertices, none farther than `range` (RRT^X's r = min(delta, ...)); running
// out-neighbours are culled beyond r(n) = min(range, (k(n) mu(X) / (zeta_d n))^(1/d)), the
// radius of a ball expected to hold k(n) of n uniform samples.
//
// Cost of change detection: finding the edges whose validity changed is timed on its own and
// reported in PlanResult::uncounted_seconds; by default (as in Sabbadini et al.) the deadline is
// extended by that time, so it does not count against the budget. count_change_detection
// counts it instead.
//
// Repairs are interruptible. The work an obstacle change causes grows with the graph (a wall
// that cuts the tree near the goal orphans most of it), so every step of it polls the deadline:
// rechecking the edges near the changes (when counted, count_change_detection), marking the
// orphans, walking their subtrees, requeueing their neighbours, resetting them, and lowering
// the costs of freed edges. Edge flags change as soon as an edge is rechecked; the rest of the
// repair is a queue of work kept in the planner. A query whose deadline comes before the
// repair is done returns `timeout` without a path (no sample drawn, the robot vertex not
// moved), and the next query resumes the repair where it stopped, after adding the changes it
// finds itself. Only a completed repair lets the robot move, the queue be reduced and a path
// be returned, so every returned path follows edges free in the query's view; an uninterrupted
// repair does exactly what one pass did (the same work in the same order).
//
// A new vertex enters with g = inf, rewires its in-neighbours, and is then made consistent
// (g = lmc: its lmc is already the minimum over its out-neighbours); the robot vertex too.
// reduce_inconsistency polls the deadline, so a long rewiring cascade does not overrun the
// budget: the queue simply carries over to the next iteration or query. Parent edges are
// always free (a collision orphans the subtree before anything else runs) and lmc only falls
// except by orphaning, so parent chains never cycle.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/child_lists.hpp"
#include "replan/planners/chunked_vector.hpp"
#include "replan/planners/indexed_heap.hpp"
#include "replan/planners/nearest_index.hpp"
#include "replan/planners/query_checks.hpp"
#include "replan/planners/rrt_star.hpp"  // rrt_star_k_constant
#include "replan/planners/termination.hpp"

namespace replan {

struct RrtXParams {
  double range = 0.3;                   // delta: longest edge, steering distance
  double rewire_factor = 1.1;           // f in k = ceil(f * k_rrt * ln n) (OMPL's RRTXstatic default)
  double epsilon = 0.0;                 // consistency threshold (Sabbadini et al.: 0)
  double goal_bias = 0.05;              // probability that a sample is the robot's state
  bool stop_at_first_solution = false;  // "RRT^X (initial)"
  bool count_change_detection = false;  // count the edge rechecks against the budget
  std::uint64_t max_iterations = 0;     // samples per query; 0 = only the deadline
};

// A checker that lists its known obstacles as (rectangle ∩ disc) pieces, like SensedView:
// RRT^X then rechecks only the edges near the pieces that appeared or disappeared.
template <class C>
concept PieceListView = requires(const C& c, std::size_t i) {
  { c.piece_count() } -> std::convertible_to<std::size_t>;
  { c.piece(i).rect } -> std::convertible_to<Box2>;
  { c.piece(i).disc } -> std::convertible_to<Disc>;
  { c.piece(i).whole } -> std::convertible_to<bool>;
};

template <int D, MotionValidator<D> Checker, template <int> class Index = NeighbourhoodIndex>
class RrtX {
 public:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr double inf = std::numeric_limits<double>::infinity();

  explicit RrtX(RrtXParams params = {}) : params_(params) {}
  const RrtXParams& params() const { return params_; }
  // Parameters may change between queries; the graph is kept.
  void set_params(const RrtXParams& params) { params_ = params; }

  // Forget the graph: the next solve() starts a new run (from a graph holding only the goal).
  void begin_run() { fresh_ = true; }

  PlanResult<D> solve(const Problem<D>& problem, const Checker& checker, const Deadline& deadline, Rng& rng) {
    const Stopwatch clock;
    PlanResult<D> result;
    if (!endpoints_valid(problem, checker, result)) return result;
    if (fresh_ || !(problem.goal == goal_state_) || !(problem.space.bounds() == bounds_)) reset(problem);

    const Stopwatch detect;
    note_changes(checker);
    // Uncounted (the default), the rechecks run to completion outside the budget.
    const bool counted = params_.count_change_detection;
    if (!counted) recheck_changes(checker, Termination(Deadline::never()));
    const double detect_seconds = detect.seconds();
    last_change_detection_seconds_ = detect_seconds;
    Deadline budget = deadline;
    if (!counted) {
      result.uncounted_seconds = detect_seconds;
      if (deadline.end() != Clock::time_point::max())
        budget = Deadline::in(seconds_between(Clock::now(), deadline.end()) + detect_seconds);
    }
    const Termination termination = Termination::for_problem(problem, budget, params_.max_iterations);
    if (counted) {
      const Stopwatch recheck;
      const bool done = recheck_changes(checker, termination);
      last_change_detection_seconds_ += recheck.seconds();
      if (!done) return unfinished_repair(result);
    }
    if (!propagate_changes(termination)) return unfinished_repair(result);
    move_robot(problem.start, checker);
    reduce_inconsistency(termination);

    double best = inf;
    note_solution(result, clock, best);
    const double k_constant = params_.rewire_factor * rrt_star_k_constant(D);
    for (;;) {
      if (best < inf && (params_.stop_at_first_solution || termination.reached(best))) break;
      if (termination.expired()) break;
      if (termination.capped(result.iterations)) break;
      ++result.iterations;
      const auto n = static_cast<double>(size() + 1);
      k_ = static_cast<std::size_t>(std::ceil(k_constant * std::log(n)));
      cull_radius_ =
          std::min(params_.range,
                   std::pow(static_cast<double>(k_) * space_measure_ / (unit_ball_volume() * n), 1.0 / D));

      Vec<D> sample;
      std::uint32_t from;
      if (rng.uniform01() < params_.goal_bias) {
        sample = state_[robot_];
        from = index_.nearest_if(sample, [&](std::uint32_t v, const Vec<D>&) { return lmc_[v] < inf; });
      } else {
        sample = problem.space.sample_uniform(rng);
        from = index_.nearest(sample);
      }
      if (from == none) continue;
      const double d = distance(state_[from], sample);
      if (d == 0.0) continue;  // a vertex is there already
      const Vec<D> x = d <= params_.range ? sample : lerp(state_[from], sample, params_.range / d);
      if (x == state_[robot_] || !checker.state_valid(x)) continue;
      const std::uint32_t v = extend(x, checker, false, &termination);
      if (v == none) continue;
      rewire_neighbours(v);
      set_g(v, lmc_[v]);
      reduce_inconsistency(termination);
      note_solution(result, clock, best);
    }
    if (best < inf) {
      if (extract_path(final_path_)) std::swap(result.path, final_path_);  // rewiring since
      result.cost = path_length(result.path);                              // the last record
      result.status = PlanStatus::solved;
    } else {
      result.status = termination.capped(result.iterations) ? PlanStatus::iteration_cap : PlanStatus::timeout;
    }
    return result;
  }

  // Works on the repair a query left unfinished until it is done or the deadline passes, e.g.
  // while the robot moves between queries; true when it is done. It does not look for new
  // obstacle changes (the next solve() does) and every call progresses, even past the deadline.
  bool continue_repair(const Checker& checker, const Deadline& deadline) {
    const Termination t(deadline);
    return recheck_changes(checker, t) && propagate_changes(t);
  }

  // Inspection, for tests and benchmarks.
  std::size_t size() const { return state_.size(); }
  std::size_t edge_count() const { return edges_.size(); }
  const Vec<D>& state(std::uint32_t v) const { return state_[v]; }
  double g(std::uint32_t v) const { return g_[v]; }
  double lmc(std::uint32_t v) const { return lmc_[v]; }
  std::uint32_t parent(std::uint32_t v) const { return parent_[v]; }
  bool queued(std::uint32_t v) const { return queue_.contains(v); }
  std::size_t queue_size() const { return queue_.size(); }
  std::uint32_t robot_vertex() const { return robot_; }
  static constexpr std::uint32_t goal_vertex() { return 0; }
  std::uint32_t edge_a(std::uint32_t e) const { return edges_[e].a; }
  std::uint32_t edge_b(std::uint32_t e) const { return edges_[e].b; }
  bool edge_blocked(std::uint32_t e) const { return edges_[e].blocked != 0; }
  // Wall time of the last query's change detection, counted or not.
  double last_change_detection_seconds() const { return last_change_detection_seconds_; }
  // Edges whose validity the last query rechecked.
  std::size_t last_rechecked_edges() const { return rechecked_; }
  // Whether the repair after obstacle changes is still unfinished (a query ran out of time
  // in it; the next query resumes it).
  bool repair_pending() const {
    return region_at_ < regions_.size() || recheck_all_ || mark_at_ < pending_blocked_.size() ||
           stage_ != Repair::mark || free_at_ < pending_free_.size();
  }

 private:
  struct QueueKey {
    double k1, k2;  // (min(g, lmc), g)
  };
  struct KeyLess {
    bool operator()(const QueueKey& a, const QueueKey& b) const {
      return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2);
    }
  };
  QueueKey key(std::uint32_t v) const { return {std::min(g_[v], lmc_[v]), g_[v]}; }
  // Edge e joins a = the vertex whose insertion made it (original for a) and an older b
  // (running for b). Blocked: it collides with the known obstacles (cost inf). Culled: b no
  // longer takes a as a parent candidate. stamp: last change detection that rechecked it.
  struct Edge {
    std::uint32_t a, b, stamp;
    std::uint8_t blocked, culled;
    double len;
  };
  // Running neighbours live in linked blocks of one pool: appending never moves other lists.
  static constexpr int kRunBlock = 14;
  struct RunBlock {
    std::uint32_t edge[kRunBlock];
    std::uint32_t count;
    std::uint32_t next;
  };
  struct KnownPiece {
    Box2 rect;
    Disc disc;
    bool whole;
    bool operator==(const KnownPiece&) const = default;
  };

  static double unit_ball_volume() {
    return std::pow(std::numbers::pi, D / 2.0) / std::tgamma(D / 2.0 + 1.0);
  }

  void reset(const Problem<D>& problem) {
    fresh_ = false;
    goal_state_ = problem.goal;
    bounds_ = problem.space.bounds();
    space_measure_ = 1.0;
    for (int i = 0; i < D; ++i) space_measure_ *= bounds_.hi[i] - bounds_.lo[i];
    for (auto* a : {&g_, &lmc_, &orig_reach_}) a->clear();
    for (auto* a : {&parent_, &parent_edge_, &first_child_, &next_sibling_, &orig_begin_, &orig_end_,
                    &run_head_, &run_tail_})
      a->clear();
    state_.clear();
    orphan_.clear();
    edges_.clear();
    pool_.clear();
    queue_.clear();
    index_.clear();
    known_.clear();
    clear_repair();
    max_edge_ = 0.0;
    robot_ = add_vertex(problem.goal);  // vertex 0: the root
    g_[0] = lmc_[0] = 0.0;
  }

  std::uint32_t add_vertex(const Vec<D>& x) {
    const auto v = static_cast<std::uint32_t>(state_.size());
    state_.push_back(x);
    g_.push_back(inf);
    lmc_.push_back(inf);
    parent_.push_back(none);
    parent_edge_.push_back(none);
    first_child_.push_back(none);
    next_sibling_.push_back(none);
    const auto e = static_cast<std::uint32_t>(edges_.size());
    orig_begin_.push_back(e);
    orig_end_.push_back(e);
    orig_reach_.push_back(0.0);
    run_head_.push_back(none);
    run_tail_.push_back(none);
    queue_.add_id();
    orphan_.push_back(0);
    index_.insert(x, v);
    return v;
  }

  // --- edges and neighbour sets -------------------------------------------------------------
  double edge_cost(std::uint32_t e) const { return edges_[e].blocked ? inf : edges_[e].len; }

  void add_running(std::uint32_t v, std::uint32_t e) {
    std::uint32_t t = run_tail_[v];
    if (t == none || pool_[t].count == kRunBlock) {
      const auto b = static_cast<std::uint32_t>(pool_.size());
      pool_.push_back(RunBlock{{}, 0, none});
      if (t == none)
        run_head_[v] = b;
      else
        pool_[t].next = b;
      run_tail_[v] = t = b;
    }
    pool_[t].edge[pool_[t].count++] = e;
  }

  // f(u, e) for every out-neighbour u of v (possible parents): original and unculled running.
  template <class F>
  void for_each_out(std::uint32_t v, F&& f) const {
    for (std::uint32_t e = orig_begin_[v]; e < orig_end_[v]; ++e) f(edges_[e].b, e);
    for (std::uint32_t b = run_head_[v]; b != none; b = pool_[b].next)
      for (std::uint32_t i = 0; i < pool_[b].count; ++i) {
        const std::uint32_t e = pool_[b].edge[i];
        if (!edges_[e].culled) f(edges_[e].a, e);
      }
  }
  // f(u, e) for every in-neighbour u of v (possible children): original and running.
  template <class F>
  void for_each_in(std::uint32_t v, F&& f) const {
    for (std::uint32_t e = orig_begin_[v]; e < orig_end_[v]; ++e) f(edges_[e].b, e);
    for (std::uint32_t b = run_head_[v]; b != none; b = pool_[b].next)
      for (std::uint32_t i = 0; i < pool_[b].count; ++i) f(edges_[pool_[b].edge[i]].a, pool_[b].edge[i]);
  }

  // Running out-neighbours beyond the current radius stop being parent candidates.
  void cull_neighbours(std::uint32_t v) {
    for (std::uint32_t b = run_head_[v]; b != none; b = pool_[b].next)
      for (std::uint32_t i = 0; i < pool_[b].count; ++i) {
        const std::uint32_t e = pool_[b].edge[i];
        if (!edges_[e].culled && edges_[e].len > cull_radius_ && parent_edge_[v] != e) edges_[e].culled = 1;
      }
  }

  // --- the shortest-path tree ---------------------------------------------------------------
  void make_parent(std::uint32_t v, std::uint32_t p, std::uint32_t e) {
    unlink(v);
    parent_[v] = p;
    parent_edge_[v] = e;
    link_child(first_child_, next_sibling_, v, p);
  }
  void unlink(std::uint32_t v) {
    const std::uint32_t p = parent_[v];
    if (p == none) return;
    unlink_child(first_child_, next_sibling_, v, p, none);
    parent_[v] = none;
    parent_edge_[v] = none;
  }

  // --- the queue: keys follow g and lmc -----------------------------------------------------
  void set_g(std::uint32_t v, double x) {
    g_[v] = x;
    if (queue_.contains(v)) queue_.update(v, key(v));
  }
  void set_lmc(std::uint32_t v, double x) {
    lmc_[v] = x;
    if (queue_.contains(v)) queue_.update(v, key(v));
  }
  // verrifyQueue: insert v, or update its key.
  void verify_queue(std::uint32_t v) { queue_.push_or_update(v, key(v)); }
  void queue_remove(std::uint32_t v) { queue_.remove(v); }

  // --- the RRT^X procedures -----------------------------------------------------------------
  // The k(n) nearest vertices within range of x, in near_.
  void near(const Vec<D>& x) {
    index_.within(x, params_.range, near_);
    if (near_.size() > k_) {
      std::nth_element(near_.begin(), near_.begin() + static_cast<std::ptrdiff_t>(k_), near_.end());
      near_.resize(k_);
    }
  }

  // Inserts a vertex at x with its best parent and every valid edge to its neighbours. Without
  // `force`, a state no neighbour can lead to the goal from is dropped (returns none), and so is
  // x when the deadline passes during its motion checks (polled every 16: with a large rewire
  // factor a vertex has thousands of neighbours).
  std::uint32_t extend(const Vec<D>& x, const Checker& checker, bool force,
                       const Termination* termination = nullptr) {
    near(x);
    valid_.clear();
    double best = inf;
    std::uint32_t parent_at = none;
    for (std::size_t i = 0; i < near_.size(); ++i) {
      if (termination != nullptr && termination->expired_every(i + 1, 16)) return none;
      const std::uint32_t u = near_[i].id;
      const bool ok = checker.motion_valid(x, state_[u]);
      valid_.push_back(ok);
      const double c = std::sqrt(near_[i].squared_distance) + lmc_[u];
      if (ok && c < best) {
        best = c;
        parent_at = static_cast<std::uint32_t>(i);
      }
    }
    if (parent_at == none && !force) return none;
    const std::uint32_t v = add_vertex(x);
    double reach = 0.0;  // its longest original edge
    for (std::size_t i = 0; i < near_.size(); ++i) {
      if (!valid_[i]) continue;
      const auto e = static_cast<std::uint32_t>(edges_.size());
      const double len = std::sqrt(near_[i].squared_distance);
      edges_.push_back({v, near_[i].id, 0, 0, 0, len});
      max_edge_ = std::max(max_edge_, len);
      reach = std::max(reach, len);
      add_running(near_[i].id, e);
      if (i == parent_at) {
        lmc_[v] = best;
        make_parent(v, near_[i].id, e);
      }
    }
    orig_end_[v] = static_cast<std::uint32_t>(edges_.size());
    orig_reach_[v] = reach;
    return v;
  }

  // v takes its best out-neighbour as parent (only ever lowers lmc(v)).
  void update_lmc(std::uint32_t v) {
    cull_neighbours(v);
    double best = lmc_[v];
    std::uint32_t p = none, pe = none;
    for_each_out(v, [&](std::uint32_t u, std::uint32_t e) {
      if (orphan_[u] || parent_[u] == v) return;
      const double c = edge_cost(e) + lmc_[u];
      if (c < best) {
        best = c;
        p = u;
        pe = e;
      }
    });
    if (p != none) {
      make_parent(v, p, pe);
      set_lmc(v, best);
    }
  }

  // v offers itself as parent to its in-neighbours.
  void rewire_neighbours(std::uint32_t v) {
    if (!(g_[v] - lmc_[v] > params_.epsilon)) return;
    cull_neighbours(v);
    for_each_in(v, [&](std::uint32_t u, std::uint32_t e) {
      if (u == parent_[v]) return;
      const double c = edge_cost(e) + lmc_[v];
      if (lmc_[u] > c) {
        make_parent(u, v, e);
        set_lmc(u, c);
        if (g_[u] - lmc_[u] > params_.epsilon) verify_queue(u);
      }
    });
  }

  bool robot_settled() const {
    const std::uint32_t r = robot_;
    if (queue_.contains(r) || g_[r] == inf || lmc_[r] != g_[r]) return false;
    return !KeyLess{}(queue_.top_key(), key(r));
  }

  // Most pops cost little more than a clock read: the deadline is polled every 8 pops.
  void reduce_inconsistency(const Termination& termination) {
    std::uint64_t pops = 0;
    while (!queue_.empty() && !robot_settled()) {
      if (termination.expired_every(++pops, 8)) return;  // the queue carries over
      const std::uint32_t v = queue_.pop();
      if (g_[v] - lmc_[v] > params_.epsilon) {
        update_lmc(v);
        rewire_neighbours(v);
      }
      set_g(v, lmc_[v]);
    }
  }

  // --- obstacle changes ---------------------------------------------------------------------
  // Which pieces appeared or disappeared since the last query: their regions join the regions
  // still to recheck (a checker that lists no pieces: every edge is to be rechecked). Cheap:
  // O(m log m) in the m pieces past the unchanged prefix.
  void note_changes(const Checker& checker) {
    rechecked_ = 0;
    if constexpr (D == 2 && PieceListView<Checker>) {
      const std::size_t n = checker.piece_count();
      current_.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const auto p = checker.piece(i);
        current_.push_back({p.rect, p.disc, p.whole});
      }
      std::size_t same = 0;  // a static world only appends pieces
      while (same < known_.size() && same < n && known_[same] == current_[same]) ++same;
      const std::size_t before = regions_.size();
      const auto region = [&](const KnownPiece& p) {
        Box2 b = p.whole ? p.rect : intersection(p.rect, p.disc.bounds());
        for (int i = 0; i < 2; ++i) {  // room for rounding: the recheck itself is exact
          b.lo[i] -= 1e-9;
          b.hi[i] += 1e-9;
        }
        regions_.push_back(b);
      };
      // The pieces of one list past `same` that the other lacks, in list order.
      if (same < known_.size()) {
        sorted_tail(current_, same, sorted_current_);
        sorted_tail(known_, same, sorted_known_);
      }
      for (std::size_t i = same; i < known_.size(); ++i)
        if (!in_sorted(current_, sorted_current_, known_[i])) region(known_[i]);  // removed
      for (std::size_t i = same; i < n; ++i)
        if (same == known_.size() || !in_sorted(known_, sorted_known_, current_[i])) region(current_[i]);
      std::swap(known_, current_);
      if (regions_.size() > before) next_epoch();  // rechecks of older regions do not count
    } else {
      recheck_all_ = true;  // from the first edge again: the obstacles may have changed since
      recheck_all_at_ = 0;
    }
  }

  static bool piece_less(const KnownPiece& a, const KnownPiece& b) {
    const auto key = [](const KnownPiece& p) {
      return std::array<double, 8>{p.rect.lo[0],     p.rect.lo[1],     p.rect.hi[0],  p.rect.hi[1],
                                   p.disc.center[0], p.disc.center[1], p.disc.radius, p.whole ? 1.0 : 0.0};
    };
    return key(a) < key(b);
  }
  // The indices of list[from...], ordered by piece_less.
  static void sorted_tail(const std::vector<KnownPiece>& list, std::size_t from,
                          std::vector<std::uint32_t>& out) {
    out.clear();
    for (std::size_t i = from; i < list.size(); ++i) out.push_back(static_cast<std::uint32_t>(i));
    std::sort(out.begin(), out.end(),
              [&](std::uint32_t a, std::uint32_t b) { return piece_less(list[a], list[b]); });
  }
  static bool in_sorted(const std::vector<KnownPiece>& list, const std::vector<std::uint32_t>& sorted,
                        const KnownPiece& p) {
    const auto it =
        std::lower_bound(sorted.begin(), sorted.end(), p,
                         [&](std::uint32_t i, const KnownPiece& q) { return piece_less(list[i], q); });
    return it != sorted.end() && list[*it] == p;
  }

  void next_epoch() {
    if (++epoch_ == 0) {
      for (std::size_t e = 0; e < edges_.size(); ++e) edges_[e].stamp = 0;
      epoch_ = 1;
    }
  }

  // Rechecks edge e: when its validity changed, its flag changes now and it joins the edges
  // whose consequences propagate_changes works out.
  void recheck(const Checker& checker, std::uint32_t e) {
    edges_[e].stamp = epoch_;
    ++rechecked_;
    const bool free = checker.motion_valid(state_[edges_[e].a], state_[edges_[e].b]);
    if (free && edges_[e].blocked) {
      edges_[e].blocked = 0;
      pending_free_.push_back(e);
    } else if (!free && !edges_[e].blocked) {
      edges_[e].blocked = 1;
      pending_blocked_.push_back(e);
    }
  }

  // Rechecks the edges near the regions noted (timed apart: the uncounted part by default).
  // False when the deadline passed first: the rest waits for the next query.
  bool recheck_changes(const Checker& checker, const Termination& termination) {
    RepairWork work{termination};
    if (edges_.empty()) {
      regions_.clear();
      region_at_ = 0;
      recheck_all_ = false;
      return true;
    }
    if (recheck_all_) {
      for (; recheck_all_at_ < edges_.size(); ++recheck_all_at_) {
        if (work.spend(1)) return false;
        recheck(checker, static_cast<std::uint32_t>(recheck_all_at_));
      }
      recheck_all_ = false;
    }
    for (; region_at_ < regions_.size(); ++region_at_) {
      const Box<D>& box = regions_[region_at_];
      if (!candidates_ready_) {
        if (work.spend(16)) return false;
        // An edge meeting the box has both ends within (half diagonal + longest edge) of its
        // centre; each edge is listed once, among its original vertex's edges.
        index_.within(box.center(), 0.5 * distance(box.lo, box.hi) + max_edge_, candidates_);
        candidate_at_ = 0;
        candidates_ready_ = true;
      }
      for (; candidate_at_ < candidates_.size(); ++candidate_at_) {
        // A candidate's original edges: a few dozen box tests and the checks of those meeting it.
        if (work.spend(4)) return false;
        const std::uint32_t a = candidates_[candidate_at_].id;
        double gap = 0.0;  // squared distance from a to the box: no shorter edge reaches it
        for (int i = 0; i < D; ++i) {
          const double d = std::max({box.lo[i] - state_[a][i], 0.0, state_[a][i] - box.hi[i]});
          gap += d * d;
        }
        if (gap > orig_reach_[a] * orig_reach_[a]) continue;
        for (std::uint32_t e = orig_begin_[a]; e < orig_end_[a]; ++e) {
          if (edges_[e].stamp == epoch_) continue;
          const Vec<D>& p = state_[a];
          const Vec<D>& q = state_[edges_[e].b];
          bool meets = true;
          for (int i = 0; i < D && meets; ++i)
            meets = std::min(p[i], q[i]) <= box.hi[i] && std::max(p[i], q[i]) >= box.lo[i];
          if (meets) recheck(checker, e);
        }
      }
      candidates_ready_ = false;
    }
    regions_.clear();
    region_at_ = 0;
    return true;
  }

  // addNewObstacle / removeObstacle / propogateDescendants on the edges rechecked so far, as a
  // resumable sequence of stages: mark the vertices whose parent edge is now blocked (orphans),
  // add their descendants, requeue their remaining neighbours with g = inf (so they offer
  // themselves again), reset the orphans, then let the ends of freed edges take them. False
  // when the deadline passed first; the stage and its position are kept for the next query.
  // Blocked edges noted while a later stage runs are marked after it, in another round.
  bool propagate_changes(const Termination& t) {
    RepairWork work{t};
    for (;;) {
      switch (stage_) {
        case Repair::mark:
          for (; mark_at_ < pending_blocked_.size(); ++mark_at_) {
            if (work.spend(1)) return false;
            const std::uint32_t e = pending_blocked_[mark_at_];
            if (!edges_[e].blocked) continue;  // freed again since it was noted
            for (const std::uint32_t v : {edges_[e].a, edges_[e].b})
              if (parent_edge_[v] == e && !orphan_[v]) make_orphan(v);
          }
          stage_ = orphans_.empty() ? Repair::free : Repair::descend;
          break;
        case Repair::descend:
          for (; descend_at_ < orphans_.size(); ++descend_at_) {
            if (work.spend(1)) return false;
            for (std::uint32_t c = first_child_[orphans_[descend_at_]]; c != none; c = next_sibling_[c])
              if (!orphan_[c]) make_orphan(c);
          }
          stage_ = Repair::requeue;
          break;
        case Repair::requeue: {
          const auto requeue = [&](std::uint32_t u) {
            if (u == none || orphan_[u]) return;
            set_g(u, inf);
            verify_queue(u);
          };
          for (; requeue_at_ < orphans_.size(); ++requeue_at_) {
            if (work.spend(16)) return false;  // each visits its out-neighbours
            const std::uint32_t v = orphans_[requeue_at_];
            for_each_out(v, [&](std::uint32_t u, std::uint32_t) { requeue(u); });
            requeue(parent_[v]);
          }
          stage_ = Repair::reset;
          break;
        }
        case Repair::reset:
          for (; reset_at_ < orphans_.size(); ++reset_at_) {
            if (work.spend(1)) return false;
            const std::uint32_t v = orphans_[reset_at_];
            orphan_[v] = 0;
            g_[v] = lmc_[v] = inf;
            unlink(v);
          }
          orphans_.clear();
          descend_at_ = requeue_at_ = reset_at_ = 0;
          stage_ = Repair::free;
          break;
        case Repair::free:
          for (; free_at_ < pending_free_.size(); ++free_at_) {
            if (work.spend(16)) return false;  // each visits its ends' neighbours
            const std::uint32_t e = pending_free_[free_at_];
            if (edges_[e].blocked) continue;  // blocked again since: its cost is infinite
            for (const std::uint32_t v : {edges_[e].a, edges_[e].b}) {
              update_lmc(v);
              if (lmc_[v] != g_[v]) verify_queue(v);
            }
          }
          pending_free_.clear();
          free_at_ = 0;
          stage_ = Repair::mark;
          if (mark_at_ < pending_blocked_.size()) break;  // blocked meanwhile: another round
          pending_blocked_.clear();
          mark_at_ = 0;
          return true;
      }
    }
  }

  // The deadline, polled once per 64 units of repair work (a unit: about one edge visited or
  // one vertex marked): at most ~64 edge visits past the deadline, and every call, even past
  // the deadline, does that much work first, so a repair always progresses from query to query.
  struct RepairWork {
    const Termination& termination;
    std::uint32_t done = 0;
    bool spend(std::uint32_t units) {
      done += units;
      if (done < 64) return false;
      done = 0;
      return termination.expired();
    }
  };

  void make_orphan(std::uint32_t v) {
    orphan_[v] = 1;
    queue_remove(v);
    orphans_.push_back(v);
  }

  void clear_repair() {
    regions_.clear();
    region_at_ = 0;
    candidates_ready_ = false;
    recheck_all_ = false;
    recheck_all_at_ = 0;
    pending_blocked_.clear();
    pending_free_.clear();
    for (const std::uint32_t v : orphans_)
      if (v < orphan_.size()) orphan_[v] = 0;
    orphans_.clear();
    stage_ = Repair::mark;
    mark_at_ = descend_at_ = requeue_at_ = reset_at_ = free_at_ = 0;
  }

  // A query whose deadline came during the repair: no path this time.
  static PlanResult<D>& unfinished_repair(PlanResult<D>& result) {
    result.status = PlanStatus::timeout;
    return result;
  }

  // --- the robot ----------------------------------------------------------------------------
  void move_robot(const Vec<D>& start, const Checker& checker) {
    const std::uint32_t at = index_.nearest(start);
    if (state_[at] == start) {
      robot_ = at;
    } else {
      const auto n = static_cast<double>(size() + 1);
      k_ = static_cast<std::size_t>(std::ceil(params_.rewire_factor * rrt_star_k_constant(D) * std::log(n)));
      robot_ = extend(start, checker, true);
      rewire_neighbours(robot_);
      set_g(robot_, lmc_[robot_]);
    }
    verify_queue(robot_);
  }

  // Records a better path from the robot vertex, if there is one.
  void note_solution(PlanResult<D>& result, const Stopwatch& clock, double& best) {
    if (!(lmc_[robot_] < best)) return;
    if (!extract_path(result.path)) return;
    best = lmc_[robot_];
    record_improvement(result, clock);
  }

  // robot ... goal along parents; false when the chain does not reach the goal.
  bool extract_path(Path<D>& out) const {
    out.clear();
    std::uint32_t v = robot_;
    if (v == goal_vertex()) {
      out = {state_[v], state_[v]};
      return true;
    }
    for (std::size_t steps = 0; v != none && steps <= size(); ++steps) {
      out.push_back(state_[v]);
      if (v == goal_vertex()) return true;
      v = parent_[v];
    }
    out.clear();
    return false;
  }

  RrtXParams params_;
  bool fresh_ = true;
  Vec<D> goal_state_{};
  Box<D> bounds_{};
  double space_measure_ = 1.0;
  std::size_t k_ = 1;
  double cull_radius_ = inf;
  std::uint32_t robot_ = 0;

  // Vertices.
  std::vector<Vec<D>> state_;
  std::vector<double> g_, lmc_, orig_reach_;  // orig_reach_: longest original edge
  std::vector<std::uint32_t> parent_, parent_edge_, first_child_, next_sibling_;
  std::vector<std::uint32_t> orig_begin_, orig_end_, run_head_, run_tail_;
  std::vector<std::uint8_t> orphan_;
  Index<D> index_;
  // Edges and running neighbour blocks: millions at large budgets, so chunked (growth copies
  // nothing).
  ChunkedVector<Edge> edges_;
  ChunkedVector<RunBlock> pool_;
  double max_edge_ = 0.0;
  // The inconsistent vertices, by key.
  IndexedHeap<QueueKey, KeyLess> queue_;
  // Change detection.
  std::vector<KnownPiece> known_, current_;
  std::vector<std::uint32_t> sorted_known_, sorted_current_;
  // The repair still to do (resumable; see propagate_changes): regions to recheck (from
  // region_at_; candidate_at_ within the current one), every edge from recheck_all_at_, blocked
  // edges to mark from mark_at_, the orphans of the current round, freed edges from free_at_.
  enum class Repair : std::uint8_t { mark, descend, requeue, reset, free };
  std::vector<Box<D>> regions_;
  std::size_t region_at_ = 0, candidate_at_ = 0;
  bool candidates_ready_ = false;
  bool recheck_all_ = false;
  std::size_t recheck_all_at_ = 0;
  std::vector<std::uint32_t> pending_blocked_, pending_free_, orphans_;
  Repair stage_ = Repair::mark;
  std::size_t mark_at_ = 0, descend_at_ = 0, requeue_at_ = 0, reset_at_ = 0, free_at_ = 0;
  std::uint32_t epoch_ = 0;
  std::size_t rechecked_ = 0;
  double last_change_detection_seconds_ = 0.0;
  // Scratch.
  std::vector<IndexNeighbour> near_, candidates_;
  std::vector<std::uint8_t> valid_;
  Path<D> final_path_;
};

}  // namespace replan
