#include "dqsd/motion/propagate.hpp"

#include <algorithm>
#include <cmath>

namespace dqsd::motion {
namespace {

// The state's and the rate's fields go in LanePairs: (x, y), (u, v), (r, δ) and ψ alone
// (lane_pair.hpp: the same bits as field by field, fewer instructions).
ShipState advanced(const ShipState& s, const StateRate& k, double h) {
  ShipState o = s;
  o.t_s += h;
  const LanePair<double> xy =
      LanePair<double>(s.x_W_m, s.y_W_m) + h * LanePair<double>(k.x_W_mps, k.y_W_mps);
  const LanePair<double> uv =
      LanePair<double>(s.u_mps, s.v_mps) + h * LanePair<double>(k.u_mps2, k.v_mps2);
  const LanePair<double> rd =
      LanePair<double>(s.r_radps, s.delta_rad) + h * LanePair<double>(k.r_radps2, k.delta_radps);
  o.x_W_m = first(xy);
  o.y_W_m = second(xy);
  o.psi_rad += h * k.psi_radps;
  o.u_mps = first(uv);
  o.v_mps = second(uv);
  o.r_radps = first(rd);
  o.delta_rad = second(rd);
  return o;
}

/// cos and sin of ψ + a from those of ψ. For the small heading changes inside one step the
/// angle-addition formula with Taylor series of cos a, sin a to a⁸ and a⁹ (error < 3e-17 for
/// |a| <= 0.05 rad) replaces two library calls per RK4 stage.
struct CosSin {
  double c, s;
  CosSin rotated(double a) const {
    if (std::abs(a) > 0.05) return {std::cos(std::atan2(s, c) + a), std::sin(std::atan2(s, c) + a)};
    // Horner form, the two series as one LanePair (cos a first, sin a / a second); reciprocals
    // as constants (a division costs ~10x a multiplication).
    const LanePair<double> i2_6(1.0 / 2, 1.0 / 6), i12_20(1.0 / 12, 1.0 / 20);
    const LanePair<double> i30_42(1.0 / 30, 1.0 / 42), i56_72(1.0 / 56, 1.0 / 72), one(1.0, 1.0);
    const double a2 = a * a;
    const LanePair<double> series =
        LanePair<double>(1.0, a) *
        (one - a2 * i2_6 * (one - a2 * i12_20 * (one - a2 * i30_42 * (one - a2 * i56_72))));
    // (c cos a - s sin a, s cos a + c sin a)
    const LanePair<double> out =
        LanePair<double>(c, s) * first(series) + LanePair<double>(-s, c) * second(series);
    return {first(out), second(out)};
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
  // (k1 + 2 (k2 + k3) + k4) / 6, field by field.
  constexpr double i6 = 1.0 / 6.0;
  const auto weighted = [&](double StateRate::*a, double StateRate::*b) {
    const LanePair<double> p1(k1.*a, k1.*b), p2(k2.*a, k2.*b), p3(k3.*a, k3.*b), p4(k4.*a, k4.*b);
    return (p1 + 2.0 * (p2 + p3) + p4) * i6;
  };
  const LanePair<double> xy = weighted(&StateRate::x_W_mps, &StateRate::y_W_mps);
  const LanePair<double> uv = weighted(&StateRate::u_mps2, &StateRate::v_mps2);
  const LanePair<double> rd = weighted(&StateRate::r_radps2, &StateRate::delta_radps);
  StateRate k;
  k.x_W_mps = first(xy);
  k.y_W_mps = second(xy);
  k.psi_radps = (k1.psi_radps + 2.0 * (k2.psi_radps + k3.psi_radps) + k4.psi_radps) * i6;
  k.u_mps2 = first(uv);
  k.v_mps2 = second(uv);
  k.r_radps2 = first(rd);
  k.delta_radps = second(rd);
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
