#pragma once
// Classical fourth-order Runge-Kutta propagation of a ship model under a held rudder order.
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/motion/sway_yaw_model.hpp"

namespace dqsd::motion {

/// One RK4 step of dt_s with the rudder order held (zero-order hold).
ShipState rk4_step(const SwayYawModel& model, const ShipState& s, double delta_order_rad,
                   double dt_s);

/// Propagates for duration_s in steps of at most max_step_s (the last step is shortened).
ShipState propagate(const SwayYawModel& model, ShipState s, double delta_order_rad,
                    double duration_s, double max_step_s);

}  // namespace dqsd::motion
