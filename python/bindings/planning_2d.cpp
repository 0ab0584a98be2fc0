// 2D planners by name, one query at a time or whole incremental runs (simulate_run), with the
// records as numpy arrays. The GIL is released while a planner runs.
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "bindings.hpp"
#include "common.hpp"
#include "replan/catalog/planner_catalog.hpp"
#include "replan/core/deadline.hpp"
#include "replan/incremental/simulation.hpp"
#include "replan/incremental/summary.hpp"

namespace replan::python {

namespace {

// A 2D planner from the catalog with its resolved parameters. Each object is independent:
// Python threads may use different planners at once.
struct Planner2D {
  std::string name;
  ParamValues params;
  std::unique_ptr<QueryPlanner2D> planner;
  std::mutex busy;  // one solve at a time: threads sharing one planner take turns

  Planner2D(const std::string& n, const ParamValues& overrides)
      : name(find_planner(n).name),
        params(resolve_params(find_planner(n), overrides)),
        planner(make_planner(n, overrides)) {}
};

double checked_budget(double budget) {
  if (!(budget > 0.0)) throw py::value_error("argument 'budget': must be > 0 seconds (inf: no time limit)");
  return budget;
}

SimulationOptions simulation_options(double budget, int max_queries, double tau, double robot_speed,
                                     double sensor_range, bool record_queries) {
  SimulationOptions o;
  o.budget = checked_budget(budget);
  o.max_queries = max_queries;
  o.tau = tau;
  o.robot_speed = robot_speed;
  o.sensor_range = sensor_range;
  o.record_queries = record_queries;
  validate(o);
  return o;
}

// The view the simulator built for query `index` of `run`: the discs of queries
// [first_sensed_query, index] with the obstacles where they were when each was sensed.
SensedView query_view(const World& world, const RunRecord& run, int index) {
  if (index < 0 || index >= static_cast<int>(run.query_records.size()))
    throw py::value_error("argument 'index': query " + std::to_string(index) +
                          " is not recorded (the run has " + std::to_string(run.query_records.size()) +
                          " query records)");
  SensedView view(world.bounds);
  const QueryRecord& q = run.query_records[static_cast<std::size_t>(index)];
  for (int j = q.first_sensed_query; j <= index; ++j) {
    const QueryRecord& s = run.query_records[static_cast<std::size_t>(j)];
    const Disc disc{s.start, run.sensor_range};
    for (const auto& o : world.obstacles) view.add(o.at(s.robot_time), disc);
  }
  return view;
}

py::dict query_arrays(const RunRecord& run) {
  const std::size_t n = run.query_records.size();
  Path<2> starts;
  std::vector<double> robot_time, planning_time, uncounted, setup, overrun, followed_length;
  py::array_t<std::int64_t> first(static_cast<py::ssize_t>(n)), pieces(static_cast<py::ssize_t>(n)),
      iterations(static_cast<py::ssize_t>(n));
  py::list status;
  for (std::size_t i = 0; i < n; ++i) {
    const QueryRecord& q = run.query_records[i];
    starts.push_back(q.start);
    robot_time.push_back(q.robot_time);
    planning_time.push_back(q.planning_time);
    uncounted.push_back(q.uncounted_time);
    setup.push_back(q.setup_time);
    overrun.push_back(q.overrun);
    followed_length.push_back(q.followed_length);
    first.mutable_data()[i] = q.first_sensed_query;
    pieces.mutable_data()[i] = static_cast<std::int64_t>(q.sensed_pieces);
    iterations.mutable_data()[i] = static_cast<std::int64_t>(q.iterations);
    status.append(std::string(to_string(q.status)));
  }
  py::dict d;
  d["start"] = path_array<2>(starts);
  d["robot_time"] = vector_array(robot_time);
  d["first_sensed_query"] = first;
  d["sensed_pieces"] = pieces;
  d["planning_time"] = vector_array(planning_time);
  d["uncounted_time"] = vector_array(uncounted);
  d["setup_time"] = vector_array(setup);
  d["overrun"] = vector_array(overrun);
  d["status"] = status;
  d["iterations"] = iterations;
  d["followed_length"] = vector_array(followed_length);
  return d;
}

}  // namespace

void bind_planning_2d(py::module_& m) {
  m.def(
      "planner_names",
      [] {
        std::vector<std::string> names;
        for (const auto& s : planner_catalog()) names.push_back(s.name);
        return names;
      },
      "Every 2D planner of this build, by name.");
  m.def(
      "planner_info", [](const std::string& name) { return spec_dict(find_planner(name)); }, py::arg("name"),
      "A planner's name, paper name, summary and every parameter (type, default, range, meaning).");

  py::class_<Planner2D>(m, "Planner", R"(A 2D planner from the catalog (planner_names()) with parameter
overrides, e.g. Planner("aorrtc", {"range": 0.2}). Unknown names, unknown parameters and values
out of range raise ValueError naming them. Each object is independent of the others.)")
      .def(py::init([](const std::string& name, const py::handle& params) {
             return std::make_unique<Planner2D>(name, param_values(params, "params"));
           }),
           py::arg("name"), py::arg("params") = py::none())
      .def_readonly("name", &Planner2D::name)
      .def_property_readonly(
          "params", [](const Planner2D& p) { return param_dict(p.params); }, "Every parameter, resolved.")
      .def(
          "solve",
          [](Planner2D& p, const py::handle& start, const py::handle& goal, const SensedView& view,
             double budget, std::uint64_t seed) {
            Problem<2> problem{EuclideanSpace<2>(view.bounds()), point<2>(start, "start"),
                               point<2>(goal, "goal")};
            checked_budget(budget);
            PlanResult<2> r;
            double seconds = 0.0;
            {
              py::gil_scoped_release release;
              const std::lock_guard<std::mutex> lock(p.busy);
              Rng rng(seed);
              p.planner->begin_run();
              const Stopwatch watch;
              r = p.planner->solve(problem, view, Deadline::in(budget), rng);
              seconds = watch.seconds();
            }
            return solution<2>(r, seconds);
          },
          py::arg("start"), py::arg("goal"), py::arg("view"), py::arg("budget") = 0.001, py::arg("seed") = 0,
          R"(Plans one query in `view` within `budget` seconds of wall time (inf: until the planner's
own limit, e.g. max_iterations). The planner starts afresh, seeded by `seed`. Returns a Solution:
path (n, 2) float64, cost its length.)")
      .def("__repr__", [](const Planner2D& p) { return "<replan.Planner '" + p.name + "'>"; });

