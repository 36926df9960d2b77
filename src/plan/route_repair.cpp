#include "route_repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "dqsd/colregs/evaluation.hpp"

namespace dqsd::plan::detail {
namespace {

/// Passes at or just beyond the safe passing distance are priced as a fraction of a failed check
/// (the project's choice): the route is sailed by an autopilot on another model, replanned from
/// sailed states and met by ships that do not keep course exactly, so a plan that passes at the
/// distance itself is sailed short of it (dqsd simulate, issue #28: 0.92 nm for a 1 nm plan). The
/// fraction falls linearly from kPassingBand at the distance to 0 at (1 + kPassingMargin) times
/// it; a pass closer than the distance pays the full price (and its failed check). Half a price at
/// the distance: at a full one a lawful pass at 1.01 nm was priced nearly like a pass at 0.64 nm
/// with its failed check, and lost to it for 16 minutes of passage (imazu-19, stop 39).
constexpr double kPassingMargin = 0.25;
constexpr double kPassingBand = 0.5;

}  // namespace

PlanStatus status_of(const VerifyResult& v) {
  if (!v.clear) return PlanStatus::failed_check;
  return v.goal_distance_m <= 0.0 ? PlanStatus::exact : PlanStatus::approximate;
}

/// The number of failed COLREGs checks of a route's trajectory, when the scenario costs the rules
/// (else 0): the officer of the watch's first question of a route, before its cost. The route's
/// own rule 10 faults (colregs/traffic_separation.hpp) count as failed checks too.
int violations_of(const world::Scenario& sc, const colregs::ColregsOptions& o,
                  const VerifyResult& check, double* shortfall) {
  if (shortfall) *shortfall = 0.0;
  if (!o.costs || (sc.encounters.empty() && sc.map.routeing.empty()) || check.trajectory.empty())
    return 0;
  const colregs::Evaluation ev = colregs::evaluate(sc, o, states_of(check.trajectory));
  int n = static_cast<int>(ev.traffic_separation.size());
  if (sc.encounters.empty()) return n;
  for (const auto& t : ev.targets) {
    n += static_cast<int>(t.reasons.size());
    // The distance the encounter owes (less than safe_passing_m where it began too close for it);
    // the safe passing distance from the ships the own ship owes none.
    const double s = t.safe_distance_m > 0.0 ? t.safe_distance_m : o.safe_passing_m;
    if (!shortfall || s <= 0.0) continue;
    *shortfall +=
        t.dcpa_m < s
            ? 1.0
            : kPassingBand *
                  std::clamp((1.0 + kPassingMargin - t.dcpa_m / s) / kPassingMargin, 0.0, 1.0);
    // Rule 8(d): a safe distance from every ship, whether or not the rules give the own ship a
    // role toward it (a ship that stopped, or that is not in risk of collision by the
    // classification): passing one closer than the distance is priced as a failed check.
    if (t.verdict == colregs::Verdict::not_applicable && t.dcpa_m < o.safe_passing_m)
      *shortfall += 1.0;
  }
  return n;
}

/// A route's rank: the objective without its COLREGs rates, plus a price per failed rule check of
/// the evaluation (issue #28: "a failed check needs a documented price against time"). The rates
/// shape the search toward lawful routes; the evaluation is what judges a route, and one scalar
/// keeps the ranking a total order (comparing failed checks first and time only when they differ
/// is not transitive: a slow route that loses to a lawful one could beat it through a fast
/// unlawful one, and candidates come in any order). The rest of the objective (time, domain
/// intrusions, rudder) is the seaman's price of the route itself.
double ranked_cost(const Route& r, double failed_check_price) {
  return r.check.cost - r.check.rule_cost +
         failed_check_price * (r.violations + r.passing_shortfall);
}

bool cheaper(const Route& a, const Route& b, double failed_check_price) {
  return ranked_cost(a, failed_check_price) < ranked_cost(b, failed_check_price);
}

double failed_check_price(const Problem& options) {
  return options.planner.w_time * options.colregs.failed_check_s;
}

/// Sails waypoints with course orders and screens the result (FCL on the planner's world); the
/// status says how it went (failed_check: a contact, at the end of the screened trajectory).
Route screen_route(const world::World& w, const Problem& options, const ClosedLoop& loop,
                   const motion::ShipState& start, std::vector<Eigen::Vector2d> waypoints,
                   std::vector<double> speeds, double first_leg_m) {
  const world::Scenario& sc = w.scenario();
  Route r;
  const auto controls =
      course_orders_along(loop, start, waypoints, sc.goal, sc.own.ship.particulars.length_m, speeds,
                          {}, std::numeric_limits<double>::infinity(), first_leg_m);
  if (!controls) return r;
  VerifyOptions screen;
  screen.exact = false;
  r.check = verify(w, options, start, *controls, screen);
  r.status = status_of(r.check);
  if (r.status == PlanStatus::exact)
    r.violations = violations_of(sc, options.colregs, r.check, &r.passing_shortfall);
  r.controls = *controls;
  r.waypoints_W = std::move(waypoints);
  r.leg_speeds_mps = std::move(speeds);
  r.first_leg_m = first_leg_m;
  return r;
}

std::optional<Route> sail_route(const world::World& w, const Problem& options,
                                const ClosedLoop& loop, const motion::ShipState& start,
                                std::vector<Eigen::Vector2d> waypoints, std::vector<double> speeds,
                                double first_leg_m) {
  Route r =
      screen_route(w, options, loop, start, std::move(waypoints), std::move(speeds), first_leg_m);
  if (r.status != PlanStatus::exact) return std::nullopt;
  return r;
}

/// Repairs a route that meets traffic: slowing to 3/4 or 1/2 speed on every leg up to the
/// contact (to let the other ship pass), or a detour waypoint abeam of the first contact, on
/// either side of the leg, 2, 4 or 8 times the larger of the ship length and the own domain's
/// side radius out; the cheapest clear one is kept, else the one whose first contact comes
/// latest is repaired again (at most four repairs).
std::optional<Route> repaired(const world::World& w, const Problem& options, const ClosedLoop& loop,
                              const motion::ShipState& start,
                              std::vector<Eigen::Vector2d> waypoints, double side_m,
                              const std::function<bool()>& stop, std::vector<double> leg_speeds) {
  const auto stopped = [&stop] { return stop && stop(); };
  if (stopped()) return std::nullopt;
  Route r = screen_route(w, options, loop, start, std::move(waypoints), std::move(leg_speeds));
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (r.status == PlanStatus::exact) return r;
    if (stopped()) return std::nullopt;
    if (r.status != PlanStatus::failed_check || r.check.trajectory.empty()) return std::nullopt;
    const auto& c = r.check.trajectory.back().state;
    const Eigen::Vector2d p(c.x_W_m, c.y_W_m);
    const std::size_t leg = nearest_leg(r.waypoints_W, p);
    const Eigen::Vector2d d = (r.waypoints_W[leg + 1] - r.waypoints_W[leg]).normalized();
    const Eigen::Vector2d normal(-d.y(), d.x());
    std::optional<Route> best_clear;
    Route furthest = r;
    bool out_of_time = false;
    const auto consider_candidate = [&](auto&& sail) {
      if (!out_of_time) out_of_time = stopped();
      if (out_of_time) return;
      Route cand = sail();
      if (cand.status == PlanStatus::exact) {
        if (!best_clear || cheaper(cand, *best_clear, failed_check_price(options)))
          best_clear = std::move(cand);
      } else if (cand.status == PlanStatus::failed_check &&
                 cand.check.contact_time_s.value_or(0.0) >
                     furthest.check.contact_time_s.value_or(0.0)) {
        furthest = std::move(cand);
      }
    };
    std::vector<double> speeds = r.leg_speeds_mps;
    speeds.resize(r.waypoints_W.size() - 1, loop.speed_orders_mps.front());
    // The contact's point on its leg: slowing up to there only, the speed ordered before resumed
    // after it (issue #28: a ship that slows to let another pass does not trail her for hours).
    const Eigen::Vector2d a = r.waypoints_W[leg], b = r.waypoints_W[leg + 1];
    const double along = std::clamp((p - a).dot(d), 0.0, (b - a).norm());
    const double length = w.scenario().own.ship.particulars.length_m;
    const bool split = along > length && (b - a).norm() - along > length;
    for (std::size_t k = 1; options.planner.speed_orders && k < loop.speed_orders_mps.size(); ++k) {
      std::vector<double> slower = speeds;
      for (std::size_t i = 0; i <= leg; ++i)
        slower[i] = std::min(slower[i], loop.speed_orders_mps[k]);
      if (split) {
        std::vector<Eigen::Vector2d> wp = r.waypoints_W;
        wp.insert(wp.begin() + static_cast<long>(leg) + 1, a + along * d);
        std::vector<double> sp = slower;
        sp.insert(sp.begin() + static_cast<long>(leg) + 1, speeds[leg]);
        consider_candidate([&] { return screen_route(w, options, loop, start, wp, sp); });
      }
      consider_candidate(
          [&] { return screen_route(w, options, loop, start, r.waypoints_W, slower); });
    }
    for (double k : {2.0, 4.0, 8.0}) {
      for (double side : {1.0, -1.0}) {
        std::vector<Eigen::Vector2d> wp = r.waypoints_W;
        wp.insert(wp.begin() + static_cast<long>(leg) + 1, p + side * k * side_m * normal);
        std::vector<double> sp = speeds;
        sp.insert(sp.begin() + static_cast<long>(leg) + 1, speeds[leg]);
        consider_candidate([&] { return screen_route(w, options, loop, start, wp, sp); });
      }
      if (best_clear || out_of_time) return best_clear;
    }
    if (furthest.check.contact_time_s.value_or(0.0) <= r.check.contact_time_s.value_or(0.0))
      return std::nullopt;  // no progress
    r = furthest;
  }
  return r.status == PlanStatus::exact ? std::optional<Route>(r) : std::nullopt;
}

