// Route planning on the shipped maps: found, clear by the brute-force geometry, within the rudder's
// limits, and domain-aware.
#include "dqsd/plan/planner.hpp"

#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <thread>

#include "dqsd/colregs/routeing_rules.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/exact_geometry.hpp"
#include "expect_error.hpp"
#include "route_checks.hpp"
#include "route_repair.hpp"
#include "search_clock.hpp"
#include "test_tier.hpp"

namespace dqsd::plan {
namespace {

using testing::expect_clear_by_brute_force;
using testing::expect_within_rudder_limits;

smooth::Problem load(const std::string& name, int iterations) {
  smooth::Problem s = io::read_scenario(std::string(DQSD_MAPS) + "/" + name);
  s.planner.iterations = iterations;
  return s;
}

// Knot spacing: validity is checked at least every L/4 of travel.
void expect_dense_knots(const world::Scenario& sc, const Trajectory& t) {
  const double L = sc.own.ship.particulars.length_m;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double d = std::hypot(t[i].state.x_W_m - t[i - 1].state.x_W_m,
                                t[i].state.y_W_m - t[i - 1].state.y_W_m);
    EXPECT_LE(d, 0.25 * L + 1e-6);
  }
}

class ShippedMap : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedMap, RouteIsFoundClearAndWithinTheRuddersLimits) {
  smooth::Problem sc = load(GetParam(), dqsd::testing::tier_iterations(60000, 15000));
  sc.planner.stop_at_first_solution = true;
  Planner planner(sc);
  const PlanResult r = planner.plan(60.0);
  ASSERT_EQ(r.status, PlanStatus::exact) << GetParam() << ": " << to_string(r.status);
  ASSERT_FALSE(r.trajectory.empty());
  const world::World w(planner.scenario());
  expect_clear_by_brute_force(w, r.trajectory);
  expect_within_rudder_limits(planner.scenario(), r.trajectory);
  expect_dense_knots(planner.scenario(), r.trajectory);
  EXPECT_LE(r.goal_distance_m, 0.0);
  EXPECT_GT(r.min_clearance_m, 0.0);
  EXPECT_NEAR(r.trajectory.front().state.x_W_m, sc.own.start_W.x(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Maps, ShippedMap,
                         ::testing::Values("open-sea-head-on.yaml",
                                           "open-sea-crossing-starboard.yaml",
                                           "open-sea-multi-ship.yaml", "strait-crossing.yaml",
                                           "archipelago.yaml"));

// ∫ Σ intrusion degrees dt along a trajectory (trapezoid over the knots).
double domain_exposure(const world::World& w, const PlannerOptions& o, const Trajectory& t) {
  double e = 0.0, last = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto& k = t[i];
    const double now = w.intrusions(objective_pose(o, k.state)).sum_of_degrees();
    if (i > 0) e += 0.5 * (now + last) * (k.state.t_s - t[i - 1].state.t_s);
    last = now;
  }
  return e;
}

TEST(Planner, DomainTermsKeepMoreRoomFromTrafficAndLand) {
  // The same problem, budget and objective, with and without the domain weight, in the strait
  // (coasts, a shoal, an anchorage and three ships). Measured by the time-integrated intrusion
  // degree of the dense trajectory (0 = nobody's domain is entered) and the least clearance.
  // With course control both start from the guide; without the domain term the shortcuts and
  // passes then trade clearance for time. (The fast tier runs a quarter of the budget.)
  // The rule terms and the ranking by failed rule checks are left out of both, so that only the
  // domain weight differs (with them, both routes avoid every domain here for the rules' sake).
  smooth::Problem on = load("strait-crossing.yaml", dqsd::testing::tier_iterations(200000, 50000));
  on.colregs.costs = false;
  smooth::Problem off = on;
  off.planner.w_domain = 0.0;
  Planner p_on(on), p_off(off);
  const PlanResult r_on = p_on.plan(60.0), r_off = p_off.plan(60.0);
  ASSERT_TRUE(r_on.has_route());
  ASSERT_TRUE(r_off.has_route());
  const world::World w(on);
  const double e_on = domain_exposure(w, on.planner, r_on.trajectory),
               e_off = domain_exposure(w, on.planner, r_off.trajectory);
  RecordProperty("exposure_on", std::to_string(e_on));
  RecordProperty("exposure_off", std::to_string(e_off));
  EXPECT_LT(e_on, 0.5 * e_off) << "on " << e_on << " s, off " << e_off << " s";
  EXPECT_GT(r_on.min_clearance_m, r_off.min_clearance_m);
  EXPECT_LE(r_off.duration_s, r_on.duration_s + 1e-6);  // the price, if any: a longer passage
}

// The goal lies in a lake inside a ring of land: the guide finds no water path even at half a
// beam of clearance, and the planner says so at once (no sampling), in both control modes.
TEST(Planner, UnreachableGoalIsReportedAsUnreachable) {
  for (auto mode : {plan::ControlMode::course, plan::ControlMode::rudder}) {
    smooth::Problem sc = io::read_scenario(DQSD_TEST_DATA "/closed-bay.yaml");
    sc.planner.iterations = 5000;
    sc.planner.control = mode;
    Planner planner(sc);
    const PlanResult r = planner.plan(60.0);
    EXPECT_FALSE(r.has_route());
    EXPECT_EQ(r.status, PlanStatus::unreachable);
    EXPECT_FALSE(r.guide.found);
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_NE(r.diagnostics.front().find("cannot be reached"), std::string::npos)
        << r.diagnostics.front();
  }
}

// Course control: the route is the guide's legs, sailed by the autopilot; its figures are a
// navigator's (no loops, mostly straight), and re-checking its orders gives the same route.
TEST(Planner, CourseControlRoutesAreLegs) {
  smooth::Problem sc = load("strait-crossing.yaml", dqsd::testing::tier_iterations(20000, 5000));
  sc.planner.control = plan::ControlMode::course;
  Planner planner(sc);
  const PlanResult r = planner.plan(60.0);
  ASSERT_EQ(r.status, PlanStatus::exact);
  ASSERT_TRUE(r.guide.found);
  EXPECT_GE(r.waypoints_W.size(), 2u);
  EXPECT_EQ(r.quality.self_intersections, 0);
  EXPECT_GE(r.quality.legs, 1);
  EXPECT_LE(r.quality.course_reversals, 2 * r.quality.legs);
  EXPECT_GE(r.quality.straight_fraction, 0.6);
  ASSERT_TRUE(r.quality.length_ratio.has_value());
  EXPECT_LT(*r.quality.length_ratio, 1.15);
  EXPECT_GT(*r.quality.length_ratio,
            0.95);  // the guide is the shortest clear path: a route can't beat it by much
  const world::World w(planner.scenario());
  expect_clear_by_brute_force(w, r.trajectory);
  expect_within_rudder_limits(planner.scenario(), r.trajectory);
  expect_dense_knots(planner.scenario(), r.trajectory);
}

TEST(Planner, UnknownPlannerNameIsRejected) {
  smooth::Problem sc = load("open-sea-head-on.yaml", 10);
  sc.planner.name = "astar";
  EXPECT_ERROR(Planner{sc}, std::invalid_argument, "planner.name = astar: is not one of",
               "sst, rrt, kpiece, est, pdst");
}

// The registry: one entry per name and id, lists by kind in table order, and the Planner takes
// exactly the DQSD ones (a baseline's name is refused with the list of those it takes).
TEST(PlannerRegistry, OneEntryPerNameAndTheKindsTheirLists) {
  std::set<std::string> names;
  std::set<PlannerId> ids;
  for (const PlannerInfo& p : planner_registry()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_TRUE(ids.insert(p.id).second) << p.name;
    ASSERT_EQ(find_planner(p.name), &p);
    EXPECT_EQ(p.uses_objective, p.id == PlannerId::sst) << p.name;
  }
  EXPECT_EQ(find_planner("astar"), nullptr);
  EXPECT_EQ(planner_list(PlannerKind::dqsd), "sst, rrt, kpiece, est, pdst");
  EXPECT_EQ(planner_list(PlannerKind::baseline), "rrtstar-dubins, grid-astar");
  EXPECT_EQ(Planner::planner_names(), planner_names(PlannerKind::dqsd));
  smooth::Problem sc = load("open-sea-head-on.yaml", 10);
  sc.planner.name = "grid-astar";
  try {
    Planner planner(sc);
    ADD_FAILURE() << "a baseline's name was taken by the Planner";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner.name = grid-astar: is not one of sst, rrt, "
                                         "kpiece, est, pdst"),
              std::string::npos)
        << e.what();
  }
}

