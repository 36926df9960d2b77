#include "dqsd/colregs/encounters.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/colregs/restricted_visibility.hpp"

namespace dqsd::colregs {

Cpa closest_approach(const Eigen::Vector2d& p_own, const Eigen::Vector2d& v_own,
                     const Eigen::Vector2d& p_target, const Eigen::Vector2d& v_target) {
  const Eigen::Vector2d r = p_target - p_own, w = v_target - v_own;
  const double ww = w.squaredNorm();
  Cpa c;
  c.tcpa_s = ww > 1e-12 ? -r.dot(w) / ww : 0.0;
  c.dcpa_m = (r + c.tcpa_s * w).norm();
  return c;
}

Eigen::Vector2d velocity_W(const motion::ShipState& s) {
  const double c = std::cos(s.psi_rad), n = std::sin(s.psi_rad);
  return {c * s.u_mps - n * s.v_mps, n * s.u_mps + c * s.v_mps};
}

Eigen::Vector2d velocity_W(const world::TargetPose& p) {
  return p.speed_mps * Eigen::Vector2d(std::cos(p.psi_rad), std::sin(p.psi_rad));
}

double wrap(double a) {
  a = std::remainder(a, 2.0 * units::kPi);
  return a <= -units::kPi ? a + 2.0 * units::kPi : a;
}

double relative_bearing(const Eigen::Vector2d& from, double heading_rad,
                        const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return wrap(std::atan2(d.y(), d.x()) - heading_rad);  // x north, y east: atan2(east, north)
}

world::Situation situation_at(const ColregsOptions& o, const motion::ShipState& own,
                              const world::TargetPose& target, Cpa* cpa_out) {
  using world::Situation;
  const Eigen::Vector2d p(own.x_W_m, own.y_W_m), v = velocity_W(own);
  const Cpa cpa = closest_approach(p, v, target.p_W, velocity_W(target));
  if (cpa_out) *cpa_out = cpa;
  if (cpa.tcpa_s < 0.0 || cpa.tcpa_s > o.risk_tcpa_s || cpa.dcpa_m > o.risk_dcpa_m)
    return Situation::none;
  const double beta = relative_bearing(p, own.psi_rad, target.p_W);  // target from the own bow
  const double alpha =
      relative_bearing(target.p_W, target.psi_rad, p);  // own ship from the target's bow
  const double own_speed = v.norm();
  // Rule 13(b): coming up from more than 22.5° abaft the other's beam.
  if (std::abs(alpha) > o.overtaking_sector_rad && own_speed > target.speed_mps)
    return Situation::overtaking;
  if (std::abs(beta) > o.overtaking_sector_rad && target.speed_mps > own_speed)
    return Situation::overtaken;
  // Rule 14(a, b): ahead or nearly ahead, on reciprocal or nearly reciprocal courses.
  if (std::abs(beta) < o.head_on_sector_rad &&
      std::abs(wrap(target.psi_rad - own.psi_rad - units::kPi)) < o.head_on_sector_rad) {
    return Situation::head_on;
  }
  // Rule 15: the vessel which has the other on her own starboard side keeps out of the way.
  return beta >= 0.0 ? Situation::crossing_give_way : Situation::crossing_stand_on;
}

bool early_risk(const ColregsOptions& o, const world::TargetShip& target,
                const motion::ShipState& s) {
  const world::TargetPose tp = target.at(s.t_s);
  if ((tp.p_W - Eigen::Vector2d(s.x_W_m, s.y_W_m)).norm() > o.observation_range_m) return false;
  Cpa cpa;
  return situation_at(o, s, tp, &cpa) != world::Situation::none;
}

namespace {

/// The first index at which the own ship has left the course and speed of the route's first state
/// (beyond the port-turn tolerance or a tenth of the speed); the track's size if never.
std::size_t initial_course_end(const ColregsOptions& o, const Track& track) {
  const double psi0 = track.front().psi_rad, u0 = velocity_W(track.front()).norm();
  for (std::size_t j = 1; j < track.size(); ++j) {
    if (std::abs(std::remainder(track[j].psi_rad - psi0, 2.0 * units::kPi)) >
            o.port_turn_tolerance_rad ||
        std::abs(velocity_W(track[j]).norm() - u0) > 0.1 * u0)
      return j;
  }
  return track.size();
}

}  // namespace

std::optional<std::size_t> first_early_risk(const ColregsOptions& o,
                                            const world::TargetShip& target, const Track& track,
                                            std::size_t end) {
  end = std::min(end, track.size());
  std::optional<std::size_t> run;  // the first state of the present run of risk states
  const std::size_t initial_end = track.empty() ? 0 : initial_course_end(o, track);
  for (std::size_t i = 0; i < track.size(); ++i) {
    if (!early_risk(o, target, track[i])) {
      run.reset();
      if (i >= end) return std::nullopt;
      continue;
    }
    if (!run) {
      if (i >= end) return std::nullopt;
      run = i;
    }
    // A risk at the route's first state, or on the course and speed held from it, is the ship's
    // present course, the one the other ship has been watching: real, however short (the
    // labelled hard cases). A risk that appears while she turns must last.
    if (*run == 0 || *run < initial_end || track[i].t_s - track[*run].t_s >= kRiskLasting_s)
      return run;
  }
  return std::nullopt;  // a run still open at the end of the track is not lasting
}

world::Encounter classify(const ColregsOptions& o, const world::TargetShip& target,
                          std::size_t index, const Track& track) {
  world::Encounter e;
  e.target = index;
  const auto range_at = [&](const motion::ShipState& s) {
    return (target.at(s.t_s).p_W - Eigen::Vector2d(s.x_W_m, s.y_W_m)).norm();
  };
  const auto set = [&](const motion::ShipState& s) {
    const world::TargetPose tp = target.at(s.t_s);
    const Eigen::Vector2d p(s.x_W_m, s.y_W_m);
    Cpa cpa;
    e.situation = situation_at(o, s, tp, &cpa);
    e.t_activation_s = s.t_s;
    e.reference_course_rad = s.psi_rad;
    e.reference_speed_mps = velocity_W(s).norm();
    e.reference_x_W_m = s.x_W_m;
    e.reference_y_W_m = s.y_W_m;
    e.reference_time_s = s.t_s;
    e.predicted_dcpa_m = cpa.dcpa_m;
    e.predicted_tcpa_s = cpa.tcpa_s;
    e.relative_bearing_rad = relative_bearing(p, s.psi_rad, tp.p_W);
    e.aspect_rad = relative_bearing(tp.p_W, tp.psi_rad, p);
  };
  std::size_t k = 0;
  while (k < track.size() && range_at(track[k]) > o.activation_range_m) ++k;
  if (k == track.size()) {
    // Never within the activation range, but a lasting risk within the observation range on the
    // way: an own action that removed it early is judged like any other (the labelled hard
    // cases: a head-on ship met at 12 nm and passed at 5.7 nm after an early alteration).
    if (const auto j = first_early_risk(o, target, track, track.size())) {
      set(track[*j]);
      e.before_activation = true;
    }
    return e;
  }
  e.in_range = true;
  // A lasting risk seen earlier within the observation range: the encounter is what it was then
  // (rule 14(c): in doubt, a head-on situation is assumed to exist; an own alteration made before
  // the activation range must not turn a head-on encounter into a crossing, nor remove it).
  if (const auto j = first_early_risk(o, target, track, k)) {
    set(track[*j]);
    e.before_activation = true;
    return e;
  }
  set(track[k]);
  return e;
}

const world::Encounter* held_encounter(const world::Scenario& sc, std::size_t i) {
  if (i >= sc.targets.size()) return nullptr;
  for (const world::HeldEncounter& h : sc.held_encounters) {
    if (h.target_id == sc.targets[i].id) return &h.encounter;
  }
  return nullptr;
}

world::Encounter classify_target(const world::Scenario& sc, const ColregsOptions& o, std::size_t i,
                                 const Track& track) {
  if (const world::Encounter* h = held_encounter(sc, i)) {
    world::Encounter e = *h;
    e.target = i;
    return e;
  }
  world::Encounter e = classify(o, sc.targets[i], i, track);
  apply_restricted_visibility(sc, o, &e);
  return e;
}

std::vector<world::Encounter> classify_all(const world::Scenario& sc, const ColregsOptions& o,
                                           const Track& track) {
  std::vector<world::Encounter> out;
  for (std::size_t i = 0; i < sc.targets.size(); ++i)
    out.push_back(classify_target(sc, o, i, track));
  return out;
}

Track nominal_track(const std::vector<Eigen::Vector2d>& wp, double speed_mps, double t0_s,
                    double step_s) {
  Track out;
  if (wp.empty() || speed_mps <= 0.0 || step_s <= 0.0) return out;
  double t = t0_s, along = 0.0;  // along: distance sailed on the current leg
  for (std::size_t i = 0; i + 1 < wp.size(); ++i) {
    const Eigen::Vector2d d = wp[i + 1] - wp[i];
    const double len = d.norm();
    if (len <= 0.0) continue;
    const double psi = std::atan2(d.y(), d.x());
    for (; along < len; along += speed_mps * step_s, t += step_s) {
      motion::ShipState s;
      s.t_s = t;
      s.x_W_m = wp[i].x() + along / len * d.x();
      s.y_W_m = wp[i].y() + along / len * d.y();
      s.psi_rad = psi;
      s.u_mps = speed_mps;
      out.push_back(s);
    }
    along -= len;
  }
  motion::ShipState last;
  last.t_s = t;
  last.x_W_m = wp.back().x();
  last.y_W_m = wp.back().y();
  last.psi_rad = out.empty() ? 0.0 : out.back().psi_rad;
  last.u_mps = speed_mps;
  out.push_back(last);
  return out;
}

}  // namespace dqsd::colregs
