// `replan experiment run | report | merge | export | status`: experiment files to a results
// database, and the database to Sabbadini et al.'s tables and figures.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/cli/figures.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/config.hpp"
#include "replan/experiments/csv_export.hpp"
#include "replan/experiments/database.hpp"
#include "replan/experiments/optimal_cost.hpp"
#include "replan/experiments/oracle_provider.hpp"
#include "replan/experiments/report.hpp"
#include "replan/experiments/results.hpp"
#include "replan/experiments/runner.hpp"
#include "replan/incremental/realtime.hpp"

namespace replan::cli {

namespace {

namespace ex = replan::experiments;
namespace fs = std::filesystem;

const char* kExperimentHelp =
    "usage:\n"
    "  replan experiment run FILE.toml --db RESULTS.sqlite [--jobs N] [--shard K/N] [--oracle]\n"
    "                       [--realtime] [--quiet]\n"
    "      run every run of the experiment not yet in the database (re-running resumes);\n"
    "      --jobs N runs N at once (recorded: wall-clock budgets then share the CPU);\n"
    "      --shard K/N runs the runs whose id % N == K - 1 (merge the shards afterwards);\n"
    "      --oracle also computes the exact optimum of every query and world (suboptimality\n"
    "      in the report; after each run, outside the timed planning)\n"
    "      --realtime pins each job to its own CPU (refusing more jobs than CPUs), tries\n"
    "      SCHED_FIFO and mlockall, says on stderr what it got and records it with the session\n"
    "  replan experiment report RESULTS.sqlite --out DIR [--no-figures] [--python EXE]\n"
    "                            [--figures-script FILE] [--formats png,svg,pdf] [--quiet]\n"
    "      DIR/report.md, Table I per budget (table-*.md, table-*.tex), figures/*.png (and\n"
    "      the vector copies --formats asks for: svg, pdf; slower)\n"
    "  replan experiment merge --out MERGED.sqlite SHARD.sqlite...\n"
    "      combine shard databases of one experiment\n"
    "  replan experiment export RESULTS.sqlite --csv DIR\n"
    "      every table as a flat CSV file\n"
    "  replan experiment status RESULTS.sqlite\n"
    "      finished and expected runs\n\n"
    "The experiment file format is described in docs/experiments.md.\n";

std::string join_command(const std::string& sub, const std::vector<std::string>& argv) {
  std::string s = "replan experiment " + sub;
  for (const auto& a : argv) s += " " + a;
  return s;
}

int run(const std::vector<std::string>& argv) {
  Args a("experiment run", argv, {"db", "jobs", "shard"}, {"help", "quiet", "oracle", "realtime"});
  if (a.has("help")) {
    std::cout << kExperimentHelp;
    return 0;
  }
  if (a.positional().size() != 1)
    throw Error("experiment run: expects exactly one experiment FILE (see 'replan experiment --help')");
  const std::string db = a.require("db");
  ex::RunnerOptions o;  // options first, then files
  o.jobs = a.integer<int>("jobs", 1, 1, 1024);
  if (auto s = a.get("shard")) o.shard = ex::parse_shard(*s);
  const ex::ExperimentConfig config = ex::load_experiment_file(a.positional()[0]);
  o.command = join_command("run", argv);
  const bool quiet = a.has("quiet");
  if (!quiet) {
    o.progress = &std::cerr;
    o.progress_bar = ::isatty(STDERR_FILENO) != 0;
  }
  if (a.has("realtime")) {
    const RealtimeSetup rt = enable_realtime(o.jobs, "experiment run");
    std::cerr << rt.description << "\n";  // even with --quiet: it qualifies every timing
    o.realtime = rt.description;
    if (o.jobs > 1) o.worker_cpus = rt.cpus;
  }
  if (o.jobs > 1 && !quiet)
    std::cerr << "experiment run: --jobs " << o.jobs
              << ": runs share the CPU, so wall-clock budgets are not those of a lone run (recorded with "
                 "every run)\n";
  // Suboptimality: with --oracle the visibility-graph oracle fills the optimal-cost columns
  // (experiments/optimal_cost.hpp), after each run and outside its timed planning.
  if (a.has("oracle")) ex::set_optimal_cost_provider(ex::oracle_cost_provider());
  const ex::RunnerResult r = ex::run_experiment(config, db, o);
  std::cout << config.name << ": " << r.ran << " runs done now, " << r.already_done << " found finished, "
            << r.runs_in_shard << " in "
            << (o.shard.count > 1
                    ? "shard " + std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count)
                    : std::string("the experiment"))
            << " (" << r.runs_total << " in all), " << r.seconds << " s -> " << db << "\n";
  if (r.queries > 0 && r.preempted_queries * 100 > r.queries)
    std::cerr << "experiment run: warning: " << r.preempted_queries << " of " << r.queries
              << " queries were preempted (wall time above CPU time by more than half the budget): the "
                 "machine's load distorts the timing; use --realtime or an idle machine\n";
  return 0;
}

int report(const std::vector<std::string>& argv) {
  Args a("experiment report", argv, {"out", "python", "figures-script", "formats"},
         {"help", "no-figures", "quiet"});
  if (a.has("help")) {
    std::cout << kExperimentHelp;
    return 0;
  }
  if (a.positional().size() != 1)
    throw Error("experiment report: expects exactly one RESULTS.sqlite (see 'replan experiment --help')");
  ex::ReportRequest req;
  req.out_dir = a.require("out");
  req.figures = !a.has("no-figures");
  if (auto f = a.get("formats")) {
    req.formats.clear();
    std::stringstream list(*f);
    for (std::string item; std::getline(list, item, ',');) {
      if (item != "png" && item != "svg" && item != "pdf")
        throw Error("experiment report: option '--formats': '" + printable(item) +
                    "' is not png, svg or pdf");
      req.formats.push_back(item);
    }
    if (req.formats.empty() || req.formats.front() != "png") {
      // report.md shows the PNGs: keep them first and always drawn.
      req.formats.erase(std::remove(req.formats.begin(), req.formats.end(), "png"), req.formats.end());
      req.formats.insert(req.formats.begin(), "png");
    }
  }
  if (!a.has("quiet")) req.progress = &std::cerr;
  req.draw_figures = figure_drawer(a.get("python").value_or("/usr/bin/python3"),
                                   find_figures_script(a.get("figures-script")), req.formats, req.progress);
  const ex::Results results = ex::load_results(a.positional()[0]);
  const ex::ReportOutput out = ex::write_report(results, req);
  for (std::size_t b = 0; b < results.budgets.size(); ++b)
    std::cout << "Planning budget " << ex::budget_text(results.budgets[b]) << "\n\n"
              << ex::table_markdown(results, static_cast<int>(b)) << "\n";
  if (!out.figures_problem.empty())
    std::cerr << "experiment report: warning: " << out.figures_problem << "\n";
  std::cout << "report: " << out.report_md << " (" << out.files.size() << " files in " << req.out_dir
            << ")\n";
  return 0;
}

int merge(const std::vector<std::string>& argv) {
  Args a("experiment merge", argv, {"out"}, {"help"});
  if (a.has("help")) {
    std::cout << kExperimentHelp;
    return 0;
  }
  if (a.positional().empty()) throw Error("experiment merge: expects one or more shard databases");
  const std::string out = a.require("out");
  for (const auto& in : a.positional()) {
    std::error_code ec;  // a path that cannot be looked up is not the output (opening it fails below)
    if (fs::equivalent(in, out, ec) && !ec)
      throw Error("experiment merge: '" + printable(in, 1000) + "' is the output database itself");
  }
  for (const auto& in : a.positional()) ex::ResultsDatabase::open_existing(in);  // all readable first
  ex::ResultsDatabase target = ex::ResultsDatabase::create(out);
  std::int64_t total = 0;
  for (const auto& in : a.positional()) {
    std::int64_t skipped = 0;
    const std::int64_t n = target.merge_from(in, skipped);
    total += n;
    std::cout << in << ": " << n << " runs merged"
              << (skipped ? ", " + std::to_string(skipped) + " already present" : "") << "\n";
  }
  std::cout << out << ": " << target.finished_run_ids().size() << " runs (" << total << " added)\n";
  return 0;
}

int export_csv(const std::vector<std::string>& argv) {
  Args a("experiment export", argv, {"csv"}, {"help"});
  if (a.has("help")) {
    std::cout << kExperimentHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw Error("experiment export: expects exactly one RESULTS.sqlite");
  const std::string dir = a.require("csv");
  const auto files = ex::export_csv(a.positional()[0], dir);
  std::cout << dir << ":";
  for (const auto& f : files) std::cout << " " << f;
  std::cout << "\n";
  return 0;
}

int status(const std::vector<std::string>& argv) {
  Args a("experiment status", argv, {}, {"help"});
  if (a.positional().size() != 1) throw Error("experiment status: expects exactly one RESULTS.sqlite");
  const ex::Results r = ex::load_results(a.positional()[0]);
  std::cout << r.name << ": " << r.runs.size() << " of " << r.expected_runs << " runs finished, "
            << r.total_queries << " queries, " << r.sessions.size() << " sessions\n";
  return 0;
}

}  // namespace

int experiment_command(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "help") {
    std::cout << kExperimentHelp;
    return argv.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "run") return run(rest);
  if (argv[0] == "report") return report(rest);
  if (argv[0] == "merge") return merge(rest);
  if (argv[0] == "export") return export_csv(rest);
  if (argv[0] == "status") return status(rest);
  throw Error("experiment: unknown subcommand '" + printable(argv[0]) +
              "' (run, report, merge, export, status)");
}

}  // namespace replan::cli