TEST(Planner, EveryNamedPlannerRuns) {
  for (const auto& name : Planner::planner_names()) {
    smooth::Problem sc = load("open-sea-crossing-port.yaml", 3000);
    sc.planner.name = name;
    Planner planner(sc);
    const PlanResult r = planner.plan(30.0);
    EXPECT_EQ(r.planner, name);
    if (!r.trajectory.empty()) {
      const world::World w(planner.scenario());
      expect_clear_by_brute_force(w, r.trajectory);
    }
  }
}

TEST(Planner, ReplanFromAStateAlongTheRoute) {
  smooth::Problem sc = load("open-sea-crossing-starboard.yaml", 40000);
  sc.planner.stop_at_first_solution = true;
  Planner planner(sc);
  const PlanResult first = planner.plan(60.0);
  ASSERT_TRUE(first.has_route());
  const motion::ShipState mid = first.trajectory[first.trajectory.size() / 3].state;
  std::vector<world::TargetShip> traffic = sc.targets;
  const PlanResult again = planner.replan(mid, traffic, 60.0);
  ASSERT_TRUE(again.has_route());
  EXPECT_NEAR(again.trajectory.front().state.x_W_m, mid.x_W_m, 1e-9);
  EXPECT_NEAR(again.trajectory.front().state.t_s, mid.t_s, 1e-9);
  const world::World w(planner.scenario());
  expect_clear_by_brute_force(w, again.trajectory);
}

