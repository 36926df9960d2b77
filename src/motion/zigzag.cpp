#include "dqsd/motion/zigzag.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/motion/propagate.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {

ZigZag simulate_zigzag(const SwayYawModel& model, double rudder_rad, double switch_heading_rad,
                       double step_s, double max_time_s) {
  ShipState start;
  start.u_mps = model.speed_mps();
  return simulate_zigzag([&model](const ShipState& s, double order,
                                  double dt) { return rk4_step(model, s, order, dt); },
                         start, rudder_rad, switch_heading_rad, step_s, max_time_s);
}

ZigZag simulate_zigzag(const StepFunction& step, const ShipState& start, double rudder_rad,
                       double switch_heading_rad, double step_s, double max_time_s) {
  ZigZag z;
  ShipState s = start;
  const double d = std::abs(rudder_rad), psi_s = std::abs(switch_heading_rad);
  double order = d;  // first execute: to starboard
  int reversals = 0;
  double extreme = 0.0;  // the heading extreme after the latest reversal
  while (s.t_s < max_time_s) {
    z.track.push_back(s);
    z.orders_rad.push_back(order);
    const ShipState next = step(s, order, step_s);
    const double psi0 = s.psi_rad, psi1 = next.psi_rad;
    if (reversals == 0 && psi1 >= psi_s) {
      z.initial_turning_time_s = s.t_s + (psi_s - psi0) / (psi1 - psi0) * step_s;
      order = -d;
      reversals = 1;
      extreme = psi1;
    } else if (reversals == 1) {
      extreme = std::max(extreme, psi1);
      if (psi1 <= -psi_s) {
        z.overshoot1_rad = extreme - psi_s;
        order = d;
        reversals = 2;
        extreme = psi1;
      }
    } else if (reversals == 2) {
      extreme = std::min(extreme, psi1);
      if (psi1 >= psi_s) {  // the second overshoot is over once the ship swings back
        z.overshoot2_rad = -psi_s - extreme;
        z.completed = true;
        s = next;
        z.track.push_back(s);
        z.orders_rad.push_back(order);
        break;
      }
    }
    s = next;
  }
  return z;
}

TurningCircle simulate_turn(const StepFunction& step, const ShipState& start, double delta0_rad,
                            double step_s, double max_time_s) {
  TurningCircle out;
  ShipState s = start;
  const double side = delta0_rad >= 0.0 ? 1.0 : -1.0;
  while (s.t_s < max_time_s) {
    const ShipState next = step(s, delta0_rad, step_s);
    const double a = side * s.psi_rad, b = side * next.psi_rad;
    const auto at = [&](double target, double p, double q) {
      return p + (target - a) / (b - a) * (q - p);
    };
    if (!out.reached_90 && b >= 0.5 * units::kPi) {
      out.advance_m = at(0.5 * units::kPi, s.x_W_m, next.x_W_m);
      out.transfer_m = side * at(0.5 * units::kPi, s.y_W_m, next.y_W_m);
      out.time_to_90_s = at(0.5 * units::kPi, s.t_s, next.t_s);
      out.reached_90 = true;
    }
    if (b >= units::kPi) {
      out.tactical_diameter_m = side * at(units::kPi, s.y_W_m, next.y_W_m);
      out.time_to_180_s = at(units::kPi, s.t_s, next.t_s);
      out.completed = true;
      out.steady_yaw_rate_radps = next.r_radps;
      return out;
    }
    s = next;
  }
  return out;
}

}  // namespace dqsd::motion
