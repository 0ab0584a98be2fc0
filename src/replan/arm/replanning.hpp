#pragma once
// Replanning from scratch around moving obstacles (the robot experiment of
// Sabbadini et al., simulated). Each control period T, at t_k = k T:
//   1. the camera takes a cloud of the world at t_k (the robot at q(t_k));
//   2. the cloud is filtered: self filter, known-static filter, shadows, spacing  } timed:
//   3. CAPT is built over it                                                      } the
//   4. a planner plans from q(t_{k+1}), where the arm will be when this plan       } cycle
//      starts executing, to the goal, with the planning budget                    }
//   5. during [t_{k+1}, t_{k+2}] the arm follows the new path at its joint velocity limits, or
//      holds still if no path was found (stopped time). Nothing unchecked is ever executed.
// Each step is a stage with its own header: replanning_sensor.hpp, replanning_cloud_filter.hpp,
// replanning_map.hpp, replanning_planner.hpp (with replanning_evasion.hpp),
// replanning_executor.hpp, replanning_log.hpp. The loop only logs raw per-cycle records;
// `summarize` computes every statistic from them afterwards.
// The map pads the cloud by its sensor padding (pixel footprint, spacing, noise bound) plus
// obstacle_speed_bound * speed_padding_periods * T: 2 periods are how far an obstacle can move
// between the snapshot and the end of the period the plan is executed in, the third warns an
// arm that holds still. An arm found inside that padding evades instead of planning (see
// replanning_evasion.hpp). The planner is never told the obstacles' trajectories.
// Afterwards an independent audit (arm/motion_audit.hpp) checks the executed motion against the
// true geometry at fine time resolution.
#include <cstdint>
#include <string>
#include <vector>

#include "replan/arm/arm_planners.hpp"
#include "replan/arm/motion_audit.hpp"
#include "replan/arm/scenario.hpp"
#include "replan/planners/planner_spec.hpp"

