#pragma once
// The report of a results database, rebuilt from the database alone: the seed paper's Table I
// per budget (Markdown and LaTeX/booktabs, best value in bold), a timing table, the figures
// (drawn by scripts/figures.py with matplotlib from a JSON file of figure data written here)
// and report.md linking everything with the configuration and version.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/experiments/results.hpp"

namespace replan::experiments {

struct ReportRequest {
  std::string out_dir;
  bool figures = true;
  std::string python = "/usr/bin/python3";
  std::string figures_script;  // scripts/figures.py; "" = figures off
  std::vector<std::string> formats{"png", "svg", "pdf"};
};

struct ReportOutput {
  std::string report_md;              // path of report.md
  std::vector<std::string> files;     // every file written (relative to out_dir)
  std::string figures_problem;        // why figures are missing, "" when drawn
};

ReportOutput write_report(const Results& results, const ReportRequest& request);

// Pieces, for tests: the Table I of one budget as Markdown and as LaTeX, and the figure data.
std::string table_markdown(const Results& r, int budget);
std::string table_latex(const Results& r, int budget);
nlohmann::json figure_data(const Results& r, const std::vector<std::string>& formats);

// "1 ms", "0.1 ms", "50 ms", "2 s".
std::string budget_text(double seconds);

}  // namespace replan::experiments
