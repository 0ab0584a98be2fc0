#include "replan/incremental/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace replan {

Summary summarize(const std::vector<RunRecord>& runs) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Summary s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> lengths, times, queries, query_times, overruns;
  for (const auto& r : runs) {
    s.successes += r.success ? 1 : 0;
    lengths.push_back(r.success ? r.path_length : inf);
    times.push_back(r.success ? r.solution_time : inf);
    queries.push_back(r.success ? r.queries : inf);
    s.total_queries += r.queries;
    s.max_overrun = std::max(s.max_overrun, r.max_overrun);
    for (const auto& q : r.query_records) {
      query_times.push_back(q.planning_time);
      overruns.push_back(q.overrun);
    }
  }
  if (s.runs > 0) s.success_rate = static_cast<double>(s.successes) / s.runs;
  s.median_path_length = median(lengths);
  s.median_solution_time = median(times);
  s.median_queries = median(queries);
  s.median_query_time = median(query_times);
  s.p99_overrun = overruns.empty() ? 0.0 : quantile(overruns, 0.99);
  return s;
}

}  // namespace replan
