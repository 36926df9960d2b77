// The closed loop of course orders: the autopilot settles on the ordered course within its rudder
// limit, the dense re-check reproduces the propagator's loop exactly, and waypoints are sailed.
#include "dqsd/plan/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan {
namespace {

smooth::Problem open_sea() {
  return io::read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml");
}

motion::ShipState at_rest_heading(double psi, double u) {
  motion::ShipState s;
  s.psi_rad = psi;
  s.u_mps = u;
  return s;
}

TEST(ClosedLoop, SettlesOnTheOrderedCourseWithinTheRudderLimit) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  EXPECT_GT(loop.period_s, 0.0);
  EXPECT_GT(loop.turn_radius_m, sc.own.ship.particulars.length_m);
  for (double order_deg : {60.0, -120.0, 10.0}) {
    motion::ShipState s = at_rest_heading(0.0, sc.own.speed_mps);
    const double order = dqsd::units::deg(order_deg);
    double max_rudder = 0.0;
    for (double t = 0.0; t < 1800.0; t += loop.period_s) {
      double o = 0.0;
      s = loop.step(s, order, &o);
      max_rudder = std::max(max_rudder, std::abs(o));
    }
    EXPECT_NEAR(std::remainder(s.psi_rad - order, 2.0 * dqsd::units::kPi), 0.0,
                dqsd::units::deg(0.5))
        << order_deg;
    EXPECT_NEAR(s.r_radps, 0.0, 1e-4);
    EXPECT_LE(max_rudder, sc.planner.autopilot_rudder_rad + 1e-12);
  }
}

// verify() re-runs course segments with the same autopilot, period and integrator as the
// planner's propagator (ClosedLoop::step): the same state at the end, bit for bit.
TEST(ClosedLoop, DenseRecheckReproducesThePropagatorsLoop) {
  const smooth::Problem sc = open_sea();
  const world::World w(sc);
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  const motion::ShipState start = at_rest_heading(sc.own.heading_rad, sc.own.speed_mps);
  const std::vector<ControlSegment> legs = {{0.0, 40 * loop.period_s, 0.5, std::nullopt},
                                            {0.0, 60 * loop.period_s, -0.3, std::nullopt}};
  motion::ShipState s = start;
  for (const auto& c : legs) {
    for (int i = 0; i < static_cast<int>(std::lround(c.duration_s / loop.period_s)); ++i)
      s = loop.step(s, *c.course_order_rad);
  }
  const VerifyResult r = verify(w, sc, start, legs);
  ASSERT_EQ(r.trajectory.size(), 101u);
  EXPECT_EQ(r.trajectory.back().state.x_W_m, s.x_W_m);
  EXPECT_EQ(r.trajectory.back().state.psi_rad, s.psi_rad);
  // Each knot holds the order the autopilot gave there: re-running them open loop is the same
  // route.
  std::vector<ControlSegment> open_loop;
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    open_loop.push_back({r.trajectory[i].rudder_order_rad,
                         r.trajectory[i + 1].state.t_s - r.trajectory[i].state.t_s, std::nullopt,
                         std::nullopt});
  }
  const VerifyResult again = verify(w, sc, start, open_loop);
  EXPECT_NEAR(again.trajectory.back().state.x_W_m, s.x_W_m, 1e-6);
  EXPECT_NEAR(again.cost, r.cost, 1e-9 * r.cost);
}

TEST(ClosedLoop, SailsWaypointsIntoTheGoalDisk) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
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
  EXPECT_FALSE(course_orders_along(loop, start, tight, world::Goal{{20.0, 100.0}, 1.0},
                                   sc.own.ship.particulars.length_m)
                   .has_value());
}

