#pragma once
// EIT* (Strub & Gammell, IJRR 2022): effort informed trees. The planner searches an
// edge-implicit random geometric graph (RGG) over batches of informed samples, with an
// asymmetric bidirectional search:
// - A reverse search from the goal, with only *sparse* collision checks (k evenly spaced
//   points per edge), computes for every state an estimated cost-to-go (cost of its reverse
//   path over edges not yet known invalid) and an effort-to-go (how many state checks the
//   edges on that path still need; 0 for edges already fully checked). The admissible
//   cost-to-go is the straight-line distance to the goal; it prunes.
// - A forward search from the start, whose every edge is fully checked before it joins the
//   tree, takes edges from a heap ordered by those heuristics: least effort-to-go first until
//   the first solution (find one fast), then lowest estimated solution cost (converge).
// - Heuristic repair: when the forward search finds invalid an edge that the reverse tree
//   uses, the reverse heuristic was wrong there. The sparse checks get denser (the number of
//   points per edge n becomes max(n + 1, ceil(repair_factor * n))) and the reverse search
//   reruns, so later reverse trees avoid obstacles the sparse checks used to miss. A larger
//   repair factor learns the obstacles faster but pays more sparse checks per reverse edge.
// - When the forward queue cannot improve the solution any more, a new batch of informed
//   samples is added, states that cannot improve the solution are pruned and the number of
//   neighbours k = ceil(f * (e + e/d) * ln n) is recomputed (f = radius factor).
// - It returns at once when the solution reaches the straight-line cost.
// The returned path consists only of fully checked edges: it is always valid.
//
// Deadline: every loop polls it, so solve() returns within one step of it whatever the
// parameters: batch sampling (every 16 samples), pruning and rebuilding the neighbour index
// (every 256 states), the reverse search (every pop and every 16 relaxed neighbours), the
// forward search (every pop and every 64 pushed edges) and sparse checks longer than 64
// points (every 64 points). A sparse check is replaced by the full check when that costs no
// more (sparse checks per edge above its motion_effort): exact, and no dearer.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "replan/planners/cost_tree.hpp"
#include "replan/planners/edge_set.hpp"
#include "replan/planners/nearest_index.hpp"
#include "replan/planners/query_checks.hpp"
#include "replan/planners/termination.hpp"
#include "replan/spaces/informed_sampler.hpp"

namespace replan {

struct EitStarParams {
  int batch_size = 100;              // informed samples added per batch
  double radius_factor = 1.001;      // f in k = ceil(f * (e + e/d) * ln n)
  double repair_factor = 1.2;        // growth of the sparse check density after a repair
  int initial_sparse_checks = 1;     // points per edge the reverse search checks at first
  double effort_resolution = 0.01;   // length per state check, for checkers that do not count
  std::uint64_t max_iterations = 0;  // 0 = only the deadline; else a cap on samples drawn
};

// The EIT*/BIT* k-nearest constant e + e/d (about 4.08 in 2D).
constexpr double eit_star_k_constant(int d) { return std::numbers::e + std::numbers::e / d; }

template <int D, MotionValidator<D> Checker, template <int> class Index = NeighbourhoodIndex>
class EitStar {
 public:
  explicit EitStar(EitStarParams params = {}) : params_(params) {}
  const EitStarParams& params() const { return params_; }

  PlanResult<D> solve(const Problem<D>& problem, const Checker& checker, const Deadline& deadline, Rng& rng) {
    const Stopwatch clock;
    PlanResult<D> result;
    if (answered_without_search(problem, checker, result, clock)) return result;
    Search s{*this, problem, checker, Termination::for_problem(problem, deadline, params_.max_iterations),
             rng,   result,  clock};
    s.run();
    return result;
  }

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr double inf = std::numeric_limits<double>::infinity();
  static constexpr std::uint32_t start_id = 0, goal_id = 1;
  // Sparse checks longer than this poll the deadline between chunks of this many points.
  static constexpr int kSparseChunk = 64;
  // Repairs grow the sparse checks up to this (beyond every edge's full effort in practice).
  static constexpr int kMaxSparseChecks = 1 << 30;

