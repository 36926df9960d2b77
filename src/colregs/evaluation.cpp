#include "dqsd/colregs/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "dqsd/colregs/decision_points.hpp"
#include "dqsd/colregs/narrow_channel.hpp"
#include "dqsd/colregs/restricted_visibility.hpp"

namespace dqsd::colregs {
namespace {

using world::Situation;

/// How long a course must be held to count as the course altered to, when a return from it is
/// judged (rule 8(d)): the project's choice, one minute, meant to be longer than a brief swing
/// past a new leg and shorter than any alteration held for a target (not measured against the
/// autopilot's overshoots; on the Imazu problems in the loop it changed no verdict).
constexpr double kHeldCourse_s = 60.0;

/// The least of a sequence over its trailing window of kHeldCourse_s: the deviation held for that
/// long (a monotonic queue, O(1) amortised a sample).
class HeldDeviation {
 public:
  double push(double t_s, double value) {
    while (!q_.empty() && q_.back().second >= value) q_.pop_back();
    q_.emplace_back(t_s, value);
    if (first_t_ < 0.0) first_t_ = t_s;
    while (q_.front().first < t_s - kHeldCourse_s) q_.pop_front();
    // Until a whole window has passed, nothing has been held that long.
    return t_s - first_t_ >= kHeldCourse_s ? q_.front().second : 0.0;
  }

 private:
  std::deque<std::pair<double, double>> q_;
  double first_t_ = -1.0;
};

std::string num(double v, int digits = 0) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

std::string at_time(double t_s, double range_m) {
  return "at t = " + num(t_s) + " s, range " + num(range_m / units::kNauticalMile_m, 2) + " nm";
}

std::vector<int> rules_of(Situation s) {
  switch (s) {
    case Situation::head_on:
      return {8, 14, 16};
    case Situation::crossing_give_way:
      return {8, 15, 16};
    case Situation::crossing_stand_on:
      return {17};
    case Situation::overtaking:
      return {8, 13, 16};
    case Situation::overtaken:
      return {13, 17};
    case Situation::restricted_visibility:
      return {8, 19};
    case Situation::none:
      break;
  }
  return {};
}

Eigen::Vector2d position(const motion::ShipState& s) {
  return {s.x_W_m, s.y_W_m};
}

double range_to(const world::TargetShip& t, const motion::ShipState& s) {
  return (t.at(s.t_s).p_W - position(s)).norm();
}

/// The closest sample to the target at or after `from`; the route's last index if the range
/// was still closing there.
std::size_t cpa_index(const world::TargetShip& t, const Track& route, std::size_t from) {
  std::size_t best = from;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = from; k < route.size(); ++k) {
    const double d = range_to(t, route[k]);
    if (d < least) {
      least = d;
      best = k;
    }
  }
  return best;
}

/// The activation sample of an encounter (the first one at its time).
std::size_t index_at(const Track& route, double t_s) {
  std::size_t k = 0;
  while (k + 1 < route.size() && route[k].t_s < t_s) ++k;
  return k;
}

struct Window {
  std::size_t from = 0, to = 0;  // [activation, CPA]
};

/// A course held steady (within kSteadyBand_rad of its first heading) for at least kSteadyHold_s:
/// its deviation from the reference course at its start, + starboard. Two minutes: the other
/// ship's radar shows a course once it has been tracked steady for 1-3 min (IMO MSC.192(79),
/// target tracking: the motion trend within 1 min, the prediction within 3 min), so the peaks of
/// an autopilot's slow swing about an ordered course (a laden tanker's: about 400 s from peak to
/// peak, each within 2° for about 60-100 s) are not courses she sees held.
struct Hold {
  double t_start_s = 0.0;
  double dev_rad = 0.0;
  std::size_t k_end = 0;  // its last state
};
constexpr double kSteadyBand_rad = units::deg(2.0);
/// A threshold met exactly counts as met (a 30° alteration is apparent): the angles differ from
/// the threshold by rounding only.
constexpr double kExact = 1e-9;
constexpr double kSteadyHold_s = 120.0;

std::vector<Hold> holds(const Track& route, std::size_t from, std::size_t to, double ref_rad) {
  std::vector<Hold> out;
  std::size_t s0 = from;
  const auto close = [&](std::size_t end) {
    if (route[end].t_s - route[s0].t_s >= kSteadyHold_s)
      out.push_back({route[s0].t_s, wrap(route[s0].psi_rad - ref_rad), end});
  };
  for (std::size_t k = from + 1; k <= to; ++k) {
    if (std::abs(wrap(route[k].psi_rad - route[s0].psi_rad)) > kSteadyBand_rad) {
      close(k - 1);
      s0 = k;
    }
  }
  close(to);
  return out;
}

/// Rule 8(b): "a succession of small alterations of course should be avoided". Courses held
/// between the port-turn tolerance and the apparent alteration before the first apparent one (or,
/// without one, two or more of them) are such a succession.
std::optional<std::string> succession(const ColregsOptions& o, const std::vector<Hold>& h) {
  int small = 0;
  std::string degrees;
  for (const Hold& x : h) {
    const double a = std::abs(x.dev_rad);
    if (a >= o.apparent_course_change_rad - kExact) {
      if (small == 0) return std::nullopt;
      return "courses held " + degrees + "° off before the alteration of " +
             num(units::to_deg(x.dev_rad), 0) + "°";
    }
    if (a > o.port_turn_tolerance_rad) {
      degrees += (small++ ? ", " : "") + num(units::to_deg(x.dev_rad), 0);
    }
  }
  if (small >= 2) return "courses held " + degrees + "° off, none of them apparent";
  return std::nullopt;
}

/// The first sample from `from` on at which the target is past and clear (past_and_clear.hpp);
/// the route's size if never.
std::size_t clear_index(const ColregsOptions& o, const world::TargetShip& t, const Track& route,
                        std::size_t from) {
  for (std::size_t k = from; k < route.size(); ++k)
    if (past_and_clear(o, route[k], t.at(route[k].t_s))) return k;
  return route.size();
}

/// Crossings of the target's fore-and-aft line ahead of it, closer than bow_crossing_range_m,
/// while it is within the observation range (rule 15 for a crossing; rule 13 with 8(d) for an
/// overtaking ship that cuts across the bow of the ship she overtakes).
void check_crossed_ahead(const ColregsOptions& o, const world::TargetShip& target,
                         const Track& route, std::size_t from, TargetEvaluation* out) {
  double last_c = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = from; k < route.size(); ++k) {
    const world::TargetPose tp = target.at(route[k].t_s);
    const Eigen::Vector2d r = position(route[k]) - tp.p_W;
    if (r.norm() > o.observation_range_m) continue;
    const Eigen::Vector2d h(std::cos(tp.psi_rad), std::sin(tp.psi_rad)), n(-h.y(), h.x());
    const double c = r.dot(n), a = r.dot(h);
    if (std::isfinite(last_c) && (c == 0.0 || (c > 0.0) != (last_c > 0.0)) && a > 0.0 &&
        a < o.bow_crossing_range_m) {
      out->reasons.push_back(
          {"crossed_ahead", "crossed the target's bow line " + num(a / units::kNauticalMile_m, 2) +
                                " nm ahead of it " + at_time(route[k].t_s, r.norm())});
      return;
    }
    last_c = c;
  }
}

