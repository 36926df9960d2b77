#include "dqsd/smooth/smoother.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/plan/verify.hpp"
#include "ipopt_adapter.hpp"
#include "nlp_evaluator.hpp"
#include "smoothing_problem.hpp"

namespace dqsd::smooth {

const char* to_string(SmoothStatus s) {
  switch (s) {
    case SmoothStatus::smoothed:
      return "smoothed";
    case SmoothStatus::not_better:
      return "not_better";
    case SmoothStatus::solver_failed:
      return "solver_failed";
    case SmoothStatus::check_failed:
      return "check_failed";
    case SmoothStatus::skipped:
      return "skipped";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

std::vector<plan::ControlSegment> controls_of(const plan::Trajectory& t) {
  std::vector<plan::ControlSegment> c;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    c.push_back(
        {t[i].rudder_order_rad, t[i + 1].state.t_s - t[i].state.t_s, std::nullopt, std::nullopt});
  }
  return c;
}

/// Rounds stop when the trust radius falls below this many ship lengths.
constexpr double kMinTrustOverL = 0.1;

/// Why a route is returned unsmoothed before any round, if it is: smoothing disabled, no route,
/// or speed orders (the NLP's propeller turns at the service revolutions only).
std::optional<std::string> why_skipped(const world::Scenario& sc, const SmoothingOptions& o,
                                       const plan::Trajectory& route) {
  if (!o.enabled) return "smoothing disabled";
  if (route.size() < 2 || plan::duration_s(route) <= 0.0) return "no route to smooth";
  for (const auto& k : route) {
    if (k.speed_order_mps &&
        std::abs(*k.speed_order_mps - sc.own.speed_mps) > 1e-9 * sc.own.speed_mps) {
      return "the route gives speed orders; the smoothing NLP has the engine at the service order "
             "only, so it is kept as planned";
    }
  }
  return std::nullopt;
}

/// The first round's trust radius, clearance margin and integration substep (0 in the options:
/// derived from the ship's length).
RoundSettings first_round_settings(const SmoothingOptions& o, double length_m) {
  RoundSettings st;
  st.trust_m = o.trust_radius_m > 0.0 ? o.trust_radius_m : length_m;
  st.margin_m = o.clearance_margin_m > 0.0 ? o.clearance_margin_m : std::max(2.0, 0.01 * length_m);
  st.substep_s = o.substep_s;
  return st;
}

/// Ipopt's limits. With an iteration budget for the planner, smoothing too stops on its own
/// counts only, so that the same seed and budget give the same route on any machine
/// (docs/design.md, determinism); else at the smoothing deadline from `t_start`.
IpoptSettings ipopt_settings(const Problem& options, Clock::time_point t_start) {
  IpoptSettings ipopt;
  ipopt.max_iterations = options.smoothing.max_iterations;
  ipopt.tolerance = options.smoothing.tolerance;
  if (options.planner.iterations <= 0) {
    ipopt.deadline = t_start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options.smoothing.time_s));
  }
  return ipopt;
}

/// The NLP's solution as rudder orders, each held for one interval.
std::vector<plan::ControlSegment> controls_of(const Reference& sol) {
  std::vector<plan::ControlSegment> controls;
  for (double d : sol.orders) controls.push_back({d, sol.h_s, std::nullopt, std::nullopt});
  return controls;
}

/// The largest distance between the re-simulated position at each interval's end and the NLP's
/// knot there.
double knot_deviation_m(const plan::VerifyResult& check, const Reference& sol, double t0_s) {
  double dev = 0.0;
  std::size_t k = 1;
  for (const auto& p : check.trajectory) {
    if (k < sol.knots.size() &&
        std::abs(p.state.t_s - (t0_s + static_cast<double>(k) * sol.h_s)) < 1e-6) {
      dev = std::max(dev,
                     std::hypot(p.state.x_W_m - sol.knots[k][0], p.state.y_W_m - sol.knots[k][1]));
      ++k;
    }
  }
  return dev;
}

/// What a failed re-check of a round found.
std::string recheck_failure(const plan::VerifyResult& check, double dev_m) {
  if (!check.clear) return "touches '" + check.contact_id + "'";
  if (check.goal_distance_m > 0.0)
    return "misses the goal by " + std::to_string(check.goal_distance_m) + " m";
  return "deviates " + std::to_string(dev_m) + " m";
}

}  // namespace

