#include "dqsd/motion/propagate.hpp"

#include <cmath>

namespace dqsd::motion {
namespace {

ShipState advanced(const ShipState& s, const StateRate& k, double h) {
  ShipState o = s;
  o.t_s += h;
  o.x_W_m += h * k.x_W_mps;
  o.y_W_m += h * k.y_W_mps;
  o.psi_rad += h * k.psi_radps;
  o.v_mps += h * k.v_mps2;
  o.r_radps += h * k.r_radps2;
  o.delta_rad += h * k.delta_radps;
  return o;
}

}  // namespace

ShipState rk4_step(const SwayYawModel& model, const ShipState& s, double delta_order_rad,
                   double dt_s) {
  const StateRate k1 = model.rate(s, delta_order_rad);
  const StateRate k2 = model.rate(advanced(s, k1, 0.5 * dt_s), delta_order_rad);
  const StateRate k3 = model.rate(advanced(s, k2, 0.5 * dt_s), delta_order_rad);
  const StateRate k4 = model.rate(advanced(s, k3, dt_s), delta_order_rad);
  StateRate k;
  k.x_W_mps = (k1.x_W_mps + 2.0 * (k2.x_W_mps + k3.x_W_mps) + k4.x_W_mps) / 6.0;
  k.y_W_mps = (k1.y_W_mps + 2.0 * (k2.y_W_mps + k3.y_W_mps) + k4.y_W_mps) / 6.0;
  k.psi_radps = (k1.psi_radps + 2.0 * (k2.psi_radps + k3.psi_radps) + k4.psi_radps) / 6.0;
  k.v_mps2 = (k1.v_mps2 + 2.0 * (k2.v_mps2 + k3.v_mps2) + k4.v_mps2) / 6.0;
  k.r_radps2 = (k1.r_radps2 + 2.0 * (k2.r_radps2 + k3.r_radps2) + k4.r_radps2) / 6.0;
  k.delta_radps = (k1.delta_radps + 2.0 * (k2.delta_radps + k3.delta_radps) + k4.delta_radps) / 6.0;
  ShipState out = advanced(s, k, dt_s);
  // Eq. (13) bounds |δ|; RK4's weighted stages may overshoot the clamp by rounding.
  const double max = model.gear().max_rad;
  out.delta_rad = std::fmax(-max, std::fmin(max, out.delta_rad));
  return out;
}

ShipState propagate(const SwayYawModel& model, ShipState s, double delta_order_rad,
                    double duration_s, double max_step_s) {
  const int steps = static_cast<int>(std::ceil(duration_s / max_step_s - 1e-12));
  if (steps <= 0) return s;
  const double dt = duration_s / steps;
  for (int i = 0; i < steps; ++i) s = rk4_step(model, s, delta_order_rad, dt);
  return s;
}

}  // namespace dqsd::motion
