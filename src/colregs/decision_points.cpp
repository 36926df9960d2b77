#include "dqsd/colregs/decision_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dqsd/colregs/encounters.hpp"

namespace dqsd::colregs {

bool past_and_clear(const ColregsOptions& o, const motion::ShipState& own,
                    const world::TargetPose& target) {
  const Eigen::Vector2d p(own.x_W_m, own.y_W_m);
  const Cpa cpa = closest_approach(p, velocity_W(own), target.p_W, velocity_W(target));
  const bool opening = cpa.tcpa_s < 0.0;
  if (!opening) return false;
  const bool abaft_beam = std::abs(relative_bearing(p, own.psi_rad, target.p_W)) > 0.5 * units::kPi;
  return abaft_beam || (target.p_W - p).norm() >= o.safe_passing_m;
}

bool clear_of_course(const ColregsOptions& o, const motion::ShipState& own,
                     const world::TargetPose& target, double course_rad, double safe_m) {
  if (!past_and_clear(o, own, target)) return false;
  const Eigen::Vector2d v_back =
      velocity_W(own).norm() * Eigen::Vector2d(std::cos(course_rad), std::sin(course_rad));
  const Cpa back = closest_approach(Eigen::Vector2d(own.x_W_m, own.y_W_m), v_back, target.p_W,
                                    velocity_W(target));
  return back.tcpa_s <= 0.0 || back.dcpa_m >= safe_m;
}

BowCrossing bow_crossing(const Eigen::Vector2d& r_own_from_target, const Eigen::Vector2d& w_rel,
                         double target_psi_rad) {
  const Eigen::Vector2d h(std::cos(target_psi_rad), std::sin(target_psi_rad));
  const Eigen::Vector2d n(-h.y(), h.x());  // the target's port side
  const double along0 = r_own_from_target.dot(h), across0 = r_own_from_target.dot(n);
  const double v_along = w_rel.dot(h), v_across = w_rel.dot(n);
  BowCrossing b;
  // Moving toward the line: the across-track offset shrinks to zero in the future.
  if (std::abs(v_across) < 1e-9 || across0 * v_across >= 0.0) return b;
  const double t_cross = -across0 / v_across;
  b.crosses = true;
  b.range_ahead_m = along0 + v_along * t_cross;
  return b;
}

bool free_to_act(const ColregsOptions& o, const world::Encounter& e,
                 const world::TargetPose& target, double t_s) {
  const Eigen::Vector2d v_kept =
      e.reference_speed_mps *
      Eigen::Vector2d(std::cos(e.reference_course_rad), std::sin(e.reference_course_rad));
  const Eigen::Vector2d p_kept =
      Eigen::Vector2d(e.reference_x_W_m, e.reference_y_W_m) + (t_s - e.reference_time_s) * v_kept;
  if ((target.p_W - p_kept).norm() > o.stand_on_action_range_m) return false;
  const Cpa c = closest_approach(p_kept, v_kept, target.p_W, velocity_W(target));
  return c.tcpa_s > 0.0 && c.dcpa_m < o.safe_passing_m;
}

bool may_resume(const ColregsOptions& o, const world::Encounter& e, const motion::ShipState& own,
                const world::TargetPose& target) {
  if (past_and_clear(o, own, target)) return true;
  if (e.situation != world::Situation::crossing_give_way) return false;
  const Eigen::Vector2d p(own.x_W_m, own.y_W_m);
  const bool crossed = relative_bearing(p, e.reference_course_rad, target.p_W) < 0.0;
  const BowCrossing b =
      bow_crossing(p - target.p_W, velocity_W(own) - velocity_W(target), target.psi_rad);
  return crossed && !(b.crosses && b.range_ahead_m > 0.0);
}

double best_attainable_pass_m(const ColregsOptions& o, const world::TargetShip& target,
                              const motion::ShipState& own) {
  constexpr double kHorizon_s = 1800.0, kStep_s = 5.0;
  const double v = velocity_W(own).norm();
  double best = 0.0;
  // The largest alterations first: they are the ones that usually reach the distance.
  for (double deg : {90.0, -90.0, 60.0, -60.0, 120.0, -120.0, 45.0, -45.0, 30.0, -30.0, 150.0,
                     -150.0, 180.0, -180.0, 0.0}) {
    const double to = own.psi_rad + units::deg(deg);
    Eigen::Vector2d p(own.x_W_m, own.y_W_m);
    double psi = own.psi_rad, least = std::numeric_limits<double>::infinity();
    for (double t = 0.0; t <= kHorizon_s; t += kStep_s) {
      least = std::min(least, (target.at(own.t_s + t).p_W - p).norm());
      if (t >= o.prompt_action_s) {
        const double left = to - psi;
        psi += std::clamp(left, -o.best_action_turn_rate_radps * kStep_s,
                          o.best_action_turn_rate_radps * kStep_s);
      }
      p += v * kStep_s * Eigen::Vector2d(std::cos(psi), std::sin(psi));
    }
    best = std::max(best, least);
    if (best >= o.safe_passing_m + o.attainable_margin_m) break;
  }
  return best;
}

double safe_distance_m(const ColregsOptions& o, const world::TargetShip& target,
                       const motion::ShipState& own) {
  const double best = best_attainable_pass_m(o, target, own);
  return std::min(o.safe_passing_m, std::max(o.close_quarters_m, best - o.attainable_margin_m));
}

bool port_turn_away(const ColregsOptions& o, const motion::ShipState& own, double course_rad,
                    double port_heading_rad, const world::TargetPose& target) {
  const Eigen::Vector2d p(own.x_W_m, own.y_W_m);
  if (relative_bearing(p, course_rad, target.p_W) >= 0.5 * units::kPi - o.abeam_sector_rad)
    return true;
  // Beyond 90° a turn to port is a turn round, not away (the way back crosses her track).
  if (std::abs(std::remainder(port_heading_rad - course_rad, 2.0 * units::kPi)) > 0.5 * units::kPi)
    return false;
  const double v = std::max(velocity_W(own).norm(), 1e-3);
  const Eigen::Vector2d v_own =
      v * Eigen::Vector2d(std::cos(port_heading_rad), std::sin(port_heading_rad));
  const BowCrossing b = bow_crossing(p - target.p_W, v_own - velocity_W(target), target.psi_rad);
  return !(b.crosses && b.range_ahead_m > 0.0);
}

}  // namespace dqsd::colregs
