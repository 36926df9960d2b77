#include "dqsd/smooth/smoother.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/domain/qsd_polygon.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/exact_geometry.hpp"
#include "ipopt_adapter.hpp"
#include "nlp_evaluator.hpp"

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

const char* to_string(SolverStatus s) {
  switch (s) {
    case SolverStatus::not_run:
      return "not_run";
    case SolverStatus::solve_succeeded:
      return "solve_succeeded";
    case SolverStatus::solved_to_acceptable_level:
      return "solved_to_acceptable_level";
    case SolverStatus::infeasible_problem_detected:
      return "infeasible_problem_detected";
    case SolverStatus::search_direction_becomes_too_small:
      return "search_direction_becomes_too_small";
    case SolverStatus::diverging_iterates:
      return "diverging_iterates";
    case SolverStatus::stopped_at_deadline:
      return "stopped_at_deadline";
    case SolverStatus::feasible_point_found:
      return "feasible_point_found";
    case SolverStatus::maximum_iterations_exceeded:
      return "maximum_iterations_exceeded";
    case SolverStatus::restoration_failed:
      return "restoration_failed";
    case SolverStatus::error_in_step_computation:
      return "error_in_step_computation";
    case SolverStatus::maximum_cputime_exceeded:
      return "maximum_cputime_exceeded";
    case SolverStatus::not_enough_degrees_of_freedom:
      return "not_enough_degrees_of_freedom";
    case SolverStatus::invalid_problem_definition:
      return "invalid_problem_definition";
    case SolverStatus::invalid_option:
      return "invalid_option";
    case SolverStatus::invalid_number_detected:
      return "invalid_number_detected";
    case SolverStatus::initialisation_failed:
      return "initialisation_failed";
    case SolverStatus::internal_error:
      return "internal_error";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
using State7 = std::array<double, kStateSize>;

State7 pack(const motion::ShipState& s) {
  return {s.x_W_m, s.y_W_m, s.psi_rad, s.v_mps, s.r_radps, s.delta_rad, s.u_mps};
}

std::vector<plan::ControlSegment> controls_of(const plan::Trajectory& t) {
  std::vector<plan::ControlSegment> c;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    c.push_back(
        {t[i].rudder_order_rad, t[i + 1].state.t_s - t[i].state.t_s, std::nullopt, std::nullopt});
  }
  return c;
}

/// Where a round starts: knots t0 + k h, orders held over each interval, and the clear route
/// (dense, heading unwrapped) they came from, whose poses the linearisation uses.
struct Reference {
  std::vector<State7> knots;
  std::vector<double> orders;
  double h_s = 0.0;
  std::vector<motion::ShipState> path;
};

std::vector<motion::ShipState> unwrapped_states(const plan::Trajectory& route) {
  std::vector<motion::ShipState> s;
  for (const auto& p : route) s.push_back(p.state);
  for (std::size_t i = 1; i < s.size(); ++i) {
    s[i].psi_rad =
        s[i - 1].psi_rad + std::remainder(s[i].psi_rad - s[i - 1].psi_rad, 2.0 * units::kPi);
  }
  return s;
}

/// The state at time t by linear interpolation (clamped to the ends).
State7 state_at(const std::vector<motion::ShipState>& s, double t) {
  const auto it = std::lower_bound(s.begin(), s.end(), t,
                                   [](const motion::ShipState& a, double x) { return a.t_s < x; });
  if (it == s.begin()) return pack(s.front());
  if (it == s.end()) return pack(s.back());
  const motion::ShipState& a = *(it - 1);
  const motion::ShipState& b = *it;
  const double w = std::clamp((t - a.t_s) / std::max(1e-9, b.t_s - a.t_s), 0.0, 1.0);
  const State7 x0 = pack(a), x1 = pack(b);
  State7 x;
  for (std::size_t q = 0; q < x.size(); ++q) x[q] = (1.0 - w) * x0[q] + w * x1[q];
  return x;
}

/// The planner's route resampled at N + 1 equally spaced times, each interval's order the time
/// average of the planner's orders over it.
Reference resample(const plan::Trajectory& route, int N) {
  Reference ref;
  ref.path = unwrapped_states(route);
  const double t0 = ref.path.front().t_s, T = ref.path.back().t_s - t0;
  ref.h_s = T / N;
  for (int k = 0; k <= N; ++k) ref.knots.push_back(state_at(ref.path, t0 + k * ref.h_s));
  ref.knots.front() = pack(ref.path.front());
  for (int k = 0; k < N; ++k) {
    const double ta = t0 + k * ref.h_s, tb = ta + ref.h_s;
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < route.size(); ++i) {
      const double lo = std::max(ta, route[i].state.t_s), hi = std::min(tb, route[i + 1].state.t_s);
      if (hi > lo) sum += route[i].rudder_order_rad * (hi - lo);
    }
    ref.orders.push_back(sum / ref.h_s);
  }
  return ref;
}

