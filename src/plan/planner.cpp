#include "dqsd/plan/planner.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/validation.hpp"
#include "ompl_problem.hpp"

namespace dqsd::plan {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::exact:
      return "exact";
    case PlanStatus::approximate:
      return "approximate";
    case PlanStatus::no_solution:
      return "no_solution";
    case PlanStatus::unreachable:
      return "unreachable";
    case PlanStatus::failed_check:
      return "failed_check";
  }
  return "unknown";
}

std::optional<PlanStatus> plan_status_from_string(std::string_view text) {
  for (const PlanStatus s : {PlanStatus::exact, PlanStatus::approximate, PlanStatus::no_solution,
                             PlanStatus::unreachable, PlanStatus::failed_check}) {
    if (text == to_string(s)) return s;
  }
  return std::nullopt;
}

std::vector<std::string> Planner::planner_names() {
  return plan::planner_names(PlannerKind::dqsd);
}

namespace {

using namespace detail;

// The planner's validity checks are at most this many ship lengths of travel apart.
constexpr double kCheckSpacingOverL = 0.25;

detail::SpaceBounds bounds_of(const world::Scenario& sc) {
  detail::SpaceBounds b;
  b.lo_W = sc.own.start_W.cwiseMin(sc.goal.p_W);
  b.hi_W = sc.own.start_W.cwiseMax(sc.goal.p_W);
  for (const auto& a : sc.map.polygons) {
    for (const auto& p : a.outer) {
      b.lo_W = b.lo_W.cwiseMin(p);
      b.hi_W = b.hi_W.cwiseMax(p);
    }
  }
  // A margin of 3 km (or a fifth of the span) around everything, for routes around the edge.
  const double margin = std::max(3000.0, 0.2 * (b.hi_W - b.lo_W).maxCoeff());
  b.lo_W.array() -= margin;
  b.hi_W.array() += margin;
  const double straight = (sc.goal.p_W - sc.own.start_W).norm();
  b.max_time_s = 3.0 * straight / sc.own.speed_mps + 3600.0;
  b.max_rudder_rad = sc.own.ship.particulars.rudder.max_rad;
  b.max_speed_mps = sc.own.speed_mps;
  return b;
}

}  // namespace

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
};

struct Planner::Impl {
  world::Scenario scenario;
  std::unique_ptr<world::World> world;
  unsigned seed = 1;
  PlannerId id = PlannerId::rrt;              // of scenario.planner.name, from the registry
  std::vector<ControlSegment> last_controls;  // of the last reported route
  double last_start_t = 0.0;

  /// statics: a world whose chart geometry and own model to share, or none to build them.
  Impl(world::Scenario s, const world::World* statics) : scenario(std::move(s)) {
    require_plannable(scenario);  // an in-memory scenario is refused as its file would be
    id = find_planner(scenario.planner.name)->id;
    configure_ompl_once();
    seed = scenario.planner.seed == 0 ? 1 : scenario.planner.seed;
    world = statics ? std::make_unique<world::World>(scenario, *statics) : make_world(scenario);
  }

  /// The planner checks states a quarter ship length apart; it plans with the hull inflated by
  /// half that on every side, so that the motion between its checks is clear as well. The dense
  /// re-check then uses the true hull, twice as densely.
  static std::unique_ptr<world::World> make_world(const world::Scenario& s) {
    return std::make_unique<world::World>(
        s, kCheckSpacingOverL * s.own.ship.particulars.length_m / 2.0);
  }

  PlanResult solve(const motion::ShipState& start, double deadline_s);

  /// The encounters of the rule costs, classified along the guide sailed at service speed (the
  /// route the ship would take without traffic); the world is rebuilt with them.
  void classify_encounters(const colregs::Track& nominal) {
    world::Scenario s = world->scenario();
    if (s.targets.empty() && s.encounters.empty()) return;
    s.encounters = colregs::classify_all(s, nominal);
    world =
        std::make_unique<world::World>(std::move(s), *world);  // the same chart: its geometry kept
  }
};

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The clearances the guide tries, widest first: the own domain's widest side radius (passing
/// land abeam keeps it out of the domain), half of it, two beams, and half a beam, the least any
/// hull needs: its reference point is the centre of a disk of radius B/2 inside the hull, so if
/// no path keeps B/2 the hull cannot pass at all.
std::vector<double> guide_clearances(const world::World& w, const motion::ShipState& start) {
  const auto& part = w.scenario().own.ship.particulars;
  const domain::Radii q = w.own_domain(objective_pose(w.scenario(), start)).radii();
  const double side = std::max(q.starb_m, q.port_m);
  std::vector<double> out;
  for (double c : {side, 0.5 * side, 2.0 * part.beam_m}) {
    if (c > 0.5 * part.beam_m && (out.empty() || c < out.back())) out.push_back(c);
  }
  out.push_back(0.5 * part.beam_m * (1.0 - 1e-6));
  return out;
}

GuideResult find_guide(const world::World& w, const motion::ShipState& start) {
  const world::Scenario& sc = w.scenario();
  GuideResult g;
  for (double c : guide_clearances(w, start)) {
    g = shortest_clear_path(sc.map, {start.x_W_m, start.y_W_m}, sc.goal.p_W, c);
    if (g.found) return g;
    if (g.reason.find("inside") != std::string::npos)
      break;  // start or goal in an area: no clearance helps
  }
  return g;
}

