#pragma once
// The smoothing NLP as plain data plus one templated evaluation (no Ipopt here; the adapter is
// ipopt_adapter.cpp), and its linearisation about a reference route (smoothing_problem.cpp). Direct
// multiple shooting (Bock & Plitt 1984): knots 0..N with the ship state s_k = (x, y, ψ, v, r, δ, u)
// and a rudder order δc_k held over interval k; one common interval length h (free final time T = N
// h). Interval k maps z_k = (s_k, δc_k, h) through m RK4 steps of the propagator's equations (eq.
// 8, the surge equation and eq. 13, sway_yaw_model.hpp) to the state at its end (the gear
// integrated exactly, see evaluate_interval). With the surge held, u̇ = 0 and u stays the start's.
//
// Constraints, per interval: the 7 defects end(z_k) - s_{k+1} = 0; the rudder rate of eq. (13),
// |δc_k - δ_k| <= δ̇_max T_E (then the gear's rate clamp is never active inside the interval,
// because δ approaches δc monotonically, so the propagator sees the same model); and, at each RK4
// sub-point, one separating half-plane per nearby obstacle or target hull, linearised around the
// route the round starts from:
//   n·p - (L/2)|n·e_fore(ψ)| - (B/2)|n·e_starb(ψ)| >= b + ḃ (t - t_ref) + margin,
// i.e. the whole hull rectangle lies on the far side of a line that has the obstacle (moving with
// the target's velocity) on its near side. Finally |p_N - goal| <= goal radius.
// Objective: Σ over sub-points of Δt (w_time + w_rudder (δ/δmax)² + w_rate (δ̇/δ̇max)²
// + w_domain Σ intrusion degrees), the planner's objective (scenario.hpp) plus the rate term. The
// intrusion degrees are 1 - gauge at the point of each intruder that was nearest in the gauge at
// the reference (its argmin); by the envelope theorem this has the exact gradient there.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/smooth/problem.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"
#include "jet.hpp"

namespace dqsd::smooth {

constexpr int kStateSize = 7;       // x, y, ψ, v, r, δ, u
constexpr int kIntervalInputs = 9;  // s_k, δc_k, h
constexpr int kDynamicInputs = 7;   // ψ_k, v_k, r_k, δ_k, u_k, δc_k, h (not x_k, y_k)
constexpr int kRudder = 5;          // δ's index in the state
constexpr int kSurge = 6;           // u's index in the state
constexpr int kKnotSize =
    kStateSize + 1;  // a knot's variables: the state and the order held after it

/// |a| made smooth: sqrt(a² + ε²), never below |a| (so the hull support stays conservative).
constexpr double kSmoothAbsEpsilon = 1e-3;
/// The hinge max(0, a) made smooth: (a + sqrt(a² + ε²)) / 2; below 1e-4 for a < -0.5.
constexpr double kSmoothHingeEpsilon = 0.02;

/// One half-plane constraint at a sub-point.
struct HalfPlane {
  Eigen::Vector2d n_W = Eigen::Vector2d::UnitX();  ///< unit normal, pointing away from the obstacle
  double b_m = 0.0;                                ///< support of the obstacle along n at t_ref
  double b_rate_mps = 0.0;                         ///< n · the target's velocity (0 for land)
  double t_ref_s = 0.0;
};

enum class TermKind { area_in_own, target_in_own, own_in_target };

/// One intrusion-degree term at a sub-point, with everything but the own pose frozen.
struct DomainTerm {
  TermKind kind = TermKind::area_in_own;
  double fore_m = 1.0, aft_m = 1.0, starb_m = 1.0, port_m = 1.0, k = 2.0;  ///< the domain
  /// The own domain's radii grow as the rudder order shrinks (Q(Θ) of eq. 11-12 at δ₀, which is
  /// the turning circle's, ∝ 1/δ₀ plus the delays): radius = base + slope_per_inv_rad / δ_eff,
  /// δ_eff = max(|δc|, Δ) smoothed. Zero slopes for the target domains (their rudder is unknown).
  double fore_slope = 0.0, aft_slope = 0.0, starb_slope = 0.0, port_slope = 0.0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< W (area), target body, or own body frame
  Eigen::Vector2d target_p_W = Eigen::Vector2d::Zero();  ///< target position at t_ref
  Eigen::Vector2d target_v_W = Eigen::Vector2d::Zero();  ///< and its velocity
  double target_psi_rad = 0.0;
  double t_ref_s = 0.0;
};

struct SubPoint {
  std::vector<HalfPlane> planes;
  std::vector<DomainTerm> terms;
};

struct Weights {
  double time = 1.0, domain = 0.0, rudder = 0.0, rate = 0.0;
};

struct SmoothingProblem {
  const motion::SwayYawModel* model = nullptr;
  double speed_mps = 0.0, length_m = 0.0, beam_m = 0.0;
  double max_rudder_rad = 0.0, max_rate_radps = 0.0, gear_time_constant_s = 1.0;
  double t0_s = 0.0;
  int intervals = 0;  ///< N
  int substeps = 1;   ///< m RK4 steps per interval
  double margin_m = 0.0;
  double small_rudder_rad = units::deg(5.0);  ///< Δ of the ship submodel (rudder-dependent radii)
  Eigen::Vector2d goal_W = Eigen::Vector2d::Zero();
  double goal_radius_m = 0.0;
  Weights w;
  /// Bounds of h and the trust box of each knot's position (knot 0 is the fixed start).
  double h_lo_s = 0.0, h_hi_s = 0.0;
  std::vector<Eigen::Vector2d> box_lo_W, box_hi_W;  ///< N + 1
  std::vector<std::vector<SubPoint>> sub;  ///< [interval][substep 0..m-1] (sub-points 1..m)
  /// The starting point: knots and orders.
  std::vector<std::array<double, kStateSize>> knots;  ///< N + 1
  std::vector<double> orders;                         ///< N
  double h0_s = 0.0;