// A first leg 60° off the ship's heading: she turns to the leg's course and then keeps the line
// from where the turn ended (a navigator's "alter to 060, steady"), so her heading never swings
// past its steady course by more than the autopilot's overshoot on a plain 60° course order, sailed
// here by the second method (ClosedLoop::step with the order held). Line-of-sight steering to the
// line through the start would order up to 45° more to regain a line she left in her turn.
TEST(ClosedLoop, TurnsToTheFirstLegThenKeepsItsLine) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  const double L = sc.own.ship.particulars.length_m;
  const motion::ShipState start = at_rest_heading(0.0, sc.own.speed_mps);
  const double course = dqsd::units::deg(60.0);
  double step_peak = 0.0;
  motion::ShipState s = start;
  for (double t = 0.0; t < 1800.0; t += loop.period_s) {
    s = loop.step(s, course);
    step_peak = std::max(step_peak, s.psi_rad);
  }
  ASSERT_GT(step_peak, course);  // the step response overshoots a little
  const Eigen::Vector2d far = 20000.0 * Eigen::Vector2d(std::cos(course), std::sin(course));
  const world::Goal goal{far, 300.0};
  const auto orders = course_orders_along(loop, start, {{0.0, 0.0}, far}, goal, L);
  ASSERT_TRUE(orders.has_value());
  s = start;
  double peak = 0.0, last_heading = 0.0;
  for (const auto& c : *orders) {
    for (int i = 0; i < static_cast<int>(std::lround(c.duration_s / loop.period_s)); ++i) {
      s = loop.step(s, *c.course_order_rad);
      peak = std::max(peak, s.psi_rad);
    }
    last_heading = s.psi_rad;
  }
  // Steady on the line from the end of the turn to the goal (a little off the course from the
  // start, as the ship advanced through her turn), and past that heading by at most the step's
  // overshoot and 3° (the line-of-sight correction as she settles on the new line; steering for
  // the line through the start swung the fog map's 60° alteration to 113°).
  EXPECT_NEAR(last_heading, course, dqsd::units::deg(5.0));
  EXPECT_LE(peak - last_heading, step_peak - course + dqsd::units::deg(3.0));
}

// A speed order: from full to half speed on a straight course. Sway, yaw and rudder stay zero, so
// the surge equation is the scalar (m + m_x) u̇ = (1 - t_P) ρ n² D⁴ K_T(J) - R'_0 ½ρLd u² with n
// the half-speed revolutions: integrated here on its own (dimensional, Euler at 0.01 s), it gives
// the closed loop's speed within 0.1 %, and the speed falls monotonically to the order.
TEST(ClosedLoop, SpeedOrderActsThroughTheSurgeEquation) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  ASSERT_EQ(loop.speed_orders_mps.size(), 3u);
  const double u0 = sc.own.speed_mps, uc = loop.speed_orders_mps[2];
  EXPECT_NEAR(uc, 0.5 * u0, 1e-12);
  const ship::Ship& ship = sc.own.ship;
  const auto& p = ship.particulars;
  const auto& q = ship.propulsion;
  const double n = loop.speed_models[2].revolutions_rps();
  const double rho = 1025.0, half = 0.5 * rho * p.length_m * p.length_m * p.draft_m;
  const double mass = half * (ship.derivatives.m + ship.derivatives.mx);
  const auto udot = [&](double u) {
    const double J = u * (1.0 - q.wake_fraction) / (n * q.diameter_m);
    const double thrust =
        rho * n * n * std::pow(q.diameter_m, 4) * (q.kt0 + q.kt1 * J + q.kt2 * J * J);
    return ((1.0 - q.thrust_deduction) * thrust -
            ship.surge.R0 * 0.5 * rho * p.length_m * p.draft_m * u * u) /
           mass;
  };
  motion::ShipState s = at_rest_heading(0.0, u0);
  double u = u0, t = 0.0, last = u0;
  for (int i = 0; i < 600; ++i) {
    s = loop.step(s, 0.0, nullptr, uc);
    while (t < s.t_s - 1e-9) {
      u += 0.01 * udot(u);
      t += 0.01;
    }
    EXPECT_LE(s.u_mps, last + 1e-12);
    last = s.u_mps;
  }
  EXPECT_NEAR(s.u_mps, u, 1e-3 * u);
  EXPECT_GT(s.u_mps, uc);
  EXPECT_NEAR(s.y_W_m, 0.0, 1e-6);
  // After three hours the ship sails at the order (large tankers take tens of minutes).
  for (int i = 0; i < 10800 / loop.period_s; ++i) s = loop.step(s, 0.0, nullptr, uc);
  EXPECT_NEAR(s.u_mps, uc, 0.01 * uc);
}