PlanStatus status_of(const VerifyResult& v) {
  if (!v.clear) return PlanStatus::failed_check;
  return v.goal_distance_m <= 0.0 ? PlanStatus::exact : PlanStatus::approximate;
}

/// The number of failed COLREGs checks of a route's trajectory, when the scenario costs the rules
/// (else 0): the officer of the watch's first question of a route, before its cost.
int violations_of(const world::Scenario& sc, const VerifyResult& check) {
  if (!sc.colregs.costs || sc.encounters.empty() || check.trajectory.empty()) return 0;
  int n = 0;
  for (const auto& t : colregs::evaluate(sc, states_of(check.trajectory)).targets)
    n += static_cast<int>(t.reasons.size());
  return n;
}

/// Between two clear routes that reach the goal: fewer failed rule checks first, then the cost.
bool cheaper(const Route& a, const Route& b) {
  if (a.violations != b.violations) return a.violations < b.violations;
  return a.check.cost < b.check.cost;
}

bool better(const Route& a, const Route& b) {  // a better than b
  if (b.status != PlanStatus::exact && b.status != PlanStatus::approximate)
    return a.status == PlanStatus::exact || a.status == PlanStatus::approximate;
  if (a.status == PlanStatus::exact && b.status != PlanStatus::exact) return true;
  if (a.status != b.status) return false;
  return a.status == PlanStatus::exact ? cheaper(a, b)
                                       : a.check.goal_distance_m < b.check.goal_distance_m;
}

/// Sails waypoints with course orders and screens the result (FCL on the planner's world); the
/// status says how it went (failed_check: a contact, at the end of the screened trajectory).
Route screen_route(const world::World& w, const ClosedLoop& loop, const motion::ShipState& start,
                   std::vector<Eigen::Vector2d> waypoints, std::vector<double> speeds = {}) {
  const world::Scenario& sc = w.scenario();
  Route r;
  const auto controls = course_orders_along(loop, start, waypoints, sc.goal,
                                            sc.own.ship.particulars.length_m, speeds);
  if (!controls) return r;
  VerifyOptions screen;
  screen.check_spacing_m = kDenseCheckSpacingOverL * sc.own.ship.particulars.length_m;
  screen.exact = false;
  r.check = verify(w, start, *controls, screen);
  r.status = status_of(r.check);
  if (r.status == PlanStatus::exact) r.violations = violations_of(sc, r.check);
  r.controls = *controls;
  r.waypoints_W = std::move(waypoints);
  r.leg_speeds_mps = std::move(speeds);
  return r;
}

std::optional<Route> sail_route(const world::World& w, const ClosedLoop& loop,
                                const motion::ShipState& start,
                                std::vector<Eigen::Vector2d> waypoints,
                                std::vector<double> speeds = {}) {
  Route r = screen_route(w, loop, start, std::move(waypoints), std::move(speeds));
  if (r.status != PlanStatus::exact) return std::nullopt;
  return r;
}

/// The leg (index of its first waypoint) of a polyline nearest to p.
std::size_t nearest_leg(const std::vector<Eigen::Vector2d>& wp, const Eigen::Vector2d& p) {
  std::size_t leg = 0;
  double nearest = INFINITY;
  for (std::size_t i = 0; i + 1 < wp.size(); ++i) {
    const Eigen::Vector2d& a = wp[i];
    const Eigen::Vector2d d = wp[i + 1] - a;
    const double t = std::clamp((p - a).dot(d) / std::max(1e-9, d.squaredNorm()), 0.0, 1.0);
    const double dist = (a + t * d - p).norm();
    if (dist < nearest) {
      nearest = dist;
      leg = i;
    }
  }
  return leg;
}

