#include "replan/catalog/planner_catalog.hpp"

#include <sstream>

#include "replan/core/error.hpp"
#ifdef REPLAN_WITH_OMPL
#include "replan/ompl/ompl_entries.hpp"
#endif

namespace replan {

const std::vector<PlannerEntry>& planner_entries() {
  static const std::vector<PlannerEntry> entries = [] {
    std::vector<PlannerEntry> all;
    // One line per planner family, in the order `replan --help` lists them.
    for (auto family : {rrt_connect_entries, asao_entries, rrtx_entries, oracle_entries})
      for (auto& e : family()) all.push_back(std::move(e));
#ifdef REPLAN_WITH_OMPL
    for (auto& e : ompl_entries()) all.push_back(std::move(e));  // src/replan/ompl/
#endif
    return all;
  }();
  return entries;
}

const std::vector<PlannerSpec>& planner_catalog() {
  static const std::vector<PlannerSpec> catalog = [] {
    std::vector<PlannerSpec> specs;
    for (const auto& e : planner_entries()) specs.push_back(e.spec);
    return specs;
  }();
  return catalog;
}

const PlannerSpec& find_planner(const std::string& name) {
  for (const auto& s : planner_catalog())
    if (s.name == name) return s;
  if (name.rfind("ompl:", 0) == 0) {
#ifdef REPLAN_WITH_OMPL
    std::ostringstream ompl;
    for (const auto& s : planner_catalog())
      if (s.name.rfind("ompl:", 0) == 0) ompl << " " << s.name;
    throw Error("unknown OMPL planner '" + name + "' (available OMPL planners:" + ompl.str() + ")");
#else
    throw Error("planner '" + name + "': replan was built without OMPL (install libompl-dev, "
                "e.g. bash scripts/install-deps.sh, and configure with -DREPLAN_WITH_OMPL=AUTO or ON)");
#endif
  }
  std::ostringstream known;
  for (const auto& s : planner_catalog()) known << " " << s.name;
  throw Error("unknown planner '" + name + "' (known:" + known.str() + ")");
}

std::unique_ptr<QueryPlanner2D> make_planner(const std::string& name, const ParamValues& overrides) {
  const PlannerSpec& spec = find_planner(name);
  const ParamValues v = resolve_params(spec, overrides);
  for (const auto& e : planner_entries())
    if (e.spec.name == name) return e.make(v);
  throw Error("planner '" + name + "' is in the catalog but has no factory");
}

}  // namespace replan