  py::class_<QueryRecord>(m, "Query",
                          "One query of a run: where it was posed, what the planner did, what was followed.")
      .def_readonly("index", &QueryRecord::index)
      .def_property_readonly("start", [](const QueryRecord& q) { return vec_array<2>(q.start); })
      .def_readonly("robot_time", &QueryRecord::robot_time)
      .def_readonly("first_sensed_query", &QueryRecord::first_sensed_query)
      .def_readonly("sensed_pieces", &QueryRecord::sensed_pieces)
      .def_readonly("planning_time", &QueryRecord::planning_time)
      .def_readonly("uncounted_time", &QueryRecord::uncounted_time)
      .def_readonly("setup_time", &QueryRecord::setup_time)
      .def_readonly("overrun", &QueryRecord::overrun)
      .def_property_readonly("status", [](const QueryRecord& q) { return std::string(to_string(q.status)); })
      .def_readonly("iterations", &QueryRecord::iterations)
      .def_property_readonly("planned", [](const QueryRecord& q) { return path_array<2>(q.planned); })
      .def_property_readonly("followed", [](const QueryRecord& q) { return path_array<2>(q.followed); })
      .def_readonly("followed_length", &QueryRecord::followed_length);

  py::class_<RunRecord>(m, "Run",
                        "One incremental run: its outcome, global metrics, global path and queries.")
      .def_readonly("seed", &RunRecord::seed)
      .def_property_readonly("outcome", [](const RunRecord& r) { return std::string(to_string(r.outcome)); })
      .def_readonly("success", &RunRecord::success)
      .def_readonly("path_length", &RunRecord::path_length)
      .def_readonly("solution_time", &RunRecord::solution_time)
      .def_readonly("queries", &RunRecord::queries)
      .def_readonly("max_overrun", &RunRecord::max_overrun)
      .def_readonly("sensor_range", &RunRecord::sensor_range)
      .def_property_readonly("global_path", [](const RunRecord& r) { return path_array<2>(r.global_path); })
      .def_readonly("query_records", &RunRecord::query_records, "Every query (empty unless record_queries).")
      .def_property_readonly(
          "query_arrays", &query_arrays,
          "The query records as numpy arrays (and a list of statuses), one entry per query.")
      .def("__repr__", [](const RunRecord& r) {
        return "<replan.Run seed=" + std::to_string(r.seed) + " " + std::string(to_string(r.outcome)) +
               " length=" + std::to_string(r.path_length) + " queries=" + std::to_string(r.queries) + ">";
      });

