#pragma once
// The zig-zag manoeuvre (IMO MSC.137(76)): rudder δ to starboard, reversed each time the heading
// change reaches ±ψ_s (δ/ψ_s = 10°/10° or 20°/20°).
#include <functional>
#include <vector>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/motion/turning.hpp"

namespace dqsd::motion {

struct ZigZag {
  double overshoot1_rad = 0.0;          ///< heading beyond +ψ_s after the first rudder reversal
  double overshoot2_rad = 0.0;          ///< heading beyond -ψ_s after the second reversal
  double initial_turning_time_s = 0.0;  ///< from the first order to a heading change of ψ_s
  bool completed = false;               ///< false if the second overshoot was not reached in time
  std::vector<ShipState> track;         ///< the states every step (for CSV output)
  std::vector<double> orders_rad;       ///< the rudder order at each state
};

ZigZag simulate_zigzag(const SwayYawModel& model, double rudder_rad, double switch_heading_rad,
                       double step_s = 0.25, double max_time_s = 3600.0);

/// One integration step of any ship model: (state, rudder order, dt) -> next state.
using StepFunction = std::function<ShipState(const ShipState&, double, double)>;

/// The same manoeuvre for any model (e.g. the MMG reference); start at `start` (straight ahead).
ZigZag simulate_zigzag(const StepFunction& step, const ShipState& start, double rudder_rad,
                       double switch_heading_rad, double step_s = 0.25, double max_time_s = 3600.0);

/// Advance and transfer at 90° and tactical diameter at 180° for any model (no steady turn).
TurningCircle simulate_turn(const StepFunction& step, const ShipState& start, double delta0_rad,
                            double step_s = 0.25, double max_time_s = 7200.0);

}  // namespace dqsd::motion