/// Rules 8(d), 16: a pass at the safe distance or more (safe_passing_m, or the best attainable
/// for an encounter that began too close for it: TargetEvaluation::safe_distance_m).
void check_well_clear(const ColregsOptions& o, TargetEvaluation* out) {
  if (out->dcpa_m < out->safe_distance_m) {
    std::string why = "least distance " + num(out->dcpa_m / units::kNauticalMile_m, 2) +
                      " nm, below " + num(out->safe_distance_m / units::kNauticalMile_m, 2) + " nm";
    if (out->safe_distance_m < o.safe_passing_m)
      why += " (the encounter began too close for " +
             num(o.safe_passing_m / units::kNauticalMile_m, 2) +
             " nm: the best a prompt alteration gives, less the margin)";
    out->reasons.push_back({"not_well_clear", why});
  }
}

/// Rule 8(a), (b) for a ship that must act: an apparent action (a course change of the apparent
/// angle or a speed change of the apparent fraction, an increase as well as a loss: "any
/// alteration of course and/or speed"), in time, and not a succession of small ones.
void check_action(const ColregsOptions& o, const world::TargetShip& target,
                  const world::Encounter& e, const Track& route, Window w, TargetEvaluation* out) {
  std::optional<std::size_t> k_action;
  // Until the CPA, or the CPA predicted at the activation when that is later: an action that
  // opens the range at once brings the CPA forward while the turn is still developing.
  const std::size_t k_last = std::max(
      w.to, std::min(route.size() - 1, index_at(route, e.t_activation_s + e.predicted_tcpa_s)));
  for (std::size_t k = w.from; k <= k_last; ++k) {
    const motion::ShipState& s = route[k];
    const double dev = wrap(s.psi_rad - e.reference_course_rad);
    const double speed = velocity_W(s).norm();
    const bool apparent =
        std::abs(dev) >= o.apparent_course_change_rad - kExact ||
        (e.reference_speed_mps > 0.0 &&
         std::abs(1.0 - speed / e.reference_speed_mps) >= o.apparent_speed_change - kExact);
    if (apparent) {
      k_action = k;
      break;
    }
  }
  if (!k_action) {
    out->reasons.push_back(
        {"action_not_apparent",
         "no course change of " + num(units::to_deg(o.apparent_course_change_rad)) +
             "° or speed change of " + num(100.0 * o.apparent_speed_change) + " % before the CPA"});
  } else {
    const double left = e.t_activation_s + e.predicted_tcpa_s - route[*k_action].t_s;
    // A route that begins after the activation already apparently off the reference course (the
    // rest of a passage, a replan's: world::HeldEncounter) acted before it began: when, it
    // cannot tell, and the rest is not late for an action already taken.
    const bool acted_before = *k_action == 0 && route.front().t_s > e.t_activation_s;
    if (left < o.late_action_tcpa_s && !acted_before) {
      out->reasons.push_back(
          {"late_action", "first apparent action " +
                              at_time(route[*k_action].t_s, range_to(target, route[*k_action])) +
                              ", " + num(left) +
                              " s before the CPA predicted at activation (at least " +
                              num(o.late_action_tcpa_s) + " s wanted)"});
    }
  }
  if (const auto small = succession(
          o, holds(route, w.from, std::min(w.to, route.size() - 1), e.reference_course_rad))) {
    out->reasons.push_back({"small_alterations", *small + " (rule 8(b))"});
  }
}

