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
  // Eq. (8) with x_G (Yasukawa & Yoshimura 2015, eq. 4) in non-dimensional time t' = t V / L:
  // M (v̇', ṙ') = A (v', r') + b δ, M = [m'+m'_y, x'_G m'; x'_G m', I'+J'+x'_G² m'],
  // A = [Y'_v, Y'_r - m' - m'_x; N'_v, N'_r - x'_G m'], b = (Y'_δ, N'_δ). With x_G = 0 this is
  // the printed eq. (10): det(sM - A) = det M s² - (M11 A22 + M22 A11 - M12 (A12 + A21)) s + C'.
  const double M11 = d.m + d.my, M12 = d.xG * d.m, M22 = d.Izz + d.Jzz + d.xG * d.xG * d.m;
  const double A11 = d.Yv, A12 = d.Yr - (d.m + d.mx), A21 = d.Nv, A22 = d.Nr - d.xG * d.m;
  const double c = d.stability_index();                   // eq. (10), C' = det A
  const double k_num = A21 * d.Ydelta - A11 * d.Ndelta;   // eq. (10), K numerator
  const double kv_num = A12 * d.Ndelta - A22 * d.Ydelta;  // corrected K_v numerator

  NomotoParameters n;
  n.stability_index = c;
  n.T1T2_s2 = tau * tau * (M11 * M22 - M12 * M12) / c;                      // eq. (10)
  n.T1_plus_T2_s = tau * -(M11 * A22 + M22 * A11 - M12 * (A12 + A21)) / c;  // eq. (10)
  n.K_per_s = k_num / (tau * c);                                            // eq. (10)
  n.T3_s = tau * (M11 * d.Ndelta - M12 * d.Ydelta) / k_num;                 // eq. (10)
  n.Kv_mps = speed_mps * kv_num / c;                                        // §5.3
  n.T3v_s = tau * (M22 * d.Ydelta - M12 * d.Ndelta) / kv_num;               // §5.3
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
