#pragma once
// `replan bench vs-ompl`: replan's planners against their nearest OMPL counterparts (the OMPL
// bridge, ompl:*) on the same single queries, through the convergence benchmark's machinery
// (benchmarks/convergence.hpp): success, median final cost over the exact optimum (the best
// found by the end of the budget), median time to a first solution and to 1.01x the best known cost, and the
// replan / OMPL ratio of each.
#include <string>
#include <vector>

#include "replan/benchmarks/convergence.hpp"

namespace replan {

struct VsOmplPair {
  std::string replan;  // catalog name, e.g. "eit-star"
  std::string ompl;    // e.g. "ompl:AITstar"
  std::string note;    // why this pair (OMPL 1.5.2 has no EIT* or AORRTC)
};

// rrt-connect / RRTConnect, rrt-star / RRTstar and InformedRRTstar, eit-star / AITstar and
// BITstar, aorrtc / ABITstar.
std::vector<VsOmplPair> vs_ompl_default_pairs();

struct VsOmplRow {
  std::string group, knowledge;
  VsOmplPair pair;
  ConvergenceCell replan, ompl;  // the convergence cells of both planners on these queries
};

// The planners to run for `pairs` (each once).
std::vector<std::string> vs_ompl_planners(const std::vector<VsOmplPair>& pairs);
// Pairs up the cells of the same group and knowledge; the last checkpoint is the final cost.
std::vector<VsOmplRow> vs_ompl_rows(const std::vector<ConvergenceCell>& cells,
                                    const std::vector<VsOmplPair>& pairs);
// a / b, or inf when either is not finite or b is 0 (shown as "-").
double vs_ompl_ratio(double a, double b);
std::string vs_ompl_markdown(const std::vector<VsOmplRow>& rows, const ConvergenceOptions& options);

}  // namespace replan