// Time is absolute: a replan from a state many hours into a passage, near the goal, is a valid
// start (the state space's time bound counts from the start, not from t = 0; the soak's one
// failed replan, issue #31).
TEST(Planner, ReplanLateInALongPassageStartsFromAValidState) {
  smooth::Problem sc = load("open-sea-crossing-starboard.yaml", 40000);
  sc.planner.stop_at_first_solution = true;
  Planner chart(sc);
  const PlanResult first = chart.plan(60.0);
  ASSERT_TRUE(first.has_route());
  motion::ShipState late = first.trajectory[first.trajectory.size() * 3 / 4].state;
  late.t_s += 10.0 * 3600.0;  // the traffic dead-reckoned ten hours on is long gone
  Planner fresh(sc, chart);   // no previous route to keep: the search must start
  const PlanResult again = fresh.replan(late, sc.targets, 60.0);
  ASSERT_TRUE(again.has_route()) << to_string(again.status);
  for (const auto& d : again.diagnostics)
    EXPECT_EQ(d.find("the start state is not valid"), std::string::npos) << d;
  EXPECT_NEAR(again.trajectory.front().state.t_s, late.t_s, 1e-9);
}

// Plans give back what they allocate: heap in use (glibc's mallinfo2) after ten more SST plans
// is within 64 kB of what it was after the first (OMPL 1.5.2's SST leaked two allocations per
// witness, about 14 kB per plan here; plan/ompl_problem.hpp). Not under a sanitizer, whose
// allocator mallinfo2 does not see (LeakSanitizer checks the same there).
TEST(Planner, RepeatedPlansReturnTheirMemory) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's allocator";
#else
  smooth::Problem sc = load("open-sea-head-on.yaml", 1500);
  sc.planner.name = "sst";
  const auto plan_once = [&sc] {
    Planner p(sc);
    return p.plan(60.0).status;
  };
  plan_once();
  const std::size_t before = mallinfo2().uordblks;
  for (int i = 0; i < 10; ++i) plan_once();
  const std::size_t after = mallinfo2().uordblks;
  EXPECT_LE(static_cast<double>(after), static_cast<double>(before) + 64.0 * 1024.0)
      << "heap in use grew from " << before << " to " << after << " bytes";
