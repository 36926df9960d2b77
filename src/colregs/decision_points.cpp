#include "dqsd/colregs/decision_points.hpp"

#include <cmath>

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

}  // namespace dqsd::colregs
