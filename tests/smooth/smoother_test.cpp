// Smoothing on every shipped map (fixed seeds, iteration budgets): cheaper, fewer rudder
// reversals, re-simulation within L/10 of the NLP's knots, clear by the brute-force geometry; and
// when it cannot do better, the planner's route comes back unchanged.
#include "dqsd/smooth/smoother.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <thread>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/smooth/final_route.hpp"
#include "dqsd/smooth/leg_optimiser.hpp"
#include "expect_error.hpp"
#include "route_checks.hpp"
#include "test_tier.hpp"

namespace dqsd::smooth {
namespace {

smooth::Problem load(const std::string& name) {
  smooth::Problem s = io::read_scenario(std::string(DQSD_MAPS) + "/" + name);
  s.planner.iterations = dqsd::testing::tier_iterations(60000, 15000);
  s.planner.seed = 1;
  // No wall-clock limit in tests: Ipopt stops on its own criteria, so results do not depend on
  // the machine's speed (or a sanitizer's slowdown).
  s.smoothing.time_s = 1e6;
  s.smoothing.rounds = 2;  // the default 4 would double the time (most under the sanitizers)
  s.planner.speed_orders =
      false;  // the NLP holds the speed; routes with speed orders are kept as planned
  return s;
}

class SmoothedMap : public ::testing::TestWithParam<const char*> {};

/// The shipped maps whose planned route (load()'s budgets and seed, the full tier) the smoother
/// must improve: status smoothed, strictly cheaper. Every other shipped map must keep the
/// planner's route (not_better or check_failed). Measured by running this test (issue #33 item 6,
/// at b517ce4's planner and smoother): strait-crossing 5695.8 -> 5516.5, open-sea-overtaking
/// 10023 -> 8562, open-sea-multi-ship 17275 -> 17235; archipelago and large fail the re-check,
/// open-sea-crossing-starboard and -head-on are not_better. A change to the planner or the smoother
/// that moves a map from one list to the other must say so here: the seamanship planner of issue
/// #28 (f6e4906: holds until past and clear, the failed-check price against time) moved
/// open-sea-crossing-port in (16374 -> 15984; it was not_better). Ranking the planner's routes by
/// one total order (issue #28, second stop) moved open-sea-head-on in (8690 -> 8500); on
/// open-sea-crossing-starboard both of Ipopt's rounds add a COLREGs violation, so it stays out.
/// Sailing legs turn first, then line (issue #28, third stop: no swing back to a line left in the
/// turn) moved three maps out, all not_better: open-sea-head-on and open-sea-multi-ship, whose
/// planned routes are now cheaper than the smoothed ones were (8107, 14381), and
/// open-sea-crossing-port, whose planned route costs 16860 (16374 before). The full-form hull's
/// surge terms anchored to KVLCC2's measured ones (issue #30 item 3: less speed lost in turns)
/// moved open-sea-crossing-port back in (15720 -> 15506).
const std::set<std::string> kImprovedMaps = {"strait-crossing.yaml", "open-sea-crossing-port.yaml",
                                             "open-sea-overtaking.yaml"};
/// The same in the fast tier, whose smaller budget (15 000 iterations) plans other routes (the
/// large map and the archipelago are skipped there), measured at the third stop:
/// open-sea-crossing-port smooths there (15590 -> 14842). The evaluation of the hard labelled
/// cases and the half price of a pass at the safe distance (issue #28, stop 39) moved
/// open-sea-overtaking out of this tier's list: its planned route there costs 11083, and the
/// smoother's rounds give 11399 (a COLREGs violation added) and 11286, not_better; in the full
/// tier it still smooths.
const std::set<std::string> kImprovedMapsFastTier = {"strait-crossing.yaml",
                                                     "open-sea-crossing-port.yaml"};

// The planner's routes are legs sailed by the autopilot (course control), often near the cheapest
// already; the smoother then may find nothing better (not_better), and must then hand back the
// planner's route unchanged. When it smooths, the route is cheaper, no more weaving, and clear.
TEST_P(SmoothedMap, CheaperSmootherAndClear) {
  // The large map, and the archipelago (two minutes under AddressSanitizer, the suite's longest
  // test there; its route is kept, not smoothed), run in the Release stage.
  DQSD_SKIP_IN_FAST_TIER_IF(
      std::string(GetParam()) == "large.yaml" || std::string(GetParam()) == "archipelago.yaml",
      "the large map and the archipelago run in the Release stage");
  smooth::Problem sc = load(GetParam());
  // The large map's 1688 knots take about two minutes a round in Release; measured with two
  // rounds, neither was kept (each added course reversals). One round takes the same path.
  if (std::string(GetParam()) == "large.yaml") sc.smoothing.rounds = 1;
  plan::Planner planner(sc);
  const plan::PlanResult planned = planner.plan(1e6);
  ASSERT_TRUE(planned.has_route()) << GetParam();
  const world::World world(planner.scenario());
  const SmoothResult r = smooth(world, sc, planned.trajectory);
  for (const auto& d : r.diagnostics) std::cout << "  " << d << "\n";
  const double L = world.scenario().own.ship.particulars.length_m;
  std::cout << "  status: " << to_string(r.status) << ", cost " << r.cost_before << " -> "
            << r.cost_after << "\n";
  // Keeping the planner's route is an honest outcome on the maps not named in kImprovedMaps;
  // on those named, the smoother must do better. Smoothing a snake is tested below.
  const auto& improved = dqsd::testing::fast_tier() ? kImprovedMapsFastTier : kImprovedMaps;
  const bool must_improve = improved.count(GetParam()) > 0;
  EXPECT_EQ(r.status == SmoothStatus::smoothed, must_improve)
      << GetParam() << " was " << to_string(r.status)
      << (must_improve ? "; it is named in kImprovedMaps: the smoother must improve it"
                       : "; it is not named in kImprovedMaps: the planner's route must be kept");
  if (r.status == SmoothStatus::not_better || r.status == SmoothStatus::check_failed) {
    ASSERT_EQ(r.trajectory.size(), planned.trajectory.size());
    EXPECT_EQ(r.cost_after, r.cost_before);
    return;
  }
  ASSERT_EQ(r.status, SmoothStatus::smoothed) << to_string(r.solver_status);
  EXPECT_LT(r.cost_after, r.cost_before);
  EXPECT_LE(plan::route_quality(r.trajectory, L).course_reversals,
            plan::route_quality(planned.trajectory, L).course_reversals);
  EXPECT_EQ(plan::route_quality(r.trajectory, L).self_intersections, 0);
  EXPECT_LT(r.max_resim_deviation_m, 0.1 * L);
  // Independently of the smoother's own check: the returned knots by the exact polygon tests,
  // and the rudder within its limits.
  plan::testing::expect_clear_by_brute_force(world, r.trajectory);
  plan::testing::expect_within_rudder_limits(world.scenario(), r.trajectory);
  // Its cost as the planner's dense re-check computes it from its orders.
  std::vector<plan::ControlSegment> controls;
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    controls.push_back({r.trajectory[i].rudder_order_rad,
                        r.trajectory[i + 1].state.t_s - r.trajectory[i].state.t_s, std::nullopt,
                        std::nullopt});
  }
  const plan::VerifyResult again = plan::verify(world, sc, r.trajectory.front().state, controls);
  EXPECT_TRUE(again.clear);
  EXPECT_EQ(again.goal_distance_m, 0.0);
  EXPECT_NEAR(again.cost, r.cost_after, 1e-6 * r.cost_after);
}

INSTANTIATE_TEST_SUITE_P(ShippedMaps, SmoothedMap,
                         ::testing::Values("strait-crossing.yaml", "archipelago.yaml", "large.yaml",
                                           "open-sea-crossing-port.yaml",
                                           "open-sea-crossing-starboard.yaml",
                                           "open-sea-head-on.yaml", "open-sea-overtaking.yaml",
                                           "open-sea-multi-ship.yaml"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           n = n.substr(0, n.find('.'));
                           for (auto& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// A re-simulation can never match the NLP's knots to a nanometre: every round fails the re-check,
// and the planner's route must come back exactly, with a status that says why.
TEST(Smoother, FailureReturnsThePlannersRoute) {
  smooth::Problem sc = load("open-sea-crossing-port.yaml");
  sc.smoothing.max_deviation_m = 1e-9;
  sc.smoothing.rounds = 1;
  plan::Planner planner(sc);
  const plan::PlanResult planned = planner.plan(1e6);
  ASSERT_TRUE(planned.has_route());
  const SmoothResult r = smooth(world::World(planner.scenario()), sc, planned.trajectory);
  EXPECT_EQ(r.status, SmoothStatus::check_failed);
  // Ipopt itself ended well: the round failed on the re-check, and the diagnostics say both.
  EXPECT_TRUE(r.solver_status == SolverStatus::solve_succeeded ||
              r.solver_status == SolverStatus::solved_to_acceptable_level)
      << to_string(r.solver_status);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics[0].find(std::string("Ipopt ") + to_string(r.solver_status)),
            std::string::npos)
      << r.diagnostics[0];
  EXPECT_NE(r.diagnostics[0].find("re-check failed (deviates"), std::string::npos)
      << r.diagnostics[0];
  ASSERT_EQ(r.trajectory.size(), planned.trajectory.size());
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    EXPECT_EQ(r.trajectory[i].state.x_W_m, planned.trajectory[i].state.x_W_m);
    EXPECT_EQ(r.trajectory[i].rudder_order_rad, planned.trajectory[i].rudder_order_rad);
  }
  EXPECT_EQ(r.cost_after, r.cost_before);
}

// Smoothers in two threads give what one gives alone: their Ipopt solves are serialised (MUMPS is
// not thread-safe), everything else is per call.
TEST(Smoother, ThreadsGiveTheSameResultAsOneAfterAnother) {
  smooth::Problem sc = load("open-sea-crossing-port.yaml");
  sc.smoothing.rounds = 1;  // three smoothings: the longest test under ThreadSanitizer (171 s)
  plan::Planner planner(sc);
  const plan::PlanResult planned = planner.plan(1e6);
  ASSERT_TRUE(planned.has_route());
  const world::World w(planner.scenario());
  const SmoothResult alone = smooth(w, sc, planned.trajectory);
  SmoothResult a, b;
  std::thread ta([&] { a = smooth(world::World(planner.scenario()), sc, planned.trajectory); });
  std::thread tb([&] { b = smooth(world::World(planner.scenario()), sc, planned.trajectory); });
  ta.join();
  tb.join();
  for (const SmoothResult* r : {&a, &b}) {
    EXPECT_EQ(r->status, alone.status);
    EXPECT_EQ(r->cost_after, alone.cost_after);
    ASSERT_EQ(r->trajectory.size(), alone.trajectory.size());
    for (std::size_t i = 0; i < alone.trajectory.size(); ++i) {
      EXPECT_EQ(r->trajectory[i].state.x_W_m, alone.trajectory[i].state.x_W_m);
    }
  }
}

// What the smoother is for: a route of the first design (rudder orders held for random times)
// weaves; smoothing it must give a cheaper route that weaves no more.
TEST(Smoother, StraightensARudderControlRoute) {
  smooth::Problem sc = load("open-sea-head-on.yaml");
  sc.planner.control = plan::ControlMode::rudder;
  sc.planner.iterations = dqsd::testing::tier_iterations(20000, 10000);
  // The NLP does not model the rule terms (smoother.hpp). With them on, the smoothed route of this
  // seed costs more than the planner's (30 412 against 28 022, measured with the surge model), so
  // this test of the smoothing itself leaves them out.
  sc.colregs.costs = false;
  plan::Planner planner(sc);
  const plan::PlanResult planned = planner.plan(1e6);
  ASSERT_TRUE(planned.has_route());
  const world::World w(planner.scenario());
  const SmoothResult r = smooth(w, sc, planned.trajectory);
  for (const auto& d : r.diagnostics) std::cout << "  " << d << "\n";
  ASSERT_EQ(r.status, SmoothStatus::smoothed) << to_string(r.solver_status);
  EXPECT_LT(r.cost_after, r.cost_before);
  const double L = sc.own.ship.particulars.length_m;
  EXPECT_LE(plan::route_quality(r.trajectory, L).course_reversals,
            plan::route_quality(planned.trajectory, L).course_reversals);
  plan::testing::expect_clear_by_brute_force(w, r.trajectory);
}

// A route that changes speed (a slow-down for traffic) is handed back unchanged: the NLP's knots
// have no surge speed. The route is made here, not planned: half ahead on the start's course for
// ten minutes, then full ahead, as the closed loop sails it (whether a planner slows down depends
// on its costs, which are not what this tests).
TEST(Smoother, RouteWithSpeedOrdersIsKeptAsPlanned) {
  smooth::Problem sc = load("open-sea-crossing-starboard.yaml");
  const world::World w(sc);
  const motion::ShipState start = plan::start_state(sc);
  const std::vector<plan::ControlSegment> controls = {
      {0.0, 600.0, sc.own.heading_rad, 0.5 * sc.own.speed_mps},
      {0.0, 600.0, sc.own.heading_rad, std::nullopt}};
  const plan::Trajectory route = plan::verify(w, sc, start, controls).trajectory;
  double lo = INFINITY, hi = 0.0;
  for (const auto& k : route) {
    lo = std::min(lo, k.state.u_mps);
    hi = std::max(hi, k.state.u_mps);
  }
  ASSERT_GT(hi - lo, 0.1);
  const SmoothResult r = smooth(w, sc, route);
  EXPECT_EQ(r.status, SmoothStatus::skipped);
  ASSERT_EQ(r.trajectory.size(), route.size());
  EXPECT_EQ(r.trajectory.back().state.x_W_m, route.back().state.x_W_m);
}

TEST(Smoother, DisabledOrEmptyIsSkipped) {
  smooth::Problem sc = load("open-sea-head-on.yaml");
  sc.smoothing.enabled = false;
  const world::World w(sc);
  EXPECT_EQ(smooth(w, sc, {}).status, SmoothStatus::skipped);
  EXPECT_EQ(smooth(w, sc, {}).solver_status, SolverStatus::not_run);
  EXPECT_STREQ(to_string(SolverStatus::not_run), "not_run");
  sc.smoothing.enabled = true;
  const world::World w2(sc);
  EXPECT_EQ(smooth(w2, sc, {}).status, SmoothStatus::skipped);
}

}  // namespace
}  // namespace dqsd::smooth

