#include "dqsd/motion/nomoto_model.hpp"

namespace dqsd::motion {
namespace {

NomotoState rate(const ship::NomotoParameters& p, const ship::SteeringGear& gear,
                 const NomotoState& s, double order) {
  const double delta_dot = gear.rudder_rate(s.delta_rad, order);
  NomotoState d;
  d.r_radps = s.r_dot_radps2;
  d.r_dot_radps2 = (p.K_per_s * (s.delta_rad + p.T3_s * delta_dot) - s.r_radps -
                    p.T1_plus_T2_s * s.r_dot_radps2) /
                   p.T1T2_s2;  // eq. (9)
  d.v_mps = s.v_dot_mps2;
  d.v_dot_mps2 =
      (p.Kv_mps * (s.delta_rad + p.T3v_s * delta_dot) - s.v_mps - p.T1_plus_T2_s * s.v_dot_mps2) /
      p.T1T2_s2;  // eq. (9)
  d.delta_rad = delta_dot;
  return d;
}

NomotoState add(const NomotoState& s, const NomotoState& d, double h) {
  return {s.r_radps + h * d.r_radps, s.r_dot_radps2 + h * d.r_dot_radps2, s.v_mps + h * d.v_mps,
          s.v_dot_mps2 + h * d.v_dot_mps2, s.delta_rad + h * d.delta_rad};
}

}  // namespace

NomotoState nomoto_rk4_step(const ship::NomotoParameters& p, const ship::SteeringGear& gear,
                            const NomotoState& s, double order, double dt) {
  const NomotoState k1 = rate(p, gear, s, order);
  const NomotoState k2 = rate(p, gear, add(s, k1, 0.5 * dt), order);
  const NomotoState k3 = rate(p, gear, add(s, k2, 0.5 * dt), order);
  const NomotoState k4 = rate(p, gear, add(s, k3, dt), order);
  NomotoState out = s;
  out = add(out, k1, dt / 6.0);
  out = add(out, k2, dt / 3.0);
  out = add(out, k3, dt / 3.0);
  out = add(out, k4, dt / 6.0);
  return out;
}

}  // namespace dqsd::motion
