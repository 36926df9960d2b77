#pragma once
// Baseline planners for the benchmark (issue #7), the approaches users often pick, measured with
// the same metrics as the DQSD planner: (1) OMPL's RRT* on Dubins curves with the ship's turning
// radius and a fixed circular safety zone; (2) A* on a grid with the obstacles inflated by a fixed
// safety distance. Neither knows time: targets are obstacles where they are at t = 0. Their paths
// are then sailed by the track-keeping autopilot on the own ship's model, and the sailed track is
// what is measured (plan::measure), so "shorter on paper" and "can be sailed" are both visible.
#include "dqsd/plan/planner.hpp"

namespace dqsd::plan {

struct BaselineOptions {
  double safety_radius_m = 0.0;  ///< the fixed safety zone / inflation; 0: two ship lengths
  double cell_m = 0.0;           ///< grid A*'s cell; 0: half a ship length (coarser for huge maps)
};

/// A baseline's outcome: `plan` measures the track sailed on the own ship's model (its trajectory),
/// `waypoints` is the path as planned, and the cross-track errors are the autopilot's on it.
struct BaselineResult {
  PlanResult plan;
  std::vector<Eigen::Vector2d> waypoints_W;
  double planned_length_m = 0.0;
  double max_cross_track_m = 0.0;
  double rms_cross_track_m = 0.0;
};

/// RRT* (Karaman & Frazzoli 2011) on Dubins curves (Dubins 1957); the turning radius is the own
/// ship's steady turn at full rudder. Uses the scenario's seed and iteration budget or deadline.
BaselineResult plan_dubins_rrtstar(const Problem& scenario, double deadline_s,
                                   const BaselineOptions& options = {});

/// A* (Hart, Nilsson & Raphael 1968) on an 8-connected grid, then line-of-sight shortcuts.
BaselineResult plan_grid_astar(const Problem& scenario, const BaselineOptions& options = {});

}  // namespace dqsd::plan
