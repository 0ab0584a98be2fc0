#include "replan/benchmarks/vs_ompl.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace replan {

namespace {

std::string number_text(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

std::vector<VsOmplPair> vs_ompl_default_pairs() {
  return {
      {"rrt-connect", "ompl:RRTConnect", "same algorithm"},
      {"rrt-star", "ompl:RRTstar", "same algorithm"},
      {"rrt-star", "ompl:InformedRRTstar", "informed variant"},
      {"eit-star", "ompl:AITstar", "OMPL 1.5.2 has no EIT*: AIT*, its predecessor"},
      {"eit-star", "ompl:BITstar", "OMPL 1.5.2 has no EIT*: BIT*"},
      {"aorrtc", "ompl:ABITstar", "OMPL 1.5.2 has no AORRTC: ABIT*, its fastest-converging planner"},
  };
}

std::vector<std::string> vs_ompl_planners(const std::vector<VsOmplPair>& pairs) {
  std::vector<std::string> out;
  auto add = [&](const std::string& n) {
    for (const auto& o : out)
      if (o == n) return;
    out.push_back(n);
  };
  for (const auto& p : pairs) add(p.replan);
  for (const auto& p : pairs) add(p.ompl);
  return out;
}

std::vector<VsOmplRow> vs_ompl_rows(const std::vector<ConvergenceCell>& cells,
                                    const std::vector<VsOmplPair>& pairs) {
  std::vector<VsOmplRow> rows;
  for (const ConvergenceCell& a : cells)
    for (const VsOmplPair& p : pairs) {
      if (a.planner != p.replan) continue;
      for (const ConvergenceCell& b : cells)
        if (b.planner == p.ompl && b.group == a.group && b.knowledge == a.knowledge)
          rows.push_back({a.group, a.knowledge, p, a, b});
    }
  return rows;
}

double vs_ompl_ratio(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b) || b == 0.0) return std::numeric_limits<double>::infinity();
  return a / b;
}

std::string vs_ompl_markdown(const std::vector<VsOmplRow>& rows, const ConvergenceOptions& options) {
  std::ostringstream o;
  const std::string tol = number_text(options.tolerance, "%g");
  o << "| queries | replan | OMPL | solved replan / OMPL | final cost/optimum replan / OMPL (ratio) | first "
       "solution replan / OMPL (ratio) | time to "
    << tol << "x optimum replan / OMPL (ratio) |\n|---|---|---|---|---|---|---|\n";
  for (const VsOmplRow& r : rows) {
    const double ca = r.replan.median_ratio_at.back(), cb = r.ompl.median_ratio_at.back();
    const double fa = r.replan.median_first_time, fb = r.ompl.median_first_time;
    const double ta = r.replan.median_time_to_tolerance, tb = r.ompl.median_time_to_tolerance;
    o << "| " << r.group << ", " << r.knowledge << " | " << r.pair.replan << " | " << r.pair.ompl << " | "
      << number_text(100 * r.replan.success, "%.0f%%") << " / " << number_text(100 * r.ompl.success, "%.0f%%")
      << " | " << number_text(ca, "%.4f") << " / " << number_text(cb, "%.4f") << " ("
      << number_text(vs_ompl_ratio(ca, cb), "%.3f") << ") | " << format_duration(fa) << " / "
      << format_duration(fb) << " (" << number_text(vs_ompl_ratio(fa, fb), "%.3g") << ") | "
      << format_duration(ta) << " / " << format_duration(tb) << " ("
      << number_text(vs_ompl_ratio(ta, tb), "%.3g") << ") |\n";
  }
  bool any_invalid = false;
  for (const VsOmplRow& r : rows)
    if (r.ompl.invalid > 0 || r.replan.invalid > 0) any_invalid = true;
  if (any_invalid) {
    o << "\nInvalid paths (counted as failures):";
    for (const VsOmplRow& r : rows)
      o << " " << r.pair.replan << " " << r.replan.invalid << ", " << r.pair.ompl << " " << r.ompl.invalid
        << ";";
    o << "\n";
  }
  return o.str();
}

}  // namespace replan
