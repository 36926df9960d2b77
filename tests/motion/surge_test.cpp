// The surge model (SurgeMode::free) against the references of the fidelity issue: the nonlinear
// tanker model of the Table 1 particulars (Van Berlekom & Goddard 1972, DESIGN.md §5.8) and the
// MMG KVLCC2 model (Yasukawa & Yoshimura 2015), an independent implementation with its own hull,
// propeller and rudder forces.
#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/motion/turning.hpp"
#include "dqsd/motion/zigzag.hpp"

namespace dqsd::motion {
namespace {

constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kDeg = M_PI / 180.0;

// The tanker at 16 kn and 30° rudder: advance ≈ 3.31 L and tactical diameter ≈ 3.27 L for the
// nonlinear model of the same particulars (DESIGN.md §5.8); within 15 % each, and the IMO
// MSC.137(76) criteria at 35° (advance ≤ 4.5 L, tactical diameter ≤ 5 L).
TEST(Surge, TankerTurnsLikeTheNonlinearModelOfItsParticulars) {
  const ship::Ship s = ship::preset("esso-osaka");
  const double L = s.particulars.length_m;
  const SwayYawModel m = SwayYawModel::of(s, 16.0 * kKnot, SurgeMode::free);
  const TurningCircle t30 = simulate_turning_circle(m, 30.0 * kDeg);
  ASSERT_TRUE(t30.completed);
  EXPECT_NEAR(t30.advance_m / L, 3.31, 0.15 * 3.31);
  EXPECT_NEAR(t30.tactical_diameter_m / L, 3.27, 0.15 * 3.27);
  EXPECT_LT(t30.speed_loss_ratio, 1.0);
  const TurningCircle t35 = simulate_turning_circle(m, 35.0 * kDeg);
  EXPECT_LE(t35.advance_m, 4.5 * L);
  EXPECT_LE(t35.tactical_diameter_m, 5.0 * L);
  EXPECT_GT(t35.time_to_180_s, t35.time_to_90_s);
}

// Nomoto + surge with the derivatives, surge terms and propulsion of the MMG KVLCC2 model against
// that model itself: tactical diameter within 10 % at 20° and 35°, the steady turn's speed within
// 10 % of the reference's, the first overshoots of the 10/10 and 20/20 zig-zags within 20 %.
TEST(Surge, MatchesTheMmgReferenceForKvlcc2) {
  const MmgParameters p = MmgParameters::kvlcc2();
  const double V = 15.5 * kKnot;
  const MmgModel mmg(p, MmgModel::propeller_for_speed(p, V));
  const ship::Ship lin = mmg.linearised_ship(V);
  const SwayYawModel nomoto = SwayYawModel::of(lin, V, SurgeMode::free);
  const StepFunction ref = [&mmg](const ShipState& s, double d, double dt) { return mmg.rk4_step(s, d, dt); };
  const StepFunction nom = [&nomoto](const ShipState& s, double d, double dt) { return rk4_step(nomoto, s, d, dt); };
  ShipState start;
  start.u_mps = V;
  for (const double deg : {20.0, 35.0}) {
    const TurningCircle a = simulate_turn(nom, start, deg * kDeg), b = simulate_turn(ref, start, deg * kDeg);
    EXPECT_NEAR(a.tactical_diameter_m / b.tactical_diameter_m, 1.0, 0.10) << deg;
    ShipState sa = start, sb = start;
    for (double t = 0.0; t < 1800.0; t += 0.25) {
      sa = nom(sa, deg * kDeg, 0.25);
      sb = ref(sb, deg * kDeg, 0.25);
    }
    EXPECT_NEAR(std::hypot(sa.u_mps, sa.v_mps) / std::hypot(sb.u_mps, sb.v_mps), 1.0, 0.10) << deg;
  }
  for (const double deg : {10.0, 20.0}) {
    const ZigZag a = simulate_zigzag(nom, start, deg * kDeg, deg * kDeg), b = simulate_zigzag(ref, start, deg * kDeg, deg * kDeg);
    ASSERT_TRUE(a.completed && b.completed);
    EXPECT_NEAR(a.overshoot1_rad / b.overshoot1_rad, 1.0, 0.20) << deg;
  }
}

// With no turn the two surge modes sail the same line at the same speed; in a turn the free one
// slows down and turns tighter (the rudder keeps its slipstream while the hull's forces fall with
// U²), the held one keeps its speed.
TEST(Surge, FreeAndHeldAgreeStraightAndDifferInATurn) {
  const ship::Ship s = ship::preset("esso-osaka");
  const double U = 12.0 * kKnot;
  const SwayYawModel held(s, U, YawTerms::with_nonlinear, SurgeMode::held);
  const SwayYawModel free(s, U, YawTerms::with_nonlinear, SurgeMode::free);
  ShipState a, b;
  a.u_mps = b.u_mps = U;
  a = propagate(held, a, 0.0, 600.0, 0.5);
  b = propagate(free, b, 0.0, 600.0, 0.5);
  EXPECT_NEAR(a.x_W_m, b.x_W_m, 1e-6);
  EXPECT_NEAR(b.u_mps, U, 1e-9);
  const TurningCircle th = simulate_turning_circle(held, 20.0 * kDeg), tf = simulate_turning_circle(free, 20.0 * kDeg);
  EXPECT_LT(tf.speed_loss_ratio, 0.9);
  EXPECT_GT(th.speed_loss_ratio, 0.99);
  EXPECT_LT(tf.tactical_diameter_m, th.tactical_diameter_m);
}

// Never a silent zero: a turn cut short reports which heading change it did not reach.
TEST(Surge, TurnCutShortSaysSo) {
  const SwayYawModel m = SwayYawModel::of(ship::preset("esso-osaka"), 16.0 * kKnot, SurgeMode::free);
  TurningOptions o;
  o.max_time_s = 60.0;
  const TurningCircle t = simulate_turning_circle(m, 35.0 * kDeg, o);
  EXPECT_FALSE(t.reached_90);
  EXPECT_FALSE(t.completed);
}

}  // namespace
}  // namespace dqsd::motion