namespace dqsd::smooth {
namespace {

// The facade gives what composing the planner and the leg optimiser by hand gives (what dqsd plan
// did before it), picks the smoothed route only when smoothing won, and refuses a bad scenario.
TEST(FinalRoute, IsThePlannerThenTheSmootherAndPicksTheWinner) {
  smooth::Problem sc = load("open-sea-crossing-port.yaml");
  const FinalRoute fr = plan_final_route(sc, 60.0);
  ASSERT_TRUE(fr.has_route());
  plan::Planner planner(sc);
  const plan::PlanResult by_hand = planner.plan(60.0 - std::min(sc.smoothing.time_s, 30.0));
  const world::World w(planner.scenario());
  // Course control: the facade's second stage is the leg optimiser (leg_optimiser.hpp).
  ASSERT_FALSE(by_hand.waypoints_W.empty());
  const SmoothResult s = optimise_legs(w, sc, by_hand.trajectory.front().state, by_hand.waypoints_W,
                                       by_hand.leg_speeds_mps);
  ASSERT_EQ(by_hand.trajectory.size(), fr.plan.trajectory.size());
  for (std::size_t i = 0; i < by_hand.trajectory.size(); ++i) {
    EXPECT_EQ(by_hand.trajectory[i].state.x_W_m, fr.plan.trajectory[i].state.x_W_m);
    EXPECT_EQ(by_hand.trajectory[i].state.y_W_m, fr.plan.trajectory[i].state.y_W_m);
  }
  EXPECT_EQ(s.status, fr.smoothing.status);
  EXPECT_EQ(s.cost_after, fr.smoothing.cost_after);
  EXPECT_EQ(fr.world->scenario().encounters.size(), planner.scenario().encounters.size());
  if (fr.smoothed()) {
    EXPECT_EQ(&fr.route(), &fr.smoothing.trajectory);
    EXPECT_EQ(fr.cost(), fr.smoothing.cost_after);
    EXPECT_LT(fr.cost(), fr.plan.cost);
  } else {
    EXPECT_EQ(&fr.route(), &fr.plan.trajectory);
    EXPECT_EQ(fr.cost(), fr.plan.cost);
  }
  sc.smoothing.rounds = 0;
  EXPECT_ERROR(plan_final_route(sc, 60.0), std::invalid_argument, "smoothing.rounds = 0", "[1");
  EXPECT_ERROR(plan_final_route(load("open-sea-crossing-port.yaml"), 0.0), std::invalid_argument,
               "the deadline must be > 0 s");
}

}  // namespace
}  // namespace dqsd::smooth
