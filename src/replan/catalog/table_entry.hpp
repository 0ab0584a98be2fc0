#pragma once
// A 2D catalog entry made from a planner template and its parameter table.
#include <memory>
#include <string>

#include "replan/incremental/query_planner.hpp"

namespace replan {

// The planner template instantiated for the 2D sensed view, behind the query-level interface.
template <class Planner>
class Planner2D final : public QueryPlanner2D {
 public:
  template <class Params>
  explicit Planner2D(const Params& p) : planner_(p) {}
  void begin_run() override {
    if constexpr (requires { planner_.begin_run(); }) planner_.begin_run();
  }
  PlanResult<2> solve(const Problem<2>& problem, const SensedView& view, const Deadline& deadline,
                      Rng& rng) override {
    return planner_.solve(problem, view, deadline, rng);
  }

 private:
  Planner planner_;
};

// `Table` returns the planner's ParamTable: the entry lists its parameters and makes the
// planner from the struct the table fills.
template <class Planner, auto Table>
PlannerEntry table_entry(std::string name, std::string display_name, std::string summary) {
  return {{std::move(name), std::move(display_name), std::move(summary), Table().specs()},
          [](const ParamValues& v) -> std::unique_ptr<QueryPlanner2D> {
            return std::make_unique<Planner2D<Planner>>(Table().make(v));
          }};
}

}  // namespace replan
