#pragma once
// Per-run-set statistics of Sabbadini et al.: success rate and the medians of global path
// length, global solution time and queries, where failed runs count as infinite (a median
// that falls on a failure is infinite). Also the deadline overrun the planners achieved.
#include <vector>

#include "replan/core/statistics.hpp"
#include "replan/incremental/simulation.hpp"

namespace replan {

struct Summary {
  int runs = 0;
  int successes = 0;
  double success_rate = 0.0;        // 0-1
  double median_path_length = 0.0;  // +inf when the median falls on failed runs
  double median_solution_time = 0.0;
  double median_queries = 0.0;
  int total_queries = 0;
  double median_query_time = 0.0;  // over every query of every run
  double max_overrun = 0.0;        // worst planning_time - budget over every query
  double p99_overrun = 0.0;
  int preempted_queries = 0;        // queries whose wall time exceeded CPU time by > budget / 2
  double preempted_fraction = 0.0;  // of total_queries
};

// summarize() one run at a time: add() keeps only the numbers the medians need (three per run
// and two per query), not the runs' paths and query records, so that a run set of any size
// is summarized without holding its runs. finish() equals summarize() of the runs added.
class SummaryBuilder {
 public:
  void add(const RunRecord& run);
  Summary finish() const;

 private:
  Summary s_;
  std::vector<double> lengths_, times_, queries_, query_times_, overruns_;
};

Summary summarize(const std::vector<RunRecord>& runs);

}  // namespace replan
