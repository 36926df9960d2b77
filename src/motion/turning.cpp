#include "dqsd/motion/turning.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dqsd/motion/propagate.hpp"

namespace dqsd::motion {

TurningCircle simulate_turning_circle(const SwayYawModel& model, double delta0_rad,
                                      const TurningOptions& options) {
  ShipState s;
  s.u_mps = model.speed_mps();
  const double side = delta0_rad >= 0.0 ? 1.0 : -1.0;
  TurningCircle out;
  bool have_90 = false;
  const double h = options.step_s;
  while (s.t_s < options.max_time_s) {
    const ShipState next = rk4_step(model, s, delta0_rad, h);
    const double turned0 = side * s.psi_rad, turned1 = side * next.psi_rad;
    // Linear interpolation of the crossing inside the step (O(h²), well below the step's travel).
    const auto crossing = [&](double target, double a, double b) {
      const double w = (target - turned0) / (turned1 - turned0);
      return a + w * (b - a);
    };
    if (!have_90 && turned1 >= 0.5 * M_PI) {
      out.advance_m = crossing(0.5 * M_PI, s.x_W_m, next.x_W_m);
      out.transfer_m = side * crossing(0.5 * M_PI, s.y_W_m, next.y_W_m);
      out.time_to_90_s = crossing(0.5 * M_PI, s.t_s, next.t_s);
      have_90 = true;
      if (options.stop_at_90) {
        out.steady_yaw_rate_radps = next.r_radps;
        return out;
      }
    }
    if (!out.completed && turned1 >= M_PI) {
      out.tactical_diameter_m = side * crossing(M_PI, s.y_W_m, next.y_W_m);
      out.completed = true;
    }
    s = next;
    if (out.completed) {
      // The steady turn from Newton's method, started from the state at 180°; if it does not
      // converge to a turn to the rudder's side, the simulation goes on to 720°.
      const SteadyTurn steady = solve_steady_turn(model, s.delta_rad, s.v_mps, s.r_radps);
      if (steady.converged && steady.r_radps * side > 0.0) {
        s.v_mps = steady.v_mps;
        s.r_radps = steady.r_radps;
        break;
      }
      if (side * s.psi_rad >= 4.0 * M_PI) break;
    }
  }
  out.steady_yaw_rate_radps = s.r_radps;
  const double speed = std::hypot(s.u_mps, s.v_mps);
  out.steady_diameter_m = std::abs(s.r_radps) > 0.0 ? 2.0 * speed / std::abs(s.r_radps) : 0.0;
  return out;
}

}  // namespace dqsd::motion

namespace dqsd::motion {

// Newton stops when a step changes v by < 1e-10 m/s and r by < 1e-12 rad/s (both far below what
// any use of the steady turn resolves: 1e-12 rad/s changes a 1 km turning diameter by < 1 nm).
constexpr double kSteadyTolerance_mps = 1e-10;
constexpr double kSteadyTolerance_radps = 1e-12;

SteadyTurn solve_steady_turn(const SwayYawModel& model, double delta_rad, double v_guess_mps,
                             double r_guess_radps) {
  // Newton on F(v, r) = (v̇, ṙ) at δ held; forward-difference Jacobian scaled to the variables.
  ShipState s;
  s.u_mps = model.speed_mps();
  s.delta_rad = delta_rad;
  s.v_mps = v_guess_mps;
  s.r_radps = r_guess_radps;
  const auto residual = [&](const ShipState& x) {
    const StateRate k = model.rate(x, delta_rad);
    return std::pair<double, double>(k.v_mps2, k.r_radps2);
  };
  SteadyTurn out;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const auto [f1, f2] = residual(s);
    const double hv = 1e-7 * std::max(1.0, std::abs(s.v_mps));
    const double hr = 1e-7 * std::max(1e-3, std::abs(s.r_radps));
    ShipState sv = s, sr = s;
    sv.v_mps += hv;
    sr.r_radps += hr;
    const auto [g1, g2] = residual(sv);
    const auto [q1, q2] = residual(sr);
    const double a = (g1 - f1) / hv, b = (q1 - f1) / hr, c = (g2 - f2) / hv, d = (q2 - f2) / hr;
    const double det = a * d - b * c;
    if (det == 0.0 || !std::isfinite(det)) return out;
    const double dv = (d * f1 - b * f2) / det, dr = (a * f2 - c * f1) / det;
    s.v_mps -= dv;
    s.r_radps -= dr;
    if (std::abs(dv) < kSteadyTolerance_mps && std::abs(dr) < kSteadyTolerance_radps) {
      out.converged = true;
      break;
    }
  }
  out.v_mps = s.v_mps;
  out.r_radps = s.r_radps;
  return out;
}

}  // namespace dqsd::motion
