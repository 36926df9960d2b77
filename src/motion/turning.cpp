#include "dqsd/motion/turning.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <utility>

#include "dqsd/motion/propagate.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {

TurningCircle simulate_turning_circle(const SwayYawModel& model, double delta0_rad,
                                      const TurningOptions& options) {
  ShipState s;
  s.u_mps = model.speed_mps();
  const double side = delta0_rad >= 0.0 ? 1.0 : -1.0;
  TurningCircle out;
  const double h = options.step_s;
  while (s.t_s < options.max_time_s) {
    const ShipState next = rk4_step(model, s, delta0_rad, h);
    const double turned0 = side * s.psi_rad, turned1 = side * next.psi_rad;
    // Linear interpolation of the crossing inside the step (O(h²), well below the step's travel).
    const auto crossing = [&](double target, double a, double b) {
      const double w = (target - turned0) / (turned1 - turned0);
      return a + w * (b - a);
    };
    if (!out.reached_90 && turned1 >= 0.5 * units::kPi) {
      out.advance_m = crossing(0.5 * units::kPi, s.x_W_m, next.x_W_m);
      out.transfer_m = side * crossing(0.5 * units::kPi, s.y_W_m, next.y_W_m);
      out.time_to_90_s = crossing(0.5 * units::kPi, s.t_s, next.t_s);
      out.reached_90 = true;
      if (options.stop_at_90) {
        out.steady_yaw_rate_radps = next.r_radps;
        return out;
      }
    }
    if (!out.completed && turned1 >= units::kPi) {
      out.tactical_diameter_m = side * crossing(units::kPi, s.y_W_m, next.y_W_m);
      out.time_to_180_s = crossing(units::kPi, s.t_s, next.t_s);
      out.completed = true;
    }
    s = next;
    if (out.completed) {
      // The steady turn from Newton's method, started from the state at 180°; if it does not
      // converge to a turn to the rudder's side, the simulation goes on to 720°.
      const SteadyTurn steady = solve_steady_turn(model, s.delta_rad, s.v_mps, s.r_radps, s.u_mps);
      if (steady.converged && steady.r_radps * side > 0.0 && steady.u_mps > 0.0) {
        s.u_mps = steady.u_mps;
        s.v_mps = steady.v_mps;
        s.r_radps = steady.r_radps;
        break;
      }
      if (side * s.psi_rad >= 4.0 * units::kPi) break;
    }
  }
  out.steady_yaw_rate_radps = s.r_radps;
  out.steady_speed_mps = std::hypot(s.u_mps, s.v_mps);
  out.speed_loss_ratio = out.steady_speed_mps / model.speed_mps();
  out.steady_diameter_m =
      std::abs(s.r_radps) > 0.0 ? 2.0 * out.steady_speed_mps / std::abs(s.r_radps) : 0.0;
  return out;
}

}  // namespace dqsd::motion

namespace dqsd::motion {

// Newton stops when a step changes u, v by < 1e-10 m/s and r by < 1e-12 rad/s (both far below what
// any use of the steady turn resolves: 1e-12 rad/s changes a 1 km turning diameter by < 1 nm).
constexpr double kSteadyTolerance_mps = 1e-10;
constexpr double kSteadyTolerance_radps = 1e-12;

SteadyTurn solve_steady_turn(const SwayYawModel& model, double delta_rad, double v_guess_mps,
                             double r_guess_radps, double u_guess_mps) {
  // Newton on F = (v̇, ṙ[, u̇]) at δ held; forward-difference Jacobian scaled to the variables.
  const bool free = model.surge() == SurgeMode::free;
  const int n = free ? 3 : 2;
  ShipState s;
  s.u_mps = free && u_guess_mps > 0.0 ? u_guess_mps : model.speed_mps();
  s.delta_rad = delta_rad;
  s.v_mps = v_guess_mps;
  s.r_radps = r_guess_radps;
  const auto residual = [&](const ShipState& x) {
    const StateRate k = model.rate(x, delta_rad);
    return Eigen::Vector3d(k.v_mps2, k.r_radps2, free ? k.u_mps2 : 0.0);
  };
  const auto shifted = [](ShipState x, int i, double h) {
    (i == 0 ? x.v_mps : i == 1 ? x.r_radps : x.u_mps) += h;
    return x;
  };
  SteadyTurn out;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector3d f = residual(s);
    const double hs[3] = {1e-7 * std::max(1.0, std::abs(s.v_mps)),
                          1e-7 * std::max(1e-3, std::abs(s.r_radps)),
                          1e-7 * std::max(1.0, std::abs(s.u_mps))};
    Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
    for (int i = 0; i < n; ++i) J.col(i) = (residual(shifted(s, i, hs[i])) - f) / hs[i];
    // Held surge: the third row and column stay the identity's, so du = 0.
    const Eigen::Vector3d dx = J.fullPivLu().solve(f);
    if (!dx.allFinite()) return out;
    s.v_mps -= dx(0);
    s.r_radps -= dx(1);
    s.u_mps -= dx(2);
    if (std::abs(dx(0)) < kSteadyTolerance_mps && std::abs(dx(1)) < kSteadyTolerance_radps &&
        std::abs(dx(2)) < kSteadyTolerance_mps) {
      out.converged = true;
      break;
    }
  }
  out.u_mps = s.u_mps;
  out.v_mps = s.v_mps;
  out.r_radps = s.r_radps;
  return out;
}

}  // namespace dqsd::motion
