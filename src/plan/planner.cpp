#include "dqsd/plan/planner.hpp"

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/validation.hpp"
#include "ompl_problem.hpp"
#include "ompl_search.hpp"
#include "replan_memory.hpp"
#include "route_repair.hpp"
#include "rule_manoeuvres.hpp"
#include "search_clock.hpp"

namespace dqsd::plan {

std::vector<std::string> Planner::planner_names() {
  return plan::planner_names(PlannerKind::dqsd);
}

namespace {

using namespace detail;

// The planner's validity checks are at most this many ship lengths of travel apart.
constexpr double kCheckSpacingOverL = 0.25;
/// The share of a replan's deadline the remaining route's longer holds may take (replan_memory.hpp,
/// kept_route): the project's choice, so that the search keeps most of it.
constexpr double kHeldLongerShare = 0.1;

}  // namespace

struct Planner::Impl {
  /// The problem, its situation always the world's (rebuilt with it: the classified encounters, a
  /// replan's traffic and start).
  Problem problem;
  std::unique_ptr<world::World> world;
  unsigned seed = 1;
  PlannerId id = PlannerId::rrt;                  // of problem.planner.name, from the registry
  std::vector<ControlSegment> last_controls;      // of the last reported route
  std::vector<Eigen::Vector2d> last_waypoints_W;  // its waypoints (course control)
  std::vector<double> last_leg_speeds_mps;        // its speed orders per leg (empty: service)
  double last_start_t = 0.0;
  double last_first_leg_m = 0.0;  // its first_leg_m (course_orders_along)
  /// The last solve's best route's rank (route_repair.hpp, ranked_cost): what a replan's kept route
  /// is weighed against, by the same measure the candidates were ranked with.
  double last_ranked_cost = 0.0;
  /// The chart's clearance grid (the shortcuts' test), built on the first solve and kept: the map
  /// does not change between replans.
  std::unique_ptr<ChartClearance> chart;
  /// With a deadline: the time kept back for what follows the search (the route's evaluation, and
  /// in replan the kept route's), the longest of the last calls (decaying, so that one slow call on
  /// a busy machine does not hold back every later one).
  double finish_reserve_s = 0.0;
  /// A replan has a clear route to fall back on (the kept one): a late candidate is dropped
  /// rather than checked past the deadline.
  bool fallback = false;
  /// Time of solve's final evaluation (report), for finish_reserve_s.
  double last_report_s = 0.0;
  /// The longest re-check time per second of route of the last calls (decaying): times the
  /// duration of the guide sailed, the search's first reserve (SearchBudget), so that the seed is
  /// not begun when its re-check cannot end by the deadline.
  double check_rate = 0.0;
  double check_reserve_s = 0.0;  // that first reserve, in the last call
  double screen_s = 0.0;         // a replan's re-sailing of its kept route: a screening's time
  /// The last solve's guide, and whether the next solve is a replan with a deadline: then the
  /// guide is the rest of the last one from the new start, when the leg to it keeps the guide's
  /// clearance (reused_guide), instead of a new search of the chart.
  GuideResult last_guide;
  bool reuse_guide = false;
  std::unique_ptr<ChartClearance> guide_chart;  // reach: the guide's clearance
  double guide_chart_reach_m = 0.0;

  /// The rest of last_guide from `start`: the start, then its waypoints after the leg nearest to
  /// it (skipping the next one when the leg past it is clear too), if the first leg keeps the
  /// guide's clearance; else nothing.
  std::optional<GuideResult> reused_guide(const motion::ShipState& start) {
    const auto& wp = last_guide.waypoints_W;
    if (!last_guide.found || wp.size() < 2) return std::nullopt;
    const double c = last_guide.clearance_m;
    if (!guide_chart || guide_chart_reach_m < c) {
      guide_chart = std::make_unique<ChartClearance>(world->scenario().map, c);
      guide_chart_reach_m = c;
    }
    const Eigen::Vector2d p(start.x_W_m, start.y_W_m);
    std::size_t next = nearest_leg(wp, p) + 1;
    constexpr double kSlack = 1.0 - 1e-6;  // as the guide's own legs
    if (next + 1 < wp.size() && guide_chart->segment_clear(p, wp[next + 1], c * kSlack))
      ++next;
    else if (!guide_chart->segment_clear(p, wp[next], c * kSlack))
      return std::nullopt;
    GuideResult g = last_guide;
    g.waypoints_W = {p};
    g.waypoints_W.insert(g.waypoints_W.end(), wp.begin() + static_cast<long>(next), wp.end());
    g.length_m = 0.0;
    for (std::size_t i = 1; i < g.waypoints_W.size(); ++i)
      g.length_m += (g.waypoints_W[i] - g.waypoints_W[i - 1]).norm();
    g.edges_tested = 0;
    return g;
  }

