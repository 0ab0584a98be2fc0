#pragma once
// The parameter table of each planner's parameter struct, shared by the 2D catalog and the
// arm's (which overrides some defaults on the same tables).
#include "replan/planners/aorrtc.hpp"
#include "replan/planners/eit_star.hpp"
#include "replan/planners/param_table.hpp"
#include "replan/planners/rrt_connect.hpp"
#include "replan/planners/rrt_star.hpp"
#include "replan/planners/rrtx.hpp"

namespace replan {

// range and balance_ratio, as RRT-Connect and AORRTC share them.
template <class P>
ParamTable<P> connect_table(P defaults = {}) {
  ParamTable<P> t(defaults);
  t.template add<&P::range>("range", 1e-9, 1e9, "longest edge added by one extension step");
  t.template add<&P::balance_ratio>(
      "balance_ratio", 1.0, 1e9,
      "grow the smaller tree while the tree sizes differ by more than this factor");
  return t;
}

inline const ParamTable<RrtConnectParams>& rrt_connect_table() {
  static const ParamTable<RrtConnectParams> t = connect_table<RrtConnectParams>().max_iterations();
  return t;
}

inline const ParamTable<RrtConnectParams>& rrt_connect_smoothed_table() {
  static const ParamTable<RrtConnectParams> t =
      ParamTable(rrt_connect_table())
          .with_defaults([](RrtConnectParams& p) {
            p.simplify = true;
            p.simplifier.smoothing_passes = 2;
          })
          .simplifier("corner-cutting (B-spline) passes after shortcutting; each new segment is checked");
  return t;
}

inline const ParamTable<RrtStarParams>& rrt_star_table() {
  static const ParamTable<RrtStarParams> t =
      ParamTable<RrtStarParams>()
          .add<&RrtStarParams::range>("range", 1e-9, 1e9, "longest edge added by one extension")
          .add<&RrtStarParams::rewire_factor>(
              "rewire_factor", 1e-3, 1e3,
              "f in k = ceil(f * 2^(d+1) e (1 + 1/d) * ln n) neighbours for choose-parent and rewiring")
          .add<&RrtStarParams::goal_bias>("goal_bias", 0, 1, "probability that a sample is the goal")
          .add<&RrtStarParams::informed>("informed", 0, 1,
                                         "1 = sample the informed set of the best solution (Gammell et al.)")
          .max_iterations();
  return t;
}

inline const ParamTable<EitStarParams>& eit_star_table() {
  static const ParamTable<EitStarParams> t =
      ParamTable<EitStarParams>()
          .add<&EitStarParams::batch_size>("batch_size", 1, 1e7, "informed samples added per batch")
          .add<&EitStarParams::radius_factor>(
              "radius_factor", 1e-3, 1e3,
              "f in k = ceil(f * (e + e/d) * ln n) nearest neighbours of each state in the graph")
          .add<&EitStarParams::repair_factor>(
              "repair_factor", 1.0, 100,
              "after the forward search finds a reverse-tree edge invalid, the sparse checks per "
              "edge grow from n to max(n + 1, ceil(repair_factor * n)) and the reverse search reruns")
          .add<&EitStarParams::initial_sparse_checks>(
              "initial_sparse_checks", 1, 1e6, "points per edge the reverse search checks before any repair")
          .add<&EitStarParams::effort_resolution>(
              "effort_resolution", 1e-9, 1e9,
              "edge length per unit of collision-checking effort (effort-to-go heuristic)")
          .max_iterations();
  return t;
}

inline const ParamTable<AorrtcParams>& aorrtc_table() {
  static const ParamTable<AorrtcParams> t =
      connect_table<AorrtcParams>()
          .add<&AorrtcParams::cost_resamples>(
              "cost_resamples", 0, 1e7, "most cheaper-parent retries (cost resampling) after each extension")
          .simplifier("corner-cutting passes after shortcutting each accepted solution")
          .max_iterations();
  return t;
}

inline const ParamTable<RrtXParams>& rrtx_table() {
  static const ParamTable<RrtXParams> t =
      ParamTable<RrtXParams>()
          .add<&RrtXParams::range>(
              "range", 1e-9, 1e9,
              "delta: longest edge; samples are steered to at most this far from the nearest vertex")
          .add<&RrtXParams::rewire_factor>(
              "rewire_factor", 1e-3, 1e3,
              "f in k = ceil(f * 2^(d+1) e (1 + 1/d) * ln n) neighbours (within range) of a new vertex")
          .add<&RrtXParams::epsilon>(
              "epsilon", 0, 1e9,
              "consistency threshold: a vertex is queued for rewiring when g - lmc exceeds it")
          .add<&RrtXParams::goal_bias>(
              "goal_bias", 0, 1,
              "probability that a sample is the robot's state (the graph is rooted at the goal)")
          .add<&RrtXParams::count_change_detection>(
              "count_change_detection", 0, 1,
              "1 = the time spent finding the edges that obstacle changes invalidate counts against the "
              "budget (0, as in Sabbadini et al.: measured, recorded as uncounted_time, not counted)")
          .max_iterations();
  return t;
}

}  // namespace replan
