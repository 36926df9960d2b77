#include "dqsd/sim/targets.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/colregs/decision_points.hpp"
#include "dqsd/colregs/encounters.hpp"

namespace dqsd::sim {
namespace {

Eigen::Vector2d direction(double course_rad) {
  return {std::cos(course_rad), std::sin(course_rad)};
}

double bearing(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

/// The own ship as a target pose for colregs' functions: its course and speed over ground.
world::TargetPose own_pose(const motion::ShipState& own) {
  const Eigen::Vector2d v = colregs::velocity_W(own);
  world::TargetPose p;
  p.p_W = Eigen::Vector2d(own.x_W_m, own.y_W_m);
  p.speed_mps = v.norm();
  p.psi_rad = p.speed_mps > 1e-9 ? std::atan2(v.y(), v.x()) : own.psi_rad;
  return p;
}

}  // namespace

const char* to_string(GiveWayPhase p) {
  switch (p) {
    case GiveWayPhase::watching:
      return "watching";
    case GiveWayPhase::altering:
      return "altering";
    case GiveWayPhase::returning:
      return "returning";
    case GiveWayPhase::done:
      return "done";
  }
  return "?";
}

motion::ShipState as_ship_state(const TargetState& s) {
  motion::ShipState o;
  o.t_s = s.t_s;
  o.x_W_m = s.p_W.x();
  o.y_W_m = s.p_W.y();
  o.psi_rad = s.course_rad;
  o.u_mps = s.speed_mps;
  return o;
}

TargetMover::TargetMover(world::TargetShip target, colregs::ColregsOptions colregs)
    : target_(std::move(target)), colregs_(colregs) {
  const world::TargetPose p0 = target_.at(0.0);
  state_.t_s = 0.0;
  state_.p_W = p0.p_W;
  state_.course_rad = p0.psi_rad;
  state_.speed_mps = p0.speed_mps;
  ordered_course_rad_ = state_.course_rad;
  ordered_speed_mps_ = state_.speed_mps;
  original_course_rad_ = state_.course_rad;
  track_.push_back({0.0, pose()});
}

world::TargetPose TargetMover::pose() const {
  world::TargetPose p;
  p.p_W = state_.p_W;
  p.psi_rad = state_.course_rad;
  p.speed_mps = state_.speed_mps;
  return p;
}

world::TargetShip TargetMover::as_observed() const {
  world::TargetShip t = target_;
  t.waypoints_W.clear();
  t.track.clear();
  t.course_rad = state_.course_rad;
  t.speed_mps = state_.speed_mps;
  t.start_W = state_.p_W - state_.speed_mps * state_.t_s * direction(state_.course_rad);
  return t;
}

void TargetMover::follow(const std::vector<Eigen::Vector2d>& points) {
  // Steer for the next point; switch at the wheel-over distance R tan(Δ/2) before it (R = V / r,
  // the turn at kTargetTurnRate_radps, Δ the course change there), or once its leg is run.
  while (next_point_ < points.size()) {
    const Eigen::Vector2d& a = points[next_point_ - 1];
    const Eigen::Vector2d& b = points[next_point_];
    const Eigen::Vector2d leg = b - a;
    const double len = leg.norm();
    const bool last = next_point_ + 1 == points.size();
    double wheel_over = 0.0;
    if (!last) {
      const double change = std::abs(
          std::remainder(bearing(b, points[next_point_ + 1]) - bearing(a, b), 2.0 * units::kPi));
      wheel_over = state_.speed_mps / kTargetTurnRate_radps * std::tan(0.5 * change);
    }
    const bool run = len <= 0.0 || (state_.p_W - a).dot(leg / len) >= len;
    if (!run && (state_.p_W - b).norm() > wheel_over) break;
    ++next_point_;
    if (target_.behaviour.kind == world::BehaviourKind::route)
      ordered_speed_mps_ = target_.behaviour.route[next_point_ - 1].speed_mps;
  }
  if (next_point_ < points.size()) {
    ordered_course_rad_ = bearing(state_.p_W, points[next_point_]);
  } else if (points.size() >= 2) {
    ordered_course_rad_ = bearing(points[points.size() - 2], points.back());
  }
}

void TargetMover::order(const motion::ShipState& own) {
  const world::TargetBehaviour& b = target_.behaviour;
  const double t = state_.t_s;
  switch (b.kind) {
    case world::BehaviourKind::keep:
    case world::BehaviourKind::ignore:
      if (target_.waypoints_W.size() >= 2) follow(target_.waypoints_W);
      break;
    case world::BehaviourKind::turn:
      if (t >= b.at_s) ordered_course_rad_ = b.course_rad;
      break;
    case world::BehaviourKind::slow:
      if (t >= b.at_s) ordered_speed_mps_ = b.speed_mps;
      break;
    case world::BehaviourKind::route: {
      std::vector<Eigen::Vector2d> points;
      for (const world::RoutePoint& p : b.route) points.push_back(p.p_W);
      follow(points);
      break;
    }
    case world::BehaviourKind::give_way: {
      // The rules from the target's side: it is "own", the own ship its "target".
      const motion::ShipState me = as_ship_state(state_);
      const world::TargetPose other = own_pose(own);
      if (phase_ == GiveWayPhase::watching) {
        if (target_.waypoints_W.size() >= 2) follow(target_.waypoints_W);
        const double range = (other.p_W - state_.p_W).norm();
        if (range <= colregs_.activation_range_m) {
          const world::Situation s = colregs::situation_at(colregs_, me, other);
          if (world::role_of(s) == world::OwnRole::give_way) {
            phase_ = GiveWayPhase::altering;
            give_way_situation_ = s;
            altered_at_s_ = t;
            original_course_rad_ = ordered_course_rad_;
          }
        }
      } else if (phase_ == GiveWayPhase::altering) {
        if (colregs::past_and_clear(colregs_, me, other)) {
          phase_ = GiveWayPhase::returning;
          returned_at_s_ = t;
        }
      } else if (phase_ == GiveWayPhase::returning &&
                 std::abs(std::remainder(state_.course_rad - original_course_rad_,
                                         2.0 * units::kPi)) < 1e-9) {
        phase_ = GiveWayPhase::done;
      }
      if (phase_ == GiveWayPhase::altering) {
        ordered_course_rad_ = original_course_rad_ + b.alteration_rad;
      } else if (phase_ != GiveWayPhase::watching) {
        ordered_course_rad_ = original_course_rad_;
      }
      break;
    }
  }
}

void TargetMover::step(const motion::ShipState& own, double dt_s) {
  order(own);
  // Course toward the order along the shorter arc, speed toward its order, each at its rate;
  // the position advanced at the step's mean course and speed.
  const double course_error =
      std::remainder(ordered_course_rad_ - state_.course_rad, 2.0 * units::kPi);
  const double max_turn = kTargetTurnRate_radps * dt_s;
  const double turn = std::clamp(course_error, -max_turn, max_turn);
  const double max_dv = kTargetSpeedRate_mps2 * dt_s;
  const double dv = std::clamp(ordered_speed_mps_ - state_.speed_mps, -max_dv, max_dv);
  state_.p_W += dt_s * (state_.speed_mps + 0.5 * dv) * direction(state_.course_rad + 0.5 * turn);
  state_.course_rad = std::remainder(state_.course_rad + turn, 2.0 * units::kPi);
  state_.speed_mps = std::max(0.0, state_.speed_mps + dv);
  state_.t_s += dt_s;
  track_.push_back({state_.t_s, pose()});
}

}  // namespace dqsd::sim