  /// statics: a world whose chart geometry and own model to share, or none to build them.
  Impl(Problem p, const world::World* statics) : problem(std::move(p)) {
    require_plannable(problem);  // an in-memory problem is refused as its file would be
    id = find_planner(problem.planner.name)->id;
    configure_ompl_once();
    seed = problem.planner.seed == 0 ? 1 : problem.planner.seed;
    world = statics ? std::make_unique<world::World>(problem, *statics) : make_world(problem);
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
    if (problem.targets.empty() && problem.encounters.empty()) return;
    problem.encounters = colregs::classify_all(problem, problem.colregs, nominal);
    world = std::make_unique<world::World>(problem, *world);  // the same chart: its geometry kept
  }
};

namespace {

/// The clearances the guide tries, widest first: the own domain's widest side radius (passing
/// land abeam keeps it out of the domain), half of it, two beams, and half a beam, the least any
/// hull needs: its reference point is the centre of a disk of radius B/2 inside the hull, so if
/// no path keeps B/2 the hull cannot pass at all.
std::vector<double> guide_clearances(const world::World& w, const PlannerOptions& o,
                                     const motion::ShipState& start) {
  const auto& part = w.scenario().own.ship.particulars;
  const domain::Radii q = w.own_domain(objective_pose(o, start)).radii();
  const double side = std::max(q.starb_m, q.port_m);
  std::vector<double> out;
  for (double c : {side, 0.5 * side, 2.0 * part.beam_m}) {
    if (c > 0.5 * part.beam_m && (out.empty() || c < out.back())) out.push_back(c);
  }
  out.push_back(0.5 * part.beam_m * (1.0 - 1e-6));
  return out;
}

GuideResult find_guide(const world::World& w, const PlannerOptions& o,
                       const motion::ShipState& start) {
  const world::Scenario& sc = w.scenario();
  GuideResult g;
  for (double c : guide_clearances(w, o, start)) {
    g = shortest_clear_path(sc.map, {start.x_W_m, start.y_W_m}, sc.goal.p_W, c);
    if (g.found) return g;
    if (g.reason.find("inside") != std::string::npos)
      break;  // start or goal in an area: no clearance helps
  }
  return g;
}

bool better(const Route& a, const Route& b, double failed_check_price) {  // a better than b
  if (b.status != PlanStatus::exact && b.status != PlanStatus::approximate)
    return a.status == PlanStatus::exact || a.status == PlanStatus::approximate;
  if (a.status == PlanStatus::exact && b.status != PlanStatus::exact) return true;
  if (a.status != b.status) return false;
  return a.status == PlanStatus::exact ? cheaper(a, b, failed_check_price)
                                       : a.check.goal_distance_m < b.check.goal_distance_m;
}

}  // namespace

GuideResult chart_guide(const Problem& problem) {
  const world::World w(problem);
  return find_guide(w, problem.planner, start_state(problem));
}

namespace {

/// The routes of one solve as they come: each is re-checked exactly (what is reported is what was
/// checked) and the best kept (cheaper()).
class Candidates {
 public:
  Candidates(const world::World& world, const Problem& options, const motion::ShipState& start,
             SearchBudget& budget, Clock::time_point t0, PlanResult* out, bool fallback)
      : world_(world),
        options_(options),
        start_(start),
        budget_(budget),
        t0_(t0),
        out_(out),
        fallback_(fallback) {}