/// Repairs a route that meets traffic: slowing to 3/4 or 1/2 speed on every leg up to the
/// contact (to let the other ship pass), or a detour waypoint abeam of the first contact, on
/// either side of the leg, 2, 4 or 8 times the larger of the ship length and the own domain's
/// side radius out; the cheapest clear one is kept, else the one whose first contact comes
/// latest is repaired again (at most four repairs).
std::optional<Route> repaired(const world::World& w, const ClosedLoop& loop,
                              const motion::ShipState& start,
                              std::vector<Eigen::Vector2d> waypoints, double side_m) {
  Route r = screen_route(w, loop, start, std::move(waypoints));
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (r.status == PlanStatus::exact) return r;
    if (r.status != PlanStatus::failed_check || r.check.trajectory.empty()) return std::nullopt;
    const auto& c = r.check.trajectory.back().state;
    const Eigen::Vector2d p(c.x_W_m, c.y_W_m);
    const std::size_t leg = nearest_leg(r.waypoints_W, p);
    const Eigen::Vector2d d = (r.waypoints_W[leg + 1] - r.waypoints_W[leg]).normalized();
    const Eigen::Vector2d normal(-d.y(), d.x());
    std::optional<Route> best_clear;
    Route furthest = r;
    const auto consider_candidate = [&](Route cand) {
      if (cand.status == PlanStatus::exact) {
        if (!best_clear || cheaper(cand, *best_clear)) best_clear = std::move(cand);
      } else if (cand.status == PlanStatus::failed_check &&
                 cand.check.contact_time_s.value_or(0.0) >
                     furthest.check.contact_time_s.value_or(0.0)) {
        furthest = std::move(cand);
      }
    };
    std::vector<double> speeds = r.leg_speeds_mps;
    speeds.resize(r.waypoints_W.size() - 1, loop.speed_orders_mps.front());
    for (std::size_t k = 1; w.scenario().planner.speed_orders && k < loop.speed_orders_mps.size();
         ++k) {
      std::vector<double> slower = speeds;
      for (std::size_t i = 0; i <= leg; ++i)
        slower[i] = std::min(slower[i], loop.speed_orders_mps[k]);
      consider_candidate(screen_route(w, loop, start, r.waypoints_W, slower));
    }
    for (double k : {2.0, 4.0, 8.0}) {
      for (double side : {1.0, -1.0}) {
        std::vector<Eigen::Vector2d> wp = r.waypoints_W;
        wp.insert(wp.begin() + static_cast<long>(leg) + 1, p + side * k * side_m * normal);
        std::vector<double> sp = speeds;
        sp.insert(sp.begin() + static_cast<long>(leg) + 1, speeds[leg]);
        consider_candidate(screen_route(w, loop, start, wp, sp));
      }
      if (best_clear) return best_clear;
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
int shortcut(const world::World& w, const ClosedLoop& loop, const motion::ShipState& start,
             Route* best, const ChartClearance& chart, const std::function<bool()>& stop) {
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
        auto r = sail_route(w, loop, start, wp, sp);
        if (r && cheaper(*r, *best)) {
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

/// The legs of an OMPL course-control path: the start, every control's end and the goal's
/// centre, with each control's speed order for the leg it begins.
struct PathLegs {
  std::vector<Eigen::Vector2d> waypoints;
  std::vector<double> speeds;
};
PathLegs legs_of(const oc::PathControl& path, const world::Goal& goal) {
  PathLegs out;
  for (unsigned i = 0; i < static_cast<unsigned>(path.getStateCount()); ++i) {
    const auto* p =
        path.getState(i)->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
    const Eigen::Vector2d q(p->values[0], p->values[1]);
    if (!out.waypoints.empty() && (q - out.waypoints.back()).norm() <= 1.0) continue;
    if (!out.waypoints.empty()) {
      out.speeds.push_back(
          path.getControl(i - 1)->as<oc::RealVectorControlSpace::ControlType>()->values[1]);
    }
    out.waypoints.push_back(q);
  }
  if (out.waypoints.size() >= 2 && (out.waypoints.back() - goal.p_W).norm() <= goal.radius_m) {
    out.waypoints.back() = goal.p_W;
  } else {
    out.waypoints.push_back(goal.p_W);
    out.speeds.push_back(out.speeds.empty() ? 0.0 : out.speeds.back());
  }
  return out;
}

/// Douglas-Peucker simplification (Douglas & Peucker 1973) of a planner's legs: its tree edges
/// are a ship length or more each, and kinks below the tolerance are not worth a turn. A leg
/// kept takes the speed of the first leg it replaces.
PathLegs simplified(const PathLegs& legs, double tolerance_m) {
  const auto& p = legs.waypoints;
  if (p.size() < 3) return legs;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, p.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Eigen::Vector2d d = p[b] - p[a];
    double worst = 0.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Eigen::Vector2d q = p[i] - p[a];
      const double n = d.norm();
      const double dist = n > 0.0 ? std::abs(d.x() * q.y() - d.y() * q.x()) / n : q.norm();
      if (dist > worst) {
        worst = dist;
        at = i;
      }
    }
    if (worst > tolerance_m) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  PathLegs out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!keep[i]) continue;
    out.waypoints.push_back(p[i]);
    if (i + 1 < p.size()) out.speeds.push_back(legs.speeds[i]);
  }
  return out;
}

/// Where and to which side an alteration for one encounter starts on the nominal track: a give-way
/// vessel at the activation (rules 8, 14-16: early and substantial, to starboard; either side when
/// overtaking, rule 13); a stand-on vessel that the other ship is not keeping clear of at the
/// rule 17(a)(ii) point (nine tenths of its range, so that the turn begins inside it), to
/// starboard for a crossing target on the port side (rule 17(c)), either side when overtaken.
struct AlterationPoint {
  std::size_t k = 0;          // index into the nominal track
  double course_rad = 0.0;    // the course the alteration departs from
  std::vector<double> sides;  // +1 starboard, -1 port
};

std::optional<AlterationPoint> alteration_point(const world::Scenario& sc,
                                                const world::Encounter& e,
                                                const colregs::Track& nominal) {
  const world::OwnRole role = world::role_of(e.situation);
  if (role == world::OwnRole::none || e.target >= sc.targets.size()) return std::nullopt;
  const bool either =
      e.situation == world::Situation::overtaking || e.situation == world::Situation::overtaken;
  AlterationPoint a;
  a.course_rad = e.reference_course_rad;
  a.sides = either ? std::vector<double>{1.0, -1.0} : std::vector<double>{1.0};
  if (role == world::OwnRole::give_way) {
    while (a.k + 1 < nominal.size() && nominal[a.k].t_s < e.t_activation_s) ++a.k;
    return a;
  }
  const world::TargetShip& t = sc.targets[e.target];
  for (; a.k < nominal.size(); ++a.k) {
    const motion::ShipState& s = nominal[a.k];
    const world::TargetPose tp = t.at(s.t_s);
    const Eigen::Vector2d p(s.x_W_m, s.y_W_m);
    if ((tp.p_W - p).norm() > 0.9 * sc.colregs.stand_on_action_range_m) continue;
    const colregs::Cpa cpa =
        colregs::closest_approach(p, colregs::velocity_W(s), tp.p_W, colregs::velocity_W(tp));
    if (cpa.tcpa_s <= 0.0 || cpa.dcpa_m >= sc.colregs.safe_passing_m)
      return std::nullopt;  // it keeps clear, or passed
    a.course_rad = s.psi_rad;
    return a;
  }
  return std::nullopt;
}

/// The alterations an officer of the watch tries first, for each encounter on the guide that
/// calls for one (alteration_point): from that point a new course 30°, 45°, 60° or 90° off,
/// held for 1, 2 or 3 nautical miles, then on to the guide's next waypoint. Empty if the guide
/// meets no such encounter.
std::vector<std::vector<Eigen::Vector2d>> rule_manoeuvres(const world::Scenario& sc,
                                                          const GuideResult& guide,
                                                          const colregs::Track& nominal) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  const auto& wp = guide.waypoints_W;
  if (wp.size() < 2 || nominal.empty()) return out;
  const double length = sc.own.ship.particulars.length_m;
  for (const world::Encounter& e : sc.encounters) {
    const auto a = alteration_point(sc, e, nominal);
    if (!a) continue;
    const Eigen::Vector2d turn(nominal[a->k].x_W_m, nominal[a->k].y_W_m);
    const std::size_t leg = nearest_leg(wp, turn);  // the guide leg the turning point is on
    for (double side : a->sides) {
      for (double deg : {30.0, 45.0, 60.0, 90.0}) {
        for (double nm : {1.0, 2.0, 3.0}) {
          const double course = a->course_rad + side * units::deg(deg);
          std::vector<Eigen::Vector2d> w(wp.begin(), wp.begin() + static_cast<long>(leg) + 1);
          if ((turn - w.back()).norm() > length) w.push_back(turn);
          w.push_back(w.back() + nm * units::kNauticalMile_m *
                                     Eigen::Vector2d(std::cos(course), std::sin(course)));
          w.insert(w.end(), wp.begin() + static_cast<long>(leg) + 1, wp.end());
          out.push_back(std::move(w));
        }
      }
    }
  }
  return out;
}

}  // namespace

