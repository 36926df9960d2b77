#include "dqsd/motion/propagate.hpp"

#include <algorithm>
#include <cmath>

namespace dqsd::motion {
namespace {

ShipState advanced(const ShipState& s, const StateRate& k, double h) {
  ShipState o = s;
  o.t_s += h;
  o.x_W_m += h * k.x_W_mps;
  o.y_W_m += h * k.y_W_mps;
  o.psi_rad += h * k.psi_radps;
  o.u_mps += h * k.u_mps2;
  o.v_mps += h * k.v_mps2;
  o.r_radps += h * k.r_radps2;
  o.delta_rad += h * k.delta_radps;
  return o;
}

/// cos and sin of ψ + a from those of ψ. For the small heading changes inside one step the
/// angle-addition formula with Taylor series of cos a, sin a to a⁸ and a⁹ (error < 3e-17 for
/// |a| <= 0.05 rad) replaces two library calls per RK4 stage.
struct CosSin {
  double c, s;
  CosSin rotated(double a) const {
    if (std::abs(a) > 0.05) return {std::cos(std::atan2(s, c) + a), std::sin(std::atan2(s, c) + a)};
    // Horner form; reciprocals as constants (a division costs ~10x a multiplication).
    constexpr double i2 = 1.0 / 2, i12 = 1.0 / 12, i30 = 1.0 / 30, i56 = 1.0 / 56;
    constexpr double i6 = 1.0 / 6, i20 = 1.0 / 20, i42 = 1.0 / 42, i72 = 1.0 / 72;
    const double a2 = a * a;
    const double ca = 1.0 - a2 * i2 * (1.0 - a2 * i12 * (1.0 - a2 * i30 * (1.0 - a2 * i56)));
    const double sa = a * (1.0 - a2 * i6 * (1.0 - a2 * i20 * (1.0 - a2 * i42 * (1.0 - a2 * i72))));
    return {c * ca - s * sa, s * ca + c * sa};
  }
};

template <SurgeMode M>
ShipState rk4_step_of(const SwayYawModel& model, const ShipState& s, double delta_order_rad,
                      double dt_s) {
  const CosSin cs0{std::cos(s.psi_rad), std::sin(s.psi_rad)};
  const StateRate k1 = model.rate_of<M>(s, delta_order_rad, cs0.c, cs0.s);
  const CosSin cs2 = cs0.rotated(0.5 * dt_s * k1.psi_radps);
  const StateRate k2 = model.rate_of<M>(advanced(s, k1, 0.5 * dt_s), delta_order_rad, cs2.c, cs2.s);
  const CosSin cs3 = cs0.rotated(0.5 * dt_s * k2.psi_radps);
  const StateRate k3 = model.rate_of<M>(advanced(s, k2, 0.5 * dt_s), delta_order_rad, cs3.c, cs3.s);
  const CosSin cs4 = cs0.rotated(dt_s * k3.psi_radps);
  const StateRate k4 = model.rate_of<M>(advanced(s, k3, dt_s), delta_order_rad, cs4.c, cs4.s);
  StateRate k;
  constexpr double i6 = 1.0 / 6.0;
  k.x_W_mps = (k1.x_W_mps + 2.0 * (k2.x_W_mps + k3.x_W_mps) + k4.x_W_mps) * i6;
  k.y_W_mps = (k1.y_W_mps + 2.0 * (k2.y_W_mps + k3.y_W_mps) + k4.y_W_mps) * i6;
  k.psi_radps = (k1.psi_radps + 2.0 * (k2.psi_radps + k3.psi_radps) + k4.psi_radps) * i6;
  k.u_mps2 = (k1.u_mps2 + 2.0 * (k2.u_mps2 + k3.u_mps2) + k4.u_mps2) * i6;
  k.v_mps2 = (k1.v_mps2 + 2.0 * (k2.v_mps2 + k3.v_mps2) + k4.v_mps2) * i6;
  k.r_radps2 = (k1.r_radps2 + 2.0 * (k2.r_radps2 + k3.r_radps2) + k4.r_radps2) * i6;
  k.delta_radps = (k1.delta_radps + 2.0 * (k2.delta_radps + k3.delta_radps) + k4.delta_radps) * i6;
  ShipState out = advanced(s, k, dt_s);
  // Eq. (13) bounds |δ|; RK4's weighted stages may overshoot the clamp by rounding.
  const double max = model.gear().max_rad;
  out.delta_rad = std::clamp(out.delta_rad, -max, max);
  return out;
}

}  // namespace

ShipState rk4_step(const SwayYawModel& model, const ShipState& s, double delta_order_rad,
                   double dt_s) {
  return model.surge() == SurgeMode::free
             ? rk4_step_of<SurgeMode::free>(model, s, delta_order_rad, dt_s)
             : rk4_step_of<SurgeMode::held>(model, s, delta_order_rad, dt_s);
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
