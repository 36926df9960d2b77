#include "dqsd/domain/wang_qsd.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dqsd::domain {

WangGains wang_gains(double speed_kn) {
  if (!std::isfinite(speed_kn) || speed_kn <= 0.0) {
    throw std::invalid_argument("eq. (5) needs a speed > 0 kn, got " + std::to_string(speed_kn));
  }
  const double lg_v = std::log10(speed_kn);
  return {std::pow(10.0, 0.3591 * lg_v + 0.0952),   // eq. (5), k_AD
          std::pow(10.0, 0.5441 * lg_v - 0.0795)};  // eq. (5), k_DT
}

Radii wang_radii(double length_m, double speed_kn) {
  if (!std::isfinite(length_m) || length_m <= 0.0) {
    throw std::invalid_argument("eq. (4) needs a length > 0 m, got " + std::to_string(length_m));
  }
  const WangGains g = wang_gains(speed_kn);
  const double s = std::sqrt(g.k_ad * g.k_ad + 0.25 * g.k_dt * g.k_dt);
  return {(1.0 + 1.34 * s) * length_m,        // eq. (4) R_fore
          (1.0 + 0.67 * s) * length_m,        // eq. (4) R_aft
          (0.2 + g.k_dt) * length_m,          // eq. (4) R_starb
          (0.2 + 0.75 * g.k_dt) * length_m};  // eq. (4) R_port
}

}  // namespace dqsd::domain