  struct ForwardEdge {
    double key1, key2;
    std::uint32_t source, target;
  };
  struct ReverseEntry {
    double key;
    double h;  // cost-to-go when pushed: stale entries are skipped
    std::uint32_t state;
  };
  static bool later_forward(const ForwardEdge& a, const ForwardEdge& b) {
    return a.key1 != b.key1 ? a.key1 > b.key1 : a.key2 > b.key2;
  }
  static bool later_reverse(const ReverseEntry& a, const ReverseEntry& b) { return a.key > b.key; }

  // The state of one solve(); buffers live in the planner and are reused across queries.
  struct Search {
    EitStar& p;
    const Problem<D>& problem;
    const Checker& checker;
    const Termination termination;
    Rng& rng;
    PlanResult<D>& result;
    const Stopwatch& clock;
    InformedSampler<D> sampler{problem.space, problem.start, problem.goal};
    double c_best = inf;
    int sparse = std::clamp(p.params_.initial_sparse_checks, 1, kMaxSparseChecks);
    std::size_t k = 1;
    std::uint32_t batch = 0;
    bool out_of_time = false;

    void run() {
      p.reset(problem);
      while (!out_of_time) {
        if (termination.capped(result.iterations)) {
          if (!result.solved()) result.status = PlanStatus::iteration_cap;
          return;
        }
        if (!add_batch()) return;
        start_reverse_search();
        refill_forward_queue();
        if (forward_search()) return;  // reached the straight-line cost
      }
    }

    bool expired() {
      if (!out_of_time && termination.expired()) out_of_time = true;
      return out_of_time;
    }
    // expired(), polled at every `period`-th value of a step counter only.
    bool poll_every(std::uint64_t count, std::uint64_t period) {
      return out_of_time || (count % period == 0 && expired());
    }

    // Prunes what cannot improve the solution, adds a batch of valid informed samples,
    // rebuilds the neighbour index. False when the deadline passed first.
    bool add_batch() {
      ++batch;
      if (std::isfinite(c_best))
        for (std::uint32_t i = 2; i < p.x_.size(); ++i) {
          if (poll_every(i, 256)) return false;
          if (p.alive_[i] && p.vertex_[i] == none && !sampler.can_improve(p.x_[i], c_best)) p.alive_[i] = 0;
        }
      for (int added = 0, attempts = 0; added < p.params_.batch_size; ++attempts) {
        // A sample and its state check cost little more than a clock read: poll every 16.
        if (termination.expired_every(static_cast<std::uint64_t>(attempts), 16)) {
          out_of_time = true;
          return false;
        }
        if (termination.capped(result.iterations)) break;
        ++result.iterations;
        const Vec<D> x = sampler.sample(rng, c_best);
        if (!checker.state_valid(x)) continue;
        p.add_state(x);
        ++added;
      }
      p.index_.clear();
      std::size_t n = 0;
      for (std::uint32_t i = 0; i < p.x_.size(); ++i) {
        if (poll_every(i + 1, 256)) return false;
        if (p.alive_[i]) {
          p.index_.insert(p.x_[i], i);
          ++n;
        }
      }
      k = static_cast<std::size_t>(
          std::ceil(p.params_.radius_factor * eit_star_k_constant(D) * std::log(double(n))));
      p.neighbours_.clear();  // neighbour lists are per batch
      std::fill(p.neighbour_batch_.begin(), p.neighbour_batch_.end(), 0u);
      return true;
    }

