#include "replan/experiments/runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include "replan/core/deadline.hpp"
#include "replan/core/error.hpp"
#include "replan/core/progress.hpp"
#include "replan/incremental/realtime.hpp"
#include "replan/incremental/records_json.hpp"

namespace replan::experiments {

RunOptima compute_optima(const World& world, const RunRecord& run,
                         const std::optional<OptimalCost>& world_cost) {
  RunOptima out;
  out.world = world_cost;
  const auto& provider = optimal_cost_provider();
  if (!provider.query) return out;
  SensedView view(world.bounds);
  int view_first = -1, view_last = -1;  // the sensed queries the view holds
  for (const auto& q : run.query_records) {
    // The view of queries [first, index] is that of [first, index - 1] plus query index's
    // disc (the same add() calls in the same order): rebuilding it at every query would be
    // quadratic in a run's queries (up to 1000).
    int from = q.first_sensed_query;
    if (from == view_first && view_last == q.index - 1)
      from = q.index;
    else
      view.clear();
    view_first = q.first_sensed_query;
    view_last = q.index;
    for (int j = from; j <= q.index; ++j) {
      const auto& sensed = run.query_records[static_cast<std::size_t>(j)];
      const Disc disc{sensed.start, run.sensor_range};
      for (const auto& o : world.obstacles) view.add(o.at(sensed.robot_time), disc);
    }
    out.queries.push_back(provider.query(view, q.start, world.goal));
  }
  return out;
}

RunnerResult run_experiment(const ExperimentConfig& config, const std::string& db_path,
                            const RunnerOptions& options) {
  if (options.jobs < 1 || options.jobs > 1024) throw Error("option '--jobs': must be in [1, 1024]");
  if (options.shard.count < 1 || options.shard.index < 1 || options.shard.index > options.shard.count)
    throw Error("option '--shard': must be K/N with 1 <= K <= N");
  // Runs are found by id (RunIndex), never listed: an experiment of millions of runs keeps
  // only the finished ids in memory.
  const RunIndex index(config);
  ResultsDatabase db = ResultsDatabase::open_for(db_path, config);
  const std::set<std::int64_t> done = db.finished_run_ids();
  const std::int64_t total = index.size();
  const std::int64_t first = options.shard.index - 1, step = options.shard.count;  // ids first + j * step
  RunnerResult result;
  result.runs_total = total;
  result.runs_in_shard = first < total ? (total - 1 - first) / step + 1 : 0;
  for (const std::int64_t id : done)
    if (id >= 0 && id < total && in_shard(id, options.shard)) ++result.already_done;
  const std::int64_t todo = result.runs_in_shard - result.already_done;
  if (todo <= 0) return result;

  SessionInfo info;
  info.replan_version = replan_version();
  info.machine = machine_description();
  info.jobs = options.jobs;
  info.shard = options.shard.count > 1
                   ? std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count)
                   : "";
  info.command = options.command;
  info.realtime = options.realtime;
  const std::int64_t session = db.start_session(info);

  const auto& provider = optimal_cost_provider();
  std::map<int, std::optional<OptimalCost>> world_costs;  // computed once per world
  std::mutex mutex;                   // guards the database, world_costs, progress and errors
  std::atomic<std::int64_t> next{0};  // the next shard position j
  std::int64_t finished = 0;
  std::exception_ptr error;
  Progress progress(options.progress, options.progress_bar, todo, "runs");
  const Stopwatch watch;

  if (!options.worker_cpus.empty() && options.worker_cpus.size() < static_cast<std::size_t>(options.jobs))
    throw Error("experiment run: " + std::to_string(options.worker_cpus.size()) + " CPUs for " +
                std::to_string(options.jobs) + " jobs");
  std::int64_t queries = 0, preempted = 0;
  auto worker = [&](int job) {
    if (!options.worker_cpus.empty()) {
      const std::string why = pin_current_thread(options.worker_cpus[static_cast<std::size_t>(job)]);
      if (!why.empty() && options.progress) {
        std::lock_guard<std::mutex> lock(mutex);
        *options.progress << "experiment run: realtime: worker " << job << " not pinned to CPU "
                          << options.worker_cpus[static_cast<std::size_t>(job)] << " (" << why << ")\n";
      }
    }
    std::vector<std::unique_ptr<QueryPlanner2D>> planners;
    for (const auto& p : config.planners) planners.push_back(make_planner(p.name, p.params));
    for (;;) {
      const std::int64_t j = next.fetch_add(1);
      if (j > (total - 1 - first) / step) return;
      const std::int64_t id = first + j * step;
      if (done.count(id)) continue;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (error) return;
      }
      try {
        const RunKey k = index.key(id);
        const auto& w = config.worlds[static_cast<std::size_t>(k.world)];
        SimulationOptions so = config.options;
        so.budget = config.budgets[static_cast<std::size_t>(k.budget)];
        so.record_queries = true;
        const RunRecord run =
            simulate_run(w.world, *planners[static_cast<std::size_t>(k.planner)], so, k.seed);
        std::optional<RunOptima> optima;
        if (!provider.empty()) {
          std::optional<OptimalCost> wc;
          {
            std::lock_guard<std::mutex> lock(mutex);
            auto it = world_costs.find(k.world);
            if (it == world_costs.end())
              it =
                  world_costs.emplace(k.world, provider.world ? provider.world(w.world) : std::nullopt).first;
            wc = it->second;
          }
          optima = compute_optima(w.world, run, wc);
        }
        std::lock_guard<std::mutex> lock(mutex);
        db.store_run(k, run, session, options.jobs, optima ? &*optima : nullptr);
        ++finished;
        queries += run.queries;
        preempted += run.preempted;
        progress.update(finished);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };

  if (options.jobs == 1) {
    worker(0);
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < options.jobs; ++j) threads.emplace_back(worker, j);
    for (auto& t : threads) t.join();
  }
  progress.update(finished, true);
  if (error) std::rethrow_exception(error);
  result.ran = finished;
  result.queries = queries;
  result.preempted_queries = preempted;
  result.seconds = watch.seconds();
  return result;
}

}  // namespace replan::experiments
