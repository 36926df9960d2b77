#include "dqsd/smooth/leg_optimiser.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/verify.hpp"
#include "ipopt_adapter.hpp"
#include "leg_nlp.hpp"

namespace dqsd::smooth {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// Where the optimiser's time went (a diagnostic line): the planner's legs re-sailed and
/// re-checked, building the NLPs, Ipopt, and judging the steps tried (re-sail, re-check, COLREGs).
struct Stopwatch {
  double before_s = 0.0, build_s = 0.0, ipopt_s = 0.0, judge_s = 0.0;
  int trials = 0, reused = 0;
  std::string text() const {
    const auto ms = [](double s) { return std::to_string(static_cast<int>(std::lround(1e3 * s))); };
    return "time (ms): the planner's legs re-sailed " + ms(before_s) + ", NLP build " +
           ms(build_s) + ", Ipopt " + ms(ipopt_s) + ", steps judged " + ms(judge_s) + " (" +
           std::to_string(trials) + " re-sailed, " + std::to_string(reused) + " already judged)";
  }
};

/// Rounds stop when the trust radius falls below this many ship lengths.
constexpr double kMinTrustOverL = 0.1;
/// The first round's trust radius when the options leave it to the ship: two ship lengths, the
/// scale of a turn's wheel-over (R tan(Δχ/2) + L) that moving a turning point changes.
constexpr double kTrustOverL = 2.0;
/// Ipopt's iterations per round at most (smoothing.max_iterations if fewer): the NLP has a few
/// tens of variables, and its quasi-Newton iterations on the COLREGs terms' ramps (differenced,
/// not smooth) crawl on for hundreds of iterations for little. Chosen for the time floor on the
/// benchmark's routes (docs/benchmarks.md): with 50 a round, 10 of the 34 routes of at most 20 legs
/// took more than 0.5 s and the median reduction was the same 6.3 %; with 30, one did.
constexpr int kMaxLegIterations = 30;
/// After a failed re-check the next round's margin is twice the last plus this many ship lengths.
constexpr double kRetryMarginOverL = 0.25;
/// The widest turn a radius variable may take, in the autopilot's rudder-limit radius R: a turn
/// at about a quarter of its rudder (the narrowest is R itself, what the ship can sail).
constexpr double kMaxRadiusOverR = 4.0;
/// A radius within this many ship lengths of R is sailed as the rudder-limit turn (R): Ipopt keeps
/// its iterates off the bounds, so a radius "at" R comes back a hair above it.
constexpr double kRadiusSnapOverL = 0.25;

/// The radii as the autopilot is given them: 0 (R, the rudder-limit turn) at the ends and
/// wherever a radius is within kRadiusSnapOverL of R.
std::vector<double> as_radii(const std::vector<double>& radii, double R, double L) {
  std::vector<double> out(radii.size(), 0.0);
  for (std::size_t i = 1; i + 1 < radii.size(); ++i)
    out[i] = radii[i] > R + kRadiusSnapOverL * L ? radii[i] : 0.0;
  return out;
}

/// Each speed as the nearest of the engine's orders; none at all (the service speed throughout,
/// as the planner writes it) when every leg is at the first order, the service speed.
std::vector<double> as_orders(const std::vector<double>& speeds, const plan::ClosedLoop& loop) {
  std::vector<double> out;
  bool all_service = true;
  for (double v : speeds) {
    double best = loop.speed_orders_mps.front();
    for (double o : loop.speed_orders_mps)
      if (std::abs(o - v) < std::abs(best - v)) best = o;
    all_service = all_service && best == loop.speed_orders_mps.front();
    out.push_back(best);
  }
  if (all_service) out.clear();
  return out;
}

/// The legs sailed by the autopilot and re-checked; none when the autopilot cannot follow them.
std::optional<plan::VerifyResult> sail_legs(const world::World& world, const Problem& options,
                                            const plan::ClosedLoop& loop,
                                            const motion::ShipState& start,
                                            const std::vector<Eigen::Vector2d>& wp,
                                            const std::vector<double>& speeds,
                                            const std::vector<double>& radii = {}) {
  const world::Scenario& sc = world.scenario();
  const auto controls = plan::course_orders_along(loop, start, wp, sc.goal,
                                                  sc.own.ship.particulars.length_m, speeds, radii);
  if (!controls) return std::nullopt;
  return plan::verify(world, options, start, *controls);
}

/// Violated encounters and the route's own rule 10 faults (colregs/traffic_separation.hpp): an
/// optimised route adds neither.
int violations_of(const world::Scenario& sc, const Problem& options, const plan::Trajectory& t) {
  const colregs::Evaluation ev = colregs::evaluate(sc, options.colregs, plan::states_of(t));
  return ev.violations + static_cast<int>(ev.traffic_separation.size());
}

/// As the smoother's (its iterations at most kMaxLegIterations): with a planner iteration budget
/// Ipopt stops on its own counts only (the same route on any machine), else at the smoothing
/// deadline.
IpoptSettings ipopt_settings(const Problem& options, Clock::time_point t_start) {
  IpoptSettings ipopt;
  ipopt.max_iterations = std::min(options.smoothing.max_iterations, kMaxLegIterations);
  ipopt.tolerance = options.smoothing.tolerance;
  if (options.planner.iterations <= 0) {
    ipopt.deadline = t_start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options.smoothing.time_s));
  }
  return ipopt;
}