    // The k nearest alive states of i (i itself excluded), cached for the batch.
    std::pair<const std::uint32_t*, const std::uint32_t*> neighbours(std::uint32_t i) {
      if (p.neighbour_batch_[i] != batch) {
        p.index_.k_nearest(p.x_[i], k + 1, p.found_);
        p.neighbour_start_[i] = static_cast<std::uint32_t>(p.neighbours_.size());
        for (const auto& nb : p.found_)
          if (nb.id != i) p.neighbours_.push_back(nb.id);
        p.neighbour_end_[i] = static_cast<std::uint32_t>(p.neighbours_.size());
        p.neighbour_batch_[i] = batch;
      }
      const std::uint32_t* base = p.neighbours_.data();
      return {base + p.neighbour_start_[i], base + p.neighbour_end_[i]};
    }

    double full_effort(std::uint32_t a, std::uint32_t b) const {
      return motion_effort(checker, p.x_[a], p.x_[b], p.params_.effort_resolution);
    }

    enum class Sparse { valid, invalid, out_of_time };
    // The reverse search's check of edge i-j (the motion from j to i) at `sparse` evenly
    // spaced points. When the full check costs no more (motion_effort below `sparse`), the
    // edge gets the full check instead, and a valid edge is then known valid. A long sparse
    // check polls the deadline every kSparseChunk points.
    Sparse sparse_check(std::uint32_t i, std::uint32_t j) {
      const Vec<D>& a = p.x_[j];
      const Vec<D>& b = p.x_[i];
      if (sparse > full_effort(i, j)) {
        if (!checker.motion_valid(a, b)) return Sparse::invalid;
        p.valid_.insert(i, j);
        return Sparse::valid;
      }
      if (sparse <= kSparseChunk)
        return sparse_motion_valid(checker, a, b, sparse) ? Sparse::valid : Sparse::invalid;
      // Points first..last of the `sparse` points t = m / (sparse + 1), m = 1..sparse.
      const double step = 1.0 / (sparse + 1);
      for (int first = 1; first <= sparse; first += kSparseChunk) {
        if (expired()) return Sparse::out_of_time;
        const int last = std::min(sparse, first + kSparseChunk - 1);
        bool free = true;
        if constexpr (requires { checker.motion_valid_at(a, b, last); }) {
          // The chunk's points are the interior points of the sub-motion around them.
          free = sparse_motion_valid(checker, lerp(a, b, step * (first - 1)), lerp(a, b, step * (last + 1)),
                                     last - first + 1);
        } else {
          for (int m = first; m <= last && free; ++m) free = checker.state_valid(lerp(a, b, step * m));
        }
        if (!free) return Sparse::invalid;
      }
      return Sparse::valid;
    }

    // Effort still needed to certify edge a-b once it passed the sparse check.
    double remaining_effort(std::uint32_t a, std::uint32_t b) const {
      if (p.valid_.contains(a, b)) return 0.0;
      return std::max(0.0, full_effort(a, b) - sparse);
    }

    // Reverse search from the goal: A* over the RGG toward the start (key h + |x - start|,
    // consistent), each improving edge sparsely checked; computes cost-to-go h and
    // effort-to-go e. Before the first solution it pauses once the start is settled (the
    // forward search needs no more to find a path) and resumes when the forward search runs
    // dry; afterwards it runs to exhaustion, since the forward queue's cost keys need final
    // values (the bound c_best keeps that small).
    void start_reverse_search() {
      std::fill(p.h_.begin(), p.h_.end(), inf);
      std::fill(p.e_.begin(), p.e_.end(), inf);
      std::fill(p.reverse_parent_.begin(), p.reverse_parent_.end(), none);
      p.reverse_queue_.clear();
      p.h_[goal_id] = 0.0;
      p.e_[goal_id] = 0.0;
      p.reverse_queue_.push_back({distance(p.x_[goal_id], problem.start), 0.0, goal_id});
      advance_reverse_search(!std::isfinite(c_best));
    }

