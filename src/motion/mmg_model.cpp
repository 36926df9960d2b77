#include "dqsd/motion/mmg_model.hpp"

#include <cmath>
#include <stdexcept>

#include "dqsd/units.hpp"

namespace dqsd::motion {

MmgParameters MmgParameters::kvlcc2() {
  // Yasukawa & Yoshimura (2015), Table 1 (principal particulars, full scale), Table 2
  // (hydrodynamic derivatives and coefficients); rudder rate 2.32°/s (full scale, as there).
  MmgParameters p;
  p.L = 320.0;
  p.B = 58.0;
  p.d = 20.8;
  p.displacement_m3 = 312600.0;
  p.x_G = 11.2;
  p.D_P = 9.86;
  p.H_R = 15.80;
  p.A_R = 112.5;
  p.mx = 0.022;
  p.my = 0.223;
  p.Jz = 0.011;
  p.R0 = 0.022;
  p.Xvv = -0.040;
  p.Xvr = 0.002;
  p.Xrr = 0.011;
  p.Xvvvv = 0.771;
  p.Yv = -0.315;
  p.Yr = 0.083;
  p.Yvvv = -1.607;
  p.Yvvr = 0.379;
  p.Yvrr = -0.391;
  p.Yrrr = 0.008;
  p.Nv = -0.137;
  p.Nr = -0.049;
  p.Nvvv = -0.030;
  p.Nvvr = -0.294;
  p.Nvrr = 0.055;
  p.Nrrr = -0.013;
  p.t_P = 0.220;
  p.w_P0 = 0.40;
  p.x_P = -0.48;
  p.k0 = 0.2931;
  p.k1 = -0.2753;
  p.k2 = -0.1385;
  p.C1 = 2.0;
  p.C2_pos = 1.6;
  p.C2_neg = 1.1;
  p.t_R = 0.387;
  p.a_H = 0.312;
  p.x_H = -0.464;
  p.gamma_R_neg = 0.395;
  p.gamma_R_pos = 0.640;
  p.l_R = -0.710;
  p.epsilon = 1.09;
  p.kappa = 0.50;
  p.f_alpha = 2.747;
  p.x_R = -0.5;
  p.gear = {units::deg(35.0), units::deg(2.32), 2.5};
  return p;
}

MmgModel::MmgModel(MmgParameters p, double n_rps) : p_(p), n_(n_rps) {
  const double half = 0.5 * p_.rho * p_.L * p_.L * p_.d;
  m_ = p_.rho * p_.displacement_m3;
  mx_ = half * p_.mx;
  my_ = half * p_.my;
  Iz_ = m_ * (0.25 * p_.L) * (0.25 * p_.L);  // k_zz = 0.25 L (Yasukawa & Yoshimura 2015)
  Jz_ = half * p_.L * p_.L * p_.Jz;
}

namespace {

struct Forces {
  double X, Y, N;
};

/// The hull, propeller and rudder forces; *rudder_only, if set, gets the rudder's alone.
Forces forces(const MmgParameters& p, double n, double u, double vm, double r, double delta,
              Forces* rudder_only = nullptr) {
  const double U = std::hypot(u, vm);
  Forces f{0, 0, 0};
  if (U < 1e-9) return f;
  const double vp = vm / U, rp = r * p.L / U;
  const double beta = std::atan2(-vm, u);
  const double q = 0.5 * p.rho * p.L * p.d * U * U;
  // Hull, eq. (9)-(10).
  f.X = q *
        (-p.R0 + p.Xvv * vp * vp + p.Xvr * vp * rp + p.Xrr * rp * rp + p.Xvvvv * vp * vp * vp * vp);
  f.Y = q * (p.Yv * vp + p.Yr * rp + p.Yvvv * vp * vp * vp + p.Yvvr * vp * vp * rp +
             p.Yvrr * vp * rp * rp + p.Yrrr * rp * rp * rp);
  f.N = q * p.L *
        (p.Nv * vp + p.Nr * rp + p.Nvvv * vp * vp * vp + p.Nvvr * vp * vp * rp +
         p.Nvrr * vp * rp * rp + p.Nrrr * rp * rp * rp);
  // Propeller, eq. (15)-(21): wake changes with the geometric inflow angle at the propeller.
  const double beta_P = beta - p.x_P * rp;
  const double C2 = beta_P > 0.0 ? p.C2_pos : p.C2_neg;
  const double w_P =
      1.0 - (1.0 - p.w_P0) * (1.0 + (1.0 - std::exp(-p.C1 * std::abs(beta_P))) * (C2 - 1.0));
  const double J = n > 0.0 ? u * (1.0 - w_P) / (n * p.D_P) : 0.0;
  const double K_T = p.k0 + p.k1 * J + p.k2 * J * J;
  f.X += (1.0 - p.t_P) * p.rho * n * n * std::pow(p.D_P, 4) * K_T;
  // Rudder, eq. (22)-(33).
  const double eta = p.D_P / p.H_R;
  const double slip = J > 1e-9 ? std::sqrt(1.0 + 8.0 * K_T / (units::kPi * J * J)) - 1.0 : 0.0;
  const double u_R = p.epsilon * u * (1.0 - w_P) *
                     std::sqrt(eta * std::pow(1.0 + p.kappa * slip, 2) + (1.0 - eta));
  const double beta_R = beta - p.l_R * rp;
  const double gamma_R = beta_R < 0.0 ? p.gamma_R_neg : p.gamma_R_pos;
  const double v_R = U * gamma_R * beta_R;
  const double U_R2 = u_R * u_R + v_R * v_R;
  const double alpha_R = delta - std::atan2(v_R, u_R);
  const double F_N = 0.5 * p.rho * p.A_R * U_R2 * p.f_alpha * std::sin(alpha_R);
  const Forces rudder{-(1.0 - p.t_R) * F_N * std::sin(delta),
                      -(1.0 + p.a_H) * F_N * std::cos(delta),
                      -(p.x_R * p.L + p.a_H * p.x_H * p.L) * F_N * std::cos(delta)};
  f.X += rudder.X;
  f.Y += rudder.Y;
  f.N += rudder.N;
  if (rudder_only) *rudder_only = rudder;
  return f;
}

}  // namespace

ship::Ship MmgModel::linearised_ship(double U, bool include_xG) const {
  ship::Ship s;
  ship::Particulars& q = s.particulars;
  q.name = "kvlcc2-linearised";
  q.length_m = p_.L;
  q.beam_m = p_.B;
  q.draft_m = p_.d;
  q.displacement_m3 = p_.displacement_m3;
  q.block_coefficient = p_.displacement_m3 / (p_.L * p_.B * p_.d);
  q.design_speed_mps = U;
  q.rudder = {p_.A_R, p_.H_R, p_.gear.max_rad, p_.gear.rate_rad_s, p_.gear.time_constant_s};
  const double hv = 1e-4 * U, hr = 1e-4 * U / p_.L, hd = 1e-4;
  Forces v1r, v0r, r1r, r0r;  // the rudder's own share
  const Forces v1 = forces(p_, n_, U, hv, 0, 0, &v1r), v0 = forces(p_, n_, U, -hv, 0, 0, &v0r);
  const Forces r1 = forces(p_, n_, U, 0, hr, 0, &r1r), r0 = forces(p_, n_, U, 0, -hr, 0, &r0r);
  const Forces d1 = forces(p_, n_, U, 0, 0, hd), d0 = forces(p_, n_, U, 0, 0, -hd);
  const double qf = 0.5 * p_.rho * p_.L * p_.d * U * U, qm = qf * p_.L;
  // ∂F/∂v' = U ∂F/∂v, ∂F/∂r' = (U/L) ∂F/∂r.
  ship::Derivatives& d = s.derivatives;
  d.Yv = (v1.Y - v0.Y) / (2 * hv) * U / qf;
  d.Nv = (v1.N - v0.N) / (2 * hv) * U / qm;
  d.Yr = (r1.Y - r0.Y) / (2 * hr) * (U / p_.L) / qf;
  d.Nr = (r1.N - r0.N) / (2 * hr) * (U / p_.L) / qm;
  d.rudder.Yv = (v1r.Y - v0r.Y) / (2 * hv) * U / qf;
  d.rudder.Nv = (v1r.N - v0r.N) / (2 * hv) * U / qm;
  d.rudder.Yr = (r1r.Y - r0r.Y) / (2 * hr) * (U / p_.L) / qf;
  d.rudder.Nr = (r1r.N - r0r.N) / (2 * hr) * (U / p_.L) / qm;
  d.Ydelta = (d1.Y - d0.Y) / (2 * hd) / qf;
  d.Ndelta = (d1.N - d0.N) / (2 * hd) / qm;
  d.m = ship::nondimensional_mass(q);
  d.mx = p_.mx;
  d.my = p_.my;
  d.Izz = d.m / 16.0;
  d.Jzz = p_.Jz;
  d.xG = include_xG ? p_.x_G / p_.L : 0.0;
  d.nonlinear = ship::kijima1990_nonlinear(q);
  // The surge equation's terms and the propulsion: the same model's (YY2015 Tables 2-3).
  s.surge = {p_.R0, p_.Xvv, p_.Xvr, p_.Xrr, p_.Xvvvv};
  ship::Propulsion& pr = s.propulsion;
  pr.diameter_m = p_.D_P;
  pr.wake_fraction = p_.w_P0;
  pr.thrust_deduction = p_.t_P;
  pr.kt0 = p_.k0;
  pr.kt1 = p_.k1;
  pr.kt2 = p_.k2;
  pr.rudder_wake_ratio = p_.epsilon;
  pr.slipstream_factor = p_.kappa;
  pr.rudder_drag_deduction = p_.t_R;
  pr.hull_rudder_interaction = p_.a_H;
  pr.flow_straightening = 0.5 * (p_.gamma_R_neg + p_.gamma_R_pos);
  pr.rudder_lever = p_.l_R;
  s.method = ship::DerivativeMethod::explicit_values;
  // The linear terms already hold the rudder's share (d.rudder); complete_ship keeps it as it is.
  s.rudder_inflow_ratio = ship::rudder_inflow_mps(q, pr, U, n_) / U;
  s.estimated = {std::string("derivatives linearised from the MMG KVLCC2 model; ") +
                 (include_xG ? "x_G = 11.2 m" : "x_G neglected")};
  return s;
}

double MmgModel::propeller_for_speed(const MmgParameters& p, double speed_mps) {
  double lo = 0.0, hi = 20.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (forces(p, mid, speed_mps, 0.0, 0.0, 0.0).X < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ShipState MmgModel::rate(const ShipState& s, double order) const {
  const Forces f = forces(p_, n_, s.u_mps, s.v_mps, s.r_radps, s.delta_rad);
  const double u = s.u_mps, v = s.v_mps, r = s.r_radps, xG = p_.x_G;
  // Eq. (4) at midship: the x_G terms couple sway and yaw.
  const double a11 = m_ + my_, a12 = xG * m_, a22 = Iz_ + xG * xG * m_ + Jz_;
  const double b1 = f.Y - (m_ + mx_) * u * r, b2 = f.N - xG * m_ * u * r;
  const double det = a11 * a22 - a12 * a12;
  ShipState d;
  d.u_mps = (f.X + (m_ + my_) * v * r + xG * m_ * r * r) / (m_ + mx_);
  d.v_mps = (a22 * b1 - a12 * b2) / det;
  d.r_radps = (a11 * b2 - a12 * b1) / det;
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  d.x_W_m = u * c - v * sn;
  d.y_W_m = u * sn + v * c;
  d.psi_rad = r;
  d.delta_rad = p_.gear.rudder_rate(s.delta_rad, order);
  d.t_s = 1.0;
  return d;
}

ShipState MmgModel::rk4_step(const ShipState& s, double order, double h) const {
  const auto add = [](const ShipState& a, const ShipState& k, double w) {
    ShipState o = a;
    o.t_s += w * k.t_s;
    o.x_W_m += w * k.x_W_m;
    o.y_W_m += w * k.y_W_m;
    o.psi_rad += w * k.psi_rad;
    o.u_mps += w * k.u_mps;
    o.v_mps += w * k.v_mps;
    o.r_radps += w * k.r_radps;
    o.delta_rad += w * k.delta_rad;
    return o;
  };
  const ShipState k1 = rate(s, order), k2 = rate(add(s, k1, h / 2), order),
                  k3 = rate(add(s, k2, h / 2), order), k4 = rate(add(s, k3, h), order);
  ShipState o = add(s, k1, h / 6);
  o = add(o, k2, h / 3);
  o = add(o, k3, h / 3);
  o = add(o, k4, h / 6);
  o.delta_rad = std::fmax(-p_.gear.max_rad, std::fmin(p_.gear.max_rad, o.delta_rad));
  return o;
}

}  // namespace dqsd::motion