/// The steps tried along a round's solution, as fractions of it.
constexpr double kSteps[] = {1.0, 0.5, 0.25};

/// How a candidate route of legs fared: the autopilot could not sail it or the re-check failed;
/// it adds COLREGs violations; it is not cheaper; or it is kept.
enum class Verdict { check_failed, not_kept, not_cheaper, accepted };

struct Trial {
  Verdict verdict = Verdict::check_failed;
  plan::VerifyResult check;
  std::vector<Eigen::Vector2d> wp;
  std::vector<double> orders;
  std::vector<double> radii;
  std::string words;
};

Trial judge(const world::World& world, const Problem& options, const plan::ClosedLoop& loop,
            const motion::ShipState& start, std::vector<Eigen::Vector2d> wp,
            std::vector<double> orders, std::vector<double> radii, int violations_before,
            double best_cost) {
  Trial t;
  std::optional<plan::VerifyResult> check =
      sail_legs(world, options, loop, start, wp, orders, radii);
  t.wp = std::move(wp);
  t.orders = std::move(orders);
  t.radii = std::move(radii);
  if (!check) {
    t.words = "the autopilot cannot sail the legs";
    return t;
  }
  if (!check->clear) {
    t.words = "re-check failed (touches '" + check->contact_id +
              "' at t = " + std::to_string(check->contact_time_s.value_or(0.0)) + " s)";
    return t;
  }
  if (check->goal_distance_m > 0.0) {
    t.words = "re-check failed (misses the goal)";
    return t;
  }
  t.words = "cost " + std::to_string(check->cost);
  const int violations = violations_of(world.scenario(), options, check->trajectory);
  if (violations > violations_before) {
    t.verdict = Verdict::not_kept;
    t.words += ", not kept: " + std::to_string(violations) + " COLREGs violations, the route had " +
               std::to_string(violations_before);
  } else {
    t.verdict = check->cost < best_cost ? Verdict::accepted : Verdict::not_cheaper;
  }
  t.check = std::move(*check);
  return t;
}

/// A candidate route as numbers (the waypoints, then each leg's speed order, the service speed
/// where none is given, then each waypoint's turn radius as the autopilot is given it, 0 where
/// none is), the key of the routes already judged: the autopilot and the re-check are
/// deterministic, so the same legs re-sailed would give the same verdict and cost.
std::vector<double> key_of(const std::vector<Eigen::Vector2d>& wp,
                           const std::vector<double>& orders, const std::vector<double>& radii,
                           double service_mps) {
  std::vector<double> key;
  for (const auto& p : wp) {
    key.push_back(p.x());
    key.push_back(p.y());
  }
  for (std::size_t k = 0; k + 1 < wp.size(); ++k)
    key.push_back(orders.empty() ? service_mps : orders[k]);
  for (std::size_t i = 0; i < wp.size(); ++i) key.push_back(i < radii.size() ? radii[i] : 0.0);
  return key;
}

/// What a judged route came to: its verdict, cost (when it reached one) and the words said.
struct Judged {
  Verdict verdict = Verdict::check_failed;
  double cost = 0.0;
  std::string words;
};