namespace {

/// What a round's solution is judged against: the route to smooth's course reversals and COLREGs
/// violations.
struct InputRoute {
  int reversals = 0;
  int violations = 0;
};

/// One round's solution, judged in this order: the solver failed; the re-check failed (not clear,
/// short of the goal, or too far from the solution); kept as good enough in cost but worse in a
/// navigator's eyes (it weaves: more course reversals than the route it started from; or it
/// breaks a rule the route kept: the NLP models the domains, not the COLREGs terms, so the
/// evaluation is the judge); not cheaper than the best so far; else accepted.
enum class Verdict { solver_failed, check_failed, not_kept, not_cheaper, accepted };

struct Judgement {
  Verdict verdict = Verdict::accepted;
  std::string why_not_kept;
};

Judgement judge_round(const world::Scenario& sc, const colregs::ColregsOptions& rules,
                      const IpoptOutcome& out, const plan::VerifyResult& check, double dev_m,
                      double max_dev_m, const InputRoute& input, double best_cost) {
  if (!out.converged && out.status != SolverStatus::stopped_at_deadline &&
      out.status != SolverStatus::maximum_iterations_exceeded)
    return {Verdict::solver_failed, ""};
  if (!check.clear || check.goal_distance_m > 0.0 || dev_m > max_dev_m)
    return {Verdict::check_failed, ""};
  const double L = sc.own.ship.particulars.length_m;
  const int reversals = plan::route_quality(check.trajectory, L).course_reversals;
  if (reversals > input.reversals) {
    return {Verdict::not_kept, std::to_string(reversals) + " course reversals, the route had " +
                                   std::to_string(input.reversals)};
  }
  const int violations = colregs::evaluate(sc, rules, plan::states_of(check.trajectory)).violations;
  if (violations > input.violations) {
    return {Verdict::not_kept, std::to_string(violations) + " COLREGs violations, the route had " +
                                   std::to_string(input.violations)};
  }
  if (check.cost >= best_cost) return {Verdict::not_cheaper, ""};
  return {Verdict::accepted, ""};
}

/// Measures a round's duration into *out when it goes out of scope (also on continue and break).
struct RoundClock {
  Clock::time_point t0;
  Clock::duration* out;
  ~RoundClock() { *out = Clock::now() - t0; }
};

/// The number of intervals N: the knot spacing of the options (0: half a ship length of travel),
/// at least 4 and at most max_knots.
int knot_count(const SmoothingOptions& o, const plan::Trajectory& route, double length_m,
               double speed_mps) {
  const double T = plan::duration_s(route);
  const double h_pref = o.knot_spacing_s > 0.0 ? o.knot_spacing_s : 0.5 * length_m / speed_mps;
  return std::clamp(static_cast<int>(std::ceil(T / h_pref)), 4, o.max_knots);
}

/// The NLP's last iterate as knots, orders and interval length.
Reference unpacked(const NlpEvaluator& nlp, const std::vector<double>& x) {
  Reference sol;
  nlp.unpack(x.data(), &sol.knots, &sol.orders, &sol.h_s);
  return sol;
}

/// A round's first diagnostic words: its number, Ipopt's status and iterations, the knots.
std::string round_summary(int round, const IpoptOutcome& out, int intervals) {
  return "round " + std::to_string(round + 1) + ": Ipopt " + to_string(out.status) + " after " +
         std::to_string(out.iterations) + " iterations, " + std::to_string(intervals) + " knots";
}

/// An accepted round's route and figures in the result.
void take_round(const plan::VerifyResult& check, double dev_m, SmoothResult* r) {
  r->cost_after = check.cost;
  r->max_resim_deviation_m = dev_m;
  plan::take_check(check, r);  // knots at every dense check, as the planner's
  r->rudder_reversals_after = plan::rudder_reversals(r->trajectory);
}

}  // namespace

