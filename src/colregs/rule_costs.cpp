#include "dqsd/colregs/rule_costs.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "dqsd/colregs/decision_points.hpp"
#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/narrow_channel.hpp"

namespace dqsd::colregs {
namespace {

/// Angles past a tolerance over which a term rises to its full weight.
constexpr double kPortSpan_rad = units::deg(10.0);

/// 0 up to the tolerance, rising linearly to 1 at tolerance + span.
double ramp(double x, double tolerance, double span) {
  return std::clamp((x - tolerance) / span, 0.0, 1.0);
}

/// Where the own ship's relative motion crosses the target's fore-and-aft line, measured ahead
/// of the target (negative: astern); nullopt if it does not cross it in the future.
std::optional<double> bow_crossing_range(const Eigen::Vector2d& r_own_from_target,
                                         const Eigen::Vector2d& w_rel, double target_psi) {
  const Eigen::Vector2d h(std::cos(target_psi), std::sin(target_psi)),
      n(-std::sin(target_psi), std::cos(target_psi));
  const double a0 = r_own_from_target.dot(h), c0 = r_own_from_target.dot(n);
  const double va = w_rel.dot(h), vc = w_rel.dot(n);
  if (std::abs(vc) < 1e-9 || c0 * vc >= 0.0) return std::nullopt;
  const double tc = -c0 / vc;
  return a0 + va * tc;
}

/// The collision-risk term of a straight-line DCPA: rising below risk_dcpa_m, and three times as
/// steeply again below safe_passing_m (rule 16's "well clear" is what the evaluation checks).
double risk_of(double dcpa_m, const ColregsOptions& o) {
  return std::max(0.0, 1.0 - dcpa_m / o.risk_dcpa_m) +
         (o.safe_passing_m > 0.0 ? 3.0 * std::max(0.0, 1.0 - dcpa_m / o.safe_passing_m) : 0.0);
}

/// The own ship at the state costed.
struct OwnMotion {
  Eigen::Vector2d p_W, v_W;
  double speed_mps = 0.0;
  double psi_rad = 0.0;
  double t_s = 0.0;
};

/// A target of an open encounter whose CPA is still ahead.
struct TargetNow {
  const world::Encounter* e = nullptr;
  world::TargetPose pose;
  Eigen::Vector2d v_W;
  Cpa cpa;
  double range_m = 0.0;
  double bearing_rad = 0.0;  ///< from the reference course, + starboard (the evaluation's 17(c))
};

/// How far the own ship's course and speed are from an apparent change (rule 8(b)): 1 unchanged,
/// 0 at the apparent course change or speed change.
double not_apparent(const OwnMotion& own, const world::Encounter& e, const ColregsOptions& o) {
  const double dev = std::abs(wrap(own.psi_rad - e.reference_course_rad));
  const double change =
      e.reference_speed_mps > 0.0 ? std::abs(1.0 - own.speed_mps / e.reference_speed_mps) : 0.0;
  return 1.0 - std::min(1.0, std::max(dev / o.apparent_course_change_rad,
                                      change / o.apparent_speed_change));
}

/// The give-way terms of one target: collision risk (rules 8, 16), the turn to port (14, 15),
/// an alteration that is not apparent (8(b)), crossing ahead (15) and the passing side (14).
void add_give_way(const OwnMotion& own, const TargetNow& t, const ColregsOptions& o, RuleCost& c) {
  using world::Situation;
  const world::Encounter& e = *t.e;
  const Eigen::Vector2d& p = own.p_W;
  const Eigen::Vector2d& v = own.v_W;
  const world::TargetPose& tp = t.pose;
  const Cpa& cpa = t.cpa;
  const double port = -wrap(own.psi_rad - e.reference_course_rad);  // > 0: to port of the reference
  c.collision_risk += risk_of(cpa.dcpa_m, o);
  const double beta = relative_bearing(p, own.psi_rad, tp.p_W);
  // Whether or not the turn has already removed the risk (the evaluation counts a turn that did);
  // not a turn away from a crossing ship abeam or abaft it (decision_points.hpp).
  motion::ShipState at;
  at.x_W_m = p.x();
  at.y_W_m = p.y();
  at.psi_rad = own.psi_rad;
  at.u_mps = v.norm();
  if ((e.situation == Situation::head_on && std::abs(beta) < 0.5 * units::kPi) ||
      (e.situation == Situation::crossing_give_way && beta > 0.0 &&
       !port_turn_away(o, at, e.reference_course_rad, own.psi_rad, tp))) {
    c.port_turn += ramp(port, o.port_turn_tolerance_rad, kPortSpan_rad);
  }
  // while the encounter is open, as the evaluation judges (overtaking included, rule 8(b))
  c.not_apparent += not_apparent(own, e, o);
  if (e.situation == Situation::crossing_give_way) {
    const auto bcr = bow_crossing_range(p - tp.p_W, v - t.v_W, tp.psi_rad);
    if (bcr && *bcr > 0.0) c.crossing_ahead += std::max(0.0, 1.0 - *bcr / o.bow_crossing_range_m);
  }
  if (e.situation == Situation::head_on) {
    const Eigen::Vector2d r_cpa =
        tp.p_W + cpa.tcpa_s * t.v_W - (p + cpa.tcpa_s * v);  // target from own at the CPA
    const double side =
        std::cos(own.psi_rad) * r_cpa.y() - std::sin(own.psi_rad) * r_cpa.x();  // + starboard
    if (side > 0.0 && cpa.dcpa_m < 2.0 * o.risk_dcpa_m) c.passing_side += 1.0;
  }
}

/// The terms of one target met in restricted visibility (rule 19(d)): collision risk and an
/// alteration that is not apparent as for a give-way ship (8(a), (b), (d)); an alteration to port
/// while the target is forward of the beam, unless the own ship overtakes it (19(d)(i)); an
/// alteration toward it while it is abeam or abaft the beam (19(d)(ii)). Both are priced with the
/// port-turn weight, from the same tolerance as the evaluation.
void add_restricted_visibility(const OwnMotion& own, const TargetNow& t, const ColregsOptions& o,
                               RuleCost& c) {
  const world::Encounter& e = *t.e;
  c.collision_risk += risk_of(t.cpa.dcpa_m, o);
  const double dev = wrap(own.psi_rad - e.reference_course_rad);  // + starboard
  const double beta = relative_bearing(own.p_W, own.psi_rad, t.pose.p_W);
  if (std::abs(beta) < 0.5 * units::kPi) {
    if (!e.own_overtaking) c.port_turn += ramp(-dev, o.port_turn_tolerance_rad, kPortSpan_rad);
  } else {
    const double toward = beta > 0.0 ? dev : -dev;
    c.port_turn += ramp(toward, o.port_turn_tolerance_rad, kPortSpan_rad);
  }
  c.not_apparent += not_apparent(own, e, o);
}

/// The stand-on terms of one target (rule 17): keep course and speed while it may give way; past
/// the range at which the stand-on may act, the give-way risk term and no turn to port.
void add_stand_on(const OwnMotion& own, const TargetNow& t, bool giving_way,
                  const ColregsOptions& o, RuleCost& c) {
  const world::Encounter& e = *t.e;
  const double dev = wrap(own.psi_rad - e.reference_course_rad);
  if (!free_to_act(o, e, t.pose, own.t_s)) {  // rule 17(a)(ii), decision_points.hpp
    if (giving_way) return;                   // keeping out of another ship's way comes first
    if (e.target < 64) c.standing_on |= std::uint64_t{1} << e.target;
    const double ds =
        e.reference_speed_mps > 0.0 ? std::abs(own.speed_mps / e.reference_speed_mps - 1.0) : 0.0;
    // Full weight at the tolerance, which the evaluation counts any departure beyond: the course
    // from half of it, the speed from any change (a speed order shows in the speed only slowly).
    const double half = 0.5 * o.stand_on_course_tolerance_rad;
    c.stand_on += ramp(std::abs(dev), half, std::max(half, 1e-3)) +
                  ramp(ds, 0.0, std::max(o.stand_on_speed_tolerance, 1e-3));
  } else {
    // Rule 17(a)(ii), (b): past the point the stand-on may act, it must not let the other ship
    // (which has not given way, or the CPA would not be a risk) come close: the give-way risk
    // term.
    c.collision_risk += risk_of(t.cpa.dcpa_m, o);
    if (e.situation == world::Situation::crossing_stand_on &&
        t.bearing_rad < 0.0) {  // still on the port side
      c.port_turn += ramp(-dev, o.port_turn_tolerance_rad, kPortSpan_rad);  // rule 17(c)
    }
  }
}

}  // namespace

bool must_not_impede(const world::Scenario& sc, const ColregsOptions& o,
                     const world::TargetShip& target, const world::TargetPose& pose) {
  return target.only_in_channel && !sc.own.only_in_channel &&
         channel_place(sc.map, pose.p_W, pose.psi_rad, o.channel_along_rad).has_value();
}

RuleCost rule_cost_rate(const world::Scenario& sc, const ColregsOptions& o,
                        const motion::ShipState& s) {
  RuleCost c;
  if (!o.costs || sc.encounters.empty()) return c;
  OwnMotion own;
  own.p_W = Eigen::Vector2d(s.x_W_m, s.y_W_m);
  own.v_W = velocity_W(s);
  own.speed_mps = own.v_W.norm();
  own.psi_rad = s.psi_rad;
  own.t_s = s.t_s;
  bool giving_way = false;
  std::vector<TargetNow> stand_on;
  for (const world::Encounter& e : sc.encounters) {
    if (e.situation == world::Situation::none || e.target >= sc.targets.size()) continue;
    TargetNow t;
    t.e = &e;
    t.pose = sc.targets[e.target].at(s.t_s);
    t.range_m = (t.pose.p_W - own.p_W).norm();
    if (t.range_m > o.observation_range_m)
      continue;  // as the evaluation looks back (encounter.hpp)
    t.v_W = velocity_W(t.pose);
    t.cpa = closest_approach(own.p_W, own.v_W, t.pose.p_W, t.v_W);
    // The give-way duty lasts until the target is past and clear (rule 8(d), decision_points.hpp),
    // also after the CPA: the alteration held until then is the rules' (RuleCost::giving_way).
    // Before her CPA she is not past and clear (decision_points.hpp), so the test is needed after.
    if (!c.giving_way && world::role_of(e.situation) != world::OwnRole::stand_on &&
        (t.cpa.tcpa_s > 0.0 || !past_and_clear(o, s, t.pose)))
      c.giving_way = true;
    if (t.cpa.tcpa_s <= 0.0) continue;  // passed
    if (world::role_of(e.situation) == world::OwnRole::stand_on) {
      if (must_not_impede(sc, o, sc.targets[e.target], t.pose)) {
        // Rules 9(b), 9(d), 8(f): toward a ship that can navigate only inside the channel she is
        // in, the own ship (not so bound) keeps out of her way early whatever rule 15 says: the
        // collision-risk term, and no price on departing from the course and speed.
        c.collision_risk += risk_of(t.cpa.dcpa_m, o);
        continue;
      }
      t.bearing_rad = relative_bearing(own.p_W, e.reference_course_rad, t.pose.p_W);
      stand_on.push_back(t);
      continue;
    }
    giving_way = true;  // open until its CPA, as the evaluation excuses stand-on changes
    if (e.situation == world::Situation::restricted_visibility)
      add_restricted_visibility(own, t, o, c);
    else
      add_give_way(own, t, o, c);
  }
  for (const TargetNow& t : stand_on) add_stand_on(own, t, giving_way, o, c);
  c.giving_way = c.giving_way || giving_way;
  c.rate = o.w_collision_risk * c.collision_risk + o.w_not_apparent * c.not_apparent +
           o.w_port_turn * c.port_turn + o.w_crossing_ahead * c.crossing_ahead +
           o.w_passing_side * c.passing_side + o.w_stand_on * c.stand_on;
  return c;
}

}  // namespace dqsd::colregs
