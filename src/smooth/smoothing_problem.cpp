#include "smoothing_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "dqsd/domain/qsd_polygon.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::smooth {
namespace {

State7 pack(const motion::ShipState& s) {
  return {s.x_W_m, s.y_W_m, s.psi_rad, s.v_mps, s.r_radps, s.delta_rad, s.u_mps};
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

/// The own domain's radii as base + slope / δ_eff (smoothing_problem.hpp): fitted through the
/// world's own domain at the pose with the order at Δ and at the rudder limit.
struct RudderFit {
  domain::Radii base, slope;
};
RudderFit fit_rudder(const world::World& w, const plan::PlannerOptions& planner,
                     const world::OwnPose& pose, double small_rudder, double max_rudder) {
  // The objective's δ₀ is the navigator's evasive rudder (plan/objective.hpp, docs/design.md §5.5),
  // not the order of the moment: both ends of the fit take it, so the slopes come out zero and
  // the NLP's domains are the re-check's. (The fit stays for a δ₀ schedule that may vary.)
  world::OwnPose lo = pose, hi = pose;
  lo.rudder_order_rad = hi.rudder_order_rad = planner.evasive_rudder_rad;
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

/// Rounds stop when the trust radius falls below this many ship lengths.
/// h may change by this fraction either way: knot k's time moves by at most this times k h.
constexpr double kTimeShift = 0.3;

/// The problem's constants and the reference it starts from (knots, orders, trust boxes); the
/// sub-points are sized, and filled by add_sub_point.
SmoothingProblem problem_frame(const world::World& world, const Problem& options,
                               const motion::SwayYawModel& model, const motion::ShipState& start,
                               const Reference& ref, const RoundSettings& st) {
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
  const plan::PlannerOptions& w = options.planner;
  P.w = {w.w_time, w.w_domain, w.w_rudder, options.smoothing.w_rate};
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
                 const domain::Qsd* own, const RoundSettings& st, SubPoint* sp) {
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
               const RoundSettings& st, SubPoint* sp) {
  for (const auto& [area, point] : nearest_area_points(world, at.p, at.psi, own, st.trust_m)) {
    DomainTerm d = domain_term(TermKind::area_in_own, own);
    set_rudder_radii(&d, at.own_fit);
    d.point = point;
    d.t_ref_s = at.t;
    sp->terms.push_back(d);
  }
}

/// Sub-point i of interval k: the separating planes of the chart pieces and targets that may be
/// met, and the domain terms (targets, then areas) when the domains are weighted.
void add_sub_point(const world::World& world, const Problem& options, const Reference& ref,
                   const RoundSettings& st, int k, int i, SmoothingProblem* P) {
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
  at.own_fit = fit_rudder(world, options.planner, pose, P->small_rudder_rad, P->max_rudder_rad);
  if (P->w.domain <= 0.0) {
    add_targets(world, *P, at, nullptr, st, &sp);
    return;
  }
  const domain::Qsd own = world.own_domain(pose).domain();
  add_targets(world, *P, at, &own, st, &sp);
  add_areas(world, at, own, st, &sp);
}

}  // namespace

std::vector<motion::ShipState> unwrapped_states(const plan::Trajectory& route) {
  std::vector<motion::ShipState> s;
  for (const auto& p : route) s.push_back(p.state);
  for (std::size_t i = 1; i < s.size(); ++i) {
    s[i].psi_rad =
        s[i - 1].psi_rad + std::remainder(s[i].psi_rad - s[i - 1].psi_rad, 2.0 * units::kPi);
  }
  return s;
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
/// The round's NLP about the reference: its frame, then every sub-point's planes and terms.
SmoothingProblem build_problem(const world::World& world, const Problem& options,
                               const motion::SwayYawModel& model, const motion::ShipState& start,
                               const Reference& ref, const RoundSettings& st) {
  SmoothingProblem P = problem_frame(world, options, model, start, ref, st);
  for (int k = 0; k < P.intervals; ++k) {
    for (int i = 0; i < P.substeps; ++i) add_sub_point(world, options, ref, st, k, i, &P);
  }
  return P;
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

HalfPlane separate(const domain::Polygon& hull_W, const domain::Polygon& obstacle_W, double t_ref) {
  const world::ClosestPoints c = world::closest_points(hull_W, obstacle_W);
  HalfPlane hp;
  const Eigen::Vector2d n =
      c.distance_m > 1e-6
          ? Eigen::Vector2d(c.on_a - c.on_b)
          : Eigen::Vector2d(world::vertex_centroid(hull_W) - world::vertex_centroid(obstacle_W));
  hp.n_W = n.normalized();
  hp.b_m = -std::numeric_limits<double>::infinity();
  for (const auto& q : obstacle_W) hp.b_m = std::max(hp.b_m, hp.n_W.dot(q));
  hp.t_ref_s = t_ref;
  return hp;
}

std::map<std::size_t, Eigen::Vector2d> nearest_area_points(const world::World& world,
                                                           const Eigen::Vector2d& p_W, double psi,
                                                           const domain::Qsd& own, double trust_m) {
  const auto& coll = world.collision();
  const auto& R = own.radii();
  const double far = kTermGauge * std::max({R.fore_m, R.aft_m, R.starb_m, R.port_m}) + trust_m;
  std::map<std::size_t, std::pair<double, Eigen::Vector2d>> nearest;  // area -> (gauge, point W)
  for (std::size_t piece :
       coll.pieces_near(p_W - Eigen::Vector2d(far, far), p_W + Eigen::Vector2d(far, far))) {
    domain::Polygon poly_B;
    for (const auto& c : coll.piece(piece)) poly_B.push_back(domain::point_to_body(c, p_W, psi));
    Eigen::Vector2d arg = Eigen::Vector2d::Zero();
    const double g = std::pow(domain::min_f_over_polygon(own, poly_B, &arg), 1.0 / own.k());
    if (!(g < kTermGauge)) continue;
    auto it = nearest.find(coll.area_of_piece(piece));
    if (it == nearest.end() || g < it->second.first)
      nearest[coll.area_of_piece(piece)] = {g, domain::point_to_world(arg, p_W, psi)};
  }
  std::map<std::size_t, Eigen::Vector2d> out;
  for (const auto& [area, gp] : nearest) out[area] = gp.second;
  return out;
}

}  // namespace dqsd::smooth