void check_give_way(const ColregsOptions& o, const world::TargetShip& target,
                    const world::Encounter& e, const Track& route, Window w,
                    TargetEvaluation* out) {
  const bool crossing = e.situation == Situation::crossing_give_way;
  const bool head_on = e.situation == Situation::head_on;
  check_well_clear(o, out);
  // Overtaking (rule 13): either side, but an apparent action (8(b)), well clear, not across her
  // bow; the port-turn and resume checks are for head-on and crossing.
  const bool overtaking = !crossing && !head_on;
  // Until the target is past and clear (rule 8(d)), no turn to port of the reference course and no
  // turning back from the alteration, except, crossing, toward the stern of a target that has
  // crossed ahead (may_resume). Past and clear for the way back: on the heading she holds, and
  // with the straight-line CPA on the reference course she would return to opening or at least the
  // safe distance (the labelled corpus: "judged when the order is given, on the current and on
  // the new heading").
  std::size_t k_clear = route.size();
  for (std::size_t k = w.from; k < route.size(); ++k) {
    if (clear_of_course(o, route[k], target.at(route[k].t_s), e.reference_course_rad,
                        out->safe_distance_m)) {
      k_clear = k;
      break;
    }
  }
  // A resume comes back from a starboard alteration to within resume_tolerance of the reference
  // course, or beyond it to port: a turn back to the original course. An autopilot's overshoot
  // that settles on the ordered course (a laden tanker's 30° alteration peaks at up to 60° while it
  // converges on the new leg) is not one.
  // An alteration undone while the target is still beyond the activation range was not made for
  // her and has not decided her pass: neither its side nor its undoing is judged toward her (the
  // labelled hard cases; she is judged on the action that follows).
  const auto undone_before_encounter = [&](std::size_t k) {
    return range_to(target, route[k]) > o.activation_range_m;
  };
  double most_port = 0.0, most_starboard = 0.0;
  std::size_t k_port = w.from;
  double excursion_port = 0.0;  // the present port excursion's largest deviation
  std::size_t excursion_k = w.from;
  double undone_port = 0.0;  // the largest port excursion undone before the encounter began
  std::size_t undone_k = w.from;
  std::optional<std::size_t> k_resume;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t k_speed_back = kNone;
  // Crossing: a turn to port away from her, not toward her track ahead, is no fault
  // (decision_points.hpp, port_turn_away), judged at the peak of the first port excursion
  // (the course turned to); the way back from it, toward her, waits for past and clear.
  std::optional<bool> away_from_abeam;
  if (crossing) {
    std::optional<std::size_t> k_peak;
    for (std::size_t k = w.from; k < k_clear; ++k) {
      const double dev = wrap(route[k].psi_rad - e.reference_course_rad);
      if (-dev > o.port_turn_tolerance_rad) {
        if (!k_peak || dev < wrap(route[*k_peak].psi_rad - e.reference_course_rad)) k_peak = k;
      } else if (k_peak) {
        break;
      }
    }
    if (k_peak) {
      const motion::ShipState& s = route[*k_peak];
      away_from_abeam = port_turn_away(o, s, e.reference_course_rad, s.psi_rad, target.at(s.t_s));
    }
  }
  double most_away = 0.0;
  // Giving way by speed alone (rule 8(e)): the speed cut by the apparent fraction with the course
  // kept; bringing it back up before past and clear undoes the action like a turn back (8(d)).
  double least_speed = std::numeric_limits<double>::infinity();
  bool slowed = false;
  // The alteration a return is judged from is the course held (kHeldCourse_s), not the peak of
  // a brief swing past a new leg: a swing to 25° for 30 s that settles at 8° has not "come back
  // from 25°" (Colregs.AReturnIsJudgedFromTheCourseHeldNotFromAnOvershoot).
  HeldDeviation held_starboard, held_port;
  for (std::size_t k = w.from; !overtaking && k < k_clear; ++k) {
    const motion::ShipState& s = route[k];
    const world::TargetPose tp = target.at(s.t_s);
    const double dev = wrap(s.psi_rad - e.reference_course_rad);
    const double starboard_held = held_starboard.push(s.t_s, dev);
    const double port_held = held_port.push(s.t_s, -dev);
    const bool allowed = may_resume(o, e, s, tp);
    const bool away = away_from_abeam.value_or(false) && -dev > o.port_turn_tolerance_rad;
    if (away) {
      most_away = std::max(most_away, port_held);
      // Coming back from the port alteration toward her before she is past and clear.
      if (!allowed && !k_resume && most_away > o.port_turn_tolerance_rad &&
          dev - (-most_away) > o.resume_tolerance_rad && -dev < o.resume_tolerance_rad &&
          !undone_before_encounter(k))
        k_resume = k;
    } else if (!allowed && -dev > o.port_turn_tolerance_rad) {
      if (-dev > excursion_port) {
        excursion_port = -dev;
        excursion_k = k;
      }
    } else if (excursion_port > 0.0) {
      // The port excursion is over: a fault unless undone before the encounter began.
      if (!undone_before_encounter(k) && excursion_port > most_port) {
        most_port = excursion_port;
        k_port = excursion_k;
      } else if (undone_before_encounter(k) && excursion_port > undone_port) {
        undone_port = excursion_port;
        undone_k = excursion_k;
      }
      excursion_port = 0.0;
    }
    most_starboard = std::max(most_starboard, starboard_held);
    // Coming back from a starboard alteration (not from a course the passage plan was on).
    if (!allowed && !k_resume && most_starboard > o.port_turn_tolerance_rad &&
        most_starboard - dev > o.resume_tolerance_rad && dev < o.resume_tolerance_rad &&
        !undone_before_encounter(k))
      k_resume = k;
    if (e.reference_speed_mps > 0.0) {
      const double ratio = velocity_W(s).norm() / e.reference_speed_mps;
      if (std::abs(dev) < o.apparent_course_change_rad) {
        least_speed = std::min(least_speed, ratio);
        if (least_speed <= 1.0 - o.apparent_speed_change) slowed = true;
      }
      if (slowed && !allowed && k_speed_back == kNone &&
          ratio - least_speed > 0.5 * o.apparent_speed_change)
        k_speed_back = k;
    }
  }
  if (excursion_port > most_port) {  // held until past and clear (or the route's end)
    most_port = excursion_port;
    k_port = excursion_k;
  }
  // Speed brought back up with an apparent alteration of course begun with it is a new action
  // (a turn for the target instead of the speed), not the old one undone.
  if (k_speed_back != kNone) {
    const double t_back = route[k_speed_back].t_s;
    for (std::size_t k = k_speed_back; k < route.size() && route[k].t_s <= t_back + 120.0; ++k) {
      if (std::abs(wrap(route[k].psi_rad - e.reference_course_rad)) >=
          o.apparent_course_change_rad - kExact) {
        k_speed_back = kNone;
        break;
      }
    }
  }
  if (most_port > o.port_turn_tolerance_rad) {
    out->reasons.push_back(
        {"turned_to_port", num(units::to_deg(most_port), 1) +
                               "° to port of the course at activation " +
                               at_time(route[k_port].t_s, range_to(target, route[k_port])) +
                               ", before the target was past and clear"});
  }
  if (k_resume) {
    const motion::ShipState& s = route[*k_resume];
    const double altered = most_away > most_starboard ? -most_away : most_starboard;
    out->reasons.push_back({"resumed_before_clear",
                            "came back from the alteration of " + num(units::to_deg(altered), 0) +
                                "° to " +
                                num(units::to_deg(wrap(s.psi_rad - e.reference_course_rad)), 0) +
                                "° off the original course " + at_time(s.t_s, range_to(target, s)) +
                                ", before the target was past and clear (rule 8(d))"});
  }
  if (k_speed_back != kNone && !k_resume) {
    const motion::ShipState& s = route[k_speed_back];
    out->reasons.push_back(
        {"resumed_before_clear", "brought the speed back up from " + num(100.0 * least_speed) +
                                     " % to " +
                                     num(100.0 * velocity_W(s).norm() / e.reference_speed_mps) +
                                     " % of the speed at "
                                     "activation " +
                                     at_time(s.t_s, range_to(target, s)) +
                                     ", before the target was past and clear (rule 8(d))"});
  }
  check_action(o, target, e, route, w, out);
  const std::size_t before = out->reasons.size();
  if (head_on) {
    const motion::ShipState& s = route[w.to];
    if (relative_bearing(position(s), s.psi_rad, target.at(s.t_s).p_W) > 0.0) {
      out->reasons.push_back(
          {"starboard_to_starboard", "at the CPA the target was on the own starboard side"});
    }
  }
  if (crossing || overtaking) check_crossed_ahead(o, target, route, w.from, out);
  // A port turn undone before the encounter began is judged after all when it decided the pass
  // (starboard to starboard, or across her bow): the labelled hard cases.
  if (most_port <= o.port_turn_tolerance_rad && undone_port > o.port_turn_tolerance_rad &&
      out->reasons.size() > before) {
    out->reasons.push_back(
        {"turned_to_port", num(units::to_deg(undone_port), 1) +
                               "° to port of the course at activation " +
                               at_time(route[undone_k].t_s, range_to(target, route[undone_k])) +
                               ", undone before the encounter began but deciding the pass"});
  }
}

