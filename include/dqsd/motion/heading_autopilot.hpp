#pragma once
// The heading autopilot: a PD controller from the heading error and the yaw rate to the rudder
// order (Fossen 2011, §12.1, "PID heading autopilot", here without the integral term: the models
// have no steady yaw moment to trim out). One controller for track-keeping (motion/track_keeping)
// and for the planner's course orders (plan/closed_loop), so that what the planner assumes an
// autopilot does is what the tracking check measures.
#include <algorithm>
#include <cmath>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {

struct HeadingAutopilot {
  double kp = 2.0;    ///< rad of rudder per rad of heading error
  double kd_s = 0.0;  ///< yaw-rate gain, s
  double max_rudder_rad = 35.0 * units::kDegree_rad;

  /// Gains for a ship of length L at speed V: kd = 1.6 L / V, about the yaw time constant of
  /// merchant hulls (T' ≈ 1.5-2, Clarke 1983), which damps the PD loop near critically.
  static HeadingAutopilot for_ship(double length_m, double speed_mps, double max_rudder_rad) {
    HeadingAutopilot a;
    a.kd_s = 1.6 * length_m / std::max(0.5, speed_mps);
    a.max_rudder_rad = max_rudder_rad;
    return a;
  }

  /// The rudder order for a course order; r_ff_radps is a feed-forward of the wanted turn rate.
  double order(const ShipState& s, double course_order_rad, double r_ff_radps = 0.0) const {
    const double err = std::remainder(course_order_rad - s.psi_rad, 2.0 * units::kPi);
    return std::clamp(kp * err - kd_s * (s.r_radps - r_ff_radps), -max_rudder_rad, max_rudder_rad);
  }
};

}  // namespace dqsd::motion
