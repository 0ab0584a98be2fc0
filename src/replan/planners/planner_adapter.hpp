#pragma once
// One adapter from any planner to a query-level interface with one virtual solve() per query
// (QueryPlanner2D in 2D, ArmPlanner on the arm): the interface's solve() fixes the dimension
// and the checker, the planner's own solve() is called directly, so its inner loops stay
// templates without virtual calls. Each catalog family only names its planner and table.
#include <memory>
#include <string>
#include <utility>

#include "replan/core/deadline.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/planner_spec.hpp"
#include "replan/planners/problem.hpp"

namespace replan {

namespace detail {
template <class F>
struct SolveOf;
template <class I, int D, class C>
struct SolveOf<PlanResult<D> (I::*)(const Problem<D>&, const C&, const Deadline&, Rng&)> {
  static constexpr int dimension = D;
  using Checker = C;
};
}  // namespace detail

template <class Interface, class Planner>
class PlannerAdapter final : public Interface {
  using Solve = detail::SolveOf<decltype(&Interface::solve)>;

 public:
  static constexpr int dimension = Solve::dimension;
  using Checker = typename Solve::Checker;

  template <class... Args>
  explicit PlannerAdapter(Args&&... args) : planner_(std::forward<Args>(args)...) {}

  // Planners that keep state across the queries of a run (RRT^X) forget it here.
  void begin_run() override {
    if constexpr (requires { planner_.begin_run(); }) planner_.begin_run();
  }
  PlanResult<dimension> solve(const Problem<dimension>& problem, const Checker& checker,
                              const Deadline& deadline, Rng& rng) override {
    return planner_.solve(problem, checker, deadline, rng);
  }

 private:
  Planner planner_;
};

// A catalog entry of `Interface` made from a planner and the function returning its
// ParamTable: the entry lists the table's parameters and makes the planner from the struct
// the table fills.
template <class Interface, class Planner, auto Table>
CatalogEntry<Interface> adapter_entry(std::string name, std::string display_name, std::string summary) {
  return {{std::move(name), std::move(display_name), std::move(summary), Table().specs()},
          [](const ParamValues& v) -> std::unique_ptr<Interface> {
            return std::make_unique<PlannerAdapter<Interface, Planner>>(Table().make(v));
          }};
}

}  // namespace replan
