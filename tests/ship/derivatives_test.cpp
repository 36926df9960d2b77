// The regressions of Kijima (1990) and Clarke (1983) against a published tank test.
#include "dqsd/ship/derivatives.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/ship/ship.hpp"
#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace dqsd::ship {
namespace {

// KVLCC2 (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20, Table 2-3): L 320 m, B 58 m,
// d 20.8 m, C_b 0.810, ∇ 312 600 m³; captive-model derivatives in the MMG convention:
// Y'_v = -0.315, Y'_r = 0.083, N'_v = -0.137, N'_r = -0.049, m'_x = 0.022, m'_y = 0.223,
// J'_z = 0.011. A regression is a fit over many hulls: agreement within its scatter is expected,
// not equality. The tolerances below are what each formula achieves on this hull.
Particulars kvlcc2() {
  return {"kvlcc2",
          320.0,
          58.0,
          20.8,
          312600.0,
          0.810,
          15.5 * dqsd::units::kKnot_mps,
          {136.7, 15.8, dqsd::units::deg(35.0), dqsd::units::deg(2.32), 2.5}};
}

void expect_within(double value, double reference, double relative, const char* what) {
  EXPECT_NEAR(value, reference, relative * std::abs(reference)) << what;
}

TEST(Derivatives, Kijima1990AgainstKvlcc2TankTests) {
  const Derivatives d = kijima1990(kvlcc2());
  expect_within(d.Yv, -0.315, 0.32, "Yv");  // the regression over-predicts sway damping
  expect_within(d.Yr, 0.083, 0.10, "Yr");
  expect_within(d.Nv, -0.137, 0.06, "Nv");
  expect_within(d.Nr, -0.049, 0.10, "Nr");
}

TEST(Derivatives, Clarke1983AgainstKvlcc2TankTests) {
  const Derivatives d = clarke1983(kvlcc2());
  expect_within(d.Yv, -0.315, 0.25, "Yv");
  expect_within(d.Yr, 0.083, 0.22, "Yr");
  expect_within(d.Nv, -0.137, 0.30, "Nv");
  expect_within(d.Nr, -0.049, 0.20, "Nr");
  expect_within(d.my, 0.223, 0.10, "my");
  expect_within(d.Jzz, 0.011, 0.16, "Jzz");
}

TEST(Derivatives, NonDimensionalMassOfTheTable1Tanker) {
  // m' = 2∇/(L²d) = 2 * 220000 / (304.8² * 18.46) = 0.25657.
  const Ship s = preset("esso-osaka");
  EXPECT_NEAR(s.derivatives.m, 0.25657, 1e-5);
  EXPECT_NEAR(s.derivatives.Izz, 0.25657 / 16.0, 1e-6);
}

TEST(Derivatives, GeometricallySimilarHullsHaveEqualNonDimensionalDerivatives) {
  Particulars small = kvlcc2();
  Particulars big = small;
  const double scale = 2.5;
  big.length_m *= scale;
  big.beam_m *= scale;
  big.draft_m *= scale;
  big.displacement_m3 *= scale * scale * scale;
  big.rudder.area_m2 *= scale * scale;
  big.rudder.height_m *= scale;
  for (auto f : {kijima1990, clarke1983}) {
    const Derivatives a = f(small), b = f(big);
    EXPECT_NEAR(a.m, b.m, 1e-12);
    EXPECT_NEAR(a.Yv, b.Yv, 1e-12);
    EXPECT_NEAR(a.Nr, b.Nr, 1e-12);
    EXPECT_NEAR(a.Ndelta, b.Ndelta, 1e-12);
    EXPECT_NEAR(a.nonlinear.N_bbr, b.nonlinear.N_bbr, 1e-12);
  }
}

TEST(Derivatives, RudderSignConventionTurnsToStarboardForPositiveDelta) {
  const Derivatives d = kijima1990(kvlcc2());
  EXPECT_LT(d.Ydelta, 0.0);
  EXPECT_GT(d.Ndelta, 0.0);
}

TEST(Derivatives, BadParticularsNameTheField) {
  Particulars p = kvlcc2();
  p.draft_m = -2.0;
  try {
    kijima1990(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("draft_m"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos);
  }
  p = kvlcc2();
  p.block_coefficient = 1.3;
  EXPECT_ERROR(clarke1983(p), std::invalid_argument, "block_coefficient = 1.3", "must be <= 1");
}

}  // namespace
}  // namespace dqsd::ship