  int plane_count(int k) const {
    int c = 0;
    for (const auto& sp : sub[static_cast<std::size_t>(k)]) c += static_cast<int>(sp.planes.size());
    return c;
  }
};

// --- the templated model ---------------------------------------------------------------------

template <class T>
T smooth_abs(const T& a) {
  using std::sqrt;
  return sqrt(a * a + kSmoothAbsEpsilon * kSmoothAbsEpsilon);
}

template <class T>
T smooth_hinge(const T& a) {
  using std::sqrt;
  return 0.5 * (a + sqrt(a * a + kSmoothHingeEpsilon * kSmoothHingeEpsilon));
}

/// The hull rectangle's support along n at heading ψ, smoothed: (L/2)|n·e_fore| + (B/2)|n·e_starb|
/// with |·| as smooth_abs, and its first two derivatives in ψ. It depends on ψ alone, so its jet
/// is the chain rule on ψ's jet, far cheaper than products of 7-input jets. With A = n·e_fore,
/// C = n·e_starb: A' = C, C' = -A; S(a) = sqrt(a² + ε²), S' = a/S, S'' = ε²/S³, so
/// (S(A))'' = S''(A) A'² + S'(A) A'' with A'' = -A, and likewise for C with C'' = -C.
struct HullSupport {
  double value, d1, d2;
};
inline HullSupport hull_support(const Eigen::Vector2d& n, double cos_psi, double sin_psi, double L2,
                                double B2) {
  const double A = n.x() * cos_psi + n.y() * sin_psi, C = -n.x() * sin_psi + n.y() * cos_psi;
  const double e2 = kSmoothAbsEpsilon * kSmoothAbsEpsilon, SA = smooth_abs(A), SC = smooth_abs(C);
  return {L2 * SA + B2 * SC, L2 * (A / SA) * C - B2 * (C / SC) * A,
          L2 * (e2 / (SA * SA * SA) * C * C - A * A / SA) +
              B2 * (e2 / (SC * SC * SC) * A * A - C * C / SC)};
}

/// The gauge f_k^(1/k) of eq. (2) at a body-frame point, with |·| smoothed; inv_rudder is
/// 1/δ_eff for the rudder-dependent radii (DomainTerm).
template <class T>
T gauge(const DomainTerm& d, const T& x_B, const T& y_B, const T& inv_rudder) {
  using std::pow;
  const bool ahead = value_of(x_B) >= 0.0, starb = value_of(y_B) >= 0.0;
  const T rx = (ahead ? d.fore_slope : d.aft_slope) * inv_rudder + (ahead ? d.fore_m : d.aft_m);
  const T ry = (starb ? d.starb_slope : d.port_slope) * inv_rudder + (starb ? d.starb_m : d.port_m);
  const T f = pow(smooth_abs(x_B) / rx, d.k) + pow(smooth_abs(y_B) / ry, d.k);
  return pow(f, 1.0 / d.k);
}

/// 1/δ_eff with δ_eff = max(|δc|, Δ) made smooth (Δ the ship submodel's small rudder, §3.1).
template <class T>
T inverse_effective_rudder(const T& order, double small_rudder_rad) {
  using std::sqrt;
  const T a = smooth_abs(order);
  const T eff =
      0.5 * (a + small_rudder_rad + sqrt((a - small_rudder_rad) * (a - small_rudder_rad) + 1e-6));
  return 1.0 / eff;
}

/// Eq. (8) and the surge equation for the states x, y, ψ, v, r, u (ds[0..4], ds[6]) at the rudder
/// angle s[5].
template <class T>
void state_rate(const SmoothingProblem& P, const T* s, T* ds) {
  using std::cos;
  using std::sin;
  const T c = cos(s[2]), sn = sin(s[2]);
  const T& u = s[kSurge];
  ds[0] = u * c - s[3] * sn;
  ds[1] = u * sn + s[3] * c;
  ds[2] = s[4];
  if (P.model->surge() == motion::SurgeMode::free) {
    P.model->free_rates(u, s[3], s[4], s[kRudder], &ds[kSurge], &ds[3], &ds[4]);
  } else {
    P.model->accelerations(s[3], s[4], s[kRudder], &ds[3], &ds[4]);
    ds[kSurge] = T(0.0);
  }
}

/// The intrusion degree of one term for the own ship at (x, y, ψ) and time t.
template <class T>
T term_degree(const DomainTerm& d, const T& x, const T& y, const T& c, const T& sn, const T& t,
              const T& inv_rudder) {
  using std::cos;
  using std::sin;
  const T dt = t - d.t_ref_s;
  const T tx = d.target_p_W.x() + d.target_v_W.x() * dt,
          ty = d.target_p_W.y() + d.target_v_W.y() * dt;
  const double tc = std::cos(d.target_psi_rad), ts = std::sin(d.target_psi_rad);
  T bx, by;  // the intruding point in the domain's body frame
  if (d.kind == TermKind::own_in_target) {
    // own body point -> W -> target body
    const T px = x + c * d.point.x() - sn * d.point.y(),
            py = y + sn * d.point.x() + c * d.point.y();
    const T ex = px - tx, ey = py - ty;
    bx = tc * ex + ts * ey;
    by = -ts * ex + tc * ey;
  } else {
    T qx, qy;  // the intruder's point in W
    if (d.kind == TermKind::area_in_own) {
      qx = T(d.point.x());
      qy = T(d.point.y());
    } else {
      qx = tx + tc * d.point.x() - ts * d.point.y();
      qy = ty + ts * d.point.x() + tc * d.point.y();
    }
    const T ex = qx - x, ey = qy - y;
    bx = c * ex + sn * ey;
    by = -1.0 * sn * ex + c * ey;
  }
  return smooth_hinge(1.0 - gauge(d, bx, by, inv_rudder));
}

/// Σ of the sub-point's intrusion degrees for the own ship at (x, y, ψ), time t, rudder order.
inline double domain_degrees(const SubPoint& sp, double small_rudder_rad, double x, double y,
                             double psi, double t, double order) {
  const double c = std::cos(psi), sn = std::sin(psi),
               inv = inverse_effective_rudder(order, small_rudder_rad);
  double sum = 0.0;
  for (const DomainTerm& d : sp.terms) sum += term_degree(d, x, y, c, sn, t, inv);
  return sum;
}
/// The same for jets: the degrees depend on five quantities only, so they are summed in a jet over
/// those five and composed once with the five's jets over the interval's inputs.
template <int N>
Jet2<N> domain_degrees(const SubPoint& sp, double small_rudder_rad, const Jet2<N>& x,
                       const Jet2<N>& y, const Jet2<N>& psi, const Jet2<N>& t,
                       const Jet2<N>& order) {
  using J5 = Jet2<5>;
  const J5 X = J5::variable(x.v, 0), Y = J5::variable(y.v, 1), P = J5::variable(psi.v, 2),
           Tt = J5::variable(t.v, 3);
  const J5 c = cos(P), sn = sin(P),
           inv = inverse_effective_rudder(J5::variable(order.v, 4), small_rudder_rad);
  J5 sum(0.0);
  for (const DomainTerm& d : sp.terms) sum = sum + term_degree(d, X, Y, c, sn, Tt, inv);
  const Jet2<N> inner[5] = {x, y, psi, t, order};
  return compose(sum, inner);
}

/// One interval. The position (x0, y0) of knot k enters linearly (the dynamics do not depend on
/// it), so it is kept apart: q = (ψ, v, r, δ, u, δc, h) are the inputs the dynamics see, in scalar
/// T, and the outputs are in scalar U, the same as T for values, or a jet over all nine inputs
/// (x, y, q) into which T's jets are lifted (lift(), jet.hpp): second derivatives then cost a
/// 7-input jet along the RK4 steps instead of a 9-input one. Writes the end state, the running
/// cost and the half-plane values (>= 0 is feasible) in the order of sub[k][i].planes.
template <class T, class U>
void evaluate_interval(const SmoothingProblem& P, int k, const U& x0, const U& y0, const T* q,
                       U* end, U* cost, U* planes) {
  using std::cos;
  using std::sin;
  const int m = P.substeps;
  const T& order = q[kDynamicInputs - 2];
  const T& h = q[kDynamicInputs - 1];
  const T dt = h * (1.0 / m);
  // s = (Δx, Δy, ψ, v, r, δ, u): the position as the offset from (x0, y0).
  T s[kStateSize], k1[kStateSize], k2[kStateSize], k3[kStateSize], k4[kStateSize], tmp[kStateSize];
  s[0] = T(0.0);
  s[1] = T(0.0);
  for (int j = 2; j < kStateSize; ++j) s[j] = q[j - 2];
  T cost_dyn(0.0);  // the running cost without the domain terms
  U cost_domain(0.0);
  int plane = 0;
  const double L2 = 0.5 * P.length_m, B2 = 0.5 * P.beam_m;
  // The steering gear, eq. (13) without its clamps (the rate constraint keeps them inactive), is
  // linear with the order held: δ(τ) = δc + (δ_0 - δc) exp(-τ/T_E), used exactly at the stage
  // times; the other six states take classical RK4 steps (motion/propagate.cpp) on it. The gear's
  // time constant (2.5 s) would otherwise limit the step: RK4's error at dt/T_E = 1.6 is 35 %.
  using std::exp;
  const T e_half = exp(dt * (-0.5 / P.gear_time_constant_s)), e_full = e_half * e_half;
  constexpr int kIntegrated[] = {0, 1, 2, 3, 4, kSurge};  // x, y, ψ, v, r, u
  for (int i = 0; i < m; ++i) {
    const T d0 = s[kRudder] - order;
    const T d_half = order + d0 * e_half, d_full = order + d0 * e_full;
    state_rate(P, s, k1);
    for (int j : kIntegrated) tmp[j] = s[j] + 0.5 * dt * k1[j];
    tmp[kRudder] = d_half;
    state_rate(P, tmp, k2);
    for (int j : kIntegrated) tmp[j] = s[j] + 0.5 * dt * k2[j];
    state_rate(P, tmp, k3);
    for (int j : kIntegrated) tmp[j] = s[j] + dt * k3[j];
    tmp[kRudder] = d_full;
    state_rate(P, tmp, k4);
    for (int j : kIntegrated)
      s[j] = s[j] + (dt * (1.0 / 6.0)) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    s[kRudder] = d_full;
    // The sub-point at time t0 + (k + (i+1)/m) h.
    const T t = P.t0_s + h * (k + (i + 1.0) / m);
    const SubPoint& sp = P.sub[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
    const double psi = value_of(s[2]), cos_psi = std::cos(psi), sin_psi = std::sin(psi);
    for (const HalfPlane& hp : sp.planes) {
      const HullSupport hull = hull_support(hp.n_W, cos_psi, sin_psi, L2, B2);
      const T rest = hp.n_W.x() * s[0] + hp.n_W.y() * s[1] -
                     apply(s[2], hull.value, hull.d1, hull.d2) -
                     (hp.b_m + hp.b_rate_mps * (t - hp.t_ref_s)) - P.margin_m;
      planes[plane++] = lift(rest) + hp.n_W.x() * x0 + hp.n_W.y() * y0;
    }
    const T rud = s[kRudder] * (1.0 / P.max_rudder_rad);
    const T rate = (order - s[kRudder]) * (1.0 / (P.gear_time_constant_s * P.max_rate_radps));
    cost_dyn = cost_dyn + dt * (P.w.time + P.w.rudder * rud * rud + P.w.rate * rate * rate);
    if (P.w.domain > 0.0 && !sp.terms.empty()) {
      const U degrees = domain_degrees(sp, P.small_rudder_rad, x0 + lift(s[0]), y0 + lift(s[1]),
                                       lift(s[2]), lift(t), lift(order));
      cost_domain = cost_domain + lift(dt) * (P.w.domain * degrees);
    }
  }
  end[0] = x0 + lift(s[0]);
  end[1] = y0 + lift(s[1]);
  for (int j = 2; j < kStateSize; ++j) end[j] = lift(s[j]);
  *cost = lift(cost_dyn) + cost_domain;
}

// --- the linearisation (smoothing_problem.cpp) -------------------------------------------------

using State7 = std::array<double, kStateSize>;

/// Where a round starts: knots t0 + k h, orders held over each interval, and the clear route
/// (dense, heading unwrapped) they came from, whose poses the linearisation uses.
struct Reference {
  std::vector<State7> knots;
  std::vector<double> orders;
  double h_s = 0.0;
  std::vector<motion::ShipState> path;
};
/// A round's trust radius, clearance margin and integration substep.
struct RoundSettings {
  double trust_m = 0.0, margin_m = 0.0, substep_s = 3.0;
};

/// A route's states with the heading unwrapped (continuous across ±π).
/// The half-plane keeping the hull (at the reference, t_ref) away from an obstacle polygon: the
/// line through the obstacle's support along the closest points' direction (the smoother and the
/// leg optimiser alike).
HalfPlane separate(const domain::Polygon& hull_W, const domain::Polygon& obstacle_W, double t_ref);

/// The domain term of `kind` for the domain q: its radii and shape index.
DomainTerm domain_term(TermKind kind, const domain::Qsd& q);

/// Intruders within this many domain radii (plus the trust radius) are modelled (the smoother and
/// the leg optimiser alike).
constexpr double kTermGauge = 1.5;

/// The chart areas in the own domain `own` at (p_W, psi) within kTermGauge of it: per area, the
/// point (W) of its piece nearest in the gauge, looked for within the largest radius times
/// kTermGauge plus trust_m.
std::map<std::size_t, Eigen::Vector2d> nearest_area_points(const world::World& world,
                                                           const Eigen::Vector2d& p_W, double psi,
                                                           const domain::Qsd& own, double trust_m);

std::vector<motion::ShipState> unwrapped_states(const plan::Trajectory& route);

/// The planner's route resampled at N + 1 equally spaced times, each interval's order the time
/// average of the planner's orders over it.
Reference resample(const plan::Trajectory& route, int N);

/// The round's NLP about the reference: its frame, then every sub-point's planes and terms; the
/// weights and the evasive rudder are `options`'.
SmoothingProblem build_problem(const world::World& world, const Problem& options,
                               const motion::SwayYawModel& model, const motion::ShipState& start,
                               const Reference& ref, const RoundSettings& st);

}  // namespace dqsd::smooth
