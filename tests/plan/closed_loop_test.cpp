// The closed loop of course orders: the autopilot settles on the ordered course within its rudder
// limit, the dense re-check reproduces the propagator's loop exactly, and waypoints are sailed.
#include "dqsd/plan/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan {
namespace {

world::Scenario open_sea() { return io::read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml"); }

motion::ShipState at_rest_heading(double psi, double u) {
  motion::ShipState s;
  s.psi_rad = psi;
  s.u_mps = u;
  return s;
}

TEST(ClosedLoop, SettlesOnTheOrderedCourseWithinTheRudderLimit) {
  const world::Scenario sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.own.speed_mps);
  EXPECT_GT(loop.period_s, 0.0);
  EXPECT_GT(loop.turn_radius_m, sc.own.ship.particulars.length_m);
  for (double order_deg : {60.0, -120.0, 10.0}) {
    motion::ShipState s = at_rest_heading(0.0, sc.own.speed_mps);
    const double order = order_deg * M_PI / 180.0;
    double max_rudder = 0.0;
    for (double t = 0.0; t < 1800.0; t += loop.period_s) {
      double o = 0.0;
      s = loop.step(s, order, &o);
      max_rudder = std::max(max_rudder, std::abs(o));
    }
    EXPECT_NEAR(std::remainder(s.psi_rad - order, 2.0 * M_PI), 0.0, 0.5 * M_PI / 180.0) << order_deg;
    EXPECT_NEAR(s.r_radps, 0.0, 1e-4);
    EXPECT_LE(max_rudder, sc.planner.autopilot_rudder_rad + 1e-12);
  }
}

// verify() re-runs course segments with the same autopilot, period and integrator as the
// planner's propagator (ClosedLoop::step): the same state at the end, bit for bit.
TEST(ClosedLoop, DenseRecheckReproducesThePropagatorsLoop) {
  const world::Scenario sc = open_sea();
  const world::World w(sc);
  const ClosedLoop loop = closed_loop_for(sc, sc.own.speed_mps);
  const motion::ShipState start = at_rest_heading(sc.own.heading_rad, sc.own.speed_mps);
  const std::vector<ControlSegment> legs = {{0.0, 40 * loop.period_s, 0.5, std::nullopt}, {0.0, 60 * loop.period_s, -0.3, std::nullopt}};
  motion::ShipState s = start;
  for (const auto& c : legs) {
    for (int i = 0; i < static_cast<int>(std::lround(c.duration_s / loop.period_s)); ++i) s = loop.step(s, *c.course_order_rad);
  }
  VerifyOptions vo;
  vo.check_spacing_m = kDenseCheckSpacingOverL * sc.own.ship.particulars.length_m;
  const VerifyResult r = verify(w, start, legs, vo);
  ASSERT_EQ(r.trajectory.size(), 101u);
  EXPECT_EQ(r.trajectory.back().state.x_W_m, s.x_W_m);
  EXPECT_EQ(r.trajectory.back().state.psi_rad, s.psi_rad);
  // Each knot holds the order the autopilot gave there: re-running them open loop is the same route.
  std::vector<ControlSegment> open_loop;
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    open_loop.push_back({r.trajectory[i].rudder_order_rad, r.trajectory[i + 1].state.t_s - r.trajectory[i].state.t_s, std::nullopt, std::nullopt});
  }
  const VerifyResult again = verify(w, start, open_loop, vo);
  EXPECT_NEAR(again.trajectory.back().state.x_W_m, s.x_W_m, 1e-6);
  EXPECT_NEAR(again.cost, r.cost, 1e-9 * r.cost);
}