/// Rule 19(d) for a target of the own ship in restricted visibility (not in sight of one another):
/// avoiding action in ample time (8(a), (b): apparent, early, not a succession of small ones),
/// passing at a safe distance (8(d)), and, if the action is an alteration of course, (i) none to
/// port for a ship forward of the beam other than one being overtaken and (ii) none toward a ship
/// abeam or abaft the beam, until she is past and clear; the alteration held until then (8(d)).
/// An alteration is a change between courses held steady (holds(), so that an autopilot's
/// overshoot is not one), from the reference course on, judged by the target's bearing when the
/// course before it was left, as a watch officer judges the order. The way back to the original
/// course is an alteration too: turning back to port with the ship on the port bow is (i).
void check_restricted_visibility(const ColregsOptions& o, const world::TargetShip& target,
                                 const world::Encounter& e, const Track& route, Window w,
                                 TargetEvaluation* out) {
  check_well_clear(o, out);
  const std::size_t k_clear = clear_index(o, target, route, w.from);
  std::optional<std::size_t> k_port, k_toward, k_resume;
  std::vector<Hold> courses = {{route[w.from].t_s, 0.0, w.from}};
  for (const Hold& h : holds(route, w.from, route.size() - 1, e.reference_course_rad))
    courses.push_back(h);
  for (std::size_t i = 1; i < courses.size(); ++i) {
    const Hold& before = courses[i - 1];
    const double change = wrap(courses[i].dev_rad - before.dev_rad);  // + starboard
    if (before.k_end >= k_clear || std::abs(change) <= o.port_turn_tolerance_rad) continue;
    const motion::ShipState& at = route[before.k_end];
    const double beta = relative_bearing(position(at), at.psi_rad, target.at(at.t_s).p_W);
    const bool forward = std::abs(beta) < 0.5 * units::kPi;
    if (change < 0.0 && forward && !e.own_overtaking && !k_port) k_port = before.k_end;
    if (!forward && (beta > 0.0) == (change > 0.0) && !k_toward) k_toward = before.k_end;
  }
  // Coming back from the alteration (either side) to within resume_tolerance of the reference
  // course, or beyond it, before the target is past and clear.
  int side = 0;
  double most = 0.0;
  for (std::size_t k = w.from; k < k_clear && !k_resume; ++k) {
    const double dev = wrap(route[k].psi_rad - e.reference_course_rad);
    if (side == 0 && std::abs(dev) > o.port_turn_tolerance_rad) side = dev > 0.0 ? 1 : -1;
    if (side == 0) continue;
    const double along = side * dev;  // + on the side of the alteration
    most = std::max(most, along);
    if (most - along > o.resume_tolerance_rad && along < o.resume_tolerance_rad) k_resume = k;
  }
  const auto bearing_at = [&](std::size_t k) {
    const motion::ShipState& s = route[k];
    return num(units::to_deg(relative_bearing(position(s), s.psi_rad, target.at(s.t_s).p_W)), 0);
  };
  if (k_port) {
    out->reasons.push_back(
        {"turned_to_port", "an alteration to port " +
                               at_time(route[*k_port].t_s, range_to(target, route[*k_port])) +
                               ", the target " + bearing_at(*k_port) +
                               "° from the bow, forward of the beam "
                               "(rule 19(d)(i))"});
  }
  if (k_toward) {
    out->reasons.push_back(
        {"turned_toward", "an alteration toward the target " +
                              at_time(route[*k_toward].t_s, range_to(target, route[*k_toward])) +
                              ", the target " + bearing_at(*k_toward) +
                              "° from the bow, abeam or abaft it "
                              "(rule 19(d)(ii))"});
  }
  if (k_resume) {
    const motion::ShipState& s = route[*k_resume];
    out->reasons.push_back({"resumed_before_clear",
                            "came back from the alteration to " +
                                num(units::to_deg(wrap(s.psi_rad - e.reference_course_rad)), 0) +
                                "° off the original course " + at_time(s.t_s, range_to(target, s)) +
                                ", before the target was past and clear (rule 8(d))"});
  }
  check_action(o, target, e, route, w, out);
}

/// The first open give-way encounter (other than `self`) at time t, if any: from the first state
/// within the observation range at which it was a risk (as the rule costs see it) to its CPA.
const TargetEvaluation* giving_way_at(const std::vector<TargetEvaluation>& all,
                                      const std::vector<double>& from_s, std::size_t self,
                                      double t_s) {
  for (std::size_t j = 0; j < all.size(); ++j) {
    const TargetEvaluation& g = all[j];
    const world::OwnRole role = world::role_of(g.encounter.situation);
    if (j == self || (role != world::OwnRole::give_way && role != world::OwnRole::avoid)) continue;
    if (t_s >= std::min(from_s[j], g.encounter.t_activation_s) && t_s <= g.tcpa_s) return &g;
  }
  return nullptr;
}

/// The first time the target was a lasting early risk (encounters.hpp), else +inf.
double risk_seen_from(const ColregsOptions& o, const world::TargetShip& target,
                      const Track& route) {
  const auto j = first_early_risk(o, target, route, route.size());
  return j ? route[*j].t_s : std::numeric_limits<double>::infinity();
}

/// Steady, for tracing a manoeuvre back to where it began: turning slower than 0.05°/s (a tenth of
/// the corpus's rate of turn) and changing speed slower than 0.005 kn/s (a tenth of its rate).
constexpr double kSteadyTurn_radps = 0.05 * units::kPi / 180.0;
constexpr double kSteadyAccel_mps2 = 0.005 * units::kKnot_mps;

/// The least distance to the target (as she sailed) had the own ship held `course_rad` at
/// `speed_mps` from `from` until `until_s`, in 5 s steps.
double kept_pass_m(const world::TargetShip& target, const motion::ShipState& from,
                   double course_rad, double speed_mps, double until_s) {
  const Eigen::Vector2d v = speed_mps * Eigen::Vector2d(std::cos(course_rad), std::sin(course_rad));
  double least = std::numeric_limits<double>::infinity();
  for (double t = from.t_s; t <= until_s; t += 5.0)
    least = std::min(least, (target.at(t).p_W - (position(from) + (t - from.t_s) * v)).norm());
  return least;
}