GuideResult chart_guide(const world::Scenario& sc) {
  const world::World w(sc);
  return find_guide(w, start_state(sc));
}

namespace {

/// Where the time of one solve went, stage by stage, for the diagnostics (an integrator tuning a
/// deadline wants to know).
class StageClock {
 public:
  explicit StageClock(Clock::time_point t0) : t0_(t0) {}
  void done(const char* what) {
    const double now = seconds_since(t0_);
    stages_.emplace_back(what, now - last_);
    last_ = now;
  }
  std::string text() const {
    std::string times = "time (ms):";
    for (const auto& [what, t] : stages_)
      times += " " + std::string(what) + " " + std::to_string(std::lround(1e3 * t)) + ";";
    times.pop_back();
    return times;
  }

 private:
  Clock::time_point t0_;
  double last_ = 0.0;
  std::vector<std::pair<const char*, double>> stages_;
};

/// The anytime search's allowance: an iteration budget (the same route on any machine) or a
/// deadline. With a deadline every stage stops early enough to finish the candidate in hand:
/// sailing it and its exact re-check, whose cost is the longest re-check seen in this call
/// (`checked`). Without that reserve a replan on a large chart returned several hundred ms late
/// (receding_horizon_benchmark).
class SearchBudget {
 public:
  SearchBudget(int iterations, double deadline_s, Clock::time_point t0)
      : budget_(iterations), deadline_s_(deadline_s), t0_(t0) {}
  /// OMPL's termination test: one iteration counted, or the deadline less twice the reserve.
  bool planner_done() { return budget_ > 0 ? ++count_ > budget_ : time_up(1.0, 2.0 * finish_s_); }
  /// A shortcut screening (it counts as 200 iterations) within num/den of the budget or deadline.
  bool shortcuts_done(int num, int den) {
    if (budget_ > 0) {
      count_ += 200;
      return count_ > budget_ * num / den;
    }
    return time_up(static_cast<double>(num) / den, finish_s_);
  }
  /// A re-check took `seconds`: the reserve is the longest.
  void checked(double seconds) { finish_s_ = std::max(finish_s_, seconds); }