#endif
}

// A replan keeps the encounters the previous plan opened until their target is past and clear
// (world::HeldEncounter): the head-on ship's encounter is the first plan's, with its reference
// course, when replanning from the altered route before the CPA; after the CPA, with the range
// opening, it is classified afresh.
TEST(Planner, ReplanHoldsAnOpenEncounterUntilPastAndClear) {
  smooth::Problem sc = load("open-sea-head-on.yaml", 3000);
  Planner planner(sc);
  const PlanResult first = planner.plan(60.0);
  ASSERT_TRUE(first.has_route());
  ASSERT_EQ(first.planned_encounters.size(), 1u);
  const world::Encounter& e = first.planned_encounters[0];
  ASSERT_EQ(e.situation, world::Situation::head_on);
  ASSERT_TRUE(e.in_range);
  // A state after the activation, before the CPA (half way from the one to the other).
  const double t_mid = 0.5 * (e.t_activation_s + first.colregs.targets[0].tcpa_s);
  std::size_t k = 0;
  while (k + 1 < first.trajectory.size() && first.trajectory[k].state.t_s < t_mid) ++k;
  const PlanResult again = planner.replan(first.trajectory[k].state, sc.targets, 60.0);
  ASSERT_TRUE(again.has_route());
  ASSERT_EQ(planner.scenario().held_encounters.size(), 1u);
  EXPECT_EQ(planner.scenario().held_encounters[0].target_id, "head-on");
  ASSERT_EQ(again.planned_encounters.size(), 1u);
  EXPECT_EQ(again.planned_encounters[0].situation, world::Situation::head_on);
  EXPECT_EQ(again.planned_encounters[0].reference_course_rad, e.reference_course_rad);
  EXPECT_EQ(again.planned_encounters[0].t_activation_s, e.t_activation_s);
  // Past the CPA by ten minutes, the range opening: nothing is held.
  const double t_late = first.colregs.targets[0].tcpa_s + 600.0;
  while (k + 1 < first.trajectory.size() && first.trajectory[k].state.t_s < t_late) ++k;
  ASSERT_LT(k + 1, first.trajectory.size());
  Planner later(sc);
  ASSERT_TRUE(later.plan(60.0).has_route());
  later.replan(first.trajectory[k].state, sc.targets, 60.0);
  EXPECT_TRUE(later.scenario().held_encounters.empty());
}

// A target that manoeuvres against the own ship releases what was held for her
// (replan_memory.hpp, kManoeuvreCourse_rad): the head-on ship seen, half way to the CPA, 20° off
// the course the first plan took her to keep, toward the own ship's altered track (the CPA
// closer) is no longer held; 20° the other way (a ship giving way, the CPA wider) she is, as
// before.
TEST(Planner, ReplanReleasesAHeldEncounterWhenTheTargetTurnsTowardTheOwnShip) {
  smooth::Problem sc = load("open-sea-head-on.yaml", 3000);
  const auto replanned_with = [&sc](double turn_deg) {
    Planner planner(sc);
    const PlanResult first = planner.plan(60.0);
    EXPECT_TRUE(first.has_route());
    const world::Encounter& e = first.planned_encounters.at(0);
    const double t_mid = 0.5 * (e.t_activation_s + first.colregs.targets.at(0).tcpa_s);
    std::size_t k = 0;
    while (k + 1 < first.trajectory.size() && first.trajectory[k].state.t_s < t_mid) ++k;
    const motion::ShipState& own = first.trajectory[k].state;
    std::vector<world::TargetShip> traffic = sc.targets;
    world::TargetShip& t = traffic.at(0);
    const world::TargetPose now = t.at(own.t_s);
    t.course_rad += units::deg(turn_deg);
    t.start_W = now.p_W - own.t_s * t.speed_mps *
                              Eigen::Vector2d(std::cos(t.course_rad), std::sin(t.course_rad));
    planner.replan(own, traffic, 60.0);
    return planner.scenario().held_encounters.size();
  };
  // The own ship altered to starboard (east, +y): the head-on ship coming south turns toward her
  // by turning to port (her port: east, a larger course), away by turning to starboard.
  EXPECT_EQ(replanned_with(-20.0), 0u);  // course 160°: toward the own ship's track
  EXPECT_EQ(replanned_with(20.0), 1u);   // course 200°: away
  EXPECT_EQ(replanned_with(5.0), 1u);    // under the 10° of a manoeuvre
}

