#pragma once
// Wang (2010) QSD parameters: eq. (4)-(5).
#include "dqsd/domain/qsd.hpp"

namespace dqsd::domain {

/// Advance and tactical-diameter gains of eq. (5): k_AD = A_D/L, k_DT = D_T/L, own speed in knots
/// (the regression is in knots; lg is log10).
struct WangGains {
  double k_ad = 0.0;
  double k_dt = 0.0;
};
WangGains wang_gains(double speed_kn);

/// The radii of eq. (4) for a ship of length_m at speed_kn (> 0).
Radii wang_radii(double length_m, double speed_kn);

}  // namespace dqsd::domain