/// The half-plane keeping the hull (at the reference) away from an obstacle polygon.
HalfPlane separate(const domain::Polygon& hull_W, const domain::Polygon& obstacle_W, double t_ref) {
  const world::ClosestPoints c = world::closest_points(hull_W, obstacle_W);
  HalfPlane hp;
  Eigen::Vector2d n =
      c.distance_m > 1e-6
          ? Eigen::Vector2d(c.on_a - c.on_b)
          : Eigen::Vector2d(world::vertex_centroid(hull_W) - world::vertex_centroid(obstacle_W));
  hp.n_W = n.normalized();
  hp.b_m = -std::numeric_limits<double>::infinity();
  for (const auto& q : obstacle_W) hp.b_m = std::max(hp.b_m, hp.n_W.dot(q));
  hp.t_ref_s = t_ref;
  return hp;
}

/// The own domain's radii as base + slope / δ_eff (smoothing_problem.hpp): fitted through the
/// world's own domain at the pose with the order at Δ and at the rudder limit.
struct RudderFit {
  domain::Radii base, slope;
};
RudderFit fit_rudder(const world::World& w, const world::OwnPose& pose, double small_rudder,
                     double max_rudder) {
  // The objective's δ₀ is the navigator's evasive rudder (plan/objective.hpp, DESIGN.md §5.5),
  // not the order of the moment: both ends of the fit take it, so the slopes come out zero and
  // the NLP's domains are the re-check's. (The fit stays for a δ₀ schedule that may vary.)
  world::OwnPose lo = pose, hi = pose;
  lo.rudder_order_rad = hi.rudder_order_rad = w.scenario().planner.evasive_rudder_rad;
  const domain::Radii a = w.own_domain(lo).radii(), b = w.own_domain(hi).radii();
  const double du = 1.0 / small_rudder - 1.0 / max_rudder;
  const auto one = [&](double ra, double rb, double* base, double* slope) {
    *slope = (ra - rb) / du;
    *base = ra - *slope / small_rudder;
  };
  RudderFit f;
  one(a.fore_m, b.fore_m, &f.base.fore_m, &f.slope.fore_m);
  one(a.aft_m, b.aft_m, &f.base.aft_m, &f.slope.aft_m);
  one(a.starb_m, b.starb_m, &f.base.starb_m, &f.slope.starb_m);
  one(a.port_m, b.port_m, &f.base.port_m, &f.slope.port_m);
  return f;
}

void set_rudder_radii(DomainTerm* d, const RudderFit& f) {
  d->fore_m = f.base.fore_m;
  d->aft_m = f.base.aft_m;
  d->starb_m = f.base.starb_m;
  d->port_m = f.base.port_m;
  d->fore_slope = f.slope.fore_m;
  d->aft_slope = f.slope.aft_m;
  d->starb_slope = f.slope.starb_m;
  d->port_slope = f.slope.port_m;
}

DomainTerm domain_term(TermKind kind, const domain::Qsd& q) {
  DomainTerm d;
  d.kind = kind;
  d.fore_m = q.radii().fore_m;
  d.aft_m = q.radii().aft_m;
  d.starb_m = q.radii().starb_m;
  d.port_m = q.radii().port_m;
  d.k = q.k();
  return d;
}