void expect_same_route(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].state.x_W_m, b.trajectory[i].state.x_W_m) << i;
    EXPECT_EQ(a.trajectory[i].state.y_W_m, b.trajectory[i].state.y_W_m) << i;
    EXPECT_EQ(a.trajectory[i].rudder_order_rad, b.trajectory[i].rudder_order_rad) << i;
  }
  EXPECT_EQ(a.cost, b.cost);
}

/// Plans a shipped COLREGs scenario with a fixed iteration budget (the same plan on every
/// machine) and expects its one target's encounter to be judged compliant.
PlanResult expect_compliant_plan(const char* name, int iterations) {
  smooth::Problem sc = load(name, iterations);
  PlanResult r = Planner(sc).plan(60.0);
  EXPECT_TRUE(r.has_route()) << name;
  EXPECT_EQ(r.colregs.targets.size(), 1u) << name;
  if (r.colregs.targets.size() != 1u) return r;
  const auto& t = r.colregs.targets[0];
  EXPECT_NE(t.encounter.situation, world::Situation::none) << name;
  EXPECT_EQ(t.verdict, colregs::Verdict::compliant)
      << name << ": " << (t.reasons.empty() ? "" : t.reasons[0].check + " " + t.reasons[0].detail);
  return r;
}

// The own ship stands on for the ship from port (rule 17): course and speed kept, judged compliant.
// Disabled from stop 20 to stop 37: with the regressions' surge terms the tanker lost most of its
// speed in any alteration, the lawful stand-on routes took 3 877-3 960 s, and the chosen one
// altered 10° to port at 5 nm (early_action). With the surge terms anchored to KVLCC2's measured
// ones (issue #30 item 3) the route holds its course and passes (seed 1, 30 000 iterations; it
// passes in both tiers, and fails with the old surge terms).
TEST(Planner, StandOnRouteKeepsCourseAndSpeed) {
  expect_compliant_plan("open-sea-crossing-port.yaml", 30000);
}

// The rule costs at work on the shipped COLREGs scenarios: the give-way routes are compliant by the
// evaluation, and the rule costs change the give-way route (without them it is not compliant).
TEST(Planner, RoutesFollowTheRulesOfTheRoad) {
  for (const char* name : {"open-sea-crossing-starboard.yaml", "open-sea-head-on.yaml"}) {
    const PlanResult r = expect_compliant_plan(name, 30000);
    ASSERT_EQ(r.planned_encounters.size(), 1u);
    EXPECT_NE(r.planned_encounters[0].situation, world::Situation::none) << name;
  }
  smooth::Problem sc = load("open-sea-crossing-starboard.yaml", 30000);
  sc.colregs.costs = false;
  const PlanResult plain = Planner(sc).plan(60.0);
  ASSERT_TRUE(plain.has_route());
  EXPECT_EQ(plain.colregs.targets[0].verdict, colregs::Verdict::violation);
}

