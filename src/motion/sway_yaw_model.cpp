#include "dqsd/motion/sway_yaw_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dqsd/ship/nomoto.hpp"
#include "dqsd/ship/propulsion.hpp"

namespace dqsd::motion {

SwayYawModel::SwayYawModel(const ship::Ship& ship, double speed_mps, YawTerms terms,
                           SurgeMode surge)
    : speed_(speed_mps),
      length_(ship.particulars.length_m),
      terms_(terms),
      surge_(surge),
      gear_(ship::SteeringGear::of(ship.particulars.rudder)),
      d_(ship.derivatives),
      x_(ship.surge) {
  if (!std::isfinite(speed_mps) || speed_mps <= 0.0) {
    throw std::invalid_argument("the sway-yaw model needs a speed > 0 m/s, got " +
                                std::to_string(speed_mps));
  }
  const double L = length_, U = speed_;
  inv_speed_ = 1.0 / U;
  inv_length_ = 1.0 / L;
  length_over_speed_ = L / U;
  inv_time_constant_ = 1.0 / gear_.time_constant_s;
  // M of eq. (8) with x_G (header), in the units of the forces on ½ρL²d and ½ρL⁴d.
  const double M11 = d_.m + d_.my, M12 = d_.xG * d_.m * L, M21 = d_.xG * d_.m / L;
  const double M22 = d_.Izz + d_.Jzz + d_.xG * d_.xG * d_.m;
  const double det = M11 * M22 - M12 * M21;
  const double mi11 = M22 / det, mi12 = -M12 / det, mi21 = -M21 / det, mi22 = M11 / det;
  mi1_ = {mi11, mi21};
  mi2_ = {mi12, mi22};
  a1_ = {mi11 * U * U / L, mi21 * U * U / L};
  a2_ = {mi12 * U * U / (L * L), mi22 * U * U / (L * L)};
  // The held model's linear terms with the mass terms of eq. (8), and Kijima's.
  held_v_ = {d_.Yv, d_.Nv};
  held_r_ = {d_.Yr - d_.m - d_.mx, d_.Nr - d_.xG * d_.m};
  held_delta_ = {d_.Ydelta, d_.Ndelta};
  const ship::NonlinearDerivatives& nl = d_.nonlinear;
  nl_bb_ = {nl.Y_bb, nl.N_bb};
  nl_rr_ = {nl.Y_rr, nl.N_rr};
  nl_bbr_ = {nl.Y_bbr, nl.N_bbr};
  nl_brr_ = {nl.Y_brr, nl.N_brr};
  // The free model: the hull's own linear terms (the totals less the rudder's share).
  hull_v_ = {d_.Yv - d_.rudder.Yv, d_.Nv - d_.rudder.Nv};
  hull_r_ = {d_.Yr - d_.rudder.Yr, d_.Nr - d_.rudder.Nr};
  share_v_ = {d_.rudder.Yv, d_.rudder.Nv};
  share_r_ = {d_.rudder.Yr, d_.rudder.Nr};
  inv_length_pair_ = {inv_length_, inv_length_ * inv_length_};
  centrifugal_ = {d_.m + d_.mx, d_.xG * d_.m / L};
  surge_mass_inv_ = 1.0 / (d_.m + d_.mx);
  surge_vr_ = d_.m + d_.my;
  surge_rr_ = d_.xG * d_.m * L;
  const ship::Particulars& p = ship.particulars;
  const ship::Propulsion& q = ship.propulsion;
  const ship::OperatingPoint op = ship::straight_operating_point(p, q, x_, U);
  n_rps_ = op.revolutions_rps;
  const double D = q.diameter_m;
  wake_keep_ = 1.0 - q.wake_fraction;
  const double j_per_u = n_rps_ > 0.0 ? wake_keep_ / (n_rps_ * D) : 0.0;  // J = j_per_u u
  const double slip_scale = 8.0 * n_rps_ * n_rps_ * D * D / units::kPi;
  const double eta = D / p.rudder.height_m;
  kappa_ = q.slipstream_factor;
  // K_T = k0 + k1 J + k2 J²  and  u_a² + slip_scale K_T, as quadratics in u.
  const double kt0 = q.kt0, kt_u1 = q.kt1 * j_per_u, kt_u2 = q.kt2 * j_per_u * j_per_u;
  const double slip_u0 = slip_scale * kt0, slip_u1 = slip_scale * kt_u1;
  const double slip_u2 = wake_keep_ * wake_keep_ + slip_scale * kt_u2;
  kt_slip_u2_ = {kt_u2, slip_u2};
  kt_slip_u1_ = {kt_u1, slip_u1};
  kt_slip_u0_ = {kt0, slip_u0};
  const double inv_uR0_sq =
      op.rudder_inflow_mps > 0.0 ? 1.0 / (op.rudder_inflow_mps * op.rudder_inflow_mps) : 0.0;
  const double inflow_scale = q.rudder_wake_ratio * q.rudder_wake_ratio * inv_uR0_sq;
  // (u_R / u_R0)² = w2 (a u + κ √S(u))² + u2 u² with a = (1 - w_P)(1 - κ), S the slipstream's
  // quadratic: w2 (a² u² + κ² S(u)) + u2 u² + 2 w2 a κ u √S(u).
  const double inflow_w2 = inflow_scale * eta;
  const double inflow_u2 = inflow_scale * (1.0 - eta) * wake_keep_ * wake_keep_;
  const double a = wake_keep_ * (1.0 - kappa_);
  q2_u2_ = inflow_w2 * (a * a + kappa_ * kappa_ * slip_u2) + inflow_u2;
  q2_u1_ = inflow_w2 * kappa_ * kappa_ * slip_u1;
  q2_u0_ = inflow_w2 * kappa_ * kappa_ * slip_u0;
  q2_us_ = 2.0 * inflow_w2 * a * kappa_;
  const double rudder_y = U * U * d_.Ydelta / L;        // U0² Y'_δ / L
  const double rudder_n = U * U * d_.Ndelta / (L * L);  // U0² N'_δ / L²
  rudder_share_ =
      d_.rudder.Yv != 0.0 || d_.rudder.Yr != 0.0 || d_.rudder.Nv != 0.0 || d_.rudder.Nr != 0.0;
  thrust_scale_ =
      (1.0 - q.thrust_deduction) * 2.0 * n_rps_ * n_rps_ * std::pow(D, 4) / (L * L * p.draft_m);
  rudder_drag_ = (1.0 - q.rudder_drag_deduction) / (1.0 + q.hull_rudder_interaction);
  rudder_vr_ = {mi11 * rudder_y + mi12 * rudder_n, mi21 * rudder_y + mi22 * rudder_n};
  rudder_u_ = surge_mass_inv_ * rudder_drag_ * rudder_y;
  if (surge_ == SurgeMode::free && !(n_rps_ > 0.0 && inv_uR0_sq > 0.0)) {
    throw std::invalid_argument(
        "ship '" + p.name + "': the surge model has no propeller operating point at " +
        std::to_string(U) + " m/s (propulsion and surge.R0 must give a positive thrust)");
  }
}

YawTerms SwayYawModel::terms_for(const ship::Ship& ship, double speed_mps, SurgeMode surge) {
  if (surge == SurgeMode::free) return YawTerms::with_nonlinear;
  const auto n = ship::nomoto_parameters(ship.derivatives, ship.particulars.length_m, speed_mps);
  return n.course_stable() ? YawTerms::linear : YawTerms::with_nonlinear;
}

}  // namespace dqsd::motion