  void consider(Route r) {
    // With a deadline that has no room left for the re-check, a candidate is dropped when there
    // is a route to return without it (a clear one of this call, or the replan's kept route).
    double route_s = 0.0;  // the orders' duration: what the re-check sails
    for (const ControlSegment& c : r.controls) route_s += c.duration_s;
    if ((fallback_ || best_.status == PlanStatus::exact) && budget_.no_time_to_check(route_s)) {
      ++dropped_;
      return;
    }
    const auto check_t0 = Clock::now();
    r.check = verify(world_, options_, start_, r.controls);
    r.status = status_of(r.check);
    r.violations =
        r.status == PlanStatus::exact
            ? violations_of(world_.scenario(), options_.colregs, r.check, &r.passing_shortfall)
            : 0;
    budget_.checked(seconds_since(check_t0), duration_s(r.check.trajectory));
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
    if (better(r, best_, failed_check_price(options_))) best_ = std::move(r);
  }

  const Route& best() const { return best_; }
  int failed_checks() const { return failed_checks_; }
  int dropped() const { return dropped_; }
  bool has_fallback() const { return fallback_; }

 private:
  const world::World& world_;
  const Problem& options_;
  const motion::ShipState& start_;
  SearchBudget& budget_;
  Clock::time_point t0_;
  PlanResult* out_;
  bool fallback_;
  Route best_;
  int failed_checks_ = 0;
  int dropped_ = 0;
};

/// An OMPL path as a route: for course control an exact path is re-sailed along its leg ends
/// (simplified first) and shortened; otherwise, or if that fails, its controls as they are.
Route route_of(const oc::PathControl& path, bool exact, const world::World& world,
               const Problem& options, const ClosedLoop& loop, const motion::ShipState& start,
               const ChartClearance& chart, bool shorten,
               const std::function<bool()>& stop_shortcuts) {
  const world::Scenario& sc = world.scenario();
  const bool course = options.planner.control == ControlMode::course;
  Route r;
  if (course && exact) {
    const PathLegs legs = legs_of(path, sc.goal);
    const PathLegs simple = simplified(legs, sc.own.ship.particulars.length_m);
    auto sailed = sail_route(world, options, loop, start, simple.waypoints, simple.speeds);
    if (!sailed) sailed = sail_route(world, options, loop, start, legs.waypoints, legs.speeds);
    if (sailed) {
      if (shorten) shortcut(world, options, loop, start, &*sailed, chart, stop_shortcuts);
      r = std::move(*sailed);
    }
  }
  if (r.controls.empty()) r.controls = controls_of(path, course);
  return r;
}

/// The first routes, before any OMPL pass (course control with the guide): the guide sailed by
/// the autopilot, repaired where traffic is in the way, and shortened within half the allowance;
/// then, when the rules are costed, the standard alteration for the encounters that call for one
/// (rules 8, 13-17) shortened within three quarters.
void seed_routes(const world::World& world, const Problem& options, const motion::ShipState& start,
                 const colregs::Track& nominal, const ClosedLoop& loop, const ChartClearance& chart,
                 SearchBudget& budget, StageClock& stages, Candidates& candidates,
                 PlanResult& out) {
  const world::Scenario& sc = world.scenario();
  const auto& part = sc.own.ship.particulars;
  const bool first_only = options.planner.stop_at_first_solution;
  // The seed: the guide sailed with the autopilot.
  const domain::Radii q = world.own_domain(objective_pose(options.planner, start)).radii();
  const double side = std::max({part.length_m, q.starb_m, q.port_m});
  // With a deadline the repairs stop in time for the re-check of the route in hand (all of the
  // deadline for the seed, three quarters for the alterations); an iteration budget never stops
  // them.
  const std::function<bool()> seed_stop = [&budget] { return budget.stage_done(1, 1); };
  const std::function<bool()> alteration_stop = [&budget] { return budget.stage_done(3, 4); };
  // Without a route to fall back on (no kept route), the guide is sailed even when the deadline
  // is near (a late route rather than none), but not repaired.
  std::optional<Route> seeded =
      !candidates.has_fallback() && seed_stop()
          ? sail_route(world, options, loop, start, out.guide.waypoints_W)
          : repaired(world, options, loop, start, out.guide.waypoints_W, side, seed_stop);
  if (seeded) {
    bool detoured = seeded->waypoints_W.size() > out.guide.waypoints_W.size();
    for (double v : seeded->leg_speeds_mps) detoured = detoured || v < sc.own.speed_mps;
    const int dropped = candidates.dropped();
    candidates.consider(*seeded);  // the first solution
    out.diagnostics.push_back(
        candidates.dropped() > dropped
            ? "the guide, sailed by the autopilot, is clear but was left unchecked (no time for "
              "its re-check before the deadline)"
        : candidates.best().status != PlanStatus::exact
            ? "the guide, sailed by the autopilot, failed the dense re-check"
        : detoured ? "the guide, sailed by the autopilot with detours or a slower speed for "
                     "traffic, is clear: the first route"
                   : "the guide, sailed by the autopilot, is clear: the first route");
    // Shortened within half the time (or budget), leaving the rest for other routes.
    const std::function<bool()> half = [&budget] {
      return budget.shortcuts_done(1, 2) || budget.stage_done(1, 1);
    };
    if (!first_only && shortcut(world, options, loop, start, &*seeded, chart, half) > 0)
      candidates.consider(std::move(*seeded));
  } else if (seed_stop()) {
    out.diagnostics.push_back("the guide's seed and its repairs were stopped by the deadline");
  } else {
    out.diagnostics.push_back(
        "the guide, sailed by the autopilot, is not clear (traffic or a turn too tight): "
        "searching");
  }
  stages.done("the guide sailed and shortened");
  // The standard alterations for the encounters that call for one (rules 8, 13-17): the clear one
  // with the fewest failed rule checks, then the least cost.
  if (!options.colregs.costs) return;
  std::optional<Route> pick;
  // Half speed (the slowest order, rule 8(b)'s readily apparent reduction) for the rule 8(e)
  // manoeuvres, when speed orders are on.
  std::vector<double> slow;
  if (options.planner.speed_orders && loop.speed_orders_mps.size() > 1)
    slow.push_back(loop.speed_orders_mps.back());
  auto manoeuvres =
      rule_manoeuvres(sc, options.colregs, out.guide, nominal, loop.turn_radius_m, &chart, slow);
  // The course alterations first; those with a speed reduction only if none of them passes every
  // check (they are sailed and repaired like the others, and there are as many again).
  std::stable_partition(manoeuvres.begin(), manoeuvres.end(),
                        [](const Manoeuvre& m) { return m.leg_speeds_mps.empty(); });
  for (auto& m : manoeuvres) {
    if (alteration_stop()) break;
    if (!m.leg_speeds_mps.empty() && pick && pick->violations == 0) break;
    auto r = repaired(world, options, loop, start, std::move(m.waypoints_W), side, alteration_stop,
                      std::move(m.leg_speeds_mps));
    if (r && (!pick || cheaper(*r, *pick, failed_check_price(options)))) pick = std::move(r);
  }
  if (pick) {
    out.diagnostics.push_back(
        "a standard alteration for an encounter, sailed by the autopilot, is clear");
    candidates.consider(*pick);
    const std::function<bool()> share = [&budget] {
      return budget.shortcuts_done(3, 4) || budget.stage_done(1, 1);
    };
    if (!first_only && shortcut(world, options, loop, start, &*pick, chart, share) > 0)
      candidates.consider(std::move(*pick));
  }
  stages.done("standard alterations");
}

/// The result from the best route, with the route-quality and COLREGs figures; true if the best
/// is a route to report (exact or approximate).
bool report(const Route& best, const world::Scenario& sc, const colregs::ColregsOptions& o,
            PlanResult* out) {
  const bool routed = best.status == PlanStatus::exact || best.status == PlanStatus::approximate;
  if (routed) {
    out->status = best.status;
    out->cost = best.check.cost;
    take_check(best.check, out);
    out->goal_distance_m = best.check.goal_distance_m;
    out->waypoints_W = best.waypoints_W;
    out->leg_speeds_mps = best.leg_speeds_mps;
    out->first_leg_m = best.first_leg_m;
    out->shortcuts = best.shortcuts;
    out->duration_s = duration_s(out->trajectory);
    out->length_m = path_length_m(out->trajectory);
    out->planner_cost = out->cost;
  } else {
    out->status = best.status;
  }
  out->quality = route_quality(out->trajectory, sc.own.ship.particulars.length_m,
                               reference_length_m(out->guide, sc.goal));
  out->colregs = colregs::evaluate(sc, o, states_of(out->trajectory));
  return routed;
}

/// What the search did (passes, dropped and failed candidates, the guide) and, without an exact
/// route, why not.
void add_search_diagnostics(const Candidates& candidates, int passes, const PlannerOptions& po,
                            PlanResult* out) {
  if (candidates.dropped() > 0)
    out->diagnostics.push_back(std::to_string(candidates.dropped()) +
                               " late candidates dropped unchecked (no time left before the "
                               "deadline for their re-check)");
  out->diagnostics.push_back(
      std::to_string(passes) + " planner passes (" + po.name + ", " + to_string(po.control) +
      " control), " + std::to_string(candidates.failed_checks()) +
      " failed the dense re-check; guide " +
      std::to_string(static_cast<long>(out->guide.length_m)) + " m at " +
      std::to_string(static_cast<long>(out->guide.clearance_m)) + " m clearance");
  if (out->status != PlanStatus::exact) {
    out->diagnostics.push_back(
        out->status == PlanStatus::approximate
            ? "no route reaches the goal disk in the time; the closest ends " +
                  std::to_string(static_cast<long>(out->goal_distance_m)) + " m from it"
            : "no clear route was found in the time (traffic or narrow water); try a longer time");
  }
}

}  // namespace

PlanResult Planner::Impl::solve(const motion::ShipState& start, double deadline_s) {
  const auto t0 = Clock::now();
  PlanResult out;
  // The chart-wide guide; without one at the least clearance a hull needs, there is no route.
  std::optional<GuideResult> reused;
  const PlannerOptions& po = problem.planner;
  if (reuse_guide && po.iterations <= 0) reused = reused_guide(start);
  out.guide = reused ? std::move(*reused) : find_guide(*world, po, start);
  last_guide = out.guide;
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
  const bool course = po.control == ControlMode::course;
  out.planner = po.name;
  out.seed = seed;
  out.planned_encounters = sc.encounters;
  if (!out.guide.found) {
    out.status = PlanStatus::unreachable;
    out.diagnostics.push_back("the goal cannot be reached on the chart: " + out.guide.reason);
    out.planning_time_s = seconds_since(t0);
    return out;
  }
  const bool use_guide = po.guide;
  if (!chart) chart = std::make_unique<ChartClearance>(sc.map, part.beam_m);
  auto seeds = std::make_shared<SeedStream>(seed);
  Corridor corridor;
  if (use_guide)
    corridor = {out.guide.waypoints_W, std::max(out.guide.clearance_m, 2.0 * part.length_m), 0.5};
  const motion::SwayYawModel model = own_model(sc, sc.own.speed_mps);
  const ClosedLoop loop = closed_loop_for(sc, po, sc.own.speed_mps);
  auto search = make_search(*world, problem, start, corridor, seeds, loop, model);
  if (!search) {
    out.diagnostics.push_back(
        "the start state is not valid (hull contact, or out of the map's bounds)");
    out.planning_time_s = seconds_since(t0);
    return out;
  }

  // Anytime by restarts: each pass grows a fresh tree until its first exact solution (or the
  // limit); its route is shortened (course control) and measured with the true objective, and
  // the cheapest clear route is kept. With stop_at_first_solution, the first route found.
  // With a deadline, the search stops in time for the evaluation that follows it.
  check_reserve_s = check_rate * out.guide.length_m / std::max(sc.own.speed_mps, 0.1);
  // A margin for a busy machine's scheduling (the project's choice: 4 %, at most 20 ms).
  const double margin_s = std::min(0.04 * deadline_s, 0.02);
  SearchBudget budget(po.iterations, std::max(0.0, deadline_s - finish_reserve_s - margin_s), t0,
                      check_reserve_s);
  budget.expect_screen(screen_s);
  budget.expect_rate(check_rate);
  const ob::PlannerTerminationCondition limit([&budget] { return budget.planner_done(); });
  // Shortcut searches count against the same allowance; with a deadline each stops in time to
  // sail, screen and re-check the route in hand.
  const std::function<bool()> stop_shortcuts = [&budget] {
    return budget.shortcuts_done(1, 1) || budget.stage_done(1, 1);
  };
  const bool first_only = po.stop_at_first_solution;
  Candidates candidates(*world, problem, start, budget, t0, &out, fallback);
  if (course && use_guide)
    seed_routes(*world, problem, start, nominal, loop, *chart, budget, stages, candidates, out);
  search->goal->start_clock();
  int passes = 0;
  while (!limit() && !(first_only && candidates.best().status == PlanStatus::exact)) {
    search_pass(*search, id, *seeds, part.length_m, po.name, limit,
                [&](const oc::PathControl& path, bool exact) {
                  candidates.consider(route_of(path, exact, *world, problem, loop, start, *chart,
                                               !first_only, stop_shortcuts));
                });
    ++passes;
  }
  stages.done("OMPL passes");
  const auto report_t0 = Clock::now();
  const Route& best = candidates.best();
  if (report(best, sc, problem.colregs, &out)) {
    last_ranked_cost = ranked_cost(best, failed_check_price(problem));
    last_controls = best.controls;
    last_waypoints_W = best.waypoints_W;
    last_leg_speeds_mps = best.leg_speeds_mps;
    last_first_leg_m = best.first_leg_m;
    last_start_t = start.t_s;
  }
  stages.done("route evaluation");
  last_report_s = seconds_since(report_t0);
  // The latest measure when there is one (a slower one is kept for a while), else the last.
  if (budget.check_rate() > 0.0) check_rate = std::max(0.8 * check_rate, budget.check_rate());
  if (reused) out.diagnostics.push_back("the guide: the rest of the last one (deadline replan)");
  out.diagnostics.push_back(stages.text());
  add_search_diagnostics(candidates, passes, po, &out);
  out.planning_time_s = seconds_since(t0);
  return out;
}

Planner::Planner(Problem problem) : impl_(std::make_unique<Impl>(std::move(problem), nullptr)) {}
Planner::Planner(Problem problem, const Planner& same_chart)
    : impl_(std::make_unique<Impl>(std::move(problem), same_chart.impl_->world.get())) {}
Planner::~Planner() = default;

const Problem& Planner::problem() const {
  return impl_->problem;
}

const world::Scenario& Planner::scenario() const {
  return impl_->world->scenario();
}

bool Planner::shares_chart_with(const Planner& other) const {
  return &impl_->world->collision() == &other.impl_->world->collision();
}

PlanResult Planner::plan(double deadline_s) {
  PlanResult r = impl_->solve(start_state(impl_->world->scenario()), deadline_s);
  impl_->finish_reserve_s = std::max(0.9 * impl_->finish_reserve_s, impl_->last_report_s);
  return r;
}

PlanResult Planner::replan(const motion::ShipState& own, std::vector<world::TargetShip> traffic,
                           double deadline_s) {
  const auto t0 = Clock::now();
  Problem& sc = impl_->problem;  // the world's situation, updated with it
  // The previous plan's encounters that are still open (not past and clear from the state now):
  // their alteration is held (rule 8(d)); a fresh route may not take it back.
  const bool holding = open_encounter(sc, sc.colregs, traffic, own);
  sc.held_encounters = held_encounters(sc, sc.colregs, traffic, own);
  sc.targets = std::move(traffic);
  sc.own.start_W = {own.x_W_m, own.y_W_m};
  sc.own.heading_rad = own.psi_rad;
  // Only the traffic and the own state changed: the chart geometry and the own ship model are
  // kept (world::World's sharing constructor), the targets' domains rebuilt.
  impl_->world = std::make_unique<world::World>(sc, *impl_->world);
  // The remaining route's re-check comes first and counts against the deadline; the search gets
  // what is left.
  double screen_s = 0.0;
  const std::optional<Route> kept =
      kept_route(*impl_->world, sc, own,
                 {impl_->last_controls, impl_->last_waypoints_W, impl_->last_leg_speeds_mps,
                  impl_->last_start_t, impl_->last_first_leg_m},
                 &screen_s, kHeldLongerShare * deadline_s);
  const double kept_s = seconds_since(t0);
  impl_->fallback = kept.has_value();
  impl_->reuse_guide = true;
  impl_->screen_s = kept ? screen_s : 0.0;
  PlanResult fresh = impl_->solve(own, std::max(0.0, deadline_s - kept_s));
  impl_->fallback = false;
  impl_->reuse_guide = false;
  impl_->screen_s = 0.0;
  const auto tail_t0 = Clock::now();
  // Decision stability (issue #28 item 7): the remaining route, if still clear and reaching the
  // goal, is kept unless the fresh route is cheaper by the margin (kHoldingMargin while an
  // encounter of the previous plan is not past and clear, else kReplanMargin). Cheaper by the
  // measure the candidates were ranked with (ranked_cost: the objective without its rule rates,
  // plus the price of each failed check): weighed by the whole objective instead, a lawful
  // alteration already under way lost to a fresh route with lower rule rates, and the first
  // replan turned the other way (imazu-14, -20, -21 in the loop: `resumed_before_clear`).
  const double margin = holding ? kHoldingMargin : kReplanMargin;
  const double price = failed_check_price(sc);
  if (kept && (!fresh.has_route() ||
               ranked_cost(*kept, price) <= (1.0 + margin) * impl_->last_ranked_cost)) {
    const VerifyResult& k = kept->check;
    fresh.status = PlanStatus::exact;
    fresh.cost = k.cost;
    take_check(k, &fresh);
    fresh.goal_distance_m = 0.0;
    fresh.duration_s = duration_s(k.trajectory);
    fresh.length_m = path_length_m(k.trajectory);
    fresh.waypoints_W = kept->waypoints_W;
    fresh.leg_speeds_mps = kept->leg_speeds_mps;
    fresh.first_leg_m = kept->first_leg_m;
    fresh.colregs =
        colregs::evaluate(impl_->world->scenario(), sc.colregs, states_of(k.trajectory));
    fresh.diagnostics.push_back(holding
                                    ? "kept the remaining part of the previous route (clear, an "
                                      "encounter not past and clear, not 25 % dearer)"
                                    : "kept the remaining part of the previous route (clear, "
                                      "not 5 % dearer)");
    impl_->last_controls = kept->controls;
    impl_->last_waypoints_W = kept->waypoints_W;
    impl_->last_leg_speeds_mps = kept->leg_speeds_mps;
    impl_->last_first_leg_m = kept->first_leg_m;
    impl_->last_start_t = own.t_s;
    impl_->last_ranked_cost = ranked_cost(*kept, price);
  }
  // The time after the search (solve's evaluation and the kept route's), held back from the next
  // calls' searches: the longest seen, decaying by a tenth per call.
  const double tail_s = seconds_since(tail_t0);
  impl_->finish_reserve_s = std::max(0.9 * impl_->finish_reserve_s, impl_->last_report_s + tail_s);
  fresh.diagnostics.push_back("replan time (ms): the previous route re-sailed and re-checked " +
                              std::to_string(std::lround(1e3 * kept_s)) + "; after the search " +
                              std::to_string(std::lround(1e3 * tail_s)) + "; kept back: re-check " +
                              std::to_string(std::lround(1e3 * impl_->check_reserve_s)) +
                              ", evaluation " +
                              std::to_string(std::lround(1e3 * impl_->finish_reserve_s)));
  fresh.planning_time_s = seconds_since(t0);
  return fresh;
}

}  // namespace dqsd::plan