// Rule 9(d) in the planner: on fairway-crossing a deep-draught ship that can navigate only inside
// the fairway comes from the own port bow, so rule 15 alone makes the own ship stand on. Knowing
// she is bound to the fairway (only_in_channel), the planner keeps out of her way: compliant and
// at least 1 nm off. Not knowing it (the flag cleared for the planner only), it stands on and the
// evaluation, which does know, finds her impeded.
TEST(Planner, DoesNotImpedeAShipThatCanNavigateOnlyInsideTheFairway) {
  const PlanResult r = expect_compliant_plan("fairway-crossing.yaml", 5000);
  ASSERT_EQ(r.colregs.targets.size(), 1u);
  EXPECT_GE(r.colregs.targets[0].dcpa_m, units::kNauticalMile_m);
  smooth::Problem blind = load("fairway-crossing.yaml", 5000);
  blind.targets[0].only_in_channel = false;
  const PlanResult b = Planner(blind).plan(60.0);
  ASSERT_TRUE(b.has_route());
  const smooth::Problem sc = load("fairway-crossing.yaml", 5000);
  const colregs::Evaluation ev = colregs::evaluate(sc, sc.colregs, states_of(b.trajectory));
  ASSERT_EQ(ev.targets.size(), 1u);
  bool impeded = false;
  for (const auto& c : ev.targets[0].reasons)
    impeded = impeded || c.check == "impeded_channel_ship";
  EXPECT_TRUE(impeded) << "the planner that does not know the flag stands on and impedes her";
}

// Rules 10(a) and 10(h) in the planner, on gibraltar-strait (the own ship in the eastbound lane
// overtakes the MED CARRIER and gives way to the ferry ESTRECHO EXPRESS crossing from starboard):
// a substantial alteration out of the lane's direction is lawful while it gives way (10(a)); after
// it the route does not sail on along the scheme just outside it (10(h)); both encounters are
// compliant and the passage is at most 1.15 times the guide's at full speed (issue #28's floor).
// Before rule 10(a) was read so, the route ranked first cut its speed by half for two hours
// (1.34 times, two `action_not_apparent`).
TEST(Planner, InTheGibraltarLaneItAltersSubstantiallyAndKeepsClearOfTheScheme) {
  const smooth::Problem sc = load("gibraltar-strait.yaml", 5000);
  const PlanResult r = Planner(sc).plan(60.0);
  ASSERT_TRUE(r.has_route());
  int judged = 0;
  for (const auto& t : r.colregs.targets) {
    if (t.encounter.situation == world::Situation::none) continue;
    ++judged;
    EXPECT_EQ(t.verdict, colregs::Verdict::compliant)
        << t.target << ": "
        << (t.reasons.empty() ? "" : t.reasons[0].check + " " + t.reasons[0].detail);
  }
  EXPECT_EQ(judged, 2);
  ASSERT_TRUE(r.guide.found);
  EXPECT_LE(r.duration_s, 1.15 * r.guide.length_m / sc.own.speed_mps);
  const world::World w(sc);
  colregs::RouteingWeights beside;  // the geometry of rule 10(h), whatever the objective's weight
  beside.near_scheme = 1.0;
  double beside_s = 0.0;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    const motion::ShipState& s = r.trajectory[i - 1].state;
    if (colregs::routeing_rate(w.routeing(), {s.x_W_m, s.y_W_m}, s.psi_rad, sc.goal.p_W, beside)
            .near_scheme > 0.0)
      beside_s += r.trajectory[i].state.t_s - s.t_s;
  }
  EXPECT_LT(beside_s, 60.0) << "sailed along beside the scheme for " << beside_s << " s";
}

// Planners in several threads at once give what they give one after another, and two instances
// with the same seed agree (every OMPL generator is seeded per Planner, not per process). Run
// under ThreadSanitizer in CI as well.
TEST(Planner, ThreadsGiveTheSameRoutesAsOneAfterAnother) {
  std::vector<smooth::Problem> sc = {load("open-sea-head-on.yaml", 8000),
                                     load("open-sea-crossing-port.yaml", 8000),
                                     load("open-sea-head-on.yaml", 8000)};
  // The seed check needs routes that only the OMPL search finds (without the guide: no seed route
  // or standard alteration that any seed would pick alike).
  sc[0].planner.guide = sc[2].planner.guide = false;
  sc[2].planner.seed = 7;
  std::vector<PlanResult> sequential, parallel(sc.size()), again(sc.size());
  for (const auto& s : sc) sequential.push_back(Planner(s).plan(60.0));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < sc.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = Planner(sc[i]).plan(60.0); });
  for (auto& t : threads) t.join();
  threads.clear();
  for (std::size_t i = 0; i < sc.size(); ++i)
    threads.emplace_back([&, i] { again[i] = Planner(sc[i]).plan(60.0); });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < sc.size(); ++i) {
    ASSERT_TRUE(sequential[i].has_route()) << i;
    expect_same_route(sequential[i], parallel[i]);
    expect_same_route(sequential[i], again[i]);
  }
  // A different seed is a different route (the seed reaches the generators).
  EXPECT_NE(sequential[0].cost, sequential[2].cost);
}

