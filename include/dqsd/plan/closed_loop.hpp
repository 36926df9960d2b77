#pragma once
// Course orders with the autopilot in the loop (DESIGN.md §9; Kuwata et al., IEEE TCST 17(5),
// 2009, "closed-loop RRT"): a leg is "turn to this course and hold it". The heading autopilot
// (motion/heading_autopilot) samples the state every period_s and holds its rudder order
// until the next sample (zero-order hold, as a digital autopilot does); the steering gear
// (eq. 13) and the yaw model (eq. 8) follow. The planner's propagator, the dense re-check and the
// guide's sailing all run this one loop, so the route the planner believes is the route re-checked.
//
// Speed orders (a manoeuvre of their own: navigators slow down to let a crossing ship pass) act
// through a first-order surge response, u̇ = (u_c − u) / T_u, until the project has a surge model
// (the fidelity issue). T_u is the linearised resistance time constant at the ordered speed,
// T_u = m (1 + m_x') / R'(u_c), R'(u) = (R/u) (2 + d ln C_F / d ln u), with R = ½ ρ S u² (1 + k) C_F:
// the ITTC-1957 friction line
// C_F = 0.075 / (log₁₀ Re − 2)², a form factor 1 + k = 1.2 (Holtrop & Mennen 1982 give 1.1–1.3 for
// full hulls) and the wetted surface of Denny–Mumford, S = 1.7 L d + ∇ / d; wave resistance is
// left out (it is small below Fn 0.15, where laden tankers sail). For the Table 1 tanker at 12 kn
// this gives about 18 minutes. Within one autopilot period the surge speed is held at its mean
// over the period (exact for the exponential); the yaw model is the one at the ordered speed.
#include <optional>
#include <vector>

#include "dqsd/motion/heading_autopilot.hpp"
#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::plan {

/// The speed orders a route may give, as fractions of the scenario's speed (full, 3/4, 1/2 ahead).
inline constexpr double kSpeedOrderFractions[] = {1.0, 0.75, 0.5};

/// Surge time constant of the first-order response at speed u (closed_loop.hpp header), s.
double surge_time_constant_s(const ship::Ship& ship, double speed_mps);

struct ClosedLoop {
  motion::SwayYawModel model;  ///< at the service speed (the scenario's)
  motion::HeadingAutopilot pilot;
  std::vector<motion::SwayYawModel> speed_models;  ///< at each of kSpeedOrderFractions
  std::vector<double> speed_orders_mps;            ///< the speeds of kSpeedOrderFractions
  std::vector<double> surge_time_constants_s;      ///< T_u at each
  double period_s = 1.0;     ///< autopilot sampling period (= the dense re-check's spacing in time)
  double max_rk4_step_s = 1.0;
  double turn_radius_m = 0.0;  ///< steady turn at the autopilot's rudder limit (for wheel-over points)

  /// One autopilot period from s under a course order (and a speed order, one of
  /// speed_orders_mps; none: the service speed); *order gets the rudder order it held.
  motion::ShipState step(const motion::ShipState& s, double course_order_rad, double* order = nullptr,
                         std::optional<double> speed_order_mps = std::nullopt) const;
};

/// The loop for a scenario at its speed: the period is the time to sail the dense re-check's
/// spacing (kDenseCheckSpacingOverL · L at 0.9 V, i.e. drift angles up to 25°), which is about a
/// tenth of the yaw time constant; the autopilot's rudder limit is PlannerOptions::autopilot_rudder_rad.
ClosedLoop closed_loop_for(const world::Scenario& scenario, double speed_mps);

/// Course orders that sail from `start` along the legs between waypoints_W (the first is the
/// start's position, the last the goal's centre): on each leg, the line-of-sight course
/// (Fossen 2011, §10.3.2; lookahead 2 L) in steps of at most 0.5°, and the turn to the next leg
/// at its wheel-over point, R tan(Δχ/2) + L before the waypoint (R: turn_radius_m). Stops on
/// entering the goal disk (1 % of its radius inside). None when the
/// ship cannot follow them (a waypoint inside the turning circle, say) within twice the time.
/// leg_speeds_mps, if not empty, gives the speed order of each leg (one per waypoint but the last).
std::optional<std::vector<ControlSegment>> course_orders_along(const ClosedLoop& loop, const motion::ShipState& start,
                                                               const std::vector<Eigen::Vector2d>& waypoints_W,
                                                               const world::Goal& goal, double ship_length_m,
                                                               const std::vector<double>& leg_speeds_mps = {});

}  // namespace dqsd::plan
