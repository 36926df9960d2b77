#pragma once
// Routes as the planner holds them (internal to src/plan): waypoints sailed by the autopilot and
// screened, repaired where traffic is in the way, and shortened.
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/guide.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan::detail {

/// A route as the planner holds it: its controls, the waypoints they sail (course control), and
/// the dense re-check.
struct Route {
  std::vector<ControlSegment> controls;
  std::vector<Eigen::Vector2d> waypoints_W;
  std::vector<double> leg_speeds_mps;  // a speed order per leg; empty: the service speed throughout
  VerifyResult check;
  PlanStatus status = PlanStatus::no_solution;
  int shortcuts = 0;  // waypoints removed from the route it came from
  int violations =
      0;  // COLREGs checks the route fails (colregs/evaluation.hpp), when the rules are costed
  double passing_shortfall = 0.0;  // violations_of's margin shortfall, priced as a fraction
  double first_leg_m = 0.0;  // course_orders_along's: the first leg is the rest of one this long
};

/// A re-check's status: failed_check if not clear, else exact if it reaches the goal disk, else
/// approximate.
PlanStatus status_of(const VerifyResult& v);

/// The number of failed COLREGs checks of a route's trajectory, when the scenario costs the rules
/// (else 0): the officer of the watch's first question of a route, before its cost.
/// With `shortfall`, also the sum over the judged encounters of how far each pass falls short of
/// the safe passing distance plus a margin (0 to 1 each; route_repair.cpp's kPassingMargin).
int violations_of(const world::Scenario& sc, const colregs::ColregsOptions& o,
                  const VerifyResult& check, double* shortfall = nullptr);

/// The objective's price of one failed rule check: w_time × failed_check_s (the passage time an
/// officer gives to pass as the rules ask).
double failed_check_price(const Problem& options);

/// A route's rank: its cost without the COLREGs rates, plus the price of each failed rule check
/// and that fraction of it for each pass within the margin beyond the safe passing distance.
double ranked_cost(const Route& r, double failed_check_price);

/// Between two clear routes that reach the goal: the lower ranked_cost (a total order).
bool cheaper(const Route& a, const Route& b, double failed_check_price);

/// Sails waypoints with course orders and screens the result (FCL on the planner's world); the
/// status says how it went (failed_check: a contact, at the end of the screened trajectory). Here
/// and below, `options` is the problem whose options the route is sailed and priced with.
/// first_leg_m: as course_orders_along's (the rest of a route, remaining_legs).
Route screen_route(const world::World& w, const Problem& options, const ClosedLoop& loop,
                   const motion::ShipState& start, std::vector<Eigen::Vector2d> waypoints,
                   std::vector<double> leg_speeds = {}, double first_leg_m = 0.0);

/// screen_route's route if it is clear and reaches the goal (exact), else nothing.
std::optional<Route> sail_route(const world::World& w, const Problem& options,
                                const ClosedLoop& loop, const motion::ShipState& start,
                                std::vector<Eigen::Vector2d> waypoints,
                                std::vector<double> leg_speeds = {}, double first_leg_m = 0.0);

/// Repairs a route that meets traffic: slowing to 3/4 or 1/2 speed on every leg up to the
/// contact (to let the other ship pass), also with the speed resumed from the contact's point on
/// its leg (a waypoint there, no turn), or a detour waypoint abeam of the first contact, on
/// either side of the leg, 2, 4 or 8 times the larger of the ship length and the own domain's
/// side radius out; the cheapest clear one is kept, else the one whose first contact comes
/// latest is repaired again (at most four repairs).
/// `stop` (optional): asked before each further candidate is sailed; when it says so the cheapest
/// clear candidate so far is returned, if any (a deadline; never asked to stop with an iteration
/// budget, so that the routes stay the budget's). `leg_speeds`: the route's speed order per leg
/// (empty: the service speed).
std::optional<Route> repaired(const world::World& w, const Problem& options, const ClosedLoop& loop,
                              const motion::ShipState& start,
                              std::vector<Eigen::Vector2d> waypoints, double side_m,
                              const std::function<bool()>& stop = {},
                              std::vector<double> leg_speeds = {});

/// Shortcuts in control space: replace a run of legs by one leg between its ends (the waypoints
/// between them removed), re-sailed and screened; kept if cheaper. Longest runs first, then
/// single waypoints, until nothing improves or the time is up.
/// Returns the number of waypoints removed.
int shortcut(const world::World& w, const Problem& options, const ClosedLoop& loop,
             const motion::ShipState& start, Route* best, const ChartClearance& chart,
             const std::function<bool()>& stop);

}  // namespace dqsd::plan::detail
