#pragma once
// The report of a results database, rebuilt from the database alone: Sabbadini et al.'s Table I
// per budget (Markdown and LaTeX/booktabs, best value in bold), a timing table, the figures
// (figure data written here as JSON; the caller draws them, e.g. with scripts/figures.py) and
// report.md linking everything with the configuration and version.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/experiments/results.hpp"

namespace replan::experiments {

// Draws every figure of the figure data file `figures_json` into `figure_dir` as
// <file>.<format> for the request's formats; returns "" when drawn, else why not. The library
// starts no processes: the caller (the CLI) supplies this.
using FigureDrawer =
    std::function<std::string(const std::string& figures_json, const std::string& figure_dir)>;

struct ReportRequest {
  std::string out_dir;
  bool figures = true;                      // false: no figure data and no figures
  FigureDrawer draw_figures;                // empty: figure data only
  std::vector<std::string> formats{"png"};  // png first: report.md shows the PNGs
  std::ostream* progress = nullptr;         // one line per step of the report (nullptr: none)
};

struct ReportOutput {
  std::string report_md;           // path of report.md
  std::vector<std::string> files;  // every file written (relative to out_dir)
  std::string figures_problem;     // why figures are missing, "" when drawn
};

ReportOutput write_report(const Results& results, const ReportRequest& request);

// Pieces, for tests: the Table I of one budget as Markdown and as LaTeX, and the figure data.
std::string table_markdown(const Results& r, int budget);
std::string table_latex(const Results& r, int budget);
nlohmann::json figure_data(const Results& r);

// The warning paragraph at the top of the report when more than 1% of the queries with recorded
// CPU times were preempted (their timing measures the machine's load); "" otherwise.
std::string preemption_warning(const Results& r);

// "1 ms", "0.1 ms", "50 ms", "2 s".
std::string budget_text(double seconds);

}  // namespace replan::experiments
