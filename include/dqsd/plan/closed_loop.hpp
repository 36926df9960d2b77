#pragma once
// Course orders with the autopilot in the loop (docs/design.md §9; Kuwata et al., IEEE TCST 17(5),
// 2009, "closed-loop RRT"): a leg is "turn to this course and hold it". The heading autopilot
// (motion/heading_autopilot) samples the state every period_s and holds its rudder order
// until the next sample (zero-order hold, as a digital autopilot does); the steering gear
// (eq. 13) and the yaw model (eq. 8) follow. The planner's propagator, the dense re-check and the
// guide's sailing all run this one loop, so the route the planner believes is the route re-checked.
//
// Speed orders (a manoeuvre of their own: navigators slow down to let a crossing ship pass) are
// engine orders: the propeller goes to the revolutions that hold the ordered speed on a straight
// course, and the surge equation (motion/sway_yaw_model.hpp, SurgeMode::free) takes the ship there
// and loses speed in every turn, as a real one does.
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "dqsd/motion/heading_autopilot.hpp"
#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/plan/options.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::plan {

/// The speed orders a route may give, as fractions of the scenario's speed (full, 3/4, 1/2 ahead).
inline constexpr double kSpeedOrderFractions[] = {1.0, 0.75, 0.5};

/// The ship the autopilot's orders drive when it is not the loop's own model (the simulator's MMG
/// own ship, sim/simulate): the state one period later from `s` under a rudder order held for the
/// period and a speed order (none: the service speed).
using Plant =
    std::function<motion::ShipState(const motion::ShipState& s, double rudder_order_rad,
                                    std::optional<double> speed_order_mps, double period_s)>;

struct ClosedLoop {
  motion::SwayYawModel model;  ///< the propeller at the service speed (the scenario's), surge free
  motion::HeadingAutopilot pilot;
  std::vector<motion::SwayYawModel> speed_models;  ///< at each of kSpeedOrderFractions
  std::vector<double> speed_orders_mps;            ///< the speeds of kSpeedOrderFractions
  double period_s = 1.0;  ///< autopilot sampling period (= the dense re-check's spacing in time)
  double max_rk4_step_s = 1.0;
  double turn_radius_m =
      0.0;  ///< steady turn at the autopilot's rudder limit (for wheel-over points)
  /// Set: the orders drive this ship instead of `model` and speed_models (the wheel-over points
  /// still come from turn_radius_m, the planner's own reading of the ship).
  Plant plant;

  /// One autopilot period from s under a course order (and a speed order, one of
  /// speed_orders_mps; none: the service speed); *order gets the rudder order it held.
  motion::ShipState step(const motion::ShipState& s, double course_order_rad,
                         double* order = nullptr,
                         std::optional<double> speed_order_mps = std::nullopt) const;

  /// The index into speed_orders_mps of the order nearest to a speed (none: the service speed, 0).
  std::size_t speed_order_index(std::optional<double> speed_order_mps) const;
};

/// The loop for a scenario at its speed: the period is the time to sail the dense re-check's
/// spacing (kDenseCheckSpacingOverL · L at 0.9 V, i.e. drift angles up to 25°), which is about a
/// tenth of the yaw time constant; the autopilot's rudder limit is
/// PlannerOptions::autopilot_rudder_rad.
ClosedLoop closed_loop_for(const world::Scenario& scenario, const PlannerOptions& planner,
                           double speed_mps);

/// Course orders that sail from `start` along the legs between waypoints_W (the first is the
/// start's position, the last the goal's centre): on each leg, the line-of-sight course
/// (Fossen 2011, §10.3.2; lookahead 2 L) in steps of at most 0.5°, and the turn to the next leg
/// at its wheel-over point, R tan(Δχ/2) + L before the waypoint (R: turn_radius_m). Stops on
/// entering the goal disk (1 % of its radius inside). None when the
/// ship cannot follow them (a waypoint inside the turning circle, say) within twice the time.
/// leg_speeds_mps, if not empty, gives the speed order of each leg (one per waypoint but the last).
/// turn_radii_m, if not empty, gives the radius of the turn at each waypoint (one per waypoint; the
/// first and last unused): a radius ρ above R puts the wheel over ρ tan(Δχ/2) + L before the
/// waypoint and turns the course order from the leg's course to the next by 1/ρ per metre of
/// distance sailed since the wheel-over, so the order sweeps the arc of radius ρ tangent to both
/// legs, in steps of at most 0.5° as every order) instead of ordering the next course at once; a
/// radius of at most R (0, say) is the turn at the autopilot's rudder limit, as without radii.
/// stop_at_s: the orders end (returned as they are) once the ship's clock reaches it, so that a
/// simulator can sail a plan one replan interval at a time.
/// A leg's wheel-over is at most half of it from its end (the other half is the turn into it),
/// the first leg's too unless first_leg_m says that it is the rest of a leg that long (what is
/// left of a route for a ship on it, remaining_legs): then half of that, so that the rest of a
/// route turns where the whole of it did.
std::optional<std::vector<ControlSegment>> course_orders_along(
    const ClosedLoop& loop, const motion::ShipState& start,
    const std::vector<Eigen::Vector2d>& waypoints_W, const world::Goal& goal, double ship_length_m,
    const std::vector<double>& leg_speeds_mps = {}, const std::vector<double>& turn_radii_m = {},
    double stop_at_s = std::numeric_limits<double>::infinity(), double first_leg_m = 0.0);

/// The leg (index of its first waypoint) of a polyline nearest to p.
std::size_t nearest_leg(const std::vector<Eigen::Vector2d>& waypoints_W, const Eigen::Vector2d& p);

/// What is left of a route of legs for a ship at p: p, then the waypoints after the nearest leg's
/// start; the speed orders (one per leg, or none) from that leg on; and the length of the leg the
/// ship is on (course_orders_along's first_leg_m; first_leg_m of the route itself if that leg is
/// its first, which was the rest of a leg already).
struct RemainingLegs {
  std::vector<Eigen::Vector2d> waypoints_W;
  std::vector<double> leg_speeds_mps;
  double first_leg_m = 0.0;
};
RemainingLegs remaining_legs(const std::vector<Eigen::Vector2d>& waypoints_W,
                             const std::vector<double>& leg_speeds_mps, const Eigen::Vector2d& p,
                             double first_leg_m = 0.0);

}  // namespace dqsd::plan
