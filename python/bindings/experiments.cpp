// Experiments: files, running them into a results database (with progress), the statistics of
// a database and its report. Reading a database's rows as tables is pure Python
// (replan/results.py, the standard sqlite3 module).
#include <cmath>
#include <iostream>
#include <mutex>
#include <streambuf>

#include "bindings.hpp"
#include "common.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/oracle_provider.hpp"
#include "replan/experiments/report.hpp"
#include "replan/experiments/results.hpp"
#include "replan/experiments/runner.hpp"

namespace replan::python {

namespace ex = replan::experiments;

namespace {

// A stream whose every line goes to a Python callable (taking the GIL for it), from any thread.
// An exception the callable raises stops nothing: the experiment goes on, and it is re-raised
// when the call that used the stream returns.
class LineCallbackBuf : public std::streambuf {
 public:
  explicit LineCallbackBuf(py::function f) : f_(std::move(f)) {}
  void rethrow() {
    if (error_) {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return 0;
    std::lock_guard<std::mutex> lock(mutex_);
    if (c == '\n' || c == '\r') {
      flush_line();
    } else {
      line_ += static_cast<char>(c);
    }
    return c;
  }

 private:
  void flush_line() {
    if (line_.empty()) return;
    py::gil_scoped_acquire gil;
    try {
      f_(line_);
    } catch (py::error_already_set& e) {
      if (!error_) error_.emplace(std::move(e));
    }
    line_.clear();
  }
  py::function f_;
  std::string line_;
  std::mutex mutex_;
  std::optional<py::error_already_set> error_;
};

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::dict experiment_dict(const ex::ExperimentConfig& c) {
  py::dict d;
  d["name"] = c.name;
  d["description"] = c.description;
  d["file_path"] = c.file_path;
  d["seed"] = c.seed;
  d["runs"] = c.runs;
  d["budgets"] = c.budgets;
  py::list planners, worlds;
  for (const auto& p : c.planners) {
    py::dict pd;
    pd["name"] = p.name;
    pd["label"] = p.label;
    pd["params"] = param_dict(p.params);
    planners.append(pd);
  }
  for (const auto& w : c.worlds) {
    py::dict wd;
    wd["label"] = w.label;
    wd["source"] = w.source;
    wd["world_seed"] = w.world_seed;
    wd["set"] = w.set;
    wd["representative"] = w.representative;
    wd["runs"] = w.runs;
    wd["world_toml"] = world_to_toml(w.world);
    worlds.append(wd);
  }
  d["planners"] = planners;
  d["worlds"] = worlds;
  return d;
}

py::dict median_dict(const ex::MedianEstimate& m) {
  py::dict d;
  d["median"] = m.median;
  d["ci"] = py::make_tuple(m.ci.lo, m.ci.hi);
  d["n"] = m.n;
  return d;
}

py::dict cell_dict(const ex::CellStats& s) {
  py::dict d;
  d["runs"] = s.runs;
  d["successes"] = s.successes;
  d["success_rate"] = s.success_rate;
  d["success_ci"] = py::make_tuple(s.success_ci.lo, s.success_ci.hi);
  d["path_length"] = median_dict(s.path_length);
  d["solution_time"] = median_dict(s.solution_time);
  d["queries"] = median_dict(s.queries);
  d["suboptimality"] = s.suboptimality ? py::object(median_dict(*s.suboptimality)) : py::object(py::none());
  d["query_suboptimality"] =
      s.query_suboptimality ? py::object(median_dict(*s.query_suboptimality)) : py::object(py::none());
  d["success_curve"] = vector_array(s.success_curve);
  d["success_curve_ci"] = py::make_tuple(vector_array(s.curve_lo), vector_array(s.curve_hi));
  d["median_query_time"] = s.median_query_time;
  d["p99_overrun"] = s.p99_overrun;
  d["max_overrun"] = s.max_overrun;
  return d;
}

int index_of(const py::handle& key, std::size_t count, const std::vector<std::string>& names,
             const char* what) {
  if (PyIndex_Check(key.ptr()) && !py::isinstance<py::bool_>(key)) {  // int, numpy integers
    const long i = py::int_(py::reinterpret_borrow<py::object>(key)).cast<long>();
    if (i >= 0 && static_cast<std::size_t>(i) < count) return static_cast<int>(i);
    throw py::value_error(std::string("argument '") + what + "': index " + std::to_string(i) +
                          " is not in [0, " + std::to_string(count) + ")");
  }
  const std::string name = py::str(key);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw py::value_error(std::string("argument '") + what + "': no " + what + " '" + name +
                        "' (known: " + known + ")");
}

}  // namespace

void bind_experiments(py::module_& m) {
  py::class_<ex::ExperimentConfig>(m, "Experiment", R"(An experiment file: planners x worlds x budgets x runs,
a master seed and the simulation options (docs/experiments.md). Every default is filled in.)")
      .def_static(
          "from_file",
          [](const py::handle& path) { return ex::load_experiment_file(path_text(path, "path")); },
          py::arg("path"))
      .def_static("from_toml", &ex::parse_experiment_toml, py::arg("text"), py::arg("source") = "<string>",
                  py::arg("base_dir") = ".",
                  "An experiment from TOML text; world files resolve against base_dir.")
      .def_readonly("name", &ex::ExperimentConfig::name)
      .def_readonly("seed", &ex::ExperimentConfig::seed)
      .def_readonly("runs", &ex::ExperimentConfig::runs)
      .def_readonly("budgets", &ex::ExperimentConfig::budgets)
      .def_property_readonly(
          "total_runs", [](const ex::ExperimentConfig& c) { return ex::total_runs(c); },
          "Runs of the whole experiment.")
      .def("to_dict", &experiment_dict, "Name, seed, runs, budgets, planners and worlds as plain Python.")
      .def_property_readonly(
          "config", [](const ex::ExperimentConfig& c) { return json_to_python(ex::resolved_config_json(c)); },
          "The resolved configuration recorded with the results (a dict).")
      .def_property_readonly("config_hash", &ex::config_hash)
      .def("__repr__", [](const ex::ExperimentConfig& c) { return "<replan.Experiment '" + c.name + "'>"; });

  m.def(
      "run_experiment",
      [](const py::object& experiment, const py::handle& db_path, int jobs, const std::string& shard,
         const py::object& progress, bool oracle) {
        const std::string db = path_text(db_path, "db");
        const ex::ExperimentConfig config =
            py::isinstance<ex::ExperimentConfig>(experiment)
                ? experiment.cast<ex::ExperimentConfig>()
                : ex::load_experiment_file(path_text(experiment, "experiment"));
        if (jobs < 1 || jobs > 1024) throw py::value_error("argument 'jobs': must be in [1, 1024]");
        ex::RunnerOptions o;
        o.jobs = jobs;
        if (!shard.empty()) o.shard = ex::parse_shard(shard);
        o.command = "python: replan.run_experiment('" + config.file_path + "', '" + db +
                    "', jobs=" + std::to_string(jobs) + (shard.empty() ? "" : ", shard='" + shard + "'") +
                    ")";
        std::optional<LineCallbackBuf> buf;
        std::optional<std::ostream> stream;
        if (py::isinstance<py::function>(progress)) {
          buf.emplace(progress.cast<py::function>());
          stream.emplace(&*buf);
          o.progress = &*stream;
        } else if (PyObject_IsTrue(progress.ptr()) == 1) {
          o.progress = &std::cerr;
        }
        ex::set_optimal_cost_provider(oracle ? ex::oracle_cost_provider() : ex::OptimalCostProvider{});
        ex::RunnerResult r;
        {
          py::gil_scoped_release release;
          r = ex::run_experiment(config, db, o);
        }
        ex::set_optimal_cost_provider({});
        if (buf) buf->rethrow();
        py::dict d;
        d["runs_total"] = r.runs_total;
        d["runs_in_shard"] = r.runs_in_shard;
        d["already_done"] = r.already_done;
        d["ran"] = r.ran;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("experiment"), py::arg("db"), py::arg("jobs") = 1, py::arg("shard") = "",
      py::arg("progress") = true, py::arg("oracle") = false,
      R"(Runs an experiment (an Experiment or a file path) into the results database `db`: every run
not yet in it, so calling again resumes. shard "K/N" runs only that shard. progress: True (lines on
stderr), False, or a callable taking each progress line. oracle=True fills the optimal costs.
Returns a dict: runs_total, runs_in_shard, already_done, ran, seconds.)");

  py::class_<ex::Results>(m, "ResultsSummary", R"(A results database read back for statistics: its planners,
worlds and budgets and the statistics of Sabbadini et al. per cell and per world set.)")
      .def(py::init([](const py::handle& db_path) {
             const std::string db = path_text(db_path, "db");
             py::gil_scoped_release release;
             return ex::load_results(db);
           }),
           py::arg("db"))
      .def_readonly("name", &ex::Results::name)
      .def_readonly("config_hash", &ex::Results::config_hash)
      .def_readonly("budgets", &ex::Results::budgets)
      .def_readonly("expected_runs", &ex::Results::expected_runs)
      .def_property_readonly("finished_runs", [](const ex::Results& r) { return r.runs.size(); })
      .def_property_readonly("planners",
                             [](const ex::Results& r) {
                               std::vector<std::string> out;
                               for (const auto& p : r.planners) out.push_back(p.label);
                               return out;
                             })
      .def_property_readonly("worlds",
                             [](const ex::Results& r) {
                               std::vector<std::string> out;
                               for (const auto& w : r.worlds) out.push_back(w.label);
                               return out;
                             })
      .def_property_readonly(
          "config", [](const ex::Results& r) { return json_to_python(nlohmann::json::parse(r.config_json)); })
      .def(
          "world",
          [](const ex::Results& r, const py::handle& world) {
            std::vector<std::string> names;
            for (const auto& w : r.worlds) names.push_back(w.label);
            return r.worlds[static_cast<std::size_t>(index_of(world, r.worlds.size(), names, "world"))].world;
          },
          py::arg("world"), "The World of a world (label or index), as stored.")
      .def(
          "cell",
          [](const ex::Results& r, const py::handle& planner, const py::handle& world,
             const py::handle& budget) {
            std::vector<std::string> pn, wn, bn;
            for (const auto& p : r.planners) pn.push_back(p.label);
            for (const auto& w : r.worlds) wn.push_back(w.label);
            for (double b : r.budgets) bn.push_back(ex::budget_text(b));
            const int pi = index_of(planner, r.planners.size(), pn, "planner");
            const int wi = index_of(world, r.worlds.size(), wn, "world");
            int bi = -1;
            if (!PyIndex_Check(budget.ptr()) && !py::isinstance<py::str>(budget) &&
                PyNumber_Check(budget.ptr())) {
              // Seconds, e.g. 0.001 or numpy.float32(0.001): the budget equal to within float32 rounding.
              const double b = py::float_(py::reinterpret_borrow<py::object>(budget)).cast<double>();
              for (std::size_t i = 0; i < r.budgets.size(); ++i)
                if (std::abs(r.budgets[i] - b) <= 1e-6 * r.budgets[i]) bi = static_cast<int>(i);
              if (bi < 0)
                throw py::value_error("argument 'budget': no budget " + std::string(py::str(budget)));
            } else {
              bi = index_of(budget, r.budgets.size(), bn, "budget");
            }
            return cell_dict(ex::cell_stats(r, pi, wi, bi));
          },
          py::arg("planner"), py::arg("world"), py::arg("budget"),
          R"(Statistics of one planner x world x budget cell (labels or indices; a budget also as its
float in seconds): success rate with its exact (Clopper-Pearson) interval, medians with their
order-statistic intervals (failed runs count as +inf), success against queries.)");

  m.def(
      "_write_report",
      [](const py::handle& db_path, const py::handle& out_path, bool figures,
         const std::vector<std::string>& formats, const py::object& drawer, const py::object& progress) {
        const std::string db = path_text(db_path, "db"), out_dir = path_text(out_path, "out_dir");
        ex::Results results;
        {
          py::gil_scoped_release release;
          results = ex::load_results(db);
        }
        ex::ReportRequest req;
        req.out_dir = out_dir;
        req.figures = figures;
        req.formats = formats;
        if (!drawer.is_none()) {
          req.draw_figures = [drawer](const std::string& json, const std::string& dir) {
            py::gil_scoped_acquire gil;
            return drawer(json, dir).cast<std::string>();
          };
        }
        std::optional<LineCallbackBuf> buf;
        std::optional<std::ostream> stream;
        if (py::isinstance<py::function>(progress)) {
          buf.emplace(progress.cast<py::function>());
          stream.emplace(&*buf);
          req.progress = &*stream;
        }
        ex::ReportOutput out;
        {
          py::gil_scoped_release release;
          out = ex::write_report(results, req);
        }
        if (buf) buf->rethrow();
        py::dict d;
        d["report_md"] = out.report_md;
        d["files"] = out.files;
        d["figures_problem"] = out.figures_problem;
        return d;
      },
      py::arg("db"), py::arg("out_dir"), py::arg("figures"), py::arg("formats"), py::arg("drawer"),
      py::arg("progress"));
}

}  // namespace replan::python