void take(const plan::VerifyResult& check, const std::vector<Eigen::Vector2d>& wp,
          const std::vector<double>& speeds, const std::vector<double>& radii, SmoothResult* r) {
  r->cost_after = check.cost;
  plan::take_check(check, r);
  r->rudder_reversals_after = plan::rudder_reversals(r->trajectory);
  r->waypoints_W = wp;
  r->leg_speeds_mps = speeds;
  r->turn_radii_m = radii;
}

}  // namespace

SmoothResult optimise_legs(const world::World& world, const Problem& options,
                           const motion::ShipState& start,
                           const std::vector<Eigen::Vector2d>& waypoints_W,
                           const std::vector<double>& leg_speeds_mps) {
  const auto t_start = Clock::now();
  const world::Scenario& sc = world.scenario();
  const SmoothingOptions& o = options.smoothing;
  const double L = sc.own.ship.particulars.length_m;
  SmoothResult r;
  const auto finish = [&] {
    r.time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return r;
  };
  if (!o.enabled) {
    r.diagnostics.push_back("smoothing disabled");
    return finish();
  }
  if (waypoints_W.size() < 2 ||
      (!leg_speeds_mps.empty() && leg_speeds_mps.size() + 1 != waypoints_W.size())) {
    r.diagnostics.push_back("no legs to optimise (" + std::to_string(waypoints_W.size()) +
                            " waypoints, " + std::to_string(leg_speeds_mps.size()) +
                            " leg speeds)");
    return finish();
  }
  const plan::ClosedLoop loop = plan::closed_loop_for(sc, options.planner, sc.own.speed_mps);
  const std::optional<plan::VerifyResult> before =
      sail_legs(world, options, loop, start, waypoints_W, leg_speeds_mps);
  if (!before || !before->clear || before->goal_distance_m > 0.0) {
    r.diagnostics.push_back("the legs to optimise, re-sailed, are not a clear route to the goal");
    return finish();
  }
  take(*before, waypoints_W, leg_speeds_mps, {}, &r);
  r.cost_before = before->cost;
  r.rudder_reversals_before = r.rudder_reversals_after;
  const int violations_before = violations_of(sc, options, before->trajectory);

  std::vector<Eigen::Vector2d> wp = waypoints_W;
  std::vector<double> speeds = leg_speeds_mps;
  if (speeds.empty()) speeds.assign(wp.size() - 1, sc.own.speed_mps);
  const double R = loop.turn_radius_m;
  std::vector<double> radii(wp.size(), R);  // the NLP's: R where the autopilot is given none
  double trust = o.trust_radius_m > 0.0 ? o.trust_radius_m : kTrustOverL * L;
  double margin = o.clearance_margin_m > 0.0 ? o.clearance_margin_m : std::max(2.0, 0.01 * L);
  const IpoptSettings ipopt = ipopt_settings(options, t_start);
  double best_cost = before->cost;
  // The routes re-sailed so far (the planner's among them): a step that rounds to one of them
  // (speeds round to the engine's orders, so a round's steps often do) is not sailed again. None
  // of them can be accepted again: each cost at least the best so far when judged.
  std::map<std::vector<double>, Judged> judged;
  judged[key_of(waypoints_W, leg_speeds_mps, {}, sc.own.speed_mps)] = {
      Verdict::not_cheaper, before->cost, "cost " + std::to_string(before->cost)};
  bool any_accepted = false;
  SmoothStatus failure = SmoothStatus::not_better;
  Stopwatch watch;
  watch.before_s = seconds_since(t_start);
  for (int round = 0; round < o.rounds && Clock::now() < ipopt.deadline; ++round) {
    auto t_stage = Clock::now();
    const LegProblem P = build_leg_problem(world, options, start.t_s, R, wp, speeds, radii,
                                           kMaxRadiusOverR * R, trust, margin);
    const LegNlp nlp(P);
    watch.build_s += seconds_since(t_stage);
    t_stage = Clock::now();
    const IpoptOutcome out = solve_nlp(nlp, ipopt);
    watch.ipopt_s += seconds_since(t_stage);
    ++r.rounds;
    r.knots = P.legs();
    r.solver_iterations += out.iterations;
    r.solver_status = out.status;
    std::string text = "round " + std::to_string(round + 1) + ": Ipopt " + to_string(out.status) +
                       " after " + std::to_string(out.iterations) + " iterations, " +
                       std::to_string(P.legs()) + " legs";
    if (out.x.empty() || (!out.converged && out.status != SolverStatus::stopped_at_deadline &&
                          out.status != SolverStatus::maximum_iterations_exceeded)) {
      r.diagnostics.push_back(text);
      if (!any_accepted) failure = SmoothStatus::solver_failed;
      trust *= 0.5;
      if (out.x.empty()) break;
      continue;
    }
    std::vector<Eigen::Vector2d> sol_wp;
    std::vector<double> sol_speeds, sol_radii;
    unpack_legs(P, out.x.data(), &sol_wp, &sol_speeds, &sol_radii);
    for (std::size_t i : {std::size_t{0}, wp.size() - 1}) sol_radii[i] = R;
    const double widest = *std::max_element(sol_radii.begin(), sol_radii.end());
    text += ", widest turn " + std::to_string(widest / R).substr(0, 4) + " R";
    // The solution is judged by the real autopilot and objective; where the surrogate misled, a
    // shorter step along the same direction often still gains (a backtracking line search on the
    // re-sailed cost: the full step, then half and a quarter of it).
    Trial kept;
    for (double alpha : kSteps) {
      std::vector<Eigen::Vector2d> step_wp = wp;
      std::vector<double> step_speeds = speeds, step_radii = radii;
      for (std::size_t i = 0; i < wp.size(); ++i) step_wp[i] = wp[i] + alpha * (sol_wp[i] - wp[i]);
      for (std::size_t k = 0; k < speeds.size(); ++k)
        step_speeds[k] = speeds[k] + alpha * (sol_speeds[k] - speeds[k]);
      for (std::size_t i = 0; i < wp.size(); ++i)
        step_radii[i] = radii[i] + alpha * (sol_radii[i] - radii[i]);
      std::vector<double> step_orders = as_orders(step_speeds, loop);
      std::vector<double> given_radii = as_radii(step_radii, R, L);
      const std::vector<double> key = key_of(step_wp, step_orders, given_radii, sc.own.speed_mps);
      Trial t;
      if (const auto seen = judged.find(key); seen != judged.end()) {
        t.verdict =
            seen->second.verdict == Verdict::accepted ? Verdict::not_cheaper : seen->second.verdict;
        t.words = seen->second.words + " (already judged)";
        ++watch.reused;
      } else {
        const auto t_judge = Clock::now();
        t = judge(world, options, loop, start, std::move(step_wp), std::move(step_orders),
                  std::move(given_radii), violations_before, best_cost);
        watch.judge_s += seconds_since(t_judge);
        ++watch.trials;
        judged[key] = {t.verdict, t.check.cost, t.words};
      }
      text += "; step " + std::to_string(alpha).substr(0, 4) + ": " + t.words;
      if (t.verdict == Verdict::accepted) {
        kept = std::move(t);
        break;
      }
      if (alpha == kSteps[0]) kept = std::move(t);  // the full step's verdict steers the next round
    }
    r.diagnostics.push_back(text);
    if (kept.verdict == Verdict::check_failed) {
      if (!any_accepted) failure = SmoothStatus::check_failed;
      // The surrogate's track differs from the sailed one most after a turn (the autopilot's
      // steadying, and the leg's line from where the turn ended): of the order of a quarter of a
      // ship length on the shipped maps, hence the margin grows by that much, not just doubles.
      trust *= 0.5;
      margin = 2.0 * margin + kRetryMarginOverL * L;
      continue;
    }
    if (kept.verdict != Verdict::accepted) {
      if (!any_accepted) failure = SmoothStatus::not_better;
      trust *= 0.5;
      // With no turning point to move (one leg: only its speed is a variable) the trust radius
      // bounds nothing and the margin is unchanged: the next round would be this one again.
      if (trust < kMinTrustOverL * L || P.interior() == 0) break;
      continue;
    }
    const bool small_gain = kept.check.cost > best_cost * (1.0 - 1e-3);
    any_accepted = true;
    best_cost = kept.check.cost;
    take(kept.check, kept.wp, kept.orders, kept.radii, &r);
    wp = kept.wp;
    for (std::size_t i = 0; i < wp.size(); ++i) radii[i] = std::max(R, kept.radii[i]);
    speeds =
        kept.orders.empty() ? std::vector<double>(wp.size() - 1, sc.own.speed_mps) : kept.orders;
    if (small_gain) break;
  }
  r.status = any_accepted ? SmoothStatus::smoothed : failure;
  r.diagnostics.push_back(watch.text());
  return finish();
}

}  // namespace dqsd::smooth
