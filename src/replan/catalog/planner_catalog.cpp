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
  static const std::vector<PlannerSpec> catalog = specs_of(planner_entries());
  return catalog;
}

const PlannerSpec& find_planner(const std::string& name) {
  if (const PlannerSpec* s = find_named(planner_catalog(), name)) return *s;
  if (name.rfind("ompl:", 0) == 0) {
#ifdef REPLAN_WITH_OMPL
    std::ostringstream ompl;
    for (const auto& s : planner_catalog())
      if (s.name.rfind("ompl:", 0) == 0) ompl << " " << s.name;
    throw Error("unknown OMPL planner '" + name + "' (available OMPL planners:" + ompl.str() + ")");
#else
    throw Error("planner '" + name +
                "': replan was built without OMPL (install libompl-dev, "
                "e.g. bash scripts/install-deps.sh, and configure with -DREPLAN_WITH_OMPL=AUTO or ON)");
#endif
  }
  return find_by_name(planner_catalog(), name, "planner", " ");
}

std::unique_ptr<QueryPlanner2D> make_planner(const std::string& name, const ParamValues& overrides) {
  find_planner(name);  // throws the errors for unknown names
  const PlannerEntry& e = *find_named(planner_entries(), name);
  return e.make(resolve_params(e.spec, overrides));
}

}  // namespace replan
