// The MMG reference model (KVLCC2, Yasukawa & Yoshimura 2015) and the Nomoto parameters derived
// for the same hull.
#include "dqsd/motion/mmg_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/motion/zigzag.hpp"
#include "dqsd/ship/nomoto.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {
namespace {

constexpr double kKnot = dqsd::units::kKnot_mps;
constexpr double kDeg = dqsd::units::kDegree_rad;
const double kV = 15.5 * kKnot;

MmgModel kvlcc2() {
  const MmgParameters p = MmgParameters::kvlcc2();
  return MmgModel(p, MmgModel::propeller_for_speed(p, kV));
}

TEST(Mmg, PropellerSpeedHoldsTheApproachSpeed) {
  const MmgModel m = kvlcc2();
  ShipState s;
  s.u_mps = kV;
  for (int i = 0; i < 1200; ++i) s = m.rk4_step(s, 0.0, 0.5);
  EXPECT_NEAR(s.u_mps, kV, 1e-6 * kV);
  EXPECT_NEAR(s.psi_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.x_W_m, kV * 600.0, 1e-3);
}

TEST(Mmg, TurningCircleLosesSpeedAndMeetsTheImoCriteria) {
  const MmgModel m = kvlcc2();
  const double L = m.parameters().L;
  ShipState start;
  start.u_mps = kV;
  const StepFunction step = [&m](const ShipState& s, double d, double dt) {
    return m.rk4_step(s, d, dt);
  };
  const TurningCircle stbd = simulate_turn(step, start, 35 * kDeg),
                      port = simulate_turn(step, start, -35 * kDeg);
  ASSERT_TRUE(stbd.completed);
  EXPECT_LE(stbd.advance_m, 4.5 * L);
  EXPECT_LE(stbd.tactical_diameter_m, 5.0 * L);
  // The propeller's wake and the rudder's flow straightening differ with the drift's sign
  // (C2, γ_R): port and starboard turns differ a little, not much.
  EXPECT_NEAR(port.advance_m / stbd.advance_m, 1.0, 0.05);
  ShipState s = start;
  for (int i = 0; i < 2400; ++i) s = m.rk4_step(s, 35 * kDeg, 0.5);
  EXPECT_LT(s.u_mps, 0.7 * kV);  // a full-form ship loses speed in a hard turn
}

TEST(Mmg, Eq10ParametersOfTheLinearisedHullMatchAStateSpaceLinearisation) {
  // Two routes to the same linear dynamics: (a) the non-dimensional derivatives of the MMG forces
  // through eq. (10) with x_G (nomoto.cpp); (b) the Jacobian of the MMG model's (v̇, ṙ) in
  // (v, r, δ). Both with x_G = 0 and with KVLCC2's own x_G = 11.2 m (0.035 L), which changes the
  // marginal stability index C' several-fold.
  for (const double xG : {0.0, 11.2}) {
    SCOPED_TRACE(xG);
    MmgParameters p = MmgParameters::kvlcc2();
    p.x_G = xG;
    const MmgModel m(p, MmgModel::propeller_for_speed(p, kV));
    const ship::Ship lin = m.linearised_ship(kV);
    const ship::NomotoParameters n =
        ship::nomoto_parameters(lin.derivatives, lin.particulars.length_m, kV);
    ShipState s;
    s.u_mps = kV;
    const double hv = 1e-4, hr = 1e-6, hd = 1e-4;
    const auto d = [&](auto set) {
      ShipState a = s, b = s;
      set(a, +1.0);
      set(b, -1.0);
      const ShipState ra = m.rate(a, a.delta_rad), rb = m.rate(b, b.delta_rad);
      return std::pair<double, double>((ra.v_mps - rb.v_mps), (ra.r_radps - rb.r_radps));
    };
    const auto [a11, a21] = d([&](ShipState& x, double sg) { x.v_mps = sg * hv; });
    const auto [a12, a22] = d([&](ShipState& x, double sg) { x.r_radps = sg * hr; });
    const auto [b1, b2] = d([&](ShipState& x, double sg) { x.delta_rad = sg * hd; });
    const double A11 = a11 / (2 * hv), A21 = a21 / (2 * hv), A12 = a12 / (2 * hr),
                 A22 = a22 / (2 * hr);
    const double B1 = b1 / (2 * hd), B2 = b2 / (2 * hd);
    const double det = A11 * A22 - A12 * A21, tr = A11 + A22;
    const double T1T2 = 1.0 / det, T1pT2 = -tr / det;
    const double K = -(-A21 * B1 + A11 * B2) / det;  // r_ss / δ = [-A⁻¹ B]_r
    // All three divide by C' = det A: with x_G it is several times smaller, and the central
    // differences' relative error in it grows as much (4e-4 measured).
    const double tol = xG == 0.0 ? 1e-4 : 1e-3;
    EXPECT_NEAR(n.T1T2_s2 / T1T2, 1.0, tol);
    EXPECT_NEAR(n.T1_plus_T2_s / T1pT2, 1.0, tol);
    EXPECT_NEAR(n.K_per_s / K, 1.0, tol);
    EXPECT_FALSE(n.course_stable());  // KVLCC2 is known to be marginally course-unstable
  }
}

TEST(Mmg, ZigZagCompletesWithPlausibleOvershoots) {
  const MmgModel m = kvlcc2();
  ShipState start;
  start.u_mps = kV;
  const StepFunction step = [&m](const ShipState& s, double d, double dt) {
    return m.rk4_step(s, d, dt);
  };
  const ZigZag z10 = simulate_zigzag(step, start, 10 * kDeg, 10 * kDeg),
               z20 = simulate_zigzag(step, start, 20 * kDeg, 20 * kDeg);
  ASSERT_TRUE(z10.completed);
  ASSERT_TRUE(z20.completed);
  EXPECT_GT(z10.overshoot1_rad, 0.0);
  EXPECT_GT(z20.overshoot1_rad, z10.overshoot1_rad);
  EXPECT_LT(z10.overshoot1_rad,
            20 * kDeg);  // IMO MSC.137(76) for L/V >= 30 s: first overshoot <= 20°
}

}  // namespace
}  // namespace dqsd::motion