TEST(ClosedLoop, SailsWaypointsIntoTheGoalDisk) {
  const world::Scenario sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.own.speed_mps);
  const motion::ShipState start = at_rest_heading(0.0, sc.own.speed_mps);
  world::Goal goal{{8000.0, 6000.0}, 300.0};
  const std::vector<Eigen::Vector2d> wp = {{0.0, 0.0}, {8000.0, 0.0}, goal.p_W};
  const auto orders = course_orders_along(loop, start, wp, goal, sc.own.ship.particulars.length_m);
  ASSERT_TRUE(orders.has_value());
  motion::ShipState s = start;
  double max_off_first_leg = 0.0;
  for (const auto& c : *orders) {
    for (int i = 0; i < static_cast<int>(std::lround(c.duration_s / loop.period_s)); ++i) {
      s = loop.step(s, *c.course_order_rad);
      if (s.x_W_m < 5000.0) max_off_first_leg = std::max(max_off_first_leg, std::abs(s.y_W_m));
    }
  }
  EXPECT_LE(std::hypot(s.x_W_m - goal.p_W.x(), s.y_W_m - goal.p_W.y()), goal.radius_m);
  EXPECT_LT(max_off_first_leg, 1.0);  // on the first leg's line, which starts at the ship
  // A waypoint the ship cannot reach in twice the time (inside its turning circle, abeam) fails.
  const std::vector<Eigen::Vector2d> tight = {{0.0, 0.0}, {10.0, 50.0}, {20.0, 100.0}};
  EXPECT_FALSE(course_orders_along(loop, start, tight, world::Goal{{20.0, 100.0}, 1.0}, sc.own.ship.particulars.length_m).has_value());
}

// A speed order: from full to half speed on a straight course. The closed form of the
// first-order response, u = u_c + (u₀ − u_c) e^(−t/T), and its integral for the distance sailed.
TEST(ClosedLoop, SpeedOrderFollowsTheFirstOrderResponse) {
  const world::Scenario sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.own.speed_mps);
  ASSERT_EQ(loop.speed_orders_mps.size(), 3u);
  const double u0 = sc.own.speed_mps, uc = loop.speed_orders_mps[2], T = loop.surge_time_constants_s[2];
  EXPECT_NEAR(uc, 0.5 * u0, 1e-12);
  motion::ShipState s = at_rest_heading(0.0, u0);
  const int n = 300;
  for (int i = 0; i < n; ++i) s = loop.step(s, 0.0, nullptr, uc);
  const double t = n * loop.period_s;
  EXPECT_NEAR(s.u_mps, uc + (u0 - uc) * std::exp(-t / T), 1e-9);
  EXPECT_NEAR(s.x_W_m, uc * t + (u0 - uc) * T * (1.0 - std::exp(-t / T)), 1e-6 * s.x_W_m);
  EXPECT_NEAR(s.y_W_m, 0.0, 1e-6);
}

// T_u is the linearised time constant of the resistance decay m' u̇ = −(R(u) − R(u_c)): a 1 %
// excess speed, integrated with the nonlinear R(u) ∝ u² C_F(u) (Euler, 0.1 s), falls to 1/e of
// itself in T_u within 2 %.
TEST(ClosedLoop, SurgeTimeConstantIsTheLinearisedResistanceDecay) {
  const world::Scenario sc = open_sea();
  const auto& p = sc.own.ship.particulars;
  const double uc = sc.own.speed_mps, T = surge_time_constant_s(sc.own.ship, uc);
  const double S = 1.7 * p.length_m * p.draft_m + p.displacement_m3 / p.draft_m;
  const auto R = [&](double u) {
    const double cf = 0.075 / std::pow(std::log10(u * p.length_m / 1.19e-6) - 2.0, 2);
    return 0.5 * 1025.0 * S * u * u * 1.2 * cf;
  };
  const double mx = sc.own.ship.derivatives.mx / sc.own.ship.derivatives.m;
  const double mass = 1025.0 * p.displacement_m3 * (1.0 + mx);
  double u = 1.01 * uc, t = 0.0;
  while (u - uc > 0.01 * uc / std::exp(1.0)) {
    u -= 0.1 * (R(u) - R(uc)) / mass;
    t += 0.1;
  }
  EXPECT_NEAR(t, T, 0.02 * T);
  // The Table 1 tanker at 10 kn: some 20 minutes (large tankers take tens of minutes to change speed).
  EXPECT_GT(T, 600.0);
  EXPECT_LT(T, 3600.0);
}

}  // namespace
}  // namespace dqsd::plan
