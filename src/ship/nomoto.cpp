#include "dqsd/ship/nomoto.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dqsd::ship {

NomotoParameters nomoto_parameters(const Derivatives& d, double length_m, double speed_mps) {
  if (!std::isfinite(speed_mps) || speed_mps <= 0.0) {
    throw std::invalid_argument("Nomoto parameters need a speed > 0 m/s, got " +
                                std::to_string(speed_mps));
  }
  const double tau = length_m / speed_mps;  // L/V, s
  const double mass_y = d.m + d.my;
  const double inertia = d.Izz + d.Jzz;
  const double yr_centrifugal = d.Yr - (d.m + d.mx);
  const double c = d.stability_index();                        // eq. (10), C'
  const double k_num = d.Nv * d.Ydelta - d.Ndelta * d.Yv;      // eq. (10), K numerator
  const double kv_num = d.Ndelta * yr_centrifugal - d.Ydelta * d.Nr;  // corrected K_v numerator

  NomotoParameters n;
  n.stability_index = c;
  n.T1T2_s2 = tau * tau * mass_y * inertia / c;                       // eq. (10)
  n.T1_plus_T2_s = tau * (-mass_y * d.Nr - inertia * d.Yv) / c;       // eq. (10)
  n.K_per_s = k_num / (tau * c);                                      // eq. (10)
  n.T3_s = tau * mass_y * d.Ndelta / k_num;                           // eq. (10)
  n.Kv_mps = speed_mps * kv_num / c;                                  // §5.3
  n.T3v_s = tau * d.Ydelta * inertia / kv_num;                        // §5.3
  // T1, T2: roots of T1T2 x² - (T1+T2) x + 1 = 0 in x = T.
  const double disc = n.T1_plus_T2_s * n.T1_plus_T2_s - 4.0 * n.T1T2_s2;
  n.real_time_constants = disc >= 0.0;
  if (n.real_time_constants) {
    const double s = std::sqrt(disc);
    n.T1_s = 0.5 * (n.T1_plus_T2_s + s);
    n.T2_s = 0.5 * (n.T1_plus_T2_s - s);
  } else {
    n.T1_s = n.T2_s = 0.5 * n.T1_plus_T2_s;  // real part of the complex pair
  }
  return n;
}

}  // namespace dqsd::ship
