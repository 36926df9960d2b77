#pragma once
// The second-order Nomoto model of eq. (9) integrated directly, with the steering gear of eq. (13).
// The planner propagates SwayYawModel (eq. 8, same transfer functions); this form is the
// independent route to the same responses and the one the tests compare against.
#include "dqsd/ship/nomoto.hpp"
#include "dqsd/ship/steering_gear.hpp"

namespace dqsd::motion {

/// States of eq. (9): r, ṙ, v, v̇ and the actual rudder angle δ.
struct NomotoState {
  double r_radps = 0.0, r_dot_radps2 = 0.0, v_mps = 0.0, v_dot_mps2 = 0.0, delta_rad = 0.0;
};

/// One RK4 step of eq. (9):  T1T2 r̈ = K (δ + T3 δ̇) - r - (T1+T2) ṙ, likewise for v with K_v, T_3v;
/// δ̇ from eq. (13) with the order held.
NomotoState nomoto_rk4_step(const ship::NomotoParameters& p, const ship::SteeringGear& gear,
                            const NomotoState& s, double delta_order_rad, double dt_s);

}  // namespace dqsd::motion