/// Intruders within this many domain radii (plus the trust radius) of the reference are modelled.
constexpr double kTermGauge = 1.5;
/// Rounds stop when the trust radius falls below this many ship lengths.
constexpr double kMinTrustOverL = 0.1;
/// h may change by this fraction either way: knot k's time moves by at most this times k h.
constexpr double kTimeShift = 0.3;

struct Settings {
  double trust_m = 0.0, margin_m = 0.0, substep_s = 3.0;
};

/// The problem's constants and the reference it starts from (knots, orders, trust boxes); the
/// sub-points are sized, and filled by add_sub_point.
SmoothingProblem problem_frame(const world::World& world, const motion::SwayYawModel& model,
                               const motion::ShipState& start, const Reference& ref,
                               const Settings& st) {
  const world::Scenario& sc = world.scenario();
  const auto& part = sc.own.ship.particulars;
  SmoothingProblem P;
  P.model = &model;
  P.speed_mps = start.u_mps;
  P.length_m = part.length_m;
  P.beam_m = part.beam_m;
  P.max_rudder_rad = part.rudder.max_rad;
  P.max_rate_radps = part.rudder.rate_rad_s;
  P.gear_time_constant_s = part.rudder.time_constant_s;
  P.t0_s = start.t_s;
  P.intervals = static_cast<int>(ref.orders.size());
  P.substeps = std::max(1, static_cast<int>(std::ceil(ref.h_s / st.substep_s - 1e-9)));
  P.margin_m = st.margin_m;
  P.small_rudder_rad = world.own_model().ship_submodel().options().small_rudder_rad;
  P.goal_W = sc.goal.p_W;
  P.goal_radius_m = 0.95 * sc.goal.radius_m;
  P.w = {sc.planner.w_time, sc.planner.w_domain, sc.planner.w_rudder, sc.smoothing.w_rate};
  P.h0_s = ref.h_s;
  P.h_lo_s = (1.0 - kTimeShift) * ref.h_s;
  P.h_hi_s = (1.0 + kTimeShift) * ref.h_s;
  P.knots = ref.knots;
  P.knots.front() = pack(start);
  P.orders = ref.orders;
  for (const auto& k : P.knots) {
    P.box_lo_W.emplace_back(k[0] - st.trust_m, k[1] - st.trust_m);
    P.box_hi_W.emplace_back(k[0] + st.trust_m, k[1] + st.trust_m);
  }
  P.sub.assign(static_cast<std::size_t>(P.intervals),
               std::vector<SubPoint>(static_cast<std::size_t>(P.substeps)));
  return P;
}

/// One sub-point of the reference: the own pose there and what the terms of it share.
struct SubPose {
  Eigen::Vector2d p;
  double psi = 0.0, t = 0.0;
  domain::Polygon hull;  ///< the own hull, W frame
  RudderFit own_fit;
  double reach_m = 0.0;   ///< obstacles farther than this cannot be met
  double own_half = 0.0;  ///< half the own hull's diagonal
};

/// A domain term whose intruding point is frozen on its own body at the reference's argmin (the
/// intruder's centre if the reference is outside the domain's bounding box). own_in_target: the
/// own hull in the target's domain q (frame: the target); target_in_own: the target's hull in the
/// own domain (frame: the own ship).
DomainTerm frozen_term(TermKind kind, const domain::Qsd& q, const domain::Polygon& poly_W,
                       const SubPose& at, const world::TargetPose& tp, const Eigen::Vector2d& v_T) {
  const bool own_frame = kind == TermKind::target_in_own;
  const Eigen::Vector2d& frame_p = own_frame ? at.p : tp.p_W;
  const double frame_psi = own_frame ? at.psi : tp.psi_rad;
  domain::Polygon poly_B;
  for (const auto& c : poly_W) poly_B.push_back(domain::point_to_body(c, frame_p, frame_psi));
  Eigen::Vector2d arg = Eigen::Vector2d::Zero();
  const double f = domain::min_f_over_polygon(q, poly_B, &arg);
  DomainTerm d = domain_term(kind, q);
  if (own_frame) set_rudder_radii(&d, at.own_fit);
  if (std::isfinite(f)) {
    const Eigen::Vector2d arg_W = domain::point_to_world(arg, frame_p, frame_psi);
    d.point = kind == TermKind::own_in_target ? domain::point_to_body(arg_W, at.p, at.psi)
                                              : domain::point_to_body(arg_W, tp.p_W, tp.psi_rad);
  }
  d.target_p_W = tp.p_W;
  d.target_v_W = v_T;
  d.target_psi_rad = tp.psi_rad;
  d.t_ref_s = at.t;
  return d;
}