/// Shortcuts in control space: replace a run of legs by one leg between its ends (the waypoints
/// between them removed), re-sailed and screened; kept if cheaper. Longest runs first, then
/// single waypoints, until nothing improves or the time is up.
int shortcut(const world::World& w, const Problem& options, const ClosedLoop& loop,
             const motion::ShipState& start, Route* best, const ChartClearance& chart,
             const std::function<bool()>& stop) {
  // A direct leg must keep at least the beam from the chart before it is worth sailing.
  const double need = w.scenario().own.ship.particulars.beam_m;
  int removed = 0;
  bool improved = true;
  while (improved && !stop()) {
    improved = false;
    const std::size_t n = best->waypoints_W.size();
    // Runs (i, j): waypoints i+1 .. j-1 removed; longest first.
    for (std::size_t span = n - 1; span >= 2 && !improved && !stop(); --span) {
      for (std::size_t i = 0; i + span < n && !improved && !stop(); ++i) {
        if (!chart.segment_clear(best->waypoints_W[i], best->waypoints_W[i + span], need)) continue;
        std::vector<Eigen::Vector2d> wp(best->waypoints_W.begin(),
                                        best->waypoints_W.begin() + static_cast<long>(i) + 1);
        wp.insert(wp.end(), best->waypoints_W.begin() + static_cast<long>(i + span),
                  best->waypoints_W.end());
        std::vector<double> sp;  // leg i takes over its own speed; the later legs keep theirs
        if (!best->leg_speeds_mps.empty()) {
          sp.assign(best->leg_speeds_mps.begin(),
                    best->leg_speeds_mps.begin() + static_cast<long>(i) + 1);
          sp.insert(sp.end(), best->leg_speeds_mps.begin() + static_cast<long>(i + span),
                    best->leg_speeds_mps.end());
        }
        auto r = sail_route(w, options, loop, start, wp, sp);
        if (r && cheaper(*r, *best, failed_check_price(options))) {
          removed += static_cast<int>(span) - 1;
          r->shortcuts = best->shortcuts + static_cast<int>(span) - 1;
          *best = std::move(*r);
          improved = true;
        }
      }
    }
  }
  return removed;
}

}  // namespace dqsd::plan::detail
