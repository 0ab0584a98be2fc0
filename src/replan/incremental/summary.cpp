#include "replan/incremental/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace replan {

void SummaryBuilder::add(const RunRecord& r) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  ++s_.runs;
  s_.successes += r.success ? 1 : 0;
  lengths_.push_back(r.success ? r.path_length : inf);
  times_.push_back(r.success ? r.solution_time : inf);
  queries_.push_back(r.success ? r.queries : inf);
  s_.total_queries += r.queries;
  s_.max_overrun = std::max(s_.max_overrun, r.max_overrun);
  s_.preempted_queries += r.preempted;
  for (const auto& q : r.query_records) {
    query_times_.push_back(q.planning_time);
    overruns_.push_back(q.overrun);
  }
}

Summary SummaryBuilder::finish() const {
  Summary s = s_;
  if (s.runs > 0) s.success_rate = static_cast<double>(s.successes) / s.runs;
  if (s.total_queries > 0) s.preempted_fraction = static_cast<double>(s.preempted_queries) / s.total_queries;
  s.median_path_length = median(lengths_);
  s.median_solution_time = median(times_);
  s.median_queries = median(queries_);
  s.median_query_time = median(query_times_);
  s.p99_overrun = overruns_.empty() ? 0.0 : quantile(overruns_, 0.99);
  return s;
}

Summary summarize(const std::vector<RunRecord>& runs) {
  SummaryBuilder b;
  for (const auto& r : runs) b.add(r);
  return b.finish();
}

}  // namespace replan