 private:
  bool time_up(double fraction, double reserve_s) const {
    return seconds_since(t0_) + reserve_s > fraction * deadline_s_;
  }
  int budget_, count_ = 0;
  double deadline_s_, finish_s_ = 0.0;
  Clock::time_point t0_;
};

/// One OMPL control planner of the registry, seeded from the solve's stream.
ob::PlannerPtr make_ompl_planner(PlannerId id, const oc::SpaceInformationPtr& si, SeedStream& seeds,
                                 double length_m, const std::string& name) {
  switch (id) {
    case PlannerId::sst: {
      auto sst = std::make_shared<Seeded<oc::SST>>(si, seeds.next());
      sst->setSelectionRadius(2.0 * length_m);
      sst->setPruningRadius(0.5 * length_m);
      sst->setGoalBias(0.1);
      return sst;
    }
    case PlannerId::rrt: {
      auto rrt = std::make_shared<Seeded<oc::RRT>>(si, seeds.next());
      rrt->setGoalBias(0.1);
      return rrt;
    }
    case PlannerId::kpiece:
      return std::make_shared<Seeded<oc::KPIECE1>>(si, seeds.next());
    case PlannerId::est:
      return std::make_shared<Seeded<oc::EST>>(si, seeds.next());
    case PlannerId::pdst:
      return std::make_shared<Seeded<oc::PDST>>(si, seeds.next());
    case PlannerId::rrtstar_dubins:
    case PlannerId::grid_astar:
      break;  // baselines: refused by the Planner's constructor
  }
  throw std::logic_error("plan::Planner: '" + name + "' is not a DQSD planner");
}

/// The OMPL side of one solve: state and control spaces with the ship's samplers, the propagator
/// (the closed loop for course control, the yaw model for rudder control), the validity checker,
/// and the problem (start, goal disk, DQSD objective). The propagators hold `loop` and `model`
/// by reference: they must outlive the search.
struct OmplSearch {
  std::shared_ptr<oc::SpaceInformation> si;
  std::shared_ptr<ob::ProblemDefinition> pdef;
  std::shared_ptr<GoalDisk> goal;
};

/// The control bounds: the rudder order, or the course order and the speed order.
ob::RealVectorBounds control_bounds(const world::Scenario& sc, bool course) {
  const auto& part = sc.own.ship.particulars;
  ob::RealVectorBounds cb(course ? 2 : 1);
  cb.setLow(0, course ? -units::kPi : -part.rudder.max_rad);
  cb.setHigh(0, course ? units::kPi : part.rudder.max_rad);
  if (course) {
    cb.setLow(1, sc.planner.speed_orders
                     ? kSpeedOrderFractions[std::size(kSpeedOrderFractions) - 1] * sc.own.speed_mps
                     : sc.own.speed_mps);
    cb.setHigh(1, sc.own.speed_mps);
  }
  return cb;
}

/// The search, or nothing if the start state is not valid.
std::optional<OmplSearch> make_search(const world::World& world, const motion::ShipState& start,
                                      const Corridor& corridor,
                                      const std::shared_ptr<SeedStream>& seeds,
                                      const ClosedLoop& loop, const motion::SwayYawModel& model) {
  const world::Scenario& sc = world.scenario();
  const bool course = sc.planner.control == world::ControlMode::course;
  const double length = sc.own.ship.particulars.length_m, speed = sc.own.speed_mps;
  auto space = make_state_space(bounds_of(sc), length);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, course ? 2 : 1);
  cspace->setBounds(control_bounds(sc, course));
  // Every OMPL generator of this call is seeded from its own stream (thread-independent results).
  space->setStateSamplerAllocator(
      [seeds, length, corridor](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<ShipStateSampler>(s, seeds->next(), length, corridor);
      });
  cspace->setControlSamplerAllocator(
      [seeds, course](const oc::ControlSpace* c) -> oc::ControlSamplerPtr {
        if (course) return std::make_shared<CourseSampler>(c, seeds->next());
        return std::make_shared<RudderSampler>(c, seeds->next());
      });
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  // Validity is checked at every propagation step: a quarter of a ship length of travel, two
  // autopilot periods (closed_loop.hpp).
  si->setPropagationStepSize(2.0 * loop.period_s);
  if (course) {
    // Legs from a ship length to 20 (6 km for a VLCC).
    si->setMinMaxControlDuration(4, 80);
    si->setDirectedControlSamplerAllocator(
        [speed, seeds](const oc::SpaceInformation* s) -> oc::DirectedControlSamplerPtr {
          return std::make_shared<CourseDirectedSampler>(s, speed, seeds->next());
        });
    si->setStatePropagator(
        [&loop](const ob::State* from, const oc::Control* c, double duration, ob::State* to) {
          motion::ShipState s = to_ship_state(from);
          const double* v = c->as<oc::RealVectorControlSpace::ControlType>()->values;
          const int n = std::max(1, static_cast<int>(std::lround(duration / loop.period_s)));
          for (int i = 0; i < n; ++i) s = loop.step(s, v[0], nullptr, v[1]);
          from_ship_state(s, to);
        });
  } else {
    si->setMinMaxControlDuration(1, 8);
    si->setStatePropagator(
        [&model](const ob::State* from, const oc::Control* c, double duration, ob::State* to) {
          motion::ShipState s = to_ship_state(from);
          const double order = c->as<oc::RealVectorControlSpace::ControlType>()->values[0];
          s = motion::propagate(model, s, order, duration, 1.0);
          from_ship_state(s, to);
        });
  }
  si->setStateValidityChecker(
      std::make_shared<ShipValidityChecker>(si, world, sc.planner.domain_hard));
  si->setup();

