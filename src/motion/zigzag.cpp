#include "dqsd/motion/zigzag.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/motion/propagate.hpp"

namespace dqsd::motion {

ZigZag simulate_zigzag(const SwayYawModel& model, double rudder_rad, double switch_heading_rad,
                       double step_s, double max_time_s) {
  ZigZag z;
  ShipState s;
  s.u_mps = model.speed_mps();
  const double d = std::abs(rudder_rad), psi_s = std::abs(switch_heading_rad);
  double order = d;        // first execute: to starboard
  int reversals = 0;
  double extreme = 0.0;    // the heading extreme after the latest reversal
  while (s.t_s < max_time_s) {
    z.track.push_back(s);
    z.orders_rad.push_back(order);
    const ShipState next = rk4_step(model, s, order, step_s);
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

}  // namespace dqsd::motion
