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
  const std::vector<ControlSegment> legs = {{0.0, 40 * loop.period_s, 0.5}, {0.0, 60 * loop.period_s, -0.3}};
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
    open_loop.push_back({r.trajectory[i].rudder_order_rad, r.trajectory[i + 1].state.t_s - r.trajectory[i].state.t_s, std::nullopt});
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

}  // namespace
}  // namespace dqsd::plan
