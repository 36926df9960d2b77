#pragma once
// The zig-zag manoeuvre (IMO MSC.137(76)): rudder δ to starboard, reversed each time the heading
// change reaches ±ψ_s (δ/ψ_s = 10°/10° or 20°/20°).
#include <vector>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/motion/sway_yaw_model.hpp"

namespace dqsd::motion {

struct ZigZag {
  double overshoot1_rad = 0.0;         ///< heading beyond +ψ_s after the first rudder reversal
  double overshoot2_rad = 0.0;         ///< heading beyond -ψ_s after the second reversal
  double initial_turning_time_s = 0.0; ///< from the first order to a heading change of ψ_s
  bool completed = false;              ///< false if the second overshoot was not reached in time
  std::vector<ShipState> track;        ///< the states every step (for CSV output)
  std::vector<double> orders_rad;      ///< the rudder order at each state
};

ZigZag simulate_zigzag(const SwayYawModel& model, double rudder_rad, double switch_heading_rad,
                       double step_s = 0.25, double max_time_s = 3600.0);

}  // namespace dqsd::motion
