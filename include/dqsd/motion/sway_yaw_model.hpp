#pragma once
// The ship's yaw model: the linear sway-yaw pair of eq. (8), whose transfer functions are the
// second-order Nomoto model of eq. (9)-(10), plus the steering gear of eq. (13) and, optionally,
// Kijima's second-order hull terms for course-unstable ships (DESIGN.md §5.7).
#include <algorithm>
#include <cmath>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/ship/ship.hpp"
#include "dqsd/ship/steering_gear.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {

/// Time derivative of the integrated part of ShipState.
struct StateRate {
  double x_W_mps = 0.0, y_W_mps = 0.0, psi_radps = 0.0;
  double u_mps2 = 0.0, v_mps2 = 0.0, r_radps2 = 0.0, delta_radps = 0.0;
};

enum class YawTerms { linear, with_nonlinear };

/// held: the surge speed of the state never changes and eq. (8) is taken at the model's speed
/// (the paper's model). free: the surge equation of the MMG method (Yasukawa & Yoshimura 2015,
/// eq. 4, 8, 9, 20, 29) with the propeller at the revolutions that hold the model's speed on a
/// straight course; the sway-yaw forces are those of eq. (8) at the current speed.
enum class SurgeMode { held, free };

/// Immutable model whose propeller holds speed_mps on a straight course. With U the speed,
/// v' = v/U, r' = r L/U, and the forces on ½ρL²d (sway, surge) and ½ρL⁴d (yaw):
///   M (v̇, ṙ) = (F_Y, F_N),  M = [m'+m'_y, x'_G m' L; x'_G m'/L, I'_zz+J'_zz+x'_G² m']   eq. (8) +
///   x_G F_Y = (U²/L) [Y'_v,h v' + Y'_r,h r' + Y'_NL] + Y_R - (m' + m'_x) u r F_N = (U²/L²) [N'_v,h
///   v' + N'_r,h r' + N'_NL] + N_R - (x'_G m'/L) u r (m' + m'_x) u̇ = (U²/L) X'_H(v', r') + X_P +
///   X_R + (m' + m'_y) v r + x'_G m' L r²   (free only)
/// The rudder's forces go with its inflow u_R (propulsion.hpp), q = u_R / u_R0 its ratio to the
/// straight-course inflow at the model's speed U0:
///   Y_R = (U0² q² Y'_δ δ + U0 q U (Y'_vR v' + Y'_rR r')) / L, N_R likewise over L²,
///   X_R = (1 - t_R) Y_R sin δ / (1 + a_H) (the normal force's drag, F_N = -Y_R / (1 + a_H)),
///   X_P = (1 - t_P) ρ n² D_P⁴ K_T(J) / (½ρL²d), J = u (1 - w_P) / (n D_P).
/// Held, q = 1 and U = U0, and the two rudder terms join the hull's: eq. (8) exactly.
/// Y'_NL, N'_NL are the Kijima terms of ship::NonlinearDerivatives (zero for YawTerms::linear).
/// ẋ = u cos ψ - v sin ψ,  ẏ = u sin ψ + v cos ψ,  ψ̇ = r,  δ̇ from eq. (13).
class SwayYawModel {
 public:
  SwayYawModel(const ship::Ship& ship, double speed_mps, YawTerms terms,
               SurgeMode surge = SurgeMode::held);

  StateRate rate(const ShipState& s, double delta_order_rad) const {
    return rate(s, delta_order_rad, std::cos(s.psi_rad), std::sin(s.psi_rad));
  }
  /// The same with cos ψ and sin ψ given (the propagator computes them once per step).
  StateRate rate(const ShipState& s, double delta_order_rad, double cos_psi, double sin_psi) const {
    return surge_ == SurgeMode::free
               ? rate_of<SurgeMode::free>(s, delta_order_rad, cos_psi, sin_psi)
               : rate_of<SurgeMode::held>(s, delta_order_rad, cos_psi, sin_psi);
  }
  /// The same for a known surge mode (the propagator's inner loop is compiled once for each).
  /// GCC 12 inlines the held model's and calls the free model's out of line (the definition's
  /// always_inline is not honoured without the attribute on this declaration too; with it, the
  /// RK4 step measured slower for both modes: 57/77/117 ns against 45/60/115 ns).
  template <SurgeMode M>
  StateRate rate_of(const ShipState& s, double delta_order_rad, double cos_psi,
                    double sin_psi) const;

  /// The terms a ship needs: with the surge free, always the nonlinear ones (speed loss makes r'
  /// large in every hard turn, where the linear model alone would spin the ship on the spot);
  /// with the surge held, linear if the linear model is course-stable at this speed, else with
  /// the nonlinear terms.
  static YawTerms terms_for(const ship::Ship& ship, double speed_mps,
                            SurgeMode surge = SurgeMode::held);