namespace replan {

struct ArmReplanningParams {
  std::string planner = "aorrtc";  // rrt-connect-smoothed, eit-star, aorrtc, ... (arm catalog)
  ParamValues planner_params;      // overrides of the arm catalog's defaults
  double control_period = 0.02;    // s
  double planning_budget = 0.005;  // s of wall time per plan
  // > 0: stop each plan after this many planner iterations instead of at the budget (runs then
  // repeat exactly for a seed; kIterationModeTimeCap, 1 s of wall time, still caps a plan).
  double planning_iterations = 0;
  double obstacle_speed_bound = 0.6;    // m/s the map assumes obstacles never exceed
  double cloud_spacing = 0.03;          // m: kept cloud points are at least this far apart (CAPT build time)
  double self_filter_margin = 0.02;     // m: points this close to a robot sphere are the robot
  double static_filter_margin = 0.015;  // m: points this close to the table are the table
  double shadow_depth =
      0.3;  // m behind each seen point assumed occupied (0: none): the depth of the largest obstacle
  double shadow_spacing = 0.05;  // m between shadow points along a ray (< 2x the padding)
  double sensor_padding = -1.0;  // m; < 0: derived from the camera (see sensor_padding())
  double audit_step = 0.001;     // m: the audit's largest motion between samples
  // The map pads the cloud by sensor padding + obstacle_speed_bound * speed_padding_periods * T.
  // 2 periods cover the cloud's age when the plan's period ends; the third is the margin an arm
  // holding still has to evade before an obstacle that keeps coming reaches it.
  double speed_padding_periods = 3.0;
  // When the arm finds itself inside the padded map (an obstacle came closer than the padding),
  // it does not plan to the goal: it moves for one period to the sampled configuration within
  // reach that keeps the most clearance from the cloud (a checked motion), then plans again.
  bool evade = true;
  double evade_samples = 64;  // configurations sampled within one period's reach
  bool record_cloud = false;  // trace frames carry the filtered cloud
  ArmCheckerParams checker = arm_planning_checker_params();
};

// Sets a numeric field of ArmReplanningParams by its name in the struct ("control_period",
// "planning_budget", ...; the bools evade and record_cloud take 0 or 1). Throws replan::Error
// naming `where` and the field for an unknown name or a bad value.
void set_replanning_param(ArmReplanningParams& p, const std::string& name, double value,
                          const std::string& where);
const std::vector<std::string>& replanning_param_names();
// Every replanning parameter (name, type, meaning) and p's values of them, by name: what is
// recorded with results and listed by `replan arm params`.
const std::vector<ParamSpec>& replanning_param_specs();
ParamValues replanning_param_values(const ArmReplanningParams& p);

// Pixel footprint at the working range (camera to target + 0.5 m) times 1.5 (surfaces up to
// ~48 degrees from the ray), plus the spacing filter and the clamped noise.
double default_sensor_padding(const DepthCameraParams& camera, const ArmReplanningParams& params);

enum class ArmStatus { moving, holding, reached };
std::string_view to_string(ArmStatus s);

// One control cycle: the raw record the loop logs (summarize derives the statistics).
struct ArmCycle {
  double t = 0.0;                          // t_k
  std::size_t raw_points = 0, points = 0;  // camera hits; after filtering (with shadows)
  double filter_seconds = 0.0, capt_seconds = 0.0, plan_seconds = 0.0;
  double cycle_seconds = 0.0;  // filter + CAPT + plan (or evasion)
  bool planned = false;        // false when the arm already reaches the goal in this period
  PlanStatus status = PlanStatus::solved;
  bool evaded = false;  // inside the padded map: an evasive motion instead of a plan
  double plan_cost = 0.0;
  bool new_motion = false;  // from t_{k+1} the arm follows a new path or evasion (else it holds)
  bool holding = false;     // during [t_k, t_{k+1}] the arm holds still (no path to follow)
  bool reached = false;     // the arm arrives at the goal within [t_k, t_{k+1}] (the last cycle)
};

// What the trace shows at t_k.
struct ArmFrame {
  double t = 0.0;
  std::vector<double> q;
  ArmStatus status = ArmStatus::moving;
  std::vector<Vec3> plan_ee;  // the hand along the path being executed
  std::vector<Vec3> cloud;    // with record_cloud
};

// What one run logs: the per-cycle records, the trace frames, the executed motion, and the
// audit of that motion. Nothing in it is a statistic.
struct ArmRunRecord {
  std::string scenario, planner;
  std::uint64_t seed = 0;
  double control_period = 0.0;                       // s (T)
  double duration = 0.0;                             // s: the scenario's; a run not arrived by then fails
  double sensor_padding = 0.0, speed_padding = 0.0;  // m
  double max_obstacle_speed = 0.0;                   // the scenario's, m/s (the map assumes a bound)
  std::vector<ArmCycle> cycle_log;
  std::vector<ArmFrame> frames;
  std::vector<TimedConfig> executed;  // knots of the executed motion
  MotionAudit audit;
};

// The statistics of one run, all derived from an ArmRunRecord by summarize(). Quantiles are
// core/statistics.hpp's (0 for no values).
struct ArmRunSummary {
  bool reached_goal = false;
  double time_to_goal = 0.0;  // s; the duration when not reached
  double stopped_time = 0.0;  // s holding still before the goal (the first period excluded)
  double path_length = 0.0;   // executed, in configuration space (rad)
  std::size_t cycles = 0, failed_plans = 0, evasions = 0;
  std::size_t overruns = 0;                       // cycles whose cycle time exceeded the control period
  double planning_p50 = 0.0, planning_p99 = 0.0;  // over the cycles that planned (or evaded)
  double cycle_p50 = 0.0, cycle_p99 = 0.0, cycle_max = 0.0;
  double capt_p50 = 0.0, filter_p50 = 0.0, points_p50 = 0.0;
};

// The statistics of a run from its records alone.
ArmRunSummary summarize(const ArmRunRecord& run);

// A run's records and their summary.
struct ArmRunResult : ArmRunRecord, ArmRunSummary {};

// Runs one scenario (already varied) to the goal or its duration. The robot's joint count
// picks the compiled pipeline (ArmChecker<D>, REPLAN_ARM_DIMS in collision/arm_dims.hpp). Throws
// replan::Error for bad parameters, a joint count without a compiled pipeline, a start or goal that is out of
// limits or collides with the table, or a robot without velocity limits.
ArmRunResult run_arm_replanning(const RobotModel& robot, const ArmScenario& scenario,
                                const ArmReplanningParams& params, std::uint64_t seed);

}  // namespace replan