    void advance_reverse_search(bool pause_at_start) {
      auto& queue = p.reverse_queue_;
      while (!queue.empty()) {
        if (expired()) return;  // each pop costs a neighbour query: a clock read is cheap
        std::pop_heap(queue.begin(), queue.end(), later_reverse);
        const ReverseEntry top = queue.back();
        queue.pop_back();
        const std::uint32_t i = top.state;
        if (top.h != p.h_[i]) continue;
        if (i == start_id && pause_at_start) {
          queue.push_back(top);  // settled, but its edges are still to be relaxed on resume
          std::push_heap(queue.begin(), queue.end(), later_reverse);
          return;
        }
        const auto [first, last] = neighbours(i);
        for (const std::uint32_t* it = first; it != last; ++it) {
          // With a large radius factor a state has thousands of neighbours, each a check.
          if (poll_every(static_cast<std::uint64_t>(it - first) + 1, 16)) return;
          const std::uint32_t j = *it;
          const double h = p.h_[i] + distance(p.x_[i], p.x_[j]);
          if (h >= p.h_[j]) continue;
          if (distance(p.x_[j], problem.start) + h >= c_best) continue;  // cannot improve
          if (p.invalid_.contains(i, j)) continue;
          if (!p.valid_.contains(i, j)) {
            const Sparse check = sparse_check(i, j);
            if (check == Sparse::out_of_time) return;
            if (check == Sparse::invalid) {
              p.invalid_.insert(i, j);
              continue;
            }
          }
          p.h_[j] = h;
          p.e_[j] = p.e_[i] + remaining_effort(i, j);
          p.reverse_parent_[j] = i;
          queue.push_back({h + distance(p.x_[j], problem.start), h, j});
          std::push_heap(queue.begin(), queue.end(), later_reverse);
        }
      }
    }

    // Pushes the edges out of forward-tree state s that could improve the tree and the solution.
    void expand(std::uint32_t s) {
      const std::uint32_t vs = p.vertex_[s];
      const double gs = p.tree_.cost(vs);
      if (gs + distance(p.x_[s], problem.goal) >= c_best) return;
      const std::uint32_t parent = p.tree_.parent(vs);
      const auto [first, last] = neighbours(s);
      for (const std::uint32_t* it = first; it != last; ++it) {
        if (poll_every(static_cast<std::uint64_t>(it - first) + 1, 64)) return;
        const std::uint32_t t = *it;
        if (!std::isfinite(p.h_[t])) continue;  // the reverse search found no way on from t
        if (parent != CostTree<D>::none && p.tree_state_[parent] == t) continue;
        const double g = gs + distance(p.x_[s], p.x_[t]);
        if (p.vertex_[t] != none && g >= p.tree_.cost(p.vertex_[t])) continue;
        if (g + distance(p.x_[t], problem.goal) >= c_best) continue;
        if (p.invalid_.contains(s, t)) continue;
        const double cost_key = g + p.h_[t];
        const double effort_key = p.e_[t] + remaining_effort(s, t);
        if (std::isfinite(c_best))
          p.forward_queue_.push_back({cost_key, effort_key, s, t});
        else
          p.forward_queue_.push_back({effort_key, cost_key, s, t});
        std::push_heap(p.forward_queue_.begin(), p.forward_queue_.end(), later_forward);
      }
    }

    void refill_forward_queue() {
      p.forward_queue_.clear();
      for (std::uint32_t v = 0; v < p.tree_.size() && !expired(); ++v) expand(p.tree_state_[v]);
    }