  /// The ship's model at speed_mps with the terms of terms_for().
  static SwayYawModel of(const ship::Ship& ship, double speed_mps, SurgeMode surge) {
    return SwayYawModel(ship, speed_mps, terms_for(ship, speed_mps, surge), surge);
  }

  double speed_mps() const { return speed_; }
  YawTerms terms() const { return terms_; }
  SurgeMode surge() const { return surge_; }
  const ship::SteeringGear& gear() const { return gear_; }
  double revolutions_rps() const { return n_rps_; }

  /// The sway and yaw accelerations of the held model (with the Kijima terms if selected),
  /// written once for any scalar: double here, the smoother's derivative scalar in src/smooth.
  template <class T>
  void accelerations(const T& v_mps, const T& r_radps, const T& delta_rad, T* v_mps2,
                     T* r_radps2) const;

  /// The free model's surge, sway and yaw accelerations (header), for any scalar: double here,
  /// the smoother's derivative scalar in src/smooth.
  template <class T>
  void free_rates(const T& u_mps, const T& v_mps, const T& r_radps, const T& delta_rad, T* u_mps2,
                  T* v_mps2, T* r_radps2) const;

 private:
  double speed_, length_;
  YawTerms terms_;
  SurgeMode surge_;
  ship::SteeringGear gear_;
  ship::Derivatives d_;
  double inv_speed_, inv_length_, length_over_speed_,
      inv_time_constant_;  // divisions kept off the hot path
  // M⁻¹ times the force scales of the held model: v̇ = a11 Y' + a12 N', ṙ = a21 Y' + a22 N'.
  double a11_, a12_, a21_, a22_;
  // The free model: M⁻¹, hull-only linear terms, rudder, propeller and surge constants.
  double mi11_, mi12_, mi21_, mi22_;
  double Yv_h_, Yr_h_, Nv_h_, Nr_h_;
  double centrifugal_y_, centrifugal_n_, surge_mass_inv_, surge_vr_, surge_rr_;
  ship::SurgeDerivatives x_;
  double n_rps_ = 0.0, wake_keep_, kappa_, thrust_scale_;
  double kt0_, kt_u1_, kt_u2_, slip_u0_, slip_u1_, slip_u2_, q2_u0_, q2_u1_, q2_u2_, q2_us_;
  double rudder_drag_, rudder_v_, rudder_r_, rudder_u_;
  bool rudder_share_ = false;
};

template <class T>
[[gnu::always_inline]] inline void SwayYawModel::accelerations(const T& v_mps, const T& r_radps,
                                                               const T& delta_rad, T* v_mps2,
                                                               T* r_radps2) const {
  using std::abs;
  const T vp = v_mps * inv_speed_;            // v'
  const T rp = r_radps * length_over_speed_;  // r'
  T Y = d_.Yv * vp + (d_.Yr - d_.m - d_.mx) * rp + d_.Ydelta * delta_rad;
  T N = d_.Nv * vp + (d_.Nr - d_.xG * d_.m) * rp + d_.Ndelta * delta_rad;
  if (terms_ == YawTerms::with_nonlinear) {
    const ship::NonlinearDerivatives& n = d_.nonlinear;
    const T b = -1.0 * vp;  // drift angle β = -v' (Kijima's form)
    const T bb = b * abs(b), rr = rp * abs(rp);
    Y = Y + n.Y_bb * bb + n.Y_rr * rr + (n.Y_bbr * b + n.Y_brr * rp) * b * rp;
    N = N + n.N_bb * bb + n.N_rr * rr + (n.N_bbr * b + n.N_brr * rp) * b * rp;
  }
  *v_mps2 = a11_ * Y + a12_ * N;
  *r_radps2 = a21_ * Y + a22_ * N;
}

// Forced inline: the propagator's inner loop (benchmarks/motion); left to itself, GCC 12 calls
// it out of line and the RK4 step takes twice as long.
template <SurgeMode M>
[[gnu::always_inline]] inline StateRate SwayYawModel::rate_of(const ShipState& s,
                                                              double delta_order_rad, double c,
                                                              double sn) const {
  StateRate out;
  out.x_W_mps = s.u_mps * c - s.v_mps * sn;
  out.y_W_mps = s.u_mps * sn + s.v_mps * c;
  out.psi_radps = s.r_radps;
  if constexpr (M == SurgeMode::free) {
    free_rates(s.u_mps, s.v_mps, s.r_radps, s.delta_rad, &out.u_mps2, &out.v_mps2, &out.r_radps2);
  } else {
    accelerations(s.v_mps, s.r_radps, s.delta_rad, &out.v_mps2, &out.r_radps2);
  }
  // Eq. (13) as in SteeringGear::rudder_rate, with the division by T_E precomputed.
  const double order = std::clamp(delta_order_rad, -gear_.max_rad, gear_.max_rad);
  out.delta_radps =
      std::clamp((order - s.delta_rad) * inv_time_constant_, -gear_.rate_rad_s, gear_.rate_rad_s);
  return out;
}

