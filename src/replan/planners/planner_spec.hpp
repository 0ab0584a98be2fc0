#pragma once
// A planner as front ends see it: its name, the paper's name, a summary and every parameter
// with its default, range and meaning. The 2D catalog (catalog/planner_catalog.hpp) and the
// arm's (arm/arm_planners.hpp) both list planners this way, as CatalogEntry lists.
#include <concepts>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "replan/core/error.hpp"
#include "replan/planners/param_table.hpp"

namespace replan {

struct PlannerSpec {
  std::string name;          // command-line name, e.g. "rrt-connect-smoothed"
  std::string display_name;  // the paper's name, e.g. "RRT-Connect (smoothed)"
  std::string summary;
  std::vector<ParamSpec> params;
};

// A catalog entry: the planner's specification and how to make one behind the query-level
// interface from resolved values (every parameter of the spec present).
template <class Interface>
struct CatalogEntry {
  PlannerSpec spec;
  std::unique_ptr<Interface> (*make)(const ParamValues& resolved);
};

template <class Entry>
const PlannerSpec& spec_of(const Entry& e) {
  if constexpr (std::same_as<Entry, PlannerSpec>)
    return e;
  else
    return e.spec;
}

// The specs of a catalog's entries, in order.
template <class Entry>
std::vector<PlannerSpec> specs_of(const std::vector<Entry>& entries) {
  std::vector<PlannerSpec> specs;
  specs.reserve(entries.size());
  for (const Entry& e : entries) specs.push_back(spec_of(e));
  return specs;
}

// The entry (or spec) named `name`, or nullptr.
template <class Entry>
const Entry* find_named(const std::vector<Entry>& entries, std::string_view name) {
  for (const Entry& e : entries)
    if (spec_of(e).name == name) return &e;
  return nullptr;
}

// The entry named `name`; throws replan::Error "unknown <what> 'name' (known: a<sep>b...)".
template <class Entry>
const Entry& find_by_name(const std::vector<Entry>& entries, const std::string& name, const std::string& what,
                          std::string_view separator) {
  if (const Entry* e = find_named(entries, name)) return *e;
  std::string known;
  for (const Entry& e : entries) {
    if (!known.empty()) known += separator;
    known += spec_of(e).name;
  }
  throw Error("unknown " + what + " '" + name + "' (known: " + known + ")");
}

// Defaults overridden by `overrides`; throws replan::Error for an unknown parameter name or a
// value outside its range.
inline ParamValues resolve_params(const PlannerSpec& spec, const ParamValues& overrides) {
  ParamValues values;
  for (const auto& p : spec.params) values[p.name] = ParamValue::of_type(p.type, p.default_value);
  for (const auto& [name, value] : overrides) {
    const ParamSpec* found = nullptr;
    for (const auto& p : spec.params)
      if (p.name == name) found = &p;
    if (found == nullptr) {
      std::ostringstream known;
      for (const auto& p : spec.params) known << " " << p.name;
      throw Error("planner '" + spec.name + "': unknown parameter '" + name + "' (known:" + known.str() +
                  ")");
    }
    check_param_value(spec.name, *found, value.real());
    values[name] = ParamValue::of_type(found->type, value.real());
  }
  return values;
}

}  // namespace replan