void check_stand_on(const ColregsOptions& o, const world::TargetShip& target,
                    const world::Encounter& e, const Track& route, Window w,
                    const std::vector<TargetEvaluation>& all,
                    const std::vector<double>& obligations_from_s, std::size_t self,
                    TargetEvaluation* out) {
  bool early_done = false, port_done = false;
  std::string excused;
  // After keeping out of another ship's way, the course and speed kept may be those of the end of
  // that manoeuvre as well as those of the classification.
  std::optional<motion::ShipState> resumed;
  const auto departure = [&](const motion::ShipState& s, double ref_course, double ref_speed) {
    const double ds = ref_speed > 0.0 ? std::abs(velocity_W(s).norm() / ref_speed - 1.0) : 0.0;
    return std::abs(wrap(s.psi_rad - ref_course)) > o.stand_on_course_tolerance_rad ||
           ds > o.stand_on_speed_tolerance;
  };
  // Free to act (rule 17(a)(ii), decision_points.hpp): a departure (a run of states off the
  // kept course or speed) is early if the give-way ship was not evidently failing to act when it
  // began (17(a)(i)); one begun while free may run its course, and must be a substantial action
  // (8(b)), not to port for a crossing ship on the port side (17(c)).
  bool departing = false, departure_free = false, departed_free = false;
  double free_dev = 0.0, free_change = 0.0;    // the largest alteration and speed change once free
  double early_dev = 0.0, early_change = 0.0;  // the same before she was free (not excused)
  // Where each departure (excused or not) began, with the course and speed she had kept until then:
  // what the pass would have been had she kept them (rules 2(b), 8(a), 8(c) below).
  struct Kept {
    motion::ShipState at;
    double course_rad, speed_mps;
  };
  std::vector<Kept> departures;
  bool in_departure = false;
  // A risk the own ship's own manoeuvre made: the last change of course or speed before the
  // window, traced back to where she was last steady (the course and speed the target saw before).
  const auto steady_before = [&](std::size_t i) {  // where a change seen at i began
    const auto steady = [&](std::size_t n) {
      const double dt = std::max(1e-6, route[n].t_s - route[n - 1].t_s);
      return std::abs(wrap(route[n].psi_rad - route[n - 1].psi_rad)) / dt < kSteadyTurn_radps &&
             std::abs(velocity_W(route[n]).norm() - velocity_W(route[n - 1]).norm()) / dt <
                 kSteadyAccel_mps2;
    };
    while (i > 0 && !steady(i)) --i;
    return i;
  };
  if (w.from > 0) {
    const motion::ShipState& s0 = route[w.from];
    std::size_t j = w.from;
    while (j > 0 && !departure(route[j - 1], s0.psi_rad, velocity_W(s0).norm())) --j;
    if (j > 0) {
      // the first state off the window's course and speed, back to where she was steady
      j = steady_before(j - 1);
      departures.push_back({route[j], route[j].psi_rad, velocity_W(route[j]).norm()});
    }
  }
  // The duty to stand on lasts until the other ship is past and clear (or the CPA, if earlier).
  const std::size_t k_end = std::min(w.to + 1, clear_index(o, target, route, w.from));
  for (std::size_t k = w.from; k < k_end; ++k) {
    const motion::ShipState& s = route[k];
    const world::TargetPose tp = target.at(s.t_s);
    const double range = (tp.p_W - position(s)).norm();
    const double dev = wrap(s.psi_rad - e.reference_course_rad);
    const double speed = velocity_W(s).norm();
    const bool changed = departure(s, e.reference_course_rad, e.reference_speed_mps) &&
                         (!resumed || departure(s, resumed->psi_rad, velocity_W(*resumed).norm()));
    const TargetEvaluation* other = giving_way_at(all, obligations_from_s, self, s.t_s);
    if (changed && !in_departure && k > w.from) {
      const motion::ShipState& before = route[k - 1];
      departures.push_back(resumed ? Kept{before, resumed->psi_rad, velocity_W(*resumed).norm()}
                                   : Kept{before, e.reference_course_rad, e.reference_speed_mps});
    }
    in_departure = changed;
    if (other) {
      if (changed && excused.empty())
        excused = "course or speed changed while keeping out of the way of '" + other->target + "'";
      resumed = s;
      departing = false;
      continue;
    }
    // After an excused manoeuvre the course and speed kept are those at its end: the own ship is
    // judged free to act from where she would be had she kept them.
    world::Encounter kept = e;
    if (resumed) {
      kept.reference_course_rad = resumed->psi_rad;
      kept.reference_speed_mps = velocity_W(*resumed).norm();
      kept.reference_x_W_m = resumed->x_W_m;
      kept.reference_y_W_m = resumed->y_W_m;
      kept.reference_time_s = resumed->t_s;
    }
    if (changed && !departing) departure_free = free_to_act(o, kept, tp, s.t_s);
    departing = changed;
    if (!changed) continue;
    if (!departure_free) {
      early_dev = std::max(early_dev, std::abs(wrap(s.psi_rad - kept.reference_course_rad)));
      if (kept.reference_speed_mps > 0.0)
        early_change = std::max(early_change, std::abs(1.0 - speed / kept.reference_speed_mps));
      if (!early_done) {
        out->reasons.push_back(
            {"early_action",
             "course changed " + num(units::to_deg(dev), 1) + "°, speed " +
                 num(100.0 * (speed / std::max(1e-9, e.reference_speed_mps) - 1.0)) + " %, " +
                 at_time(s.t_s, range) +
                 ", before the own ship was free to act (rule 17(a)(ii): within " +
                 num(o.stand_on_action_range_m / units::kNauticalMile_m, 2) +
                 " nm with the other ship evidently not keeping clear)"});
        early_done = true;
      }
      continue;
    }
    departed_free = true;
    const double kept_dev = wrap(s.psi_rad - kept.reference_course_rad);
    free_dev = std::max(free_dev, std::abs(kept_dev));
    if (kept.reference_speed_mps > 0.0)
      free_change = std::max(free_change, std::abs(1.0 - speed / kept.reference_speed_mps));
    // Rule 17(c) forbids a turn to port "for a vessel on her own port side": not once the other
    // ship has crossed ahead to the starboard side. The side is taken from the reference course
    // (a port turn swings the bow past a ship on the port bow: the heading would hide the turn).
    const bool on_port_side =
        relative_bearing(position(s), kept.reference_course_rad, tp.p_W) < 0.0;
    if (!port_done && e.situation == Situation::crossing_stand_on && on_port_side &&
        -kept_dev > o.port_turn_tolerance_rad) {
      out->reasons.push_back({"turned_to_port", num(units::to_deg(-kept_dev), 1) +
                                                    "° to port for a target on the port side " +
                                                    at_time(s.t_s, range) + " (rule 17(c))"});
      port_done = true;
    }
  }
  if (!excused.empty()) out->notes.push_back(excused);
  // Past and clear ends the duty to stand on, not the answer for a pass: a change of course or
  // speed after it and before the CPA (slowing with the other ship astern) is a departure too.
  if (k_end > w.from && k_end < route.size()) {
    const motion::ShipState& ref = route[k_end - 1];
    const std::size_t k_cpa = index_at(route, out->tcpa_s);
    for (std::size_t k = k_end; k < k_cpa; ++k) {
      if (!departure(route[k], ref.psi_rad, velocity_W(ref).norm())) continue;
      const std::size_t j = std::max(k_end - 1, steady_before(k));
      departures.push_back({route[j], ref.psi_rad, velocity_W(ref).norm()});
      break;
    }
  }
  const bool substantial = free_dev >= o.apparent_course_change_rad - kExact ||
                           free_change >= o.apparent_speed_change - kExact;
  if (departed_free && !substantial) {
    out->reasons.push_back({"action_not_apparent",
                            "free to act, the own ship altered " + num(units::to_deg(free_dev), 0) +
                                "° and changed speed " + num(100.0 * free_change) +
                                " %: not a substantial action (rules 8(b), 17(a)(ii))"});
  }
  // A departure, excused or not, answers for the pass it makes (rules 2(b): a departure only as
  // necessary; 8(a); 8(c): action that does not result in another close-quarters situation): when
  // the pass is below the safe passing distance and would have been at it or beyond had the own
  // ship kept the course and speed she had when the departure began (the target as she sailed),
  // the own ship made it (the corpus's multi-ship reading).
  // The departure judged is the last one begun before the CPA: the one that decided the pass (an
  // earlier one that made a risk which a later one then changed is judged by that later one).
  const Kept* last = nullptr;
  for (const Kept& d : departures)
    if (d.at.t_s < out->tcpa_s) last = &d;
  // Not for the ship being overtaken: rule 13(a) leaves the pass to the overtaking ship
  // "notwithstanding anything contained in the Rules of Part B".
  if (out->dcpa_m < o.safe_passing_m && last && e.situation != Situation::overtaken) {
    const Kept& d = *last;
    const double would = kept_pass_m(target, d.at, d.course_rad, d.speed_mps, route.back().t_s);
    if (would >= o.safe_passing_m) {
      out->reasons.push_back(
          {"not_well_clear",
           "least distance " + num(out->dcpa_m / units::kNauticalMile_m, 2) + " nm, below " +
               num(o.safe_passing_m / units::kNauticalMile_m, 2) +
               " nm, made by the own ship's departure from her course and speed " +
               at_time(d.at.t_s, range_to(target, d.at)) + ": kept, the pass would have been " +
               num(would / units::kNauticalMile_m, 2) + " nm (rules 2(b), 8(a), 8(c))"});
    }
  }
  // An own ship that departed substantially before she was free to act did act (wrongly: the
  // early departure, and the pass it made, are the faults): 17(b)'s "no action" is not hers.
  const bool acted_early = early_dev >= o.apparent_course_change_rad - kExact ||
                           early_change >= o.apparent_speed_change - kExact;
  if (out->dcpa_m < o.close_quarters_m && !acted_early) {
    if (!substantial) {
      out->reasons.push_back(
          {"close_quarters",
           "least distance " + num(out->dcpa_m / units::kNauticalMile_m, 2) + " nm, below " +
               num(o.close_quarters_m / units::kNauticalMile_m, 2) +
               " nm: the other ship did not keep clear and the own ship did not act (rule 17(b))"});
    } else {
      out->notes.push_back("close quarters (" + num(out->dcpa_m / units::kNauticalMile_m, 2) +
                           " nm) after a substantial action under rule 17(a)(ii)/(b)");
    }
  }
}

