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

}  // namespace dqsd::motion
