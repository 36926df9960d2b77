// Wang (2010) QSD parameters, eq. (4)-(5).
#include "dqsd/domain/wang_qsd.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "expect_error.hpp"

namespace dqsd::domain {
namespace {

TEST(WangQsd, GainsArePowerLawsInKnots) {
  // Eq. (5) is a straight line in log-log axes: slope 0.3591 for k_AD and 0.5441 for k_DT.
  const WangGains a = wang_gains(8.0), b = wang_gains(20.0);
  EXPECT_NEAR(std::log10(b.k_ad / a.k_ad) / std::log10(20.0 / 8.0), 0.3591, 1e-12);
  EXPECT_NEAR(std::log10(b.k_dt / a.k_dt) / std::log10(20.0 / 8.0), 0.5441, 1e-12);
  // At 1 kn, lg V = 0: the intercepts.
  EXPECT_NEAR(wang_gains(1.0).k_ad, std::pow(10.0, 0.0952), 1e-12);
  EXPECT_NEAR(wang_gains(1.0).k_dt, std::pow(10.0, -0.0795), 1e-12);
}

TEST(WangQsd, RadiiOfEq4) {
  const double L = 100.0;
  const Radii r = wang_radii(L, 1.0);  // k_AD = 10^0.0952, k_DT = 10^-0.0795
  const double kad = std::pow(10.0, 0.0952), kdt = std::pow(10.0, -0.0795);
  const double s = std::hypot(kad, kdt / 2.0);
  EXPECT_NEAR(r.fore_m, (1.0 + 1.34 * s) * L, 1e-9);
  EXPECT_NEAR(r.aft_m, (1.0 + 0.67 * s) * L, 1e-9);
  EXPECT_NEAR(r.starb_m, (0.2 + kdt) * L, 1e-9);
  EXPECT_NEAR(r.port_m, (0.2 + 0.75 * kdt) * L, 1e-9);
  // The radii grow with speed (the paper's Section 1 reading of eq. 4-5).
  const Radii fast = wang_radii(L, 20.0);
  EXPECT_GT(fast.fore_m, r.fore_m);
  EXPECT_GT(fast.port_m, r.port_m);
  EXPECT_ERROR(wang_radii(L, 0.0), std::invalid_argument, "speed > 0 kn", "got 0");
  EXPECT_ERROR(wang_radii(-1.0, 10.0), std::invalid_argument, "length > 0 m", "got -1");
}

}  // namespace
}  // namespace dqsd::domain
