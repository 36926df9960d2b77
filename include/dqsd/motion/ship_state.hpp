#pragma once
// The state of a ship in the world frame W (x north, y east, ψ clockwise from north).

namespace dqsd::motion {

struct ShipState {
  double t_s = 0.0;        ///< time
  double x_W_m = 0.0;      ///< north
  double y_W_m = 0.0;      ///< east
  double psi_rad = 0.0;    ///< heading, clockwise from north
  double u_mps = 0.0;      ///< surge speed (body x, forward), held constant by the models here
  double v_mps = 0.0;      ///< sway speed (body y, starboard)
  double r_radps = 0.0;    ///< yaw rate, positive turning to starboard
  double delta_rad = 0.0;  ///< actual rudder angle, positive turns the ship to starboard
};

}  // namespace dqsd::motion