// The forces of the header multiplied out (v' U = v, r' U = r L, β = -v'), so that U enters only
// where it must: U in the linear hull terms, 1/U in Kijima's cubic ones, 1/U² in X'_vvvv. U = √U²
// and 1/U² are independent (the square root and the division overlap in the pipeline).
template <class T>
[[gnu::always_inline]] inline void SwayYawModel::free_rates(const T& u, const T& v, const T& r,
                                                            const T& delta, T* u_mps2, T* v_mps2,
                                                            T* r_radps2) const {
  using std::abs;
  using std::sqrt;
  const double L = length_, inv_L = inv_length_, inv_L2 = inv_length_ * inv_length_;
  const T U2 = u * u + v * v + 1e-12;  // never 0 (a ship at rest), 1e-16 of U² at sea
  const T U = sqrt(U2), inv_U2 = 1.0 / U2;
  const T Lr = L * r;
  T Yh = U * (Yv_h_ * v + Yr_h_ * Lr),
    Nh = U * (Nv_h_ * v + Nr_h_ * Lr);  // U² × (linear in v', r')
  if (terms_ == YawTerms::with_nonlinear) {
    const ship::NonlinearDerivatives& n = d_.nonlinear;
    const T vv = v * abs(v), rr = Lr * abs(Lr),
            cross = (-1.0 * v) * Lr * (U * inv_U2);  // U² β r' / U
    Yh = Yh - n.Y_bb * vv + n.Y_rr * rr + (n.Y_brr * Lr - n.Y_bbr * v) * cross;
    Nh = Nh - n.N_bb * vv + n.N_rr * rr + (n.N_brr * Lr - n.N_bbr * v) * cross;
  }
  // Propeller at n (YY2015 eq. 20-21) and the rudder inflow (eq. 31-32, actuator-disc form). With
  // u_a = u (1 - w_P) and J = u_a / (n D_P), K_T and the slipstream's u_a² + 8 K_T n² D_P² / π are
  // quadratics in u; (u_R / u_R0)² = η (ε(1-κ) u_a + κ √slipstream)² + (1-η) ε² u_a² multiplied
  // out is a quadratic in u plus a term in u √slipstream (coefficients in the constructor), so the
  // square root is the only step between u and the rudder force.
  const T kt = (kt_u2_ * u + kt_u1_) * u + kt0_;
  const T slip = sqrt((slip_u2_ * u + slip_u1_) * u + slip_u0_);
  const T q2 = ((q2_u2_ * u + q2_u1_) * u + q2_u0_) + (q2_us_ * u) * slip;  // (u_R / u_R0)²
  const T ur = u * r;
  // Eq. (8) solved: M⁻¹ (hull and centrifugal forces) plus M⁻¹ (Y_R, N_R), whose rudder part is
  // (M⁻¹ (Y'_δ, N'_δ) U0²) δ q2 (the products taken in the constructor).
  const T FY = Yh * inv_L - centrifugal_y_ * ur;
  const T FN = Nh * inv_L2 - centrifugal_n_ * ur;
  const T dq2 = delta * q2;
  *v_mps2 = (mi11_ * FY + mi12_ * FN) + rudder_v_ * dq2;
  *r_radps2 = (mi21_ * FY + mi22_ * FN) + rudder_r_ * dq2;
  // Surge (YY2015 eq. 4 and 9): hull, propeller thrust, rudder drag (F_N = -Y_R / (1 + a_H)),
  // centrifugal; sin δ by its Taylor series to δ⁵ (error < 1e-5 up to 40°).
  const T v2 = v * v;
  const T XH = inv_L * (x_.Xvv * v2 + x_.Xvr * v * Lr + x_.Xrr * Lr * Lr +
                        x_.Xvvvv * v2 * v2 * inv_U2 - x_.R0 * U2);
  const T d2 = delta * delta;
  const T sin_delta = delta * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0)));
  *u_mps2 = surge_mass_inv_ * (XH + thrust_scale_ * kt + surge_vr_ * v * r + surge_rr_ * r * r) +
            rudder_u_ * (dq2 * sin_delta);
  if (rudder_share_) {
    // The rudder's damping share (the flow straightening of its inflow angle): in Y_R and N_R, and
    // in F_N, so in the rudder drag as well.
    const T lin = speed_ * sqrt(q2);  // U0 q: the rudder's damping goes with u_R U (v' U = v)
    const T YRl = lin * (d_.rudder.Yv * v + d_.rudder.Yr * Lr) * inv_L;
    const T NRl = lin * (d_.rudder.Nv * v + d_.rudder.Nr * Lr) * inv_L2;
    *v_mps2 = *v_mps2 + (mi11_ * YRl + mi12_ * NRl);
    *r_radps2 = *r_radps2 + (mi21_ * YRl + mi22_ * NRl);
    *u_mps2 = *u_mps2 + (surge_mass_inv_ * rudder_drag_) * (YRl * sin_delta);
  }
}

}  // namespace dqsd::motion
