#include "replan_memory.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dqsd/colregs/decision_points.hpp"
#include "dqsd/colregs/encounters.hpp"
#include "dqsd/units.hpp"
#include "search_clock.hpp"

namespace dqsd::plan::detail {

namespace {

/// The hold lengthenings tried on a remaining route that fails a check (a tenth and a quarter of a
/// mile: the project's choice, the spread of the standard alterations' 0.8-1.0 holds).
constexpr double kLongerHolds_m[] = {0.1 * units::kNauticalMile_m, 0.25 * units::kNauticalMile_m};
/// The turning points ahead that are tried (the next few: the alteration's hold and its return).
constexpr std::size_t kLongerHoldPoints = 3;

/// A screened route re-checked exactly (what is reported) and its failed checks counted from that;
/// false if it does not reach the goal clear.
bool checked_exactly(const world::World& world, const Problem& options,
                     const motion::ShipState& own, Route* r) {
  r->check = verify(world, options, own, r->controls);
  r->status = status_of(r->check);
  if (r->status != PlanStatus::exact) return false;
  r->violations = violations_of(world.scenario(), options.colregs, r->check, &r->passing_shortfall);
  return true;
}

/// The remaining route with one of its next turning points moved on along its incoming leg
/// (kLongerHolds_m): sailed from the state now (the planner's model), the previous plan's hold can
/// end a few seconds early against the target and its return turn fail rule 8(d) by a hair, where
/// the plan as made did not. The navigator holds on a little longer rather than turn the other
/// way (imazu-21 in the loop: the first replans found `resumed_before_clear` toward ts3 28 min
/// ahead, and the third turned to starboard instead of the port alteration under way). `*best`
/// becomes the variant that fails fewer checks than it and ranks lowest, if one does. The variants
/// are ranked on their screening (sail_route); only the one chosen is re-checked exactly (and kept
/// if it still fails fewer). Within budget_s (a replan's deadline matters; none: no limit).
void held_longer(const world::World& world, const Problem& options, const motion::ShipState& own,
                 const std::vector<Eigen::Vector2d>& ahead, const std::vector<double>& speeds,
                 double first_leg_m, double budget_s, Route* best) {
  const world::Scenario& sc = world.scenario();
  const double price = failed_check_price(options);
  const ClosedLoop loop = closed_loop_for(sc, options.planner, sc.own.speed_mps);
  const auto t0 = Clock::now();
  std::optional<Route> pick;
  for (std::size_t j = 1; j + 1 < ahead.size() && j <= kLongerHoldPoints; ++j) {
    const Eigen::Vector2d in = ahead[j] - ahead[j - 1];
    if (in.norm() <= 0.0) continue;
    for (double d : kLongerHolds_m) {
      if (seconds_since(t0) > budget_s) break;
      std::vector<Eigen::Vector2d> w = ahead;
      w[j] += d * in.normalized();
      if ((ahead[j + 1] - w[j]).norm() < sc.own.ship.particulars.length_m) continue;
      std::optional<Route> r =
          sail_route(world, options, loop, own, w, speeds,
                     j == 1 && first_leg_m > 0.0 ? first_leg_m + d : first_leg_m);
      if (!r || r->violations >= best->violations) continue;
      if (!pick || ranked_cost(*r, price) < ranked_cost(*pick, price)) pick = std::move(r);
    }
  }
  if (!pick) return;
  if (!checked_exactly(world, options, own, &*pick)) return;
  if (pick->violations < best->violations && ranked_cost(*pick, price) < ranked_cost(*best, price))
    *best = std::move(*pick);
}

}  // namespace

std::optional<Route> kept_route(const world::World& world, const Problem& options,
                                const motion::ShipState& own, const PreviousRoute& previous,
                                double* screen_s, double budget_s) {
  const auto& wp = previous.waypoints_W;
  if (wp.size() >= 2) {
    RemainingLegs left = remaining_legs(
        wp, previous.leg_speeds_mps, Eigen::Vector2d(own.x_W_m, own.y_W_m), previous.first_leg_m);
    std::vector<Eigen::Vector2d>& ahead = left.waypoints_W;
    std::vector<double>& speeds = left.leg_speeds_mps;
    if (ahead.size() < 2) return std::nullopt;
    const world::Scenario& sc = world.scenario();
    const auto t0 = Clock::now();
    std::optional<Route> r =
        sail_route(world, options, closed_loop_for(sc, options.planner, sc.own.speed_mps), own,
                   ahead, speeds, left.first_leg_m);
    if (screen_s) *screen_s = seconds_since(t0);
    if (!r) return std::nullopt;
    // What is reported: the exact re-check's figures.
    if (!checked_exactly(world, options, own, &*r)) return std::nullopt;
    if (r->violations > 0)
      held_longer(world, options, own, ahead, speeds, left.first_leg_m, budget_s, &*r);
    return r;
  }
  // The remaining orders, from the new state's time on.
  std::vector<ControlSegment> remaining;
  double t = previous.start_t_s;
  for (const ControlSegment& c : previous.controls) {
    const double end = t + c.duration_s;
    if (end > own.t_s + 1e-9)
      remaining.push_back(
          {c.rudder_order_rad, end - std::max(t, own.t_s), c.course_order_rad, c.speed_order_mps});
    t = end;
  }
  if (remaining.empty()) return std::nullopt;
  Route r;
  const auto t0 = Clock::now();
  r.check = verify(world, options, own, remaining);
  if (screen_s) *screen_s = seconds_since(t0);
  r.status = status_of(r.check);
  r.controls = remaining;
  if (r.status != PlanStatus::exact) return std::nullopt;
  return r;
}

namespace {

/// Whether a target has manoeuvred against the own ship since the previous plan: her course now
/// more than kManoeuvreCourse_rad off the one that plan predicted for now, or her speed more than
/// kManoeuvreSpeed off it (and 0.5 m/s), and the straight-line CPA from the own state closer by
/// kManoeuvreCloser_m than with her as predicted. The decision held for her was made for a ship
/// that is no longer doing what she did; one that manoeuvres away (a ship giving way as the rules
/// ask) leaves the decision held.
bool manoeuvred(const world::TargetShip& before, const world::TargetShip& now,
                const motion::ShipState& own) {
  const world::TargetPose predicted = before.at(own.t_s), seen = now.at(own.t_s);
  const double dpsi = std::abs(std::remainder(seen.psi_rad - predicted.psi_rad, 2.0 * units::kPi));
  const double dv = std::abs(seen.speed_mps - predicted.speed_mps);
  const bool changed =
      dpsi > kManoeuvreCourse_rad ||
      dv > std::max(0.5, kManoeuvreSpeed * std::max(predicted.speed_mps, seen.speed_mps));
  if (!changed) return false;
  const Eigen::Vector2d p(own.x_W_m, own.y_W_m), v = colregs::velocity_W(own);
  const colregs::Cpa was =
      colregs::closest_approach(p, v, predicted.p_W, colregs::velocity_W(predicted));
  const colregs::Cpa is = colregs::closest_approach(p, v, seen.p_W, colregs::velocity_W(seen));
  return is.dcpa_m < was.dcpa_m - kManoeuvreCloser_m;
}

/// The previous plan's encounters with a role for the own ship whose target (by id, in the
/// traffic now) is not past and clear at `own` and has not manoeuvred since (manoeuvred()); with
/// opened_only, only those activated by now.
std::vector<world::HeldEncounter> unpassed(const world::Scenario& previous,
                                           const colregs::ColregsOptions& o,
                                           const std::vector<world::TargetShip>& traffic,
                                           const motion::ShipState& own, bool opened_only) {
  std::vector<world::HeldEncounter> out;
  for (const world::Encounter& e : previous.encounters) {
    if (world::role_of(e.situation) == world::OwnRole::none || e.target >= previous.targets.size())
      continue;
    if (opened_only && (!e.in_range || e.t_activation_s > own.t_s)) continue;
    const std::string& id = previous.targets[e.target].id;
    for (const world::TargetShip& t : traffic) {
      if (t.id == id && !colregs::past_and_clear(o, own, t.at(own.t_s)) &&
          !manoeuvred(previous.targets[e.target], t, own))
        out.push_back({id, e});
    }
  }
  return out;
}

}  // namespace

bool open_encounter(const world::Scenario& previous, const colregs::ColregsOptions& o,
                    const std::vector<world::TargetShip>& traffic, const motion::ShipState& own) {
  return !unpassed(previous, o, traffic, own, false).empty();
}

std::vector<world::HeldEncounter> held_encounters(const world::Scenario& previous,
                                                  const colregs::ColregsOptions& o,
                                                  const std::vector<world::TargetShip>& traffic,
                                                  const motion::ShipState& own) {
  return unpassed(previous, o, traffic, own, true);
}

}  // namespace dqsd::plan::detail
