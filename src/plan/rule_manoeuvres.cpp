#include "rule_manoeuvres.hpp"

#include <cmath>
#include <optional>
#include <utility>

#include "dqsd/colregs/decision_points.hpp"
#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/rule_costs.hpp"
#include "dqsd/units.hpp"
#include "route_repair.hpp"

namespace dqsd::plan::detail {
namespace {

/// The longest hold tried for past and clear (the project's choice: a ship not past and clear after
/// 8 nm on the alteration course is left to the OMPL passes).
constexpr double kMaxHoldNm = 8.0;

/// Where and to which side an alteration for one encounter starts on the nominal track: a give-way
/// vessel at the activation (rules 8, 14-16: early and substantial, to starboard; either side when
/// overtaking, rule 13, or away from a crossing ship abeam); a stand-on vessel that the other ship
/// is not keeping clear of at the rule 17(a)(ii) point (nine tenths of its range, so that the turn
/// begins inside it), to starboard for a crossing target on the port side (rule 17(c)), either side
/// when overtaken; in restricted visibility as a give-way vessel, to the side rule 19(d) leaves
/// open.
struct AlterationPoint {
  std::size_t k = 0;          // index into the nominal track
  double course_rad = 0.0;    // the course the alteration departs from
  std::vector<double> sides;  // +1 starboard, -1 port
};

std::optional<AlterationPoint> alteration_point(const world::Scenario& sc,
                                                const colregs::ColregsOptions& o,
                                                const world::Encounter& e,
                                                const colregs::Track& nominal) {
  world::OwnRole role = world::role_of(e.situation);
  if (role == world::OwnRole::none || e.target >= sc.targets.size()) return std::nullopt;
  // A stand-on own ship that shall not impede a ship bound to her channel keeps out of her way
  // early, as a give-way ship does (rules 9(d), 8(f)(i)).
  if (role == world::OwnRole::stand_on && !nominal.empty()) {
    std::size_t k = 0;
    while (k + 1 < nominal.size() && nominal[k].t_s < e.t_activation_s) ++k;
    if (colregs::must_not_impede(sc, o, sc.targets[e.target],
                                 sc.targets[e.target].at(nominal[k].t_s)))
      role = world::OwnRole::give_way;
  }
  const bool either =
      e.situation == world::Situation::overtaking || e.situation == world::Situation::overtaken;
  AlterationPoint a;
  a.course_rad = e.reference_course_rad;
  a.sides = either ? std::vector<double>{1.0, -1.0} : std::vector<double>{1.0};
  if (role == world::OwnRole::give_way || role == world::OwnRole::avoid) {
    while (a.k + 1 < nominal.size() && nominal[a.k].t_s < e.t_activation_s) ++a.k;
    // A crossing ship abeam or abaft it: away from her to port as well (rules 15, 16 name no
    // side; to starboard the own ship would cross ahead of her): decision_points.hpp,
    // port_turn_away, whose other cases (a port course that does not head for her track ahead)
    // are left to the search.
    if (e.situation == world::Situation::crossing_give_way) {
      const motion::ShipState& s = nominal[a.k];
      const double beta = colregs::relative_bearing({s.x_W_m, s.y_W_m}, e.reference_course_rad,
                                                    sc.targets[e.target].at(s.t_s).p_W);
      if (beta >= 0.5 * units::kPi - o.abeam_sector_rad) a.sides = {1.0, -1.0};
    }
    if (role == world::OwnRole::avoid && e.target < sc.targets.size()) {
      // Rule 19(d): to starboard for a ship forward of the beam (either side when overtaking
      // her), away from a ship abeam or abaft the beam.
      const motion::ShipState& s = nominal[a.k];
      const double beta = colregs::relative_bearing({s.x_W_m, s.y_W_m}, s.psi_rad,
                                                    sc.targets[e.target].at(s.t_s).p_W);
      if (std::abs(beta) >= 0.5 * units::kPi)
        a.sides = {beta > 0.0 ? -1.0 : 1.0};
      else if (e.own_overtaking)
        a.sides = {1.0, -1.0};
    }
    return a;
  }
  const world::TargetShip& t = sc.targets[e.target];
  for (; a.k < nominal.size(); ++a.k) {
    const motion::ShipState& s = nominal[a.k];
    const world::TargetPose tp = t.at(s.t_s);
    const Eigen::Vector2d p(s.x_W_m, s.y_W_m);
    if ((tp.p_W - p).norm() > 0.9 * o.stand_on_action_range_m) continue;
    // Free to act as the evaluation reads it (colregs/decision_points.hpp); else it keeps clear,
    // or has passed.
    if (!colregs::free_to_act(o, e, tp, s.t_s)) return std::nullopt;
    a.course_rad = s.psi_rad;
    return a;
  }
  return std::nullopt;
}

/// Whether the own ship at `s` (heading back) may resume toward every target whose encounter is
/// open there (a give-way or rule 19 role, within the activation range): with two ships to keep
/// clear of, the way back must not turn toward, or to port for, the one not yet past (rules 8(d),
/// 19(d)). With stand_on, also every stand-on target within the range: the course she holds is
/// then the one she keeps for it (rule 17(a)(i)), and the turn back waits until it is past too.
bool clear_of_open_encounters(const world::Scenario& sc, const colregs::ColregsOptions& opts,
                              const motion::ShipState& s, bool stand_on) {
  const Eigen::Vector2d p(s.x_W_m, s.y_W_m);
  for (const world::Encounter& o : sc.encounters) {
    const world::OwnRole role = world::role_of(o.situation);
    const bool judged = role == world::OwnRole::give_way || role == world::OwnRole::avoid ||
                        (stand_on && role == world::OwnRole::stand_on);
    if (!judged || o.target >= sc.targets.size()) continue;
    const world::TargetPose tp = sc.targets[o.target].at(s.t_s);
    if ((tp.p_W - p).norm() > opts.activation_range_m) continue;
    if (!colregs::may_resume(opts, o, s, tp)) return false;
  }
  return true;
}

/// How far the own ship sails on `course` from `turn` (at time t_turn_s, service speed) before she
/// may turn back toward `back_to` (colregs::may_resume: past and clear, or a crossing's stern),
/// in steps of a tenth of a mile up to max_m; none if not within it. With all_open 1, also past
/// every other open give-way or rule 19 encounter, with 2 also every stand-on one
/// (clear_of_open_encounters). speed_mps: the speed sailed on the hold. The autopilot starts the
/// turn back at
/// its wheel-over point, R tan(Δχ/2) + L before the waypoint (plan/closed_loop, R the steady
/// turn's radius): that is where she must be free to turn.
std::optional<double> hold_until_clear(const world::Scenario& sc, const colregs::ColregsOptions& o,
                                       const world::Encounter& e, const Eigen::Vector2d& turn,
                                       double t_turn_s, double course_rad,
                                       const Eigen::Vector2d& back_to, double max_m, int all_open,
                                       double turn_radius_m, double speed_mps) {
  const world::TargetShip& t = sc.targets[e.target];
  const Eigen::Vector2d dir(std::cos(course_rad), std::sin(course_rad));
  const double step = 0.1 * units::kNauticalMile_m, v = speed_mps;
  const double L = sc.own.ship.particulars.length_m;
  if (v <= 0.0) return std::nullopt;
  for (double d = step; d <= max_m; d += step) {
    const Eigen::Vector2d w = turn + d * dir;  // the waypoint
    const double back = std::atan2((back_to - w).y(), (back_to - w).x());
    const double turn_back =
        std::min(std::abs(std::remainder(back - course_rad, 2.0 * units::kPi)), 0.5 * units::kPi);
    const double wheel_over = std::min(d, turn_radius_m * std::tan(0.5 * turn_back) + L);
    const Eigen::Vector2d p = turn + (d - wheel_over) * dir;
    const Eigen::Vector2d to = back_to - p;
    motion::ShipState s;  // on the way back: the heading she turns to
    s.t_s = t_turn_s + (d - wheel_over) / v;
    s.x_W_m = p.x();
    s.y_W_m = p.y();
    s.psi_rad = std::atan2(to.y(), to.x());
    s.u_mps = v;
    if (!colregs::may_resume(o, e, s, t.at(s.t_s))) continue;
    if (all_open == 0 || clear_of_open_encounters(sc, o, s, all_open == 2)) return d;
  }
  return std::nullopt;
}

/// Whether p lies in a traffic lane, deep-water route or fairway (world/routeing.hpp), where an
/// alteration of 30° or more leaves the lane's general direction (rule 10(b)(i)).
bool in_lane(const world::Map& map, const Eigen::Vector2d& p) {
  for (const world::RouteingArea& r : map.routeing) {
    const bool lane = r.kind == world::RouteingKind::tss_lane ||
                      r.kind == world::RouteingKind::deep_water_route ||
                      r.kind == world::RouteingKind::fairway;
    if (lane && world::contains(r, p)) return true;
  }
  return false;
}

/// Where an alteration held from `from` to `hold` rejoins the passage plan: the first guide
/// waypoint from `next` on that lies ahead of the beam at the end of the hold, at least two turn
/// radii off (room to turn for it), and that the ship can steer for without meeting the chart. A
/// navigator among islands heads back for the next waypoint in open water ahead, not through an
/// island, and not for one left astern that she would have to circle back to (a guide waypoint
/// abeam of the turning point, with a short leg after it, cannot be sailed that way). The goal
/// (the last waypoint) needs only the clear line. Nothing if the hold leg itself meets the chart,
/// or no waypoint is in reach; without a chart, `next`.
std::optional<std::size_t> rejoin_leg(const ChartClearance* chart,
                                      const std::vector<Eigen::Vector2d>& wp, std::size_t next,
                                      const Eigen::Vector2d& from, const Eigen::Vector2d& hold,
                                      double hull_m, double turn_radius_m) {
  if (chart == nullptr) return next;
  if (!chart->segment_clear(from, hold, hull_m)) return std::nullopt;
  const Eigen::Vector2d ahead = hold - from;
  for (std::size_t j = next; j < wp.size(); ++j) {
    const Eigen::Vector2d to = wp[j] - hold;
    const bool last = j + 1 == wp.size();
    const bool sailable = last || (to.dot(ahead) > 0.0 && to.norm() >= 2.0 * turn_radius_m);
    if (sailable && chart->segment_clear(hold, wp[j], hull_m)) return j;
  }
  return std::nullopt;
}

/// Rule 8(e) ("slacken her speed"; rule 8(b): a substantial reduction, to half or less, is readily
/// apparent): from the alteration point `turn` on guide leg `leg`, the guide's own course at
/// slow_mps until the target is past and clear, and with it every other open encounter's target
/// (kept clear of, and stood on for: one reduction held until all are past, rule 17(a)(i) for the
/// ones the own ship stands on for), then the service speed again: the way a navigator keeps out
/// of the way without turning, and in a multi-ship meeting without a departure of course toward
/// the ship she stands on for. Only where the hold ends on that leg, a ship length short of its
/// end.
void slowed_manoeuvres(const world::Scenario& sc, const colregs::ColregsOptions& o,
                       const world::Encounter& e, const std::vector<Eigen::Vector2d>& wp,
                       std::size_t leg, const Eigen::Vector2d& turn, double t_turn_s,
                       double slow_mps, double turn_radius_m, std::vector<Manoeuvre>* out) {
  // Not for a head-on ship (rule 14(a): each alters to starboard) nor one overtaken (rule 13: a
  // slower own ship trails her, issue #28), nor the ship overtaking the own ship (17(a)(ii)
  // against a ship astern: slowing brings her closer).
  const bool crossing = e.situation == world::Situation::crossing_give_way ||
                        e.situation == world::Situation::crossing_stand_on ||
                        e.situation == world::Situation::restricted_visibility;
  if (!crossing || leg + 1 >= wp.size()) return;
  const double length = sc.own.ship.particulars.length_m;
  const Eigen::Vector2d along = wp[leg + 1] - turn;
  const double room = along.norm() - length;
  if (room <= 0.0) return;
  const double course = std::atan2(along.y(), along.x());
  double last = 0.0;
  for (int all_open : {0, 1, 2}) {
    const auto clear = hold_until_clear(sc, o, e, turn, t_turn_s, course, wp[leg + 1],
                                        std::min(room, kMaxHoldNm * units::kNauticalMile_m),
                                        all_open, turn_radius_m, slow_mps);
    if (!clear || *clear <= last) continue;
    last = *clear;
    std::vector<Eigen::Vector2d> w(wp.begin(), wp.begin() + static_cast<long>(leg) + 1);
    if ((turn - w.back()).norm() > length) w.push_back(turn);
    std::vector<double> speeds(w.size() - 1, sc.own.speed_mps);
    w.push_back(turn + *clear * along.normalized());
    speeds.push_back(slow_mps);
    for (std::size_t j = leg + 1; j < wp.size(); ++j) {
      w.push_back(wp[j]);
      speeds.push_back(sc.own.speed_mps);
    }
    out->push_back({std::move(w), std::move(speeds)});
  }
}

}  // namespace

std::vector<Manoeuvre> rule_manoeuvres(const world::Scenario& sc, const colregs::ColregsOptions& o,
                                       const GuideResult& guide, const colregs::Track& nominal,
                                       double turn_radius_m, const ChartClearance* chart,
                                       const std::vector<double>& slow_mps) {
  std::vector<Manoeuvre> out;
  const double hull_m = 0.5 * sc.own.ship.particulars.beam_m;
  const auto& wp = guide.waypoints_W;
  if (wp.size() < 2 || nominal.empty()) return out;
  const double length = sc.own.ship.particulars.length_m;
  for (const world::Encounter& e : sc.encounters) {
    const auto a = alteration_point(sc, o, e, nominal);
    if (!a) continue;
    const Eigen::Vector2d turn(nominal[a->k].x_W_m, nominal[a->k].y_W_m);
    const std::size_t leg = nearest_leg(wp, turn);  // the guide leg the turning point is on
    // In a lane, also 20°: inside the lane's general direction (rule 10(b)(i), the route check's
    // 25°), for a lane the ship cannot leave (land or a separation zone beside it), where the
    // ranking weighs a smaller alteration than rule 8(b) asks (a failed check) against the time.
    // Rule 10(a): the lane does not relieve the ship of rules 13-17, and the objective does not
    // price the larger ones' heading while she gives way (plan/objective.hpp).
    // 35° rather than rule 8(b)'s 30°: a 30° order sailed on the MMG model (dqsd simulate) came
    // out at 29.x°, not readily apparent; a navigator orders beyond the threshold.
    std::vector<double> degrees{35.0, 45.0, 60.0, 90.0};
    if (in_lane(sc.map, turn)) degrees.insert(degrees.begin(), 20.0);
    for (double side : a->sides) {
      for (double deg : degrees) {
        const double course = a->course_rad + side * units::deg(deg);
        if (side < 0.0 && e.situation == world::Situation::crossing_give_way &&
            !colregs::port_turn_away(o, nominal[a->k], a->course_rad, course,
                                     sc.targets[e.target].at(nominal[a->k].t_s)))
          continue;
        // Held 1, 2 or 3 nm, and held just until the target is past and clear (rule 8(d)), and
        // until every open encounter's target is (those the own ship keeps clear of; and those
        // she stands on for): the return to the passage plan is then one turn, and no longer out
        // than the rule asks (a hold between the round miles would otherwise be sailed to the
        // next one). hold_until_clear times the hold at the service speed from the turning point
        // (no turn, no speed lost in it), so the ship comes later than it reckons and the target
        // is further past: 0.9 and 0.8 of its hold are offered as well, and the evaluation of the
        // route sailed decides (head-on-ignore in the loop: 1.26 -> 1.23 times the straight
        // passage, three-ships 1.34 -> 1.23, Gibraltar 1.28 -> 1.15).
        std::vector<double> holds_m = {1.0 * units::kNauticalMile_m, 2.0 * units::kNauticalMile_m,
                                       3.0 * units::kNauticalMile_m};
        for (int all_open : {0, 1, 2}) {
          const auto clear = hold_until_clear(sc, o, e, turn, nominal[a->k].t_s, course,
                                              wp[leg + 1], kMaxHoldNm * units::kNauticalMile_m,
                                              all_open, turn_radius_m, sc.own.speed_mps);
          if (!clear) continue;
          for (double f : {1.0, 0.9, 0.8}) {
            bool known = false;
            for (double h : holds_m) known = known || std::abs(h - f * *clear) < 1.0;
            if (!known) holds_m.push_back(f * *clear);
          }
        }
        for (double hold_m : holds_m) {
          std::vector<Eigen::Vector2d> w(wp.begin(), wp.begin() + static_cast<long>(leg) + 1);
          if ((turn - w.back()).norm() > length) w.push_back(turn);
          const Eigen::Vector2d from = w.back();
          w.push_back(from + hold_m * Eigen::Vector2d(std::cos(course), std::sin(course)));
          const auto back = rejoin_leg(chart, wp, leg + 1, from, w.back(), hull_m, turn_radius_m);
          if (!back) continue;
          w.insert(w.end(), wp.begin() + static_cast<long>(*back), wp.end());
          out.push_back({std::move(w), {}});
        }
        // The alteration and a lower speed together (rule 8(e)), held until every open
        // encounter's target is past and clear.
        for (double slow : slow_mps) {
          const auto clear =
              hold_until_clear(sc, o, e, turn, nominal[a->k].t_s, course, wp[leg + 1],
                               kMaxHoldNm * units::kNauticalMile_m, 2, turn_radius_m, slow);
          if (!clear) continue;
          std::vector<Eigen::Vector2d> w(wp.begin(), wp.begin() + static_cast<long>(leg) + 1);
          if ((turn - w.back()).norm() > length) w.push_back(turn);
          const Eigen::Vector2d from = w.back();
          std::vector<double> speeds(w.size() - 1, sc.own.speed_mps);
          w.push_back(from + *clear * Eigen::Vector2d(std::cos(course), std::sin(course)));
          speeds.push_back(slow);
          const auto back = rejoin_leg(chart, wp, leg + 1, from, w.back(), hull_m, turn_radius_m);
          if (!back) continue;
          for (std::size_t j = *back; j < wp.size(); ++j) {
            w.push_back(wp[j]);
            speeds.push_back(sc.own.speed_mps);
          }
          out.push_back({std::move(w), std::move(speeds)});
        }
      }
    }
    for (double slow : slow_mps) {
      if (slow <= 0.5 * sc.own.speed_mps + 1e-9)
        slowed_manoeuvres(sc, o, e, wp, leg, turn, nominal[a->k].t_s, slow, turn_radius_m, &out);
    }
  }
  return out;
}

}  // namespace dqsd::plan::detail