/// Targets: a separating plane for each that may come near, and the two domain terms for each
/// near enough in the gauge (with h free, the own ship may pass here up to `shift` earlier or
/// later, so a target counts if it comes near at any time in that window).
void add_targets(const world::World& world, const SmoothingProblem& P, const SubPose& at,
                 const domain::Qsd* own, const Settings& st, SubPoint* sp) {
  const world::Scenario& sc = world.scenario();
  const double shift = kTimeShift * (at.t - P.t0_s) + P.h0_s;
  for (std::size_t ti = 0; ti < sc.targets.size(); ++ti) {
    const world::TargetShip& tg = sc.targets[ti];
    const world::TargetPose tp = tg.at(at.t);
    const Eigen::Vector2d v_T = 0.5 * (tg.at(at.t + 1.0).p_W - tg.at(at.t - 1.0).p_W);
    const domain::Polygon th = world.target_hull_W(ti, tp);
    const double gap =
        world::point_segment_distance(at.p, tg.at(at.t - shift).p_W, tg.at(at.t + shift).p_W) -
        at.own_half - 0.5 * std::hypot(tg.length_m, tg.beam_m);
    if (gap <= at.reach_m) {
      HalfPlane hp = separate(at.hull, th, at.t);
      hp.b_rate_mps = hp.n_W.dot(v_T);
      sp->planes.push_back(hp);
    }
    if (own == nullptr) continue;
    // Own hull in the target's domain, and the target's hull in the own domain.
    const domain::Qsd theirs = world.target_domain(ti, at.t);
    const double far = std::max({theirs.radii().fore_m, theirs.radii().aft_m,
                                 theirs.radii().starb_m, theirs.radii().port_m, own->radii().fore_m,
                                 own->radii().aft_m, own->radii().starb_m, own->radii().port_m});
    if (gap > kTermGauge * far + st.trust_m) continue;
    sp->terms.push_back(frozen_term(TermKind::own_in_target, theirs, at.hull, at, tp, v_T));
    sp->terms.push_back(frozen_term(TermKind::target_in_own, *own, th, at, tp, v_T));
  }
}

/// Areas in the own domain: per area, the piece nearest in the gauge.
void add_areas(const world::World& world, const SubPose& at, const domain::Qsd& own,
               const Settings& st, SubPoint* sp) {
  const auto& coll = world.collision();
  const auto& R = own.radii();
  const double far = kTermGauge * std::max({R.fore_m, R.aft_m, R.starb_m, R.port_m}) + st.trust_m;
  std::map<std::size_t, std::pair<double, Eigen::Vector2d>> nearest;  // area -> (gauge, point W)
  for (std::size_t piece :
       coll.pieces_near(at.p - Eigen::Vector2d(far, far), at.p + Eigen::Vector2d(far, far))) {
    domain::Polygon poly_B;
    for (const auto& c : coll.piece(piece))
      poly_B.push_back(domain::point_to_body(c, at.p, at.psi));
    Eigen::Vector2d arg = Eigen::Vector2d::Zero();
    const double g = std::pow(domain::min_f_over_polygon(own, poly_B, &arg), 1.0 / own.k());
    if (!(g < kTermGauge)) continue;
    auto it = nearest.find(coll.area_of_piece(piece));
    if (it == nearest.end() || g < it->second.first)
      nearest[coll.area_of_piece(piece)] = {g, domain::point_to_world(arg, at.p, at.psi)};
  }
  for (const auto& [area, gp] : nearest) {
    DomainTerm d = domain_term(TermKind::area_in_own, own);
    set_rudder_radii(&d, at.own_fit);
    d.point = gp.second;
    d.t_ref_s = at.t;
    sp->terms.push_back(d);
  }
}

