// Turning circles and the RK4 propagator.
#include "dqsd/motion/turning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/io/ship_file.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/ship/nomoto.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {
namespace {

constexpr double kDeg = dqsd::units::kDegree_rad;
constexpr double kKnot = dqsd::units::kKnot_mps;

ship::Ship stable_ship() {
  return io::read_ship_file(DQSD_TEST_DATA "/s175_clarke.yaml");
}

TEST(Propagate, StraightAheadWithMidshipsRudder) {
  const SwayYawModel model(stable_ship(), 8.0, YawTerms::linear);
  ShipState s;
  s.u_mps = 8.0;
  s.psi_rad = 0.5;
  s = propagate(model, s, 0.0, 100.0, 0.5);
  EXPECT_NEAR(s.x_W_m, 800.0 * std::cos(0.5), 1e-9);
  EXPECT_NEAR(s.y_W_m, 800.0 * std::sin(0.5), 1e-9);
  EXPECT_NEAR(s.t_s, 100.0, 1e-12);
}

TEST(Propagate, Rk4ErrorFallsWithTheFourthPowerOfTheStep) {
  // Smooth problem (rudder already at the order, so the gear's clamp never switches).
  const SwayYawModel model(stable_ship(), 8.0, YawTerms::with_nonlinear);
  ShipState s0;
  s0.u_mps = 8.0;
  s0.delta_rad = 20.0 * kDeg;
  const ShipState ref = propagate(model, s0, 20.0 * kDeg, 200.0, 0.01);
  const auto error = [&](double h) {
    const ShipState s = propagate(model, s0, 20.0 * kDeg, 200.0, h);
    return std::hypot(s.x_W_m - ref.x_W_m, s.y_W_m - ref.y_W_m);
  };
  const double ratio = error(2.0) / error(1.0);
  EXPECT_GT(ratio, 12.0);  // 2^4 = 16 for a fourth-order method
  EXPECT_LT(ratio, 20.0);
}

TEST(Turning, LinearSteadyDiameterIsTwoVOverKDelta) {
  const ship::Ship s = stable_ship();
  for (double deg : {10.0, 20.0, 35.0}) {
    const double V = 16.0 * kKnot;
    const SwayYawModel model(s, V, YawTerms::linear);
    const auto n = ship::nomoto_parameters(s.derivatives, s.particulars.length_m, V);
    const TurningCircle turn = simulate_turning_circle(model, deg * kDeg);
    ASSERT_TRUE(turn.completed);
    // 2V/|Kδ| (eq. 11) uses the surge speed; the simulation's path speed includes the sway.
    const double closed_form = 2.0 * V / std::abs(n.K_per_s * deg * kDeg);
    const double path_speed_ratio = std::hypot(V, n.Kv_mps * deg * kDeg) / V;
    EXPECT_NEAR(turn.steady_diameter_m, closed_form * path_speed_ratio, 1e-4 * closed_form) << deg;
    const SteadyTurn steady = solve_steady_turn(model, deg * kDeg, 0.0, 0.0);
    ASSERT_TRUE(steady.converged);
    EXPECT_NEAR(steady.r_radps, n.K_per_s * deg * kDeg, 1e-10);
    EXPECT_NEAR(steady.v_mps, n.Kv_mps * deg * kDeg, 1e-8);
  }
}

TEST(Turning, PortAndStarboardTurnsAreMirrorImages) {
  const SwayYawModel model(stable_ship(), 7.0, YawTerms::with_nonlinear);
  const TurningCircle a = simulate_turning_circle(model, 25.0 * kDeg);
  const TurningCircle b = simulate_turning_circle(model, -25.0 * kDeg);
  EXPECT_NEAR(a.advance_m, b.advance_m, 1e-6);
  EXPECT_NEAR(a.tactical_diameter_m, b.tactical_diameter_m, 1e-6);
}

TEST(Turning, TheCourseUnstableTankerTurnsOnlyWithItsNonlinearTerms) {
  const ship::Ship tanker = ship::preset("esso-osaka");
  const double V = 16.0 * kKnot;
  EXPECT_EQ(SwayYawModel::terms_for(tanker, V), YawTerms::with_nonlinear);
  const SwayYawModel model(tanker, V, YawTerms::with_nonlinear);
  const TurningCircle turn = simulate_turning_circle(model, 35.0 * kDeg);
  ASSERT_TRUE(turn.completed);
  const double L = tanker.particulars.length_m;
  EXPECT_GT(turn.advance_m, 1.5 * L);
  EXPECT_LT(turn.advance_m, 4.5 * L);            // IMO MSC.137(76) criterion
  EXPECT_LT(turn.tactical_diameter_m, 5.0 * L);  // IMO MSC.137(76) criterion
  // The linear model of an unstable ship does not settle into a turn to the rudder's side.
  const SwayYawModel linear(tanker, V, YawTerms::linear);
  const SteadyTurn steady = solve_steady_turn(linear, 35.0 * kDeg, 0.0, 0.0);
  EXPECT_TRUE(!steady.converged || steady.r_radps < 0.0);
}

}  // namespace
}  // namespace dqsd::motion
