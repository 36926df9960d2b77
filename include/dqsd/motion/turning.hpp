#pragma once
// The turning-circle manoeuvre (IMO MSC.137(76) definitions) simulated with the yaw model.
#include "dqsd/motion/sway_yaw_model.hpp"

namespace dqsd::motion {

/// From steady straight motion at the model's speed, the rudder is ordered to delta0 at t = 0.
struct TurningCircle {
  double advance_m = 0.0;            ///< distance along the approach course at 90° heading change
  double transfer_m = 0.0;           ///< distance across it at 90° heading change
  double tactical_diameter_m = 0.0;  ///< distance across at 180° heading change
  double steady_diameter_m = 0.0;    ///< 2 V / |r| of the steady turn (solve_steady_turn)
  double time_to_90_s = 0.0;         ///< from the rudder order to 90° heading change
  double time_to_180_s = 0.0;        ///< and to 180°
  double steady_yaw_rate_radps = 0.0;
  double steady_speed_mps = 0.0;  ///< √(u² + v²) in the steady turn
  double speed_loss_ratio = 1.0;  ///< steady speed over the approach speed (1 with surge held)
  bool reached_90 = false;        ///< false if 90° was not reached within max_time_s
  bool completed = false;         ///< false if 180° was not reached within max_time_s
};

struct TurningOptions {
  double step_s = 0.25;
  double max_time_s = 7200.0;
  /// Stop at 90° heading change (advance and transfer only; the rest stays 0).
  bool stop_at_90 = false;
};

/// The steady turn at a held rudder angle: v̇ = ṙ = 0 (and u̇ = 0 with the surge free) with
/// δ = delta_rad, found by Newton's method from the guess (u, v, r); u stays the model's speed when
/// the surge is held. Returns false in `converged` if Newton did not converge.
struct SteadyTurn {
  double u_mps = 0.0;
  double v_mps = 0.0;
  double r_radps = 0.0;
  bool converged = false;
};
SteadyTurn solve_steady_turn(const SwayYawModel& model, double delta_rad, double v_guess_mps,
                             double r_guess_radps, double u_guess_mps = 0.0);

/// delta0_rad > 0 turns to starboard; the result is reported for a turn of either side as
/// positive distances.
TurningCircle simulate_turning_circle(const SwayYawModel& model, double delta0_rad,
                                      const TurningOptions& options = {});

}  // namespace dqsd::motion