SmoothResult smooth(const world::World& world, const Problem& options,
                    const plan::Trajectory& route) {
  const auto t_start = Clock::now();
  const world::Scenario& sc = world.scenario();
  const SmoothingOptions& o = options.smoothing;
  const auto& part = sc.own.ship.particulars;
  SmoothResult r;
  r.trajectory = route;
  r.rudder_reversals_before = r.rudder_reversals_after = plan::rudder_reversals(route);
  const auto finish = [&] {
    r.time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return r;
  };
  if (const std::optional<std::string> why = why_skipped(sc, o, route)) {
    r.diagnostics.push_back(*why);
    return finish();
  }
  const motion::ShipState start = route.front().state;
  const motion::SwayYawModel model = plan::own_model(sc, sc.own.speed_mps);
  const plan::VerifyResult before = plan::verify(world, options, start, controls_of(route));
  r.cost_before = r.cost_after = before.cost;
  const InputRoute input{plan::route_quality(route, part.length_m).course_reversals,
                         colregs::evaluate(sc, options.colregs, plan::states_of(route)).violations};
  r.min_clearance_m = before.min_clearance_m;
  r.max_intrusion_degree = before.max_intrusion_degree;
  if (!before.clear || before.goal_distance_m > 0.0) {
    r.diagnostics.push_back("the route to smooth is not a clear route to the goal");
    return finish();
  }

  Reference ref = resample(route, knot_count(o, route, part.length_m, start.u_mps));
  RoundSettings st = first_round_settings(o, part.length_m);
  const double max_dev = o.max_deviation_m > 0.0 ? o.max_deviation_m : 0.1 * part.length_m;
  const IpoptSettings ipopt = ipopt_settings(options, t_start);
  const double min_trust_m = kMinTrustOverL * part.length_m;

  double best_cost = before.cost;
  bool any_accepted = false;
  SmoothStatus failure = SmoothStatus::solver_failed;
  // A round is not started unless the last one's duration still fits before the deadline: the
  // overrun is then at most one round's linearisation and re-check (deadline_benchmark).
  Clock::duration last_round{0};
  for (int round = 0; round < o.rounds &&
                      Clock::now() + (round > 0 ? last_round : Clock::duration{0}) < ipopt.deadline;
       ++round) {
    const RoundClock round_clock{Clock::now(), &last_round};
    const SmoothingProblem P = build_problem(world, options, model, start, ref, st);
    const NlpEvaluator nlp(P);
    const IpoptOutcome out = solve_nlp(nlp, ipopt);
    ++r.rounds;
    r.knots = P.intervals;
    r.solver_iterations += out.iterations;
    r.solver_status = out.status;
    if (out.x.empty()) {
      failure = SmoothStatus::solver_failed;
      break;
    }
    Reference sol = unpacked(nlp, out.x);
    const plan::VerifyResult check = plan::verify(world, options, start, controls_of(sol));
    const double dev = knot_deviation_m(check, sol, start.t_s);
    const std::string round_text = round_summary(round, out, P.intervals);
    const Judgement j =
        judge_round(sc, options.colregs, out, check, dev, max_dev, input, best_cost);
    if (j.verdict == Verdict::solver_failed) {
      r.diagnostics.push_back(round_text);
      failure = SmoothStatus::solver_failed;
      st.trust_m *= 0.5;
      continue;
    }
    if (j.verdict == Verdict::check_failed) {
      r.diagnostics.push_back(round_text + "; re-check failed (" + recheck_failure(check, dev) +
                              ")");
      if (!any_accepted) failure = SmoothStatus::check_failed;
      st.trust_m *= 0.5;
      st.margin_m *= 2.0;
      continue;
    }
    r.diagnostics.push_back(round_text + "; cost " + std::to_string(check.cost) + ", deviation " +
                            std::to_string(dev) + " m");
    if (j.verdict != Verdict::accepted) {
      // Not kept, or the linearisation did not hold this far from the reference: try closer to
      // it, while the trust region lasts.
      if (j.verdict == Verdict::not_kept) r.diagnostics.back() += "; not kept: " + j.why_not_kept;
      if (!any_accepted) failure = SmoothStatus::not_better;
      st.trust_m *= 0.5;
      if (st.trust_m < min_trust_m) break;
      continue;
    }
    const bool small_gain = check.cost > best_cost * (1.0 - 1e-3);
    any_accepted = true;
    best_cost = check.cost;
    take_round(check, dev, &r);
    sol.path = unwrapped_states(check.trajectory);
    ref = sol;
    if (small_gain) break;
  }
  r.status = any_accepted ? SmoothStatus::smoothed : failure;
  return finish();
}

}  // namespace dqsd::smooth