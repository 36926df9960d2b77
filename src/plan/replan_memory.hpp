#pragma once
// What a replan carries over from the previous plan (internal to src/plan; Planner::replan):
// the rest of the previous route, re-sailed from the state now; whether an encounter of that
// plan is still open; and the encounters it opened that are held until past and clear.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/scenario.hpp"
#include "dqsd/world/world.hpp"
#include "route_repair.hpp"

namespace dqsd::plan::detail {

/// How much cheaper a fresh route must be to replace the remaining part of the previous one (the
/// project's choices: a replan that changes the plan for 5 % is not worth a new order to the helm;
/// while an encounter of the previous plan is not past and clear, its alteration is held unless
/// the fresh route is cheaper by a quarter, as when the other ship does something new).
constexpr double kReplanMargin = 0.05;
constexpr double kHoldingMargin = 0.25;

/// A target whose course or speed now is this far off what the previous plan predicted for now,
/// and whose CPA with the own ship came this much closer by it, has manoeuvred against her (the
/// project's choices: 10°, a quarter of her speed, 0.1 nm): her encounter is no longer held as
/// first classified, and the alteration made for it not held at kHoldingMargin (turn-toward: the
/// straight route was held while the target turned onto the own track).
constexpr double kManoeuvreCourse_rad = units::deg(10.0);
constexpr double kManoeuvreSpeed = 0.25;
constexpr double kManoeuvreCloser_m = 185.2;

/// The previous plan's route as the planner handed it out.
struct PreviousRoute {
  const std::vector<ControlSegment>& controls;
  const std::vector<Eigen::Vector2d>& waypoints_W;  // course control; empty otherwise
  const std::vector<double>& leg_speeds_mps;        // one per leg, or empty (service speed)
  double start_t_s = 0.0;                           // the time its controls start at
  double first_leg_m = 0.0;  // its first leg is the rest of one this long (0: the whole)
};

/// The remaining part of the previous route from `own`, clear and reaching the goal, if it still
/// is: with course control its waypoints still ahead sailed again from the state now (a helm
/// follows waypoints, not the orders' times, sailed with the scenario's closed loop), else its
/// remaining orders. Either way the route is re-checked exactly (plan/verify), as every route the
/// planner reports is; waypoints are screened (FCL) first, so that a route in contact is dropped
/// at the screening's price. screen_s (optional): the time of the first check (the waypoints'
/// sailing and screening, or the orders' re-check), the search's estimate of one such step.
/// A rest that fails a check is also tried with one of its next turning points a little further
/// on (a longer hold; replan_memory.cpp, held_longer), within budget_s, and returned so if that
/// fails fewer checks and ranks lower.
std::optional<Route> kept_route(const world::World& world, const Problem& options,
                                const motion::ShipState& own, const PreviousRoute& previous,
                                double* screen_s = nullptr,
                                double budget_s = std::numeric_limits<double>::infinity());

/// Whether a target of the previous plan's encounters (by id) still has its encounter open at the
/// own state `own`: a give-way or stand-on role, not yet past and clear, and the target doing what
/// the previous plan predicted (within kManoeuvreCourse_rad and kManoeuvreSpeed).
bool open_encounter(const world::Scenario& previous, const colregs::ColregsOptions& o,
                    const std::vector<world::TargetShip>& traffic, const motion::ShipState& own);

/// The previous plan's encounters that had opened by now (activated at or before the state's
/// time, with a role for the own ship) and whose target is not past and clear: the next plan
/// keeps them as they were classified (world::HeldEncounter).
std::vector<world::HeldEncounter> held_encounters(const world::Scenario& previous,
                                                  const colregs::ColregsOptions& o,
                                                  const std::vector<world::TargetShip>& traffic,
                                                  const motion::ShipState& own);

}  // namespace dqsd::plan::detail
