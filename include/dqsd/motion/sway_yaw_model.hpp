#pragma once
// The ship's yaw model: the linear sway-yaw pair of eq. (8), whose transfer functions are the
// second-order Nomoto model of eq. (9)-(10), plus the steering gear of eq. (13) and, optionally,
// Kijima's second-order hull terms for course-unstable ships (DESIGN.md §5.7).
#include <algorithm>
#include <cmath>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/ship/ship.hpp"
#include "dqsd/ship/steering_gear.hpp"

namespace dqsd::motion {

/// Time derivative of the integrated part of ShipState.
struct StateRate {
  double x_W_mps = 0.0, y_W_mps = 0.0, psi_radps = 0.0;
  double v_mps2 = 0.0, r_radps2 = 0.0, delta_radps = 0.0;
};

enum class YawTerms { linear, with_nonlinear };

/// Immutable model at one surge speed. With v' = v/U, r' = r L/U:
///   (m' + m'_y) v̇ = (U²/L) [Y'_v v' + (Y'_r - m' - m'_x) r' + Y'_δ δ + Y'_NL]     eq. (8)
///   (I'_zz + J'_zz) ṙ = (U²/L²) [N'_v v' + N'_r r' + N'_δ δ + N'_NL]               eq. (8)
///   δ̇ from eq. (13);  ẋ = u cos ψ - v sin ψ,  ẏ = u sin ψ + v cos ψ,  ψ̇ = r.
/// Y'_NL, N'_NL are the Kijima terms of ship::NonlinearDerivatives (zero for YawTerms::linear).
class SwayYawModel {
 public:
  SwayYawModel(const ship::Ship& ship, double speed_mps, YawTerms terms);

  StateRate rate(const ShipState& s, double delta_order_rad) const {
    return rate(s, delta_order_rad, std::cos(s.psi_rad), std::sin(s.psi_rad));
  }
  /// The same with cos ψ and sin ψ given (the propagator computes them once per step).
  StateRate rate(const ShipState& s, double delta_order_rad, double cos_psi, double sin_psi) const;

  /// The terms a ship needs: linear if its linear model is course-stable at this speed, else
  /// with the nonlinear terms.
  static YawTerms terms_for(const ship::Ship& ship, double speed_mps);

  double speed_mps() const { return speed_; }
  YawTerms terms() const { return terms_; }
  const ship::SteeringGear& gear() const { return gear_; }

  /// The sway and yaw accelerations of eq. (8) (with the Kijima terms if selected), written once
  /// for any scalar: double here, the smoother's derivative scalar in src/smooth.
  template <class T>
  void accelerations(const T& v_mps, const T& r_radps, const T& delta_rad, T* v_mps2, T* r_radps2) const;

 private:
  double speed_, length_;
  YawTerms terms_;
  ship::SteeringGear gear_;
  ship::Derivatives d_;
  double sway_scale_, yaw_scale_;  // (U²/L)/(m'+m'_y), (U²/L²)/(I'+J')
  double inv_speed_, length_over_speed_, inv_time_constant_;  // divisions kept off the hot path
};

template <class T>
void SwayYawModel::accelerations(const T& v_mps, const T& r_radps, const T& delta_rad, T* v_mps2,
                                 T* r_radps2) const {
  using std::abs;
  const T vp = v_mps * inv_speed_;              // v'
  const T rp = r_radps * length_over_speed_;    // r'
  T Y = d_.Yv * vp + (d_.Yr - d_.m - d_.mx) * rp + d_.Ydelta * delta_rad;
  T N = d_.Nv * vp + d_.Nr * rp + d_.Ndelta * delta_rad;
  if (terms_ == YawTerms::with_nonlinear) {
    const ship::NonlinearDerivatives& n = d_.nonlinear;
    const T b = -1.0 * vp;  // drift angle β = -v' (Kijima's form)
    const T bb = b * abs(b), rr = rp * abs(rp);
    Y = Y + n.Y_bb * bb + n.Y_rr * rr + (n.Y_bbr * b + n.Y_brr * rp) * b * rp;
    N = N + n.N_bb * bb + n.N_rr * rr + (n.N_bbr * b + n.N_brr * rp) * b * rp;
  }
  *v_mps2 = sway_scale_ * Y;
  *r_radps2 = yaw_scale_ * N;
}

// Inline: the propagator's inner loop (benchmarks/motion).
inline StateRate SwayYawModel::rate(const ShipState& s, double delta_order_rad, double c,
                             double sn) const {
  StateRate out;
  out.x_W_mps = s.u_mps * c - s.v_mps * sn;
  out.y_W_mps = s.u_mps * sn + s.v_mps * c;
  out.psi_radps = s.r_radps;
  accelerations(s.v_mps, s.r_radps, s.delta_rad, &out.v_mps2, &out.r_radps2);
  // Eq. (13) as in SteeringGear::rudder_rate, with the division by T_E precomputed.
  const double order = std::clamp(delta_order_rad, -gear_.max_rad, gear_.max_rad);
  out.delta_radps =
      std::clamp((order - s.delta_rad) * inv_time_constant_, -gear_.rate_rad_s, gear_.rate_rad_s);
  return out;
}

}  // namespace dqsd::motion
