#pragma once
// Resolved catalog values (every parameter of the planner's spec present) to each planner's
// parameter struct. One place for the mapping, shared by the 2D catalog and the arm's.
#include <cstdint>

#include "replan/planners/aorrtc.hpp"
#include "replan/planners/catalog.hpp"
#include "replan/planners/eit_star.hpp"
#include "replan/planners/rrt_connect.hpp"
#include "replan/planners/rrt_star.hpp"

namespace replan {

inline std::uint64_t max_iterations_param(const ParamValues& v) {
  return static_cast<std::uint64_t>(v.at("max_iterations"));
}

inline RrtConnectParams rrt_connect_params(const ParamValues& v, bool smoothed) {
  RrtConnectParams p;
  p.range = v.at("range");
  p.balance_ratio = v.at("balance_ratio");
  p.max_iterations = max_iterations_param(v);
  p.simplify = smoothed;
  if (smoothed) {
    p.simplifier.smoothing_passes = static_cast<int>(v.at("smoothing_passes"));
    p.simplifier.cut_fraction = v.at("cut_fraction");
  }
  return p;
}

inline RrtStarParams rrt_star_params(const ParamValues& v) {
  RrtStarParams p;
  p.range = v.at("range");
  p.rewire_factor = v.at("rewire_factor");
  p.goal_bias = v.at("goal_bias");
  p.informed = v.at("informed") != 0.0;
  p.max_iterations = max_iterations_param(v);
  return p;
}

// effort_resolution is optional: checkers that report their own motion effort (the arm's)
// have no use for it.
inline EitStarParams eit_star_params(const ParamValues& v) {
  EitStarParams p;
  p.batch_size = static_cast<int>(v.at("batch_size"));
  p.radius_factor = v.at("radius_factor");
  p.repair_factor = v.at("repair_factor");
  p.initial_sparse_checks = static_cast<int>(v.at("initial_sparse_checks"));
  if (auto it = v.find("effort_resolution"); it != v.end()) p.effort_resolution = it->second;
  p.max_iterations = max_iterations_param(v);
  return p;
}

inline AorrtcParams aorrtc_params(const ParamValues& v) {
  AorrtcParams p;
  p.range = v.at("range");
  p.balance_ratio = v.at("balance_ratio");
  p.cost_resamples = static_cast<int>(v.at("cost_resamples"));
  p.simplifier.smoothing_passes = static_cast<int>(v.at("smoothing_passes"));
  p.simplifier.cut_fraction = v.at("cut_fraction");
  p.max_iterations = max_iterations_param(v);
  return p;
}

}  // namespace replan