// A turn wider than the rudder-limit one (issue #30 item 1's wheel-over variables): a 60°
// alteration sailed with turn radius ρ = 2R and 3R. Against the closed form of a circular arc of
// radius ρ tangent to both legs: the wheel goes over (the first order off the first leg's
// course) ρ tan(Δχ/2) + L before the waypoint, within two autopilot periods' run (the leg ends at
// the first period past the wheel-over point, the swept order is given from the next); the ship's
// turning radius U/r while her heading is halfway round is ρ within 15 % (the autopilot lags the
// swept order, so she turns a little tighter once she has started late); and she passes inside
// the corner by about ρ (1/cos(Δχ/2) - 1), the arc's middle, within two ship lengths (the
// wheel-over's L and the lag). The rudder-limit turn (no radius) passes nearer the corner.
TEST(ClosedLoop, SailsAGivenTurnRadius) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  const double L = sc.own.ship.particulars.length_m, R = loop.turn_radius_m;
  const double dchi = dqsd::units::deg(60.0);
  const motion::ShipState start = at_rest_heading(0.0, sc.own.speed_mps);
  const Eigen::Vector2d corner(12000.0, 0.0);
  const Eigen::Vector2d goal_p = corner + 12000.0 * Eigen::Vector2d(std::cos(dchi), std::sin(dchi));
  const world::Goal goal{goal_p, 300.0};
  const std::vector<Eigen::Vector2d> wp = {{0.0, 0.0}, corner, goal_p};
  const auto sail = [&](double rho, double* wheel_over_x, double* radius_halfway, double* inside) {
    const auto orders = course_orders_along(loop, start, wp, goal, L, {}, {0.0, rho, 0.0});
    ASSERT_TRUE(orders.has_value());
    motion::ShipState s = start;
    *wheel_over_x = NAN;
    *radius_halfway = NAN;
    *inside = INFINITY;
    for (const auto& c : *orders) {
      if (std::isnan(*wheel_over_x) && std::abs(*c.course_order_rad) > dqsd::units::deg(0.6))
        *wheel_over_x = s.x_W_m;
      for (int i = 0; i < static_cast<int>(std::lround(c.duration_s / loop.period_s)); ++i) {
        const double psi_before = s.psi_rad;
        s = loop.step(s, *c.course_order_rad);
        if (psi_before < 0.5 * dchi && s.psi_rad >= 0.5 * dchi)
          *radius_halfway = std::hypot(s.u_mps, s.v_mps) / std::abs(s.r_radps);
        *inside = std::min(*inside, (Eigen::Vector2d(s.x_W_m, s.y_W_m) - corner).norm());
      }
    }
    EXPECT_LE((Eigen::Vector2d(s.x_W_m, s.y_W_m) - goal_p).norm(), goal.radius_m);
  };
  const double run = sc.own.speed_mps * loop.period_s;
  double x_R = 0.0, r_R = 0.0, inside_R = 0.0;
  sail(0.0, &x_R, &r_R, &inside_R);
  for (double k : {2.0, 3.0}) {
    const double rho = k * R;
    double x = 0.0, r = 0.0, inside = 0.0;
    sail(rho, &x, &r, &inside);
    std::cout << "rho " << rho << " (R " << R << ", L " << L << ", run " << run
              << "): wheel over at " << x << " (closed form "
              << corner.x() - (rho * std::tan(0.5 * dchi) + L) << "), radius halfway " << r
              << ", inside the corner by " << inside << " (arc middle "
              << rho * (1.0 / std::cos(0.5 * dchi) - 1.0) << "); rudder-limit turn " << inside_R
              << "\n";
    EXPECT_NEAR(x, corner.x() - (rho * std::tan(0.5 * dchi) + L), 2.0 * run) << k;
    EXPECT_NEAR(r, rho, 0.15 * rho) << k;
    EXPECT_NEAR(inside, rho * (1.0 / std::cos(0.5 * dchi) - 1.0), 2.0 * L) << k;
    EXPECT_GT(inside, inside_R) << k;
  }
}