  m.def(
      "simulate_run",
      [](const World& world, Planner2D& planner, double budget, std::uint64_t seed, int max_queries,
         double tau, double robot_speed, double sensor_range, bool record_queries) {
        const SimulationOptions o =
            simulation_options(budget, max_queries, tau, robot_speed, sensor_range, record_queries);
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(planner.busy);
        return simulate_run(world, *planner.planner, o, seed);
      },
      py::arg("world"), py::arg("planner"), py::arg("budget") = 0.001, py::arg("seed") = 0,
      py::arg("max_queries") = 1000, py::arg("tau") = INFINITY, py::arg("robot_speed") = 1.0,
      py::arg("sensor_range") = 0.0, py::arg("record_queries") = true,
      R"(One incremental run: plan (budget seconds per query), follow the path to the edge of the sensed
area, sense, plan again, until the goal, a failed query or max_queries. sensor_range 0: the world's.)");

  m.def(
      "simulate_runs",
      [](const World& world, const std::string& planner, const py::handle& params, double budget, int runs,
         std::uint64_t seed, int jobs, int max_queries, double tau, double robot_speed, double sensor_range,
         bool record_queries) {
        const ParamValues overrides = param_values(params, "params");
        const SimulationOptions o =
            simulation_options(budget, max_queries, tau, robot_speed, sensor_range, record_queries);
        if (runs < 0) throw py::value_error("argument 'runs': must be >= 0");
        if (jobs < 1) throw py::value_error("argument 'jobs': must be >= 1");
        make_planner(planner, overrides);  // errors before any thread starts
        std::vector<RunRecord> out(static_cast<std::size_t>(runs));
        {
          py::gil_scoped_release release;
          // Run k always uses derive_seed(seed, k) and a planner of its own worker: the records do
          // not depend on jobs (except wall-clock budgets, which more jobs distort).
          std::vector<std::thread> workers;
          std::atomic<int> next{0};
          const auto work = [&] {
            std::unique_ptr<QueryPlanner2D> p = make_planner(planner, overrides);
            for (int k = next++; k < runs; k = next++)
              out[static_cast<std::size_t>(k)] =
                  simulate_run(world, *p, o, derive_seed(seed, static_cast<std::uint64_t>(k)));
          };
          for (int j = 1; j < std::min(jobs, std::max(runs, 1)); ++j) workers.emplace_back(work);
          work();
          for (auto& w : workers) w.join();
        }
        return out;
      },
      py::arg("world"), py::arg("planner"), py::arg("params") = py::none(), py::arg("budget") = 0.001,
      py::arg("runs") = 10, py::arg("seed") = 1, py::arg("jobs") = 1, py::arg("max_queries") = 1000,
      py::arg("tau") = INFINITY, py::arg("robot_speed") = 1.0, py::arg("sensor_range") = 0.0,
      py::arg("record_queries") = true,
      R"(Many runs of a planner (by name) in a world: run k uses the seed derive_seed(seed, k), as the
CLI and the experiments do. jobs > 1 runs them on that many threads (wall-clock budgets then
compete for cores). Returns a list of Run.)");

  m.def(
      "summarize_runs",
      [](const std::vector<RunRecord>& runs) {
        const Summary s = summarize(runs);
        py::dict d;
        d["runs"] = s.runs;
        d["successes"] = s.successes;
        d["success_rate"] = s.success_rate;
        d["median_path_length"] = s.median_path_length;
        d["median_solution_time"] = s.median_solution_time;
        d["median_queries"] = s.median_queries;
        d["total_queries"] = s.total_queries;
        d["median_query_time"] = s.median_query_time;
        d["max_overrun"] = s.max_overrun;
        d["p99_overrun"] = s.p99_overrun;
        return d;
      },
      py::arg("runs"), "Success rate and medians (failed runs count as +inf), as the CLI's summary.");

  m.def("derive_seed", &derive_seed, py::arg("master"), py::arg("index"),
        "The seed of run `index` of an experiment with master seed `master`.");
  m.def("query_view", &query_view, py::arg("world"), py::arg("run"), py::arg("index"),
        "The sensed view query `index` of `run` planned in, rebuilt exactly as the simulator built it.");
}

}  // namespace replan::python
