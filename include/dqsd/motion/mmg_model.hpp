#pragma once
// A higher-fidelity reference: the 3-DOF MMG standard method (Yasukawa & Yoshimura 2015, J. Mar.
// Sci. Technol. 20:37-52) with hull, propeller and rudder forces, surge speed free. Independent of
// the Nomoto reduction; used to measure the propagator's error.
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/ship/ship.hpp"
#include "dqsd/ship/steering_gear.hpp"

namespace dqsd::motion {

/// Parameters in the MMG convention (non-dimensional hull terms on ½ρLdU², ½ρL²dU²; masses on
/// ½ρL²d, inertia on ½ρL⁴d).
struct MmgParameters {
  double L = 0, B = 0, d = 0, displacement_m3 = 0, x_G = 0, D_P = 0, H_R = 0, A_R = 0;
  double rho = 1025.0;
  double mx = 0, my = 0, Jz = 0;  // added masses and inertia, non-dimensional
  double R0 = 0, Xvv = 0, Xvr = 0, Xrr = 0, Xvvvv = 0;
  double Yv = 0, Yr = 0, Yvvv = 0, Yvvr = 0, Yvrr = 0, Yrrr = 0;
  double Nv = 0, Nr = 0, Nvvv = 0, Nvvr = 0, Nvrr = 0, Nrrr = 0;
  double t_P = 0, w_P0 = 0, x_P = 0, k0 = 0, k1 = 0, k2 = 0, C1 = 0, C2_pos = 0, C2_neg = 0;
  double t_R = 0, a_H = 0, x_H = 0, gamma_R_neg = 0, gamma_R_pos = 0, l_R = 0, epsilon = 0,
         kappa = 0, f_alpha = 0, x_R = 0;
  ship::SteeringGear gear;

  /// KVLCC2 at full scale, Yasukawa & Yoshimura (2015), Tables 1-3.
  static MmgParameters kvlcc2();
};

/// The model at a fixed propeller speed; the state's u changes.
class MmgModel {
 public:
  /// n_rps: propeller revolutions; see propeller_for_speed().
  MmgModel(MmgParameters p, double n_rps);

  /// The revolutions at which the ship runs straight at speed_mps (X = 0), by bisection.
  static double propeller_for_speed(const MmgParameters& p, double speed_mps);

  /// d/dt of (x, y, ψ, u, v, r, δ), in ShipState's fields (t_s unused).
  ShipState rate(const ShipState& s, double delta_order_rad) const;
  ShipState rk4_step(const ShipState& s, double delta_order_rad, double dt_s) const;

  const MmgParameters& parameters() const { return p_; }

  /// The linear sway-yaw derivatives of this model at straight motion at speed_mps (central
  /// differences of its hull, propeller and rudder forces in v, r and δ, non-dimensional in the
  /// MMG convention; the rudder's share kept apart in Derivatives::rudder), as a ship for the
  /// project's Nomoto model, with this model's surge terms and propulsion. x_G (11.2 m) is kept
  /// if include_xG; Kijima's (1990) second-order hull terms are added for the nonlinear yaw model.
  ship::Ship linearised_ship(double speed_mps, bool include_xG = true) const;

 private:
  MmgParameters p_;
  double n_;
  double m_, mx_, my_, Iz_, Jz_;
};

}  // namespace dqsd::motion