  OmplSearch search{si, std::make_shared<ob::ProblemDefinition>(si), nullptr};
  ob::ScopedState<> start_state(space);
  from_ship_state(start, start_state.get());
  if (!si->isValid(start_state.get())) return std::nullopt;
  search.pdef->addStartState(start_state);
  search.goal = std::make_shared<GoalDisk>(si, sc.goal);
  search.goal->seed(seeds->next());
  search.pdef->setGoal(search.goal);
  search.pdef->setOptimizationObjective(std::make_shared<DomainObjective>(si, world));
  return search;
}

/// The routes of one solve as they come: each is re-checked exactly (what is reported is what was
/// checked) and the best kept (cheaper()).
class Candidates {
 public:
  Candidates(const world::World& world, const motion::ShipState& start, SearchBudget& budget,
             Clock::time_point t0, PlanResult* out)
      : world_(world), start_(start), budget_(budget), t0_(t0), out_(out) {
    vo_.check_spacing_m = kDenseCheckSpacingOverL * world.scenario().own.ship.particulars.length_m;
  }

  void consider(Route r) {
    const auto check_t0 = Clock::now();
    r.check = verify(world_, start_, r.controls, vo_);
    budget_.checked(seconds_since(check_t0));
    r.status = status_of(r.check);
    r.violations = r.status == PlanStatus::exact ? violations_of(world_.scenario(), r.check) : 0;
    if (r.status == PlanStatus::failed_check) {
      ++failed_checks_;
      if (best_.status == PlanStatus::no_solution) {
        best_.status = PlanStatus::failed_check;
        out_->diagnostics.push_back(
            "a planner's path touches '" + r.check.contact_id + "' at t = " +
            std::to_string(r.check.contact_time_s.value_or(0.0)) + " s in the dense re-check");
      }
      return;
    }
    if (!out_->first_solution_time_s && r.status == PlanStatus::exact)
      out_->first_solution_time_s = seconds_since(t0_);
    if (better(r, best_)) best_ = std::move(r);
  }

  const Route& best() const { return best_; }
  int failed_checks() const { return failed_checks_; }

 private:
  const world::World& world_;
  const motion::ShipState& start_;
  SearchBudget& budget_;
  Clock::time_point t0_;
  PlanResult* out_;
  VerifyOptions vo_;
  Route best_;
  int failed_checks_ = 0;
};

/// An OMPL path as a route: for course control an exact path is re-sailed along its leg ends
/// (simplified first) and shortened; otherwise, or if that fails, its controls as they are.
Route route_of(const oc::PathControl& path, bool exact, const world::World& world,
               const ClosedLoop& loop, const motion::ShipState& start, const ChartClearance& chart,
               bool shorten, const std::function<bool()>& stop_shortcuts) {
  const world::Scenario& sc = world.scenario();
  const bool course = sc.planner.control == world::ControlMode::course;
  Route r;
  if (course && exact) {
    const PathLegs legs = legs_of(path, sc.goal);
    const PathLegs simple = simplified(legs, sc.own.ship.particulars.length_m);
    auto sailed = sail_route(world, loop, start, simple.waypoints, simple.speeds);
    if (!sailed) sailed = sail_route(world, loop, start, legs.waypoints, legs.speeds);
    if (sailed) {
      if (shorten) shortcut(world, loop, start, &*sailed, chart, stop_shortcuts);
      r = std::move(*sailed);
    }
  }
  if (r.controls.empty()) {
    for (unsigned i = 0; i < static_cast<unsigned>(path.getControlCount()); ++i) {
      const double* v = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
      if (course)
        r.controls.push_back({0.0, path.getControlDuration(i), v[0], v[1]});
      else
        r.controls.push_back({v[0], path.getControlDuration(i), std::nullopt, std::nullopt});
    }
  }
  return r;
}

/// The first routes, before any OMPL pass (course control with the guide): the guide sailed by
/// the autopilot, repaired where traffic is in the way, and shortened within half the allowance;
/// then, when the rules are costed, the standard alteration for the encounters that call for one
/// (rules 8, 13-17) shortened within three quarters.
void seed_routes(const world::World& world, const motion::ShipState& start,
                 const colregs::Track& nominal, const ClosedLoop& loop, const ChartClearance& chart,
                 SearchBudget& budget, StageClock& stages, Candidates& candidates,
                 PlanResult& out) {
  const world::Scenario& sc = world.scenario();
  const auto& part = sc.own.ship.particulars;
  const bool first_only = sc.planner.stop_at_first_solution;
  // The seed: the guide sailed with the autopilot.
  const domain::Radii q = world.own_domain(objective_pose(sc, start)).radii();
  const double side = std::max({part.length_m, q.starb_m, q.port_m});
  if (auto seeded = repaired(world, loop, start, out.guide.waypoints_W, side)) {
    bool detoured = seeded->waypoints_W.size() > out.guide.waypoints_W.size();
    for (double v : seeded->leg_speeds_mps) detoured = detoured || v < sc.own.speed_mps;
    candidates.consider(*seeded);  // the first solution
    out.diagnostics.push_back(
        candidates.best().status != PlanStatus::exact
            ? "the guide, sailed by the autopilot, failed the dense re-check"
        : detoured ? "the guide, sailed by the autopilot with detours or a slower speed for "
                     "traffic, is clear: the first route"
                   : "the guide, sailed by the autopilot, is clear: the first route");
    // Shortened within half the time (or budget), leaving the rest for other routes.
    const std::function<bool()> half = [&budget] { return budget.shortcuts_done(1, 2); };
    if (!first_only && shortcut(world, loop, start, &*seeded, chart, half) > 0)
      candidates.consider(std::move(*seeded));
  } else {
    out.diagnostics.push_back(
        "the guide, sailed by the autopilot, is not clear (traffic or a turn too tight): "
        "searching");
  }
  stages.done("the guide sailed and shortened");
  // The standard alterations for the encounters that call for one (rules 8, 13-17): the clear one
  // with the fewest failed rule checks, then the least cost.
  if (!sc.colregs.costs) return;
  std::optional<Route> pick;
  for (auto& wp : rule_manoeuvres(sc, out.guide, nominal)) {
    auto r = repaired(world, loop, start, std::move(wp), side);
    if (r && (!pick || cheaper(*r, *pick))) pick = std::move(r);
  }
  if (pick) {
    out.diagnostics.push_back(
        "a standard alteration for an encounter, sailed by the autopilot, is clear");
    candidates.consider(*pick);
    const std::function<bool()> share = [&budget] { return budget.shortcuts_done(3, 4); };
    if (!first_only && shortcut(world, loop, start, &*pick, chart, share) > 0)
      candidates.consider(std::move(*pick));
  }
  stages.done("standard alterations");
}