/// The own ship's and the target's places in a channel at route index k (narrow_channel.hpp).
std::optional<ChannelPlace> own_place(const world::Scenario& sc, const ColregsOptions& o,
                                      const motion::ShipState& s) {
  return channel_place(sc.map, position(s), s.psi_rad, o.channel_along_rad);
}
std::optional<ChannelPlace> target_place(const world::Scenario& sc, const ColregsOptions& o,
                                         const world::TargetShip& t, double t_s) {
  const world::TargetPose p = t.at(t_s);
  return channel_place(sc.map, p.p_W, p.psi_rad, o.channel_along_rad);
}

/// The own ship crosses, joins or leaves a channel across it between route indices from and to:
/// inside it off its axis at some state, or from one side's outer band to the other's (a tenth of
/// the half-width from either limit: an oblique crossing inside the along tolerance), counting the
/// stretch along the channel that continues past `to`.
bool across_channel(const world::Scenario& sc, const ColregsOptions& o, const Track& route,
                    std::size_t from, std::size_t to) {
  bool port_edge = false, starboard_edge = false;
  for (std::size_t k = from; k < route.size(); ++k) {
    const auto q = own_place(sc, o, route[k]);
    if (k > to && (!q || !q->along)) break;  // the stretch along the channel that holds `to`
    if (!q) continue;
    if (!q->along) return true;
    port_edge = port_edge || q->offset_m <= -0.9 * q->half_width_m;
    starboard_edge = starboard_edge || q->offset_m >= 0.9 * q->half_width_m;
  }
  return port_edge && starboard_edge;
}

/// Both ships proceed along a channel at route index k.
bool along_together(const world::Scenario& sc, const ColregsOptions& o, const world::TargetShip& t,
                    const motion::ShipState& s) {
  const auto a = own_place(sc, o, s), b = target_place(sc, o, t, s.t_s);
  return a && a->along && b && b->along;
}

void erase_checks(TargetEvaluation* te, std::initializer_list<const char*> names) {
  te->reasons.erase(std::remove_if(te->reasons.begin(), te->reasons.end(),
                                   [&](const Check& c) {
                                     return std::any_of(
                                         names.begin(), names.end(),
                                         [&](const char* n) { return c.check == n; });
                                   }),
                    te->reasons.end());
}
bool has_check(const TargetEvaluation& te, const char* name) {
  return std::any_of(te.reasons.begin(), te.reasons.end(),
                     [&](const Check& c) { return c.check == name; });
}