// Several planners on one chart share its geometry (Planner(scenario, same_chart)) and plan from
// separate threads: the routes are those of planners that built their own.
TEST(Planner, ThreadsSharingOneChartGiveTheRoutesOfSeparatePlanners) {
  const smooth::Problem base = load("archipelago.yaml", dqsd::testing::tier_iterations(6000, 2000));
  std::vector<smooth::Problem> sc(3, base);
  sc[1].planner.seed = 5;
  sc[2].targets.clear();  // other traffic on the same chart
  std::vector<PlanResult> separate;
  for (const auto& s : sc) separate.push_back(Planner(s).plan(60.0));
  const Planner first(sc[0]);
  std::vector<std::unique_ptr<Planner>> sharing;
  for (const auto& s : sc) sharing.push_back(std::make_unique<Planner>(s, first));
  std::vector<PlanResult> parallel(sc.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < sc.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = sharing[i]->plan(60.0); });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < sc.size(); ++i) {
    ASSERT_TRUE(separate[i].has_route()) << i;
    expect_same_route(separate[i], parallel[i]);
    // One geometry, also after planning (which rebuilds each planner's world on it).
    EXPECT_TRUE(sharing[i]->shares_chart_with(first)) << i;
    EXPECT_TRUE(sharing[i]->shares_chart_with(*sharing[(i + 1) % sc.size()])) << i;
  }
  EXPECT_FALSE(Planner(sc[0]).shares_chart_with(first));  // built its own
  // Another chart is refused.
  smooth::Problem other = base;
  other.map.polygons.pop_back();
  EXPECT_ERROR(Planner(other, first), std::invalid_argument, "the map differs");
}

// Issue #31: with a deadline every stage stops in time. A replan whose deadline is already past
// when it starts still returns a clear route: the remaining part of the previous one (no timing
// is asserted, only what comes back).
TEST(Planner, ReplanWithNoTimeLeftReturnsTheKeptRoute) {
  smooth::Problem sc = load("open-sea-crossing-starboard.yaml", 0);  // a deadline, no budget
  Planner planner(sc);
  const PlanResult first = planner.plan(2.0);
  ASSERT_TRUE(first.has_route());
  const motion::ShipState mid = first.trajectory[first.trajectory.size() / 3].state;
  const PlanResult again = planner.replan(mid, sc.targets, 1e-6);
  ASSERT_TRUE(again.has_route()) << to_string(again.status);
  bool kept = false;
  for (const auto& d : again.diagnostics) kept = kept || d.find("kept the remaining") == 0;
  EXPECT_TRUE(kept);
  EXPECT_NEAR(again.trajectory.front().state.x_W_m, mid.x_W_m, 1e-9);
  const world::World w(planner.scenario());
  expect_clear_by_brute_force(w, again.trajectory);
  // Reported as exact, so re-checked exactly: its least clearance is the polygons' own.
  EXPECT_NEAR(again.min_clearance_m, testing::least_clearance_by_brute_force(w, again.trajectory),
              1.0);
}

