#pragma once
// Sailing a planned route with the track-keeping autopilot (motion/track_keeping.hpp): on the
// planner's own model, or on the independent MMG reference model (KVLCC2, Yasukawa & Yoshimura
// 2015), so that "planned" and "can be sailed" are both measured.
#include "dqsd/motion/track_keeping.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::plan {

enum class SailModel { own_model, mmg_reference };
const char* to_string(SailModel m);

/// Waypoints: the route's knots thinned to at least one ship length apart (plus the last).
std::vector<Eigen::Vector2d> route_waypoints(const Trajectory& route, double min_spacing_m);

/// Sails `route` from its first state at its speed. A route with
/// fewer than two knots gives a result with completed = false.
motion::TrackKeepingResult sail(const world::Scenario& scenario, const Trajectory& route,
                                SailModel model);

/// Sails from `start` along waypoints (at least two) at start's surge speed.
motion::TrackKeepingResult sail_waypoints(const world::Scenario& scenario, motion::ShipState start,
                                          const std::vector<Eigen::Vector2d>& waypoints_W,
                                          SailModel model);

/// A sailed track as a trajectory (the autopilot's orders held from state to state).
Trajectory to_trajectory(const motion::TrackKeepingResult& sailed);

}  // namespace dqsd::plan