/// Sub-point i of interval k: the separating planes of the chart pieces and targets that may be
/// met, and the domain terms (targets, then areas) when the domains are weighted.
void add_sub_point(const world::World& world, const Reference& ref, const Settings& st, int k,
                   int i, SmoothingProblem* P) {
  const auto& part = world.scenario().own.ship.particulars;
  const auto& coll = world.collision();
  const double order = P->orders[static_cast<std::size_t>(k)];
  SubPose at;
  at.t = P->t0_s + (k + (i + 1.0) / P->substeps) * P->h0_s;
  const State7 s = state_at(ref.path, at.t);
  at.p = Eigen::Vector2d(s[0], s[1]);
  at.psi = s[2];
  at.hull = world.own_hull_W(at.p, at.psi);
  at.own_half = 0.5 * std::hypot(part.length_m, part.beam_m);
  at.reach_m = st.trust_m + 0.5 * part.length_m;
  SubPoint& sp = P->sub[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  const Eigen::Vector2d box(at.reach_m + at.own_half, at.reach_m + at.own_half);
  for (std::size_t piece : coll.pieces_near(at.p - box, at.p + box)) {
    const domain::Polygon& poly = coll.piece(piece);
    if (world::closest_points(at.hull, poly).distance_m > at.reach_m) continue;
    sp.planes.push_back(separate(at.hull, poly, at.t));
  }
  const world::OwnPose pose{at.p, at.psi, s[kSurge], order, at.t};
  at.own_fit = fit_rudder(world, pose, P->small_rudder_rad, P->max_rudder_rad);
  if (P->w.domain <= 0.0) {
    add_targets(world, *P, at, nullptr, st, &sp);
    return;
  }
  const domain::Qsd own = world.own_domain(pose).domain();
  add_targets(world, *P, at, &own, st, &sp);
  add_areas(world, at, own, st, &sp);
}

/// The round's NLP about the reference: its frame, then every sub-point's planes and terms.
SmoothingProblem build_problem(const world::World& world, const motion::SwayYawModel& model,
                               const motion::ShipState& start, const Reference& ref,
                               const Settings& st) {
  SmoothingProblem P = problem_frame(world, model, start, ref, st);
  for (int k = 0; k < P.intervals; ++k) {
    for (int i = 0; i < P.substeps; ++i) add_sub_point(world, ref, st, k, i, &P);
  }
  return P;
}

/// Why a route is returned unsmoothed before any round, if it is: smoothing disabled, no route,
/// or speed orders (the NLP's propeller turns at the service revolutions only).
std::optional<std::string> why_skipped(const world::Scenario& sc, const plan::Trajectory& route) {
  if (!sc.smoothing.enabled) return "smoothing disabled";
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
Settings first_round_settings(const world::SmoothingOptions& o, double length_m) {
  Settings st;
  st.trust_m = o.trust_radius_m > 0.0 ? o.trust_radius_m : length_m;
  st.margin_m = o.clearance_margin_m > 0.0 ? o.clearance_margin_m : std::max(2.0, 0.01 * length_m);
  st.substep_s = o.substep_s;
  return st;
}

/// Ipopt's limits. With an iteration budget for the planner, smoothing too stops on its own
/// counts only, so that the same seed and budget give the same route on any machine (DESIGN.md,
/// determinism); else at the smoothing deadline from `t_start`.
IpoptSettings ipopt_settings(const world::Scenario& sc, Clock::time_point t_start) {
  IpoptSettings ipopt;
  ipopt.max_iterations = sc.smoothing.max_iterations;
  ipopt.tolerance = sc.smoothing.tolerance;
  if (sc.planner.iterations <= 0) {
    ipopt.deadline = t_start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(sc.smoothing.time_s));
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

Judgement judge_round(const world::Scenario& sc, const IpoptOutcome& out,
                      const plan::VerifyResult& check, double dev_m, double max_dev_m,
                      const InputRoute& input, double best_cost) {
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
  const int violations = colregs::evaluate(sc, plan::states_of(check.trajectory)).violations;
  if (violations > input.violations) {
    return {Verdict::not_kept, std::to_string(violations) + " COLREGs violations, the route had " +
                                   std::to_string(input.violations)};
  }
  if (check.cost >= best_cost) return {Verdict::not_cheaper, ""};
  return {Verdict::accepted, ""};
}

}  // namespace

SmoothResult smooth(const world::World& world, const plan::Trajectory& route) {
  const auto t_start = Clock::now();
  const world::Scenario& sc = world.scenario();
  const world::SmoothingOptions& o = sc.smoothing;
  const auto& part = sc.own.ship.particulars;
  SmoothResult r;
  r.trajectory = route;
  r.rudder_reversals_before = r.rudder_reversals_after = plan::rudder_reversals(route);
  const auto finish = [&] {
    r.time_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return r;
  };
  if (const std::optional<std::string> why = why_skipped(sc, route)) {
    r.diagnostics.push_back(*why);
    return finish();
  }
  const motion::ShipState start = route.front().state;
  const motion::SwayYawModel model = plan::own_model(sc, sc.own.speed_mps);
  plan::VerifyOptions vo;
  vo.check_spacing_m = plan::kDenseCheckSpacingOverL * part.length_m;
  const plan::VerifyResult before = plan::verify(world, start, controls_of(route), vo);
  r.cost_before = r.cost_after = before.cost;
  const InputRoute input{plan::route_quality(route, part.length_m).course_reversals,
                         colregs::evaluate(sc, plan::states_of(route)).violations};
  r.min_clearance_m = before.min_clearance_m;
  r.max_intrusion_degree = before.max_intrusion_degree;
  if (!before.clear || before.goal_distance_m > 0.0) {
    r.diagnostics.push_back("the route to smooth is not a clear route to the goal");
    return finish();
  }

  const double T = plan::duration_s(route);
  const double h_pref =
      o.knot_spacing_s > 0.0 ? o.knot_spacing_s : 0.5 * part.length_m / start.u_mps;
  const int N = std::clamp(static_cast<int>(std::ceil(T / h_pref)), 4, o.max_knots);
  Reference ref = resample(route, N);
  Settings st = first_round_settings(o, part.length_m);
  const double max_dev = o.max_deviation_m > 0.0 ? o.max_deviation_m : 0.1 * part.length_m;
  const IpoptSettings ipopt = ipopt_settings(sc, t_start);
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
    const auto round_start = Clock::now();
    struct RoundClock {
      Clock::time_point t0;
      Clock::duration* out;
      ~RoundClock() { *out = Clock::now() - t0; }
    } round_clock{round_start, &last_round};
    const SmoothingProblem P = build_problem(world, model, start, ref, st);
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
    Reference sol;
    nlp.unpack(out.x.data(), &sol.knots, &sol.orders, &sol.h_s);
    const plan::VerifyResult check = plan::verify(world, start, controls_of(sol), vo);
    const double dev = knot_deviation_m(check, sol, start.t_s);
    const std::string round_text =
        "round " + std::to_string(round + 1) + ": Ipopt " + to_string(out.status) + " after " +
        std::to_string(out.iterations) + " iterations, " + std::to_string(P.intervals) + " knots";
    const Judgement j = judge_round(sc, out, check, dev, max_dev, input, best_cost);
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
    r.cost_after = check.cost;
    r.max_resim_deviation_m = dev;
    r.min_clearance_m = check.min_clearance_m;
    r.max_intrusion_degree = check.max_intrusion_degree;
    r.trajectory = check.trajectory;  // knots at every dense check, as the planner's
    r.rudder_reversals_after = plan::rudder_reversals(r.trajectory);
    sol.path = unwrapped_states(check.trajectory);
    ref = sol;
    if (small_gain) break;
  }
  r.status = any_accepted ? SmoothStatus::smoothed : failure;
  return finish();
}

}  // namespace dqsd::smooth
