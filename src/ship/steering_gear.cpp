#include "dqsd/ship/steering_gear.hpp"

#include <algorithm>
#include <cmath>

namespace dqsd::ship {

double SteeringGear::rudder_rate(double delta, double delta_order) const {
  const double order = std::clamp(delta_order, -max_rad, max_rad);
  return std::clamp((order - delta) / time_constant_s, -rate_rad_s, rate_rad_s);  // eq. (13)
}

double SteeringGear::rudder_time_t1(double delta0_rad) const {
  const double d0 = std::min(std::abs(delta0_rad), max_rad);
  if (d0 <= rate_rad_s * time_constant_s) return 2.0 * time_constant_s;
  const double t_a = d0 / rate_rad_s - time_constant_s;
  const double half = t_a - rate_rad_s * t_a * t_a / (2.0 * d0) +
                      rate_rad_s * time_constant_s * time_constant_s / d0;
  return 2.0 * half;
}

}  // namespace dqsd::ship