// A plant (ClosedLoop::plant, the simulator's way to have the orders drive another ship) that is
// the loop's own model, stepped by the second method (motion::propagate, as ClosedLoop::step does
// without a plant), gives the orders of the loop without one to the last digit, and is called once
// per autopilot period with the speed order of each leg; stop_at_s ends the orders at that time,
// as the first part of the whole run's.
TEST(ClosedLoop, APlantDrivesTheOrdersAndStopAtEndsThem) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  const motion::ShipState start = at_rest_heading(0.0, sc.own.speed_mps);
  const world::Goal goal{{8000.0, 6000.0}, 300.0};
  const std::vector<Eigen::Vector2d> wp = {{0.0, 0.0}, {8000.0, 0.0}, goal.p_W};
  const std::vector<double> speeds = {loop.speed_orders_mps[2], loop.speed_orders_mps[0]};
  const double L = sc.own.ship.particulars.length_m;
  const auto plain = course_orders_along(loop, start, wp, goal, L, speeds);
  ASSERT_TRUE(plain.has_value());

  ClosedLoop driven = loop;
  int calls = 0, slow_calls = 0;
  driven.plant = [&](const motion::ShipState& s, double order, std::optional<double> speed,
                     double period_s) {
    ++calls;
    EXPECT_EQ(period_s, loop.period_s);
    EXPECT_TRUE(speed.has_value());
    const bool slow = speed && *speed == loop.speed_orders_mps[2];
    if (slow) ++slow_calls;
    return motion::propagate(slow ? loop.speed_models[2] : loop.speed_models[0], s, order, period_s,
                             loop.max_rk4_step_s);
  };
  const auto same = course_orders_along(driven, start, wp, goal, L, speeds);
  ASSERT_TRUE(same.has_value());
  ASSERT_EQ(same->size(), plain->size());
  double total_s = 0.0;
  for (std::size_t i = 0; i < plain->size(); ++i) {
    EXPECT_EQ(*(*same)[i].course_order_rad, *(*plain)[i].course_order_rad);
    EXPECT_EQ((*same)[i].duration_s, (*plain)[i].duration_s);
    total_s += (*plain)[i].duration_s;
  }
  EXPECT_EQ(calls, static_cast<int>(std::lround(total_s / loop.period_s)));
  EXPECT_GT(slow_calls, 0);
  EXPECT_LT(slow_calls, calls);

  // Stopped at 600 s: the orders of the first 600 s of the whole run (the last one cut short).
  const auto part = course_orders_along(loop, start, wp, goal, L, speeds, {}, 600.0);
  ASSERT_TRUE(part.has_value());
  double part_s = 0.0;
  for (std::size_t i = 0; i < part->size(); ++i) {
    EXPECT_EQ(*(*part)[i].course_order_rad, *(*plain)[i].course_order_rad);
    part_s += (*part)[i].duration_s;
  }
  EXPECT_GE(part_s, 600.0 - 1e-9);
  EXPECT_LT(part_s, 600.0 + loop.period_s + 1e-9);
  EXPECT_LT(part_s, total_s);
}