    // Processes forward edges until the queue cannot improve the solution. True when the
    // search is over (straight-line cost reached or deadline).
    bool forward_search() {
      auto& queue = p.forward_queue_;
      for (;;) {
        if (expired()) return true;
        if (queue.empty()) {
          if (p.reverse_queue_.empty()) break;
          advance_reverse_search(false);  // states the paused reverse search had not reached
          refill_forward_queue();
          continue;
        }
        std::pop_heap(queue.begin(), queue.end(), later_forward);
        const ForwardEdge edge = queue.back();
        queue.pop_back();
        if (std::isfinite(c_best) && edge.key1 >= c_best) break;  // nothing left can improve
        const std::uint32_t s = edge.source, t = edge.target;
        const double g = p.tree_.cost(p.vertex_[s]) + distance(p.x_[s], p.x_[t]);
        if (p.vertex_[t] != none && g >= p.tree_.cost(p.vertex_[t])) continue;
        if (g + distance(p.x_[t], problem.goal) >= c_best) continue;
        if (!p.valid_.contains(s, t)) {
          if (p.invalid_.contains(s, t)) continue;
          if (!checker.motion_valid(p.x_[s], p.x_[t])) {
            p.invalid_.insert(s, t);
            if (p.reverse_parent_[s] == t) repair();
            continue;
          }
          p.valid_.insert(s, t);
        }
        if (p.vertex_[t] == none)
          p.add_vertex(t, s);
        else
          p.tree_.rewire(p.vertex_[t], p.vertex_[s]);
        if (p.vertex_[goal_id] != none && p.tree_.cost(p.vertex_[goal_id]) < c_best) {
          const bool first = !std::isfinite(c_best);
          c_best = p.tree_.cost(p.vertex_[goal_id]);
          p.tree_.path_to(p.vertex_[goal_id], result.path);
          record_improvement(result, clock);
          if (termination.reached(c_best)) return true;
          if (first) {  // from least effort to least cost, with final heuristics
            advance_reverse_search(false);
            refill_forward_queue();
            continue;
          }
        }
        if (t != goal_id) expand(t);
      }
      return false;
    }

    // A reverse-tree edge was invalid: densify the sparse checks, rerun the reverse search
    // and reorder the forward queue by the repaired heuristic.
    void repair() {
      const double grown = std::max(sparse + 1.0, std::ceil(p.params_.repair_factor * sparse));
      sparse = static_cast<int>(std::min(grown, static_cast<double>(kMaxSparseChecks)));
      start_reverse_search();
      refill_forward_queue();
    }
  };

  void reset(const Problem<D>& problem) {
    x_.clear();
    alive_.clear();
    vertex_.clear();
    h_.clear();
    e_.clear();
    reverse_parent_.clear();
    neighbour_batch_.clear();
    neighbour_start_.clear();
    neighbour_end_.clear();
    tree_.clear();
    tree_state_.clear();
    valid_.clear();
    invalid_.clear();
    add_state(problem.start);
    add_state(problem.goal);
    add_vertex(start_id, none);
  }

  void add_state(const Vec<D>& x) {
    x_.push_back(x);
    alive_.push_back(1);
    vertex_.push_back(none);
    h_.push_back(inf);
    e_.push_back(inf);
    reverse_parent_.push_back(none);
    neighbour_batch_.push_back(0);
    neighbour_start_.push_back(0);
    neighbour_end_.push_back(0);
  }

  void add_vertex(std::uint32_t state, std::uint32_t parent_state) {
    vertex_[state] =
        parent_state == none ? tree_.add_root(x_[state]) : tree_.add(x_[state], vertex_[parent_state]);
    tree_state_.push_back(state);
  }

  EitStarParams params_;
  // Per state (index 0 = start, 1 = goal, then samples).
  std::vector<Vec<D>> x_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> vertex_;  // forward-tree vertex, or none
  std::vector<double> h_, e_;          // reverse search: cost-to-go and effort-to-go
  std::vector<std::uint32_t> reverse_parent_;
  std::vector<std::uint32_t> neighbour_batch_, neighbour_start_, neighbour_end_;
  std::vector<std::uint32_t> neighbours_;
  // Forward tree (fully checked edges only) and the state of each of its vertices.
  CostTree<D> tree_;
  std::vector<std::uint32_t> tree_state_;
  EdgeSet valid_, invalid_;  // edges fully checked valid / found invalid (by any check)
  Index<D> index_;
  std::vector<IndexNeighbour> found_;
  std::vector<ForwardEdge> forward_queue_;
  std::vector<ReverseEntry> reverse_queue_;
};

}  // namespace replan
