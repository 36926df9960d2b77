#include "dqsd/motion/sway_yaw_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dqsd/ship/nomoto.hpp"

namespace dqsd::motion {

SwayYawModel::SwayYawModel(const ship::Ship& ship, double speed_mps, YawTerms terms)
    : speed_(speed_mps),
      length_(ship.particulars.length_m),
      terms_(terms),
      gear_(ship::SteeringGear::of(ship.particulars.rudder)),
      d_(ship.derivatives) {
  if (!std::isfinite(speed_mps) || speed_mps <= 0.0) {
    throw std::invalid_argument("the sway-yaw model needs a speed > 0 m/s, got " +
                                std::to_string(speed_mps));
  }
  inv_speed_ = 1.0 / speed_;
  length_over_speed_ = length_ / speed_;
  inv_time_constant_ = 1.0 / gear_.time_constant_s;
  sway_scale_ = speed_ * speed_ / length_ / (d_.m + d_.my);
  yaw_scale_ = speed_ * speed_ / (length_ * length_) / (d_.Izz + d_.Jzz);
}

YawTerms SwayYawModel::terms_for(const ship::Ship& ship, double speed_mps) {
  const auto n = ship::nomoto_parameters(ship.derivatives, ship.particulars.length_m, speed_mps);
  return n.course_stable() ? YawTerms::linear : YawTerms::with_nonlinear;
}

StateRate SwayYawModel::rate(const ShipState& s, double delta_order_rad, double c,
                             double sn) const {
  const double vp = s.v_mps * inv_speed_;              // v'
  const double rp = s.r_radps * length_over_speed_;    // r'
  double Y = d_.Yv * vp + (d_.Yr - d_.m - d_.mx) * rp + d_.Ydelta * s.delta_rad;
  double N = d_.Nv * vp + d_.Nr * rp + d_.Ndelta * s.delta_rad;
  if (terms_ == YawTerms::with_nonlinear) {
    const ship::NonlinearDerivatives& n = d_.nonlinear;
    const double b = -vp;  // drift angle β = -v' (Kijima's form)
    const double bb = b * std::abs(b), rr = rp * std::abs(rp);
    Y += n.Y_bb * bb + n.Y_rr * rr + (n.Y_bbr * b + n.Y_brr * rp) * b * rp;
    N += n.N_bb * bb + n.N_rr * rr + (n.N_bbr * b + n.N_brr * rp) * b * rp;
  }
  StateRate out;
  out.x_W_mps = s.u_mps * c - s.v_mps * sn;
  out.y_W_mps = s.u_mps * sn + s.v_mps * c;
  out.psi_radps = s.r_radps;
  out.v_mps2 = sway_scale_ * Y;
  out.r_radps2 = yaw_scale_ * N;
  // Eq. (13) as in SteeringGear::rudder_rate, with the division by T_E precomputed.
  const double order = std::clamp(delta_order_rad, -gear_.max_rad, gear_.max_rad);
  out.delta_radps =
      std::clamp((order - s.delta_rad) * inv_time_constant_, -gear_.rate_rad_s, gear_.rate_rad_s);
  return out;
}

}  // namespace dqsd::motion