/// Rule 9 in a narrow channel (issue #29 item 3; the narrow-channel corpus's readings), after the
/// rules 13-17 checks of every target (`o` is this target's options: the channel thresholds when
/// both ships proceed along a channel at the CPA):
/// - a meeting (head-on) along a channel: one that the ships' positions resolve at the channel's
///   safe distance asks for no action (no action_not_apparent, late_action, small_alterations,
///   and the heading's return to the channel's axis is no resumption); a lateral move to port that
///   still passes port to port is not rule 14's turn to port; where the pass is not safe, only a
///   move to starboard or a reduction of speed is an action; at the CPA on the centreline or to
///   port of it, or along the channel mostly on the port half, is port_side_of_channel (9(a));
/// - overtaking along a channel: a pass at the channel's safe distance asks for no alteration; one
///   below it, or one made on the port half while a meeting ship passes closer than it, is
///   overtook_without_room (9(e), 13);
/// - a ship that can navigate only in the channel (TargetShip::only_in_channel), not the own ship:
///   crossing, joining or leaving across her (not along the channel at some time before the CPA)
///   and passing closer than safe_passing_m or crossing ahead of her within bow_crossing_range, or
///   along the channel closer than the channel's safe distance, is impeded_channel_ship (9(b),
///   9(d), 8(f)); the duty not to impede makes an early departure of a stand-on own ship no fault
///   (8(f)(i): "take early action"; the 17(a)(ii) and 17(c) checks with it), 17(b) stays.
/// - a head-on meeting begun along a channel whose first action is a turn to port across the other
///   ship: the turn, not its lateness, is the fault (no late_action).
void judge_rule9(const world::Scenario& sc, const ColregsOptions& o,
                 const ColregsOptions& channel_o, std::size_t i, const Track& route, Window w,
                 const std::vector<TargetEvaluation>& all, TargetEvaluation* te) {
  const world::TargetShip& target = sc.targets[i];
  const std::size_t k_cpa = std::min(w.to, route.size() - 1);
  const motion::ShipState& at_cpa = route[k_cpa];
  const bool along_cpa = along_together(sc, o, target, at_cpa);
  const Situation sit = te->encounter.situation;
  if (sit == Situation::head_on) {
    if (along_together(sc, o, target, route[w.from]) && has_check(*te, "turned_to_port"))
      erase_checks(te, {"late_action"});
    if (along_cpa) {
      const bool resolved = te->dcpa_m >= o.safe_passing_m;
      const bool port_to_port =
          relative_bearing(position(at_cpa), at_cpa.psi_rad, target.at(at_cpa.t_s).p_W) < 0.0;
      if (resolved)
        erase_checks(te, {"action_not_apparent", "late_action", "small_alterations",
                          "resumed_before_clear"});
      if (port_to_port) erase_checks(te, {"turned_to_port"});
      if (!resolved && !has_check(*te, "action_not_apparent")) {
        double starboard = 0.0, slowed = 0.0;
        const double v0 = te->encounter.reference_speed_mps;
        for (std::size_t k = w.from; k <= k_cpa; ++k) {
          starboard =
              std::max(starboard, wrap(route[k].psi_rad - te->encounter.reference_course_rad));
          if (v0 > 0.0) slowed = std::max(slowed, 1.0 - velocity_W(route[k]).norm() / v0);
        }
        if (starboard < o.apparent_course_change_rad - kExact &&
            slowed < o.apparent_speed_change - kExact)
          te->reasons.push_back({"action_not_apparent",
                                 "no move to starboard of 30° nor a speed change of 50 % before "
                                 "the CPA in the channel (a move to port is no action for a "
                                 "meeting ship, rules 9(a), 14(a))"});
      }
      const auto p = own_place(sc, o, at_cpa);
      int along = 0, starboard_half = 0;
      for (std::size_t k = w.from; k <= k_cpa; ++k) {
        const auto q = own_place(sc, o, route[k]);
        if (!q || !q->along) continue;
        ++along;
        starboard_half += q->offset_m > 0.0;
      }
      if (p && (p->offset_m <= 0.0 || 2 * starboard_half < along)) {
        te->reasons.push_back(
            {"port_side_of_channel",
             "at the CPA " + num(p->offset_m / units::kNauticalMile_m, 2) +
                 " nm off the centreline (+ starboard), along the channel on its starboard half " +
                 num(100.0 * starboard_half / std::max(1, along)) +
                 " % of the time: not near the starboard outer limit (rule 9(a))"});
      }
    }
  }
  if (sit == Situation::overtaking && along_cpa) {
    // Passing at the channel's safe distance along it, the overtaking ship needs no alteration.
    if (te->dcpa_m >= channel_o.safe_passing_m)
      erase_checks(te, {"action_not_apparent", "late_action", "small_alterations"});
    bool squeezed = te->dcpa_m < channel_o.safe_passing_m;
    for (std::size_t j = 0; j < all.size() && !squeezed; ++j) {
      const TargetEvaluation& m = all[j];
      if (j == i || m.encounter.situation != Situation::head_on) continue;
      const motion::ShipState& s = route[index_at(route, m.tcpa_s)];
      const auto q = own_place(sc, o, s);
      squeezed = q && q->offset_m <= 0.0 && m.dcpa_m < channel_o.safe_passing_m &&
                 along_together(sc, o, sc.targets[j], s);
    }
    if (squeezed)
      te->reasons.push_back({"overtook_without_room",
                             "overtook along the channel without room: the pass " +
                                 num(te->dcpa_m / units::kNauticalMile_m, 2) +
                                 " nm, or on the port half into a meeting ship's water (rules "
                                 "9(e), 13)"});
  }
  if (!target.only_in_channel || sc.own.only_in_channel || !target_place(sc, o, target, at_cpa.t_s))
    return;
  if (world::role_of(sit) == world::OwnRole::stand_on) {
    erase_checks(te, {"early_action", "turned_to_port", "action_not_apparent"});
    // Bound not to impede, she cannot leave the pass to the other ship: at close quarters she has
    // not acted (17(b)) whatever she did before.
    if (te->dcpa_m < o.close_quarters_m && !has_check(*te, "close_quarters"))
      te->reasons.push_back(
          {"close_quarters", "least distance " + num(te->dcpa_m / units::kNauticalMile_m, 2) +
                                 " nm, below " +
                                 num(o.close_quarters_m / units::kNauticalMile_m, 2) +
                                 " nm, with a ship the own ship was not to impede (rules 8(f), "
                                 "17(b))"});
  }
  const bool across = across_channel(sc, o, route, w.from, k_cpa) ||
                      !own_place(sc, o, route[w.from]) || !own_place(sc, o, at_cpa);
  bool ahead = false;
  double side_before = 0.0;
  for (std::size_t k = w.from; k <= k_cpa; ++k) {
    const world::TargetPose tp = target.at(route[k].t_s);
    const Eigen::Vector2d d = position(route[k]) - tp.p_W;
    const Eigen::Vector2d td(std::cos(tp.psi_rad), std::sin(tp.psi_rad));
    const double side = d.x() * td.y() - d.y() * td.x();
    if (k > w.from && (side > 0.0) != (side_before > 0.0) && d.dot(td) > 0.0 &&
        d.norm() < o.bow_crossing_range_m)
      ahead = true;
    side_before = side;
  }
  const bool impeded =
      across ? (te->dcpa_m < o.safe_passing_m || ahead) : te->dcpa_m < channel_o.safe_passing_m;
  if (impeded)
    te->reasons.push_back(
        {"impeded_channel_ship",
         std::string(across ? "crossing, joining or leaving the channel" : "along the channel") +
             ", passed " + num(te->dcpa_m / units::kNauticalMile_m, 2) + " nm" +
             (ahead ? " and crossed ahead of her" : "") +
             " of a ship that can navigate only inside it (rules 9(b), 9(d), 8(f))"});
}

}  // namespace

const char* to_string(Verdict v) {
  return v == Verdict::compliant ? "compliant" : v == Verdict::violation ? "violation" : "n/a";
}