// The stage budget: with an iteration budget a stage is never stopped by the clock (the routes
// stay the budget's); with a deadline that is past, every stage stops.
TEST(SearchBudget, StagesStopAtTheDeadlineOnlyWithoutAnIterationBudget) {
  const auto long_ago = detail::Clock::now() - std::chrono::seconds(10);
  detail::SearchBudget timed(0, 1.0, long_ago);
  EXPECT_TRUE(timed.stage_done(1, 1));
  EXPECT_TRUE(timed.no_time_to_check());
  detail::SearchBudget counted(3000, 1.0, long_ago);
  EXPECT_FALSE(counted.stage_done(1, 1));
  EXPECT_FALSE(counted.no_time_to_check());
  // A deadline not yet near, but a re-check as long as the time left: the stage stops.
  detail::SearchBudget fresh(0, 1.0, detail::Clock::now());
  EXPECT_FALSE(fresh.stage_done(1, 1));
  fresh.checked(0.9, 100.0);
  EXPECT_TRUE(fresh.stage_done(1, 1));
  EXPECT_DOUBLE_EQ(fresh.check_rate(), 0.009);
}

// The guide's repairs ask the stop before each route they sail: told to stop, nothing is sailed.
TEST(SearchBudget, RepairsStopWhenTold) {
  smooth::Problem sc = load("open-sea-head-on.yaml", 3000);
  const world::World w(sc);
  const ClosedLoop loop = closed_loop_for(sc, sc.planner, sc.own.speed_mps);
  int asked = 0;
  const std::function<bool()> stop = [&asked] {
    ++asked;
    return true;
  };
  const auto r =
      detail::repaired(w, sc, loop, start_state(sc), {sc.own.start_W, sc.goal.p_W}, 300.0, stop);
  EXPECT_FALSE(r.has_value());
  EXPECT_EQ(asked, 1);
}

// Among islands the standard alterations rejoin the passage plan at a waypoint ahead in open
// water (rule_manoeuvres' rejoin_leg). On the large map the guide meets t06 (crossing, the own
// ship stands on) where its next waypoint lies abeam of the turning point with a 330 m leg after
// it: every alteration that turned back for that waypoint could not be sailed (the autopilot
// circled). With the surge terms anchored to KVLCC2's (c123bc4) none was clear before rejoin_leg
// (this test fails there); now at least one is.
TEST(Planner, StandardAlterationsAmongIslandsCanBeSailed) {
  DQSD_SKIP_IN_FAST_TIER("the large map is left to the Release tier");
  const PlanResult r = Planner(load("large.yaml", 2000)).plan(60.0);
  ASSERT_TRUE(r.has_route());
  const auto& d = r.diagnostics;
  EXPECT_NE(std::find(d.begin(), d.end(),
                      "a standard alteration for an encounter, sailed by the autopilot, is clear"),
            d.end());
}

// The planner's ranking counts the route's own rule 10 faults as failed checks (route_repair.hpp,
// violations_of), on a map without any traffic too: 20 km against a northbound lane's flow
// (55 min at 6 m/s, over the 3 min of wrong_way_in_lane) is one; the same along it none.
TEST(RouteRanking, TheRoutesRule10FaultsAreFailedChecks) {
  world::Scenario sc;
  world::RouteingArea lane;
  lane.id = "lane";
  lane.kind = world::RouteingKind::tss_lane;
  lane.outer = {{0, -1000}, {20000, -1000}, {20000, 1000}, {0, 1000}};
  lane.orientation_rad = 0.0;
  sc.map.routeing.push_back(lane);
  const auto sailed = [](double psi) {
    VerifyResult v;
    for (int k = 0; k <= 2000; ++k) {
      TrajectoryPoint p;
      const double along = k * 12.0;
      p.state.x_W_m = psi == 0.0 ? -2000.0 + along : 22000.0 - along;
      p.state.psi_rad = psi;
      p.state.u_mps = 6.0;
      p.state.t_s = k * 2.0;
      v.trajectory.push_back(p);
    }
    return v;
  };
  EXPECT_EQ(detail::violations_of(sc, colregs::ColregsOptions{}, sailed(0.0)), 0);
  EXPECT_EQ(detail::violations_of(sc, colregs::ColregsOptions{}, sailed(units::kPi)), 1);
}

}  // namespace
}  // namespace dqsd::plan