// What is left of a route for a ship on its second leg: her position, then the second leg's end
// and the rest; the speed orders from the second leg on. Speed orders that do not match the legs
// are dropped (the service speed), a one-point route leaves nothing.
TEST(ClosedLoop, RemainingLegsStartAtTheShipOnTheNearestLeg) {
  const std::vector<Eigen::Vector2d> wp = {
      {0.0, 0.0}, {1000.0, 0.0}, {1000.0, 1000.0}, {2000.0, 1000.0}};
  const RemainingLegs left = remaining_legs(wp, {3.0, 4.0, 5.0}, {1010.0, 400.0});
  ASSERT_EQ(left.waypoints_W.size(), 3u);
  EXPECT_EQ(left.waypoints_W[0], Eigen::Vector2d(1010.0, 400.0));
  EXPECT_EQ(left.waypoints_W[1], wp[2]);
  EXPECT_EQ(left.waypoints_W[2], wp[3]);
  EXPECT_EQ(left.leg_speeds_mps, (std::vector<double>{4.0, 5.0}));
  EXPECT_EQ(nearest_leg(wp, {1010.0, 400.0}), 1u);
  EXPECT_TRUE(remaining_legs(wp, {3.0}, {1010.0, 400.0}).leg_speeds_mps.empty());
  EXPECT_TRUE(remaining_legs({{0.0, 0.0}}, {}, {1.0, 1.0}).waypoints_W.empty());
}

// The rest of a route turns where the whole of it did: the ship is sailed along a 3 km leg and a
// 60° turn, stopped 2.3 km along (before the wheel-over, R tan 30° + L ≈ 530 m before the corner),
// and the rest (remaining_legs: from her, 700 m left on the leg) sailed from there. With the
// whole leg's length (first_leg_m) the wheel goes over where it did for the whole route (within an
// autopilot period's run); halved from the 700 m left instead, 350 m before the corner: 180 m
// later.
TEST(ClosedLoop, TheRestOfARouteTurnsWhereTheWholeDid) {
  const smooth::Problem sc = open_sea();
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  const double L = sc.own.ship.particulars.length_m;
  const motion::ShipState start = at_rest_heading(0.0, sc.own.speed_mps);
  const Eigen::Vector2d corner(3000.0, 0.0);
  const Eigen::Vector2d end =
      corner + 4000.0 * Eigen::Vector2d(std::cos(units::deg(60.0)), std::sin(units::deg(60.0)));
  const world::Goal goal{end, 300.0};
  const std::vector<Eigen::Vector2d> wp = {{0.0, 0.0}, corner, end};
  // Where the first order off the first leg's course is given, sailing `orders` from `from`.
  const auto wheel_over_x = [&](motion::ShipState s, const std::vector<ControlSegment>& orders) {
    for (const ControlSegment& c : orders) {
      if (std::abs(*c.course_order_rad) > units::deg(1.0)) return s.x_W_m;
      for (long i = 0; i < std::lround(c.duration_s / loop.period_s); ++i)
        s = loop.step(s, *c.course_order_rad);
    }
    return std::numeric_limits<double>::quiet_NaN();
  };
  const auto whole = course_orders_along(loop, start, wp, goal, L);
  ASSERT_TRUE(whole.has_value());
  const double x_whole = wheel_over_x(start, *whole);
  const double expected = corner.x() - (loop.turn_radius_m * std::tan(units::deg(30.0)) + L);
  EXPECT_NEAR(x_whole, expected, sc.own.speed_mps * loop.period_s);
  // The ship 2.3 km along (the orders of the whole route up to then).
  motion::ShipState mid = start;
  while (mid.x_W_m < 2300.0) mid = loop.step(mid, 0.0);
  const RemainingLegs left = remaining_legs(wp, {}, {mid.x_W_m, mid.y_W_m});
  EXPECT_NEAR(left.first_leg_m, 3000.0, 1e-9);
  const auto rest = course_orders_along(loop, mid, left.waypoints_W, goal, L, {}, {},
                                        std::numeric_limits<double>::infinity(), left.first_leg_m);
  ASSERT_TRUE(rest.has_value());
  EXPECT_NEAR(wheel_over_x(mid, *rest), x_whole, sc.own.speed_mps * loop.period_s);
  const auto halved = course_orders_along(loop, mid, left.waypoints_W, goal, L);
  ASSERT_TRUE(halved.has_value());
  const double x_halved = wheel_over_x(mid, *halved);
  EXPECT_NEAR(x_halved, corner.x() - 0.5 * (corner.x() - mid.x_W_m),
              sc.own.speed_mps * loop.period_s);
  EXPECT_GT(x_halved - x_whole, 150.0);
}

}  // namespace
}  // namespace dqsd::plan