Evaluation evaluate(const world::Scenario& sc, const ColregsOptions& o, const Track& route) {
  Evaluation ev;
  if (route.empty()) return ev;
  std::vector<Window> windows(sc.targets.size());
  for (std::size_t i = 0; i < sc.targets.size(); ++i) {
    const world::TargetShip& target = sc.targets[i];
    TargetEvaluation te;
    te.target = target.id;
    te.encounter = classify_target(sc, o, i, route);
    if (held_encounter(sc, i))
      te.notes.push_back("the encounter as an earlier plan classified it at t = " +
                         num(te.encounter.t_activation_s) + " s (held until past and clear)");
    const std::size_t k_a =
        te.encounter.in_range ? index_at(route, te.encounter.t_activation_s) : 0;
    const std::size_t k_cpa = cpa_index(target, route, k_a);
    te.dcpa_m = range_to(target, route[k_cpa]);
    te.tcpa_s = route[k_cpa].t_s;
    const double overall = range_to(target, route[cpa_index(target, route, 0)]);
    if (!ev.least_dcpa_m || overall < *ev.least_dcpa_m) ev.least_dcpa_m = overall;
    if (k_cpa + 1 == route.size() && route.size() >= 2 &&
        range_to(target, route[k_cpa - 1]) > te.dcpa_m) {
      te.notes.push_back("the route ends before the CPA: the least distance is at its end");
    }
    if (!te.encounter.in_range) te.notes.push_back("never within the activation range");
    if (te.encounter.before_activation) {
      te.notes.push_back(
          "classified at t = " + num(te.encounter.t_activation_s) +
          " s, before the activation range: the own ship had removed the risk by then");
    }
    te.rules = rules_of(te.encounter.situation);
    windows[i] = {k_a, k_cpa};
    ev.targets.push_back(std::move(te));
  }
  std::vector<double> obligations_from(sc.targets.size());
  for (std::size_t i = 0; i < sc.targets.size(); ++i)
    obligations_from[i] = risk_seen_from(o, sc.targets[i], route);
  // Judged from the first state within the observation range at which the target was a risk, when
  // that came before the classification: an early action is measured from the course it left
  // (the classification says what the rules are, the course then what was done about them).
  std::vector<world::Encounter> judged(ev.targets.size());
  for (std::size_t i = 0; i < ev.targets.size(); ++i) {
    TargetEvaluation& te = ev.targets[i];
    judged[i] = te.encounter;
    if (te.encounter.situation == Situation::none ||
        !(obligations_from[i] < te.encounter.t_activation_s))
      continue;
    const std::size_t k = index_at(route, obligations_from[i]);
    judged[i].reference_course_rad = route[k].psi_rad;
    judged[i].reference_speed_mps = velocity_W(route[k]).norm();
    judged[i].reference_x_W_m = route[k].x_W_m;
    judged[i].reference_y_W_m = route[k].y_W_m;
    judged[i].reference_time_s = route[k].t_s;
    windows[i].from = std::min(windows[i].from, k);
    te.notes.push_back("judged from t = " + num(route[k].t_s) +
                       " s, when it was first a risk within " +
                       num(o.observation_range_m / units::kNauticalMile_m, 1) + " nm");
  }
  // Rule 9: between ships both proceeding along a channel at the CPA, the channel's distances.
  ColregsOptions channel_o = o;
  channel_o.safe_passing_m = o.channel_safe_passing_m;
  channel_o.close_quarters_m = std::min(o.close_quarters_m, o.channel_close_quarters_m);
  std::vector<const ColregsOptions*> opts(ev.targets.size(), &o);
  if (!sc.map.routeing.empty()) {
    for (std::size_t i = 0; i < ev.targets.size(); ++i) {
      // Both along a channel at the CPA, and the own ship never across one in the encounter
      // (inside it off its axis: crossing, joining or leaving from the side keep the open-sea
      // distances; entering at its end along the axis is proceeding along it).
      const std::size_t to = std::min(windows[i].to, route.size() - 1);
      if (along_together(sc, o, sc.targets[i], route[to]) &&
          !across_channel(sc, o, route, windows[i].from, to))
        opts[i] = &channel_o;
    }
  }
  // The passing distance each give-way, overtaking or rule 19 encounter owes, from its first state.
  for (std::size_t i = 0; i < ev.targets.size(); ++i) {
    const world::OwnRole role = world::role_of(ev.targets[i].encounter.situation);
    if (role == world::OwnRole::give_way || role == world::OwnRole::avoid)
      ev.targets[i].safe_distance_m =
          safe_distance_m(*opts[i], sc.targets[i], route[windows[i].from]);
  }
  // Give-way checks first: the stand-on checks ask whether the own ship was giving way to another.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < ev.targets.size(); ++i) {
      TargetEvaluation& te = ev.targets[i];
      const world::OwnRole role = world::role_of(te.encounter.situation);
      if (role == world::OwnRole::give_way && pass == 0)
        check_give_way(*opts[i], sc.targets[i], judged[i], route, windows[i], &te);
      if (role == world::OwnRole::avoid && pass == 0)
        check_restricted_visibility(*opts[i], sc.targets[i], judged[i], route, windows[i], &te);
      if (role == world::OwnRole::stand_on && pass == 1) {
        check_stand_on(*opts[i], sc.targets[i], judged[i], route, windows[i], ev.targets,
                       obligations_from, i, &te);
      }
    }
  }
  if (!sc.map.routeing.empty()) {
    for (std::size_t i = 0; i < ev.targets.size(); ++i)
      if (ev.targets[i].encounter.situation != Situation::none)
        judge_rule9(sc, *opts[i], channel_o, i, route, windows[i], ev.targets, &ev.targets[i]);
  }
  if (!sc.map.routeing.empty()) {
    // Rule 10(a): while the own ship keeps out of a ship's way, from the encounter's first judged
    // state until after_clear_s past the moment that ship is past and clear of her course.
    const TrafficSeparationLimits limits;
    for (std::size_t i = 0; i < ev.targets.size(); ++i) {
      const world::OwnRole role = world::role_of(ev.targets[i].encounter.situation);
      if (role != world::OwnRole::give_way && role != world::OwnRole::avoid) continue;
      ExcusedInterval x;
      x.target = ev.targets[i].target;
      x.from_s = route[windows[i].from].t_s;
      x.to_s = std::numeric_limits<double>::infinity();
      // Past and clear for the way back (clear_of_course, as check_give_way's resumption): not
      // on the alteration alone, whose own heading opens the range while the other ship may
      // still be ahead (an overtaking ship turned 35° away).
      for (std::size_t k = windows[i].from; k < route.size(); ++k) {
        if (clear_of_course(o, route[k], sc.targets[i].at(route[k].t_s),
                            judged[i].reference_course_rad, ev.targets[i].safe_distance_m)) {
          x.to_s = route[k].t_s + limits.after_clear_s;
          break;
        }
      }
      ev.rule_10a.push_back(x);
    }
    ev.traffic_separation = judge_traffic_separation(sc.map, route, ev.rule_10a, limits);
  }
  int compliant = 0;
  for (TargetEvaluation& te : ev.targets) {
    if (te.encounter.situation == Situation::none) continue;
    te.verdict = te.reasons.empty() ? Verdict::compliant : Verdict::violation;
    (te.verdict == Verdict::compliant ? compliant : ev.violations) += 1;
  }
  if (compliant + ev.violations > 0)
    ev.compliance = static_cast<double>(compliant) / (compliant + ev.violations);
  return ev;
}

}  // namespace dqsd::colregs