/// The result from the best route, with the route-quality and COLREGs figures; true if the best
/// is a route to report (exact or approximate).
bool report(const Route& best, const world::Scenario& sc, PlanResult* out) {
  const bool routed = best.status == PlanStatus::exact || best.status == PlanStatus::approximate;
  if (routed) {
    out->status = best.status;
    out->cost = best.check.cost;
    out->min_clearance_m = best.check.min_clearance_m;
    out->max_intrusion_degree = best.check.max_intrusion_degree;
    out->goal_distance_m = best.check.goal_distance_m;
    out->trajectory = best.check.trajectory;
    out->waypoints_W = best.waypoints_W;
    out->shortcuts = best.shortcuts;
    out->duration_s = duration_s(out->trajectory);
    out->length_m = path_length_m(out->trajectory);
    out->planner_cost = out->cost;
  } else {
    out->status = best.status;
  }
  out->quality = route_quality(out->trajectory, sc.own.ship.particulars.length_m,
                               reference_length_m(out->guide, sc.goal));
  out->colregs = colregs::evaluate(sc, states_of(out->trajectory));
  return routed;
}

}  // namespace

PlanResult Planner::Impl::solve(const motion::ShipState& start, double deadline_s) {
  const auto t0 = Clock::now();
  PlanResult out;
  // The chart-wide guide; without one at the least clearance a hull needs, there is no route.
  out.guide = find_guide(*world, start);
  StageClock stages(t0);
  colregs::Track nominal;
  if (out.guide.found) {
    nominal = colregs::nominal_track(out.guide.waypoints_W, world->scenario().own.speed_mps,
                                     start.t_s, 10.0);
    classify_encounters(nominal);
  }
  stages.done("guide and encounters");
  const world::Scenario& sc = world->scenario();
  const auto& part = sc.own.ship.particulars;
  const bool course = sc.planner.control == world::ControlMode::course;
  out.planner = sc.planner.name;
  out.seed = seed;
  out.planned_encounters = sc.encounters;
  if (!out.guide.found) {
    out.status = PlanStatus::unreachable;
    out.diagnostics.push_back("the goal cannot be reached on the chart: " + out.guide.reason);
    out.planning_time_s = seconds_since(t0);
    return out;
  }
  const bool use_guide = sc.planner.guide;
  const ChartClearance chart(sc.map, part.beam_m);
  auto seeds = std::make_shared<SeedStream>(seed);
  Corridor corridor;
  if (use_guide)
    corridor = {out.guide.waypoints_W, std::max(out.guide.clearance_m, 2.0 * part.length_m), 0.5};
  const motion::SwayYawModel model = own_model(sc, sc.own.speed_mps);
  const ClosedLoop loop = closed_loop_for(sc, sc.own.speed_mps);
  std::optional<OmplSearch> search = make_search(*world, start, corridor, seeds, loop, model);
  if (!search) {
    out.diagnostics.push_back(
        "the start state is not valid (hull contact, or out of the map's bounds)");
    out.planning_time_s = seconds_since(t0);
    return out;
  }

  // Anytime by restarts: each pass grows a fresh tree until its first exact solution (or the
  // limit); its route is shortened (course control) and measured with the true objective, and
  // the cheapest clear route is kept. With stop_at_first_solution, the first route found.
  SearchBudget budget(sc.planner.iterations, deadline_s, t0);
  const ob::PlannerTerminationCondition limit([&budget] { return budget.planner_done(); });
  // Shortcut searches count against the same allowance.
  const std::function<bool()> stop_shortcuts = [&budget] { return budget.shortcuts_done(1, 1); };
  const bool first_only = sc.planner.stop_at_first_solution;
  Candidates candidates(*world, start, budget, t0, &out);
  if (course && use_guide)
    seed_routes(*world, start, nominal, loop, chart, budget, stages, candidates, out);
  GoalDisk& goal = *search->goal;
  goal.start_clock();
  int passes = 0;
  while (!limit() && !(first_only && candidates.best().status == PlanStatus::exact)) {
    goal.start_clock();
    const ob::PlannerTerminationCondition ptc(
        [&limit, &goal] { return limit() || goal.first_reached_s() >= 0.0; });
    search->pdef->clearSolutionPaths();
    ob::PlannerPtr planner =
        make_ompl_planner(id, search->si, *seeds, part.length_m, sc.planner.name);
    planner->setProblemDefinition(search->pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(ptc);
    ++passes;
    if (status != ob::PlannerStatus::EXACT_SOLUTION &&
        status != ob::PlannerStatus::APPROXIMATE_SOLUTION)
      continue;
    candidates.consider(route_of(*search->pdef->getSolutionPath()->as<oc::PathControl>(),
                                 status == ob::PlannerStatus::EXACT_SOLUTION, *world, loop, start,
                                 chart, !first_only, stop_shortcuts));
  }
  stages.done("OMPL passes");
  const Route& best = candidates.best();
  if (report(best, sc, &out)) {
    last_controls = best.controls;
    last_start_t = start.t_s;
  }
  stages.done("route evaluation");
  out.diagnostics.push_back(stages.text());
  out.diagnostics.push_back(
      std::to_string(passes) + " planner passes (" + sc.planner.name + ", " +
      world::to_string(sc.planner.control) + " control), " +
      std::to_string(candidates.failed_checks()) + " failed the dense re-check; guide " +
      std::to_string(static_cast<long>(out.guide.length_m)) + " m at " +
      std::to_string(static_cast<long>(out.guide.clearance_m)) + " m clearance");
  if (out.status != PlanStatus::exact) {
    out.diagnostics.push_back(
        out.status == PlanStatus::approximate
            ? "no route reaches the goal disk in the time; the closest ends " +
                  std::to_string(static_cast<long>(out.goal_distance_m)) + " m from it"
            : "no clear route was found in the time (traffic or narrow water); try a longer time");
  }
  out.planning_time_s = seconds_since(t0);
  return out;
}

Planner::Planner(world::Scenario scenario)
    : impl_(std::make_unique<Impl>(std::move(scenario), nullptr)) {}
Planner::Planner(world::Scenario scenario, const Planner& same_chart)
    : impl_(std::make_unique<Impl>(std::move(scenario), same_chart.impl_->world.get())) {}
Planner::~Planner() = default;

const world::Scenario& Planner::scenario() const {
  return impl_->world->scenario();
}

PlanResult Planner::plan(double deadline_s) {
  return impl_->solve(start_state(impl_->world->scenario()), deadline_s);
}

PlanResult Planner::replan(const motion::ShipState& own, std::vector<world::TargetShip> traffic,
                           double deadline_s) {
  const auto t0 = Clock::now();
  // The remaining part of the previous route, as orders from the new state's time on.
  std::vector<ControlSegment> remaining;
  double t = impl_->last_start_t;
  for (const ControlSegment& c : impl_->last_controls) {
    const double end = t + c.duration_s;
    if (end > own.t_s + 1e-9)
      remaining.push_back(
          {c.rudder_order_rad, end - std::max(t, own.t_s), c.course_order_rad, c.speed_order_mps});
    t = end;
  }
  world::Scenario sc = impl_->world->scenario();
  sc.targets = std::move(traffic);
  sc.own.start_W = {own.x_W_m, own.y_W_m};
  sc.own.heading_rad = own.psi_rad;
  // Only the traffic and the own state changed: the chart geometry and the own ship model are
  // kept (world::World's sharing constructor), the targets' domains rebuilt.
  impl_->world = std::make_unique<world::World>(sc, *impl_->world);
  // The remaining route's re-check comes first and counts against the deadline; the search gets
  // what is left.
  std::optional<VerifyResult> kept_check;
  if (!remaining.empty()) {
    VerifyOptions vo;
    vo.check_spacing_m = kDenseCheckSpacingOverL * sc.own.ship.particulars.length_m;
    kept_check = verify(*impl_->world, own, remaining, vo);
  }
  PlanResult fresh = impl_->solve(own, std::max(0.0, deadline_s - seconds_since(t0)));
  if (kept_check) {
    const VerifyResult& kept = *kept_check;
    if (kept.clear && kept.goal_distance_m <= 0.0 &&
        (!fresh.has_route() || kept.cost < fresh.cost)) {
      fresh.status = PlanStatus::exact;
      fresh.cost = kept.cost;
      fresh.trajectory = kept.trajectory;
      fresh.min_clearance_m = kept.min_clearance_m;
      fresh.max_intrusion_degree = kept.max_intrusion_degree;
      fresh.goal_distance_m = 0.0;
      fresh.duration_s = duration_s(kept.trajectory);
      fresh.length_m = path_length_m(kept.trajectory);
      fresh.diagnostics.push_back(
          "kept the remaining part of the previous route (still clear, cheaper)");
      impl_->last_controls = remaining;
      impl_->last_start_t = own.t_s;
    }
  }
  fresh.planning_time_s = seconds_since(t0);
  return fresh;
}

}  // namespace dqsd::plan
