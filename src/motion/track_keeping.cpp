#include "dqsd/motion/track_keeping.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/motion/heading_autopilot.hpp"

namespace dqsd::motion {

TrackKeepingResult keep_track(const StepFunction& step, const ShipState& start,
                              const std::vector<Eigen::Vector2d>& wp,
                              const TrackKeepingOptions& o) {
  TrackKeepingResult out;
  if (wp.size() < 2) return out;
  const double L = o.ship_length_m > 0.0 ? o.ship_length_m : 100.0;
  const double delta = o.lookahead_m > 0.0 ? o.lookahead_m : 2.0 * L;
  HeadingAutopilot pilot = HeadingAutopilot::for_ship(L, start.u_mps, o.max_rudder_rad);
  pilot.kp = o.kp;
  if (o.kd_s > 0.0) pilot.kd_s = o.kd_s;
  ShipState s = start;
  std::size_t leg = 0;
  double sum_e2 = 0.0, sum_rudder = 0.0;
  int n = 0, side = 0;
  // Turn first, then keep the track, as plan/closed_loop does: on a new leg whose course is more
  // than kTurnPhase_rad off the heading, the order is the leg's course until the heading is
  // within it; the leg's line then starts where the turn ended.
  constexpr double kTurnPhase_rad = 5.0 * units::kDegree_rad;
  std::size_t started_leg = wp.size();  // the leg whose turn phase was decided
  bool turning = false;
  Eigen::Vector2d a = wp[0];
  while (s.t_s < o.max_time_s) {
    const Eigen::Vector2d& b = wp[leg + 1];
    const Eigen::Vector2d p(s.x_W_m, s.y_W_m);
    if (started_leg != leg) {
      started_leg = leg;
      a = wp[leg];
      const Eigen::Vector2d d0 = b - a;
      turning = std::abs(std::remainder(std::atan2(d0.y(), d0.x()) - s.psi_rad, 2.0 * units::kPi)) >
                kTurnPhase_rad;
    }
    if (turning) {
      const Eigen::Vector2d d0 = b - a;
      if (std::abs(std::remainder(std::atan2(d0.y(), d0.x()) - s.psi_rad, 2.0 * units::kPi)) <=
          kTurnPhase_rad) {
        turning = false;
        if ((b - p).norm() > L) a = p;
      }
    }
    // The leg as planned (its switching point and the reported cross-track error) and the line
    // steered (from where the turn ended).
    const Eigen::Vector2d& a0 = wp[leg];
    const double len = (b - a0).norm();
    const Eigen::Vector2d t = (b - a0) / len;
    const double along = (p - a0).dot(t);
    const double e =
        t.x() * (p - a0).y() - t.y() * (p - a0).x();  // + to the right (east of a northward leg)
    const Eigen::Vector2d ts = (b - a).normalized();
    const double e_steer = ts.x() * (p - a).y() - ts.y() * (p - a).x();
    const bool last = leg + 2 >= wp.size();
    // Switch to the next leg within the circle of acceptance (two ship lengths) of the waypoint;
    // the last leg ends at its waypoint's normal.
    if (along >= len - (last ? 0.0 : std::min(2.0 * L, 0.5 * len))) {
      if (!last) {
        ++leg;
        continue;
      }
      out.completed = true;
      break;
    }
    out.max_cross_track_m = std::max(out.max_cross_track_m, std::abs(e));
    sum_e2 += e * e;
    ++n;
    const double leg_course = std::atan2(ts.y(), ts.x());
    const double course =
        turning ? leg_course : leg_course + std::atan(-e_steer / delta);  // LOS (Fossen 2011)
    // Feed-forward of the path's turn rate: the next leg's course change over this leg's time.
    double r_path = 0.0;
    if (!last) {
      const Eigen::Vector2d dn = wp[leg + 2] - wp[leg + 1];
      r_path =
          std::remainder(std::atan2(dn.y(), dn.x()) - leg_course, 2.0 * units::kPi) * s.u_mps / len;
    }
    const double order = pilot.order(s, course, r_path);
    sum_rudder += std::abs(s.delta_rad);
    const int sd = order > units::kDegree_rad ? 1 : order < -units::kDegree_rad ? -1 : 0;
    if (sd != 0) {
      if (side != 0 && sd != side) ++out.rudder_reversals;
      side = sd;
    }
    out.track.push_back(s);
    out.orders.push_back(order);
    s = step(s, order, o.step_s);
  }
  out.duration_s = s.t_s - start.t_s;
  out.rms_cross_track_m = n > 0 ? std::sqrt(sum_e2 / n) : 0.0;
  out.mean_abs_rudder_rad = n > 0 ? sum_rudder / n : 0.0;
  return out;
}

}  // namespace dqsd::motion
