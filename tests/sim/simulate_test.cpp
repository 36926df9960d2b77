// The simulator (sim/): the targets' behaviours move as specified, a timed track is interpolated, a
// small closed loop reaches the goal clear of the traffic and repeats itself, and the summary's
// counters count what they say on hand-made tracks.
#include "dqsd/sim/simulate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "dqsd/colregs/decision_points.hpp"
#include "dqsd/colregs/encounters.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/sim/metrics.hpp"
#include "dqsd/sim/targets.hpp"

namespace dqsd::sim {
namespace {

constexpr double kKn = units::kKnot_mps;
constexpr double kNm = units::kNauticalMile_m;

world::TargetShip target(Eigen::Vector2d p, double course_deg, double speed_kn) {
  world::TargetShip t;
  t.id = "t";
  t.start_W = p;
  t.course_rad = units::deg(course_deg);
  t.speed_mps = speed_kn * kKn;
  t.length_m = 150.0;
  t.beam_m = 25.0;
  return t;
}

/// An own ship on a straight line north at 12 kn from the origin (far from the targets below
/// unless a test puts it near).
motion::ShipState own_at(double t_s, Eigen::Vector2d p0 = Eigen::Vector2d(-50 * kNm, 0.0)) {
  motion::ShipState s;
  s.t_s = t_s;
  s.x_W_m = p0.x() + 12.0 * kKn * t_s;
  s.y_W_m = p0.y();
  s.u_mps = 12.0 * kKn;
  return s;
}

double course_deg(const TargetMover& m) {
  return units::to_deg(m.state().course_rad);
}

/// Steps the mover to time t_s (0.5 s steps) with the own ship on its straight line from p0.
void run_to(TargetMover& m, double t_s, Eigen::Vector2d p0 = Eigen::Vector2d(-50 * kNm, 0.0)) {
  while (m.state().t_s < t_s - 1e-9) m.step(own_at(m.state().t_s, p0), 0.5);
}

TEST(TargetBehaviour, KeepHoldsCourseAndSpeed) {
  TargetMover m(target({0.0, 0.0}, 45.0, 10.0), {});
  run_to(m, 600.0);
  const double d = 10.0 * kKn * 600.0;
  EXPECT_NEAR(m.state().p_W.x(), d * std::cos(units::deg(45.0)), 1e-6);
  EXPECT_NEAR(m.state().p_W.y(), d * std::sin(units::deg(45.0)), 1e-6);
  EXPECT_NEAR(course_deg(m), 45.0, 1e-9);
}

TEST(TargetBehaviour, TurnChangesCourseAtItsTimeAtHalfADegreePerSecond) {
  world::TargetShip t = target({0.0, 0.0}, 0.0, 10.0);
  t.behaviour.kind = world::BehaviourKind::turn;
  t.behaviour.at_s = 100.0;
  t.behaviour.course_rad = units::deg(90.0);
  TargetMover m(t, {});
  run_to(m, 100.0);
  EXPECT_NEAR(course_deg(m), 0.0, 1e-9);
  EXPECT_NEAR(m.state().p_W.x(), 10.0 * kKn * 100.0, 1e-6);  // straight north until T
  EXPECT_NEAR(m.state().p_W.y(), 0.0, 1e-9);
  run_to(m, 150.0);
  EXPECT_NEAR(course_deg(m), 25.0, 1e-6);  // 50 s at 0.5 °/s
  run_to(m, 280.0);
  EXPECT_NEAR(course_deg(m), 90.0, 1e-6);  // 90° takes 180 s
  run_to(m, 400.0);
  EXPECT_NEAR(course_deg(m), 90.0, 1e-9);
  EXPECT_NEAR(m.state().speed_mps, 10.0 * kKn, 1e-12);
  // The arc: radius V/r = 589 m, so the ship ends 589 m further north than at T, then runs east.
  const double R = 10.0 * kKn / kTargetTurnRate_radps;
  EXPECT_NEAR(m.state().p_W.x(), 10.0 * kKn * 100.0 + R, 2.0);
}

TEST(TargetBehaviour, SlowChangesSpeedAtItsTimeAtTheDocumentedRate) {
  world::TargetShip t = target({0.0, 0.0}, 90.0, 10.0);
  t.behaviour.kind = world::BehaviourKind::slow;
  t.behaviour.at_s = 60.0;
  t.behaviour.speed_mps = 0.0;
  TargetMover m(t, {});
  run_to(m, 60.0);
  EXPECT_NEAR(m.state().speed_mps, 10.0 * kKn, 1e-12);
  run_to(m, 160.0);
  EXPECT_NEAR(m.state().speed_mps, 10.0 * kKn - 100.0 * kTargetSpeedRate_mps2, 1e-9);
  const double stop_s = 60.0 + 10.0 * kKn / kTargetSpeedRate_mps2;  // 574 s
  run_to(m, stop_s + 1.0);
  EXPECT_EQ(m.state().speed_mps, 0.0);
  const Eigen::Vector2d stopped = m.state().p_W;
  // Stopping distance v²/(2a) after T, plus 60 s at speed before it.
  const double v = 10.0 * kKn;
  EXPECT_NEAR(stopped.y(), v * 60.0 + v * v / (2.0 * kTargetSpeedRate_mps2), 3.0);
  run_to(m, stop_s + 600.0);
  EXPECT_EQ(m.state().p_W, stopped);
}

world::TargetPose pose_of(const motion::ShipState& s) {
  world::TargetPose p;
  p.p_W = Eigen::Vector2d(s.x_W_m, s.y_W_m);
  p.psi_rad = s.psi_rad;
  p.speed_mps = s.u_mps;
  return p;
}

// A crossing: the target eastbound, the own ship northbound on its starboard side: the target is
// the give-way vessel. It alters 40° to starboard, holds until past and clear (from its side, by
// colregs::past_and_clear), then returns to 090° in one turn.
TEST(TargetBehaviour, GiveWayAltersToStarboardAndReturnsWhenPastAndClear) {
  const colregs::ColregsOptions o;
  world::TargetShip t = target({3.0 * kNm, -3.0 * kNm}, 90.0, 12.0);
  t.behaviour.kind = world::BehaviourKind::give_way;
  const Eigen::Vector2d own0(0.0, 0.0);
  TargetMover m(t, o);
  double max_course = 0.0, first_clear = -1.0;
  bool turned_back_before_clear = false;
  while (m.state().t_s < 3000.0) {
    const motion::ShipState own = own_at(m.state().t_s, own0);
    const bool clear = colregs::past_and_clear(o, as_ship_state(m.state()), pose_of(own));
    if (clear && first_clear < 0.0 && m.altered_at_s()) first_clear = m.state().t_s;
    const double before = course_deg(m);
    m.step(own, 0.5);
    max_course = std::max(max_course, course_deg(m));
    if (first_clear < 0.0 && m.altered_at_s() && course_deg(m) < before - 1e-9)
      turned_back_before_clear = true;
  }
  ASSERT_TRUE(m.altered_at_s());
  EXPECT_EQ(m.give_way_situation(), world::Situation::crossing_give_way);
  // 4.24 nm apart at t = 0: within the 5 nm activation range at once.
  EXPECT_DOUBLE_EQ(*m.altered_at_s(), 0.0);
  EXPECT_NEAR(max_course, 130.0, 1e-6);
  EXPECT_FALSE(turned_back_before_clear);
  ASSERT_TRUE(m.returned_at_s());
  EXPECT_DOUBLE_EQ(*m.returned_at_s(), first_clear);
  EXPECT_GT(*m.returned_at_s(), 80.0);  // after the 80 s turn at least
  EXPECT_EQ(m.phase(), GiveWayPhase::done);
  EXPECT_NEAR(course_deg(m), 90.0, 1e-6);
  // The course on the track: 130° while holding, 90° once back (80 s after turning back).
  EXPECT_NEAR(units::to_deg(m.track()[2 * 100].pose.psi_rad), 130.0, 1e-6);
  const double back_s = *m.returned_at_s() + 80.0;
  EXPECT_NEAR(units::to_deg(m.target().at(0).psi_rad), 90.0, 1e-9);
  world::TargetShip actual = t;
  actual.track = m.track();
  EXPECT_NEAR(units::to_deg(actual.at(back_s + 1.0).psi_rad), 90.0, 1e-6);
  EXPECT_NEAR(units::to_deg(actual.at(*m.returned_at_s() + 40.0).psi_rad), 110.0, 0.3);
}

TEST(TargetBehaviour, GiveWayStandsOnWhenItIsTheStandOnVessel) {
  // The same crossing mirrored: the own ship on the target's port side; the target stands on.
  world::TargetShip t = target({3.0 * kNm, 3.0 * kNm}, 270.0, 12.0);
  t.behaviour.kind = world::BehaviourKind::give_way;
  TargetMover m(t, {});
  run_to(m, 2000.0, Eigen::Vector2d(0.0, 0.0));
  EXPECT_FALSE(m.altered_at_s());
  EXPECT_NEAR(std::remainder(m.state().course_rad - units::deg(270.0), 2 * units::kPi), 0.0, 1e-9);
}

TEST(TargetBehaviour, IgnoreKeepsOnWhereGiveWayWouldAct) {
  world::TargetShip t = target({3.0 * kNm, -3.0 * kNm}, 90.0, 12.0);
  t.behaviour.kind = world::BehaviourKind::ignore;
  TargetMover m(t, {});
  run_to(m, 900.0, Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(course_deg(m), 90.0, 1e-9);
  EXPECT_NEAR(m.state().p_W.y(), -3.0 * kNm + 12.0 * kKn * 900.0, 1e-6);
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double f = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + f * d)).norm();
}

TEST(TargetBehaviour, RouteSailsItsWaypointsAtTheirSpeeds) {
  world::TargetShip t = target({0.0, 0.0}, 0.0, 10.0);
  t.behaviour.kind = world::BehaviourKind::route;
  t.behaviour.route = {
      {{0.0, 0.0}, 10.0 * kKn}, {{3000.0, 0.0}, 6.0 * kKn}, {{3000.0, 3000.0}, 6.0 * kKn}};
  TargetMover m(t, {});
  double least_to_corner = 1e9, farthest_from_route = 0.0;
  bool slowed_on_first_leg = false;
  while (m.state().t_s < 1500.0) {
    m.step(own_at(m.state().t_s), 0.5);
    const Eigen::Vector2d p = m.state().p_W;
    least_to_corner = std::min(least_to_corner, (p - Eigen::Vector2d(3000.0, 0.0)).norm());
    const double off = std::min(distance_to_segment(p, {0.0, 0.0}, {3000.0, 0.0}),
                                distance_to_segment(p, {3000.0, 0.0}, {3000.0, 1e5}));
    farthest_from_route = std::max(farthest_from_route, off);
    if (p.x() < 2000.0 && m.state().speed_mps < 10.0 * kKn - 1e-9) slowed_on_first_leg = true;
  }
  EXPECT_FALSE(slowed_on_first_leg);
  // The 90° corner is cut on the turning circle from the wheel-over point R tan 45° before it:
  // it passes R (√2 - 1) from the corner, R = V / r at the speed of the turn (10 kn slowing to 6).
  const double R = 10.0 * kKn / kTargetTurnRate_radps;
  EXPECT_LT(least_to_corner, R * (std::sqrt(2.0) - 1.0) + 20.0);
  EXPECT_LT(farthest_from_route, R * (std::sqrt(2.0) - 1.0) + 20.0);
  EXPECT_NEAR(course_deg(m), 90.0, 0.5);  // on the last leg, east
  EXPECT_NEAR(m.state().speed_mps, 6.0 * kKn, 1e-9);
  EXPECT_NEAR(m.state().p_W.x(), 3000.0, 30.0);
}

TEST(TimedTrack, AtInterpolatesTheTrackAndDeadReckonsOutsideIt) {
  world::TargetShip t = target({0.0, 0.0}, 0.0, 10.0);
  world::TargetPose a, b;
  a.p_W = {0.0, 0.0};
  a.psi_rad = units::deg(350.0);
  a.speed_mps = 4.0;
  b.p_W = {100.0, 20.0};
  b.psi_rad = units::deg(10.0);
  b.speed_mps = 6.0;
  t.track = {{10.0, a}, {30.0, b}};
  const world::TargetPose mid = t.at(20.0);
  EXPECT_NEAR(mid.p_W.x(), 50.0, 1e-9);
  EXPECT_NEAR(mid.p_W.y(), 10.0, 1e-9);
  EXPECT_NEAR(mid.speed_mps, 5.0, 1e-12);
  EXPECT_NEAR(std::remainder(mid.psi_rad, 2 * units::kPi), 0.0, 1e-12);  // the shorter arc
  const world::TargetPose after = t.at(40.0);                            // 10 s on at 6 m/s, 10°
  EXPECT_NEAR(after.p_W.x(), 100.0 + 60.0 * std::cos(units::deg(10.0)), 1e-9);
  EXPECT_NEAR(after.p_W.y(), 20.0 + 60.0 * std::sin(units::deg(10.0)), 1e-9);
  const world::TargetPose before = t.at(0.0);  // 10 s back at 4 m/s, 350°
  EXPECT_NEAR(before.p_W.x(), -40.0 * std::cos(units::deg(350.0)), 1e-9);
  t.track.clear();  // without a track: course and speed from start_W
  EXPECT_NEAR(t.at(20.0).p_W.x(), 200.0 * kKn, 1e-9);
}

colregs::Track headings(const std::vector<double>& deg) {
  colregs::Track t;
  for (std::size_t i = 0; i < deg.size(); ++i) {
    motion::ShipState s;
    s.t_s = static_cast<double>(i);
    s.psi_rad = units::deg(deg[i]);
    t.push_back(s);
  }
  return t;
}

/// Headings from `from` to `to` in 1° steps.
void sweep(std::vector<double>& h, double from, double to) {
  const double step = to > from ? 1.0 : -1.0;
  for (double x = from; step * (to - x) > 0.0; x += step) h.push_back(x);
  h.push_back(to);
}

TEST(Metrics, CourseReversalsCountTurnsBackOfMoreThan90Degrees) {
  std::vector<double> h;
  sweep(h, 0, 40);
  sweep(h, 40, 0);
  EXPECT_EQ(course_reversals(headings(h)), 0);  // an alteration and return
  h.clear();
  sweep(h, 0, 100);
  sweep(h, 100, 0);
  EXPECT_EQ(course_reversals(headings(h)), 1);
  sweep(h, 0, 120);
  sweep(h, 120, 60);  // back 60° only: not a reversal
  EXPECT_EQ(course_reversals(headings(h)), 2);
  h.clear();
  sweep(h, 0, 720);  // two full circles, one way: no reversal (the angle wraps)
  EXPECT_EQ(course_reversals(headings(h)), 0);
  h.clear();
  sweep(h, 350, 260);  // across north: 90° is not more than 90°
  sweep(h, 260, 350);
  EXPECT_EQ(course_reversals(headings(h)), 0);
  h.clear();
  sweep(h, 10, -85);  // 95° to port across north, then back 95°
  sweep(h, -85, 10);
  EXPECT_EQ(course_reversals(headings(h)), 1);
}

plan::Trajectory straight_north(double speed_mps, double duration_s) {
  plan::Trajectory r;
  for (double t = 0.0; t <= duration_s; t += 10.0) {
    motion::ShipState s;
    s.t_s = t;
    s.x_W_m = speed_mps * t;
    s.u_mps = speed_mps;
    r.push_back({s, 0.0});
  }
  return r;
}

TEST(Metrics, PassingSideIsTheTargetsSideAtTheLeastDistance) {
  const plan::Trajectory route = straight_north(6.0, 1000.0);  // 6 km north
  EXPECT_EQ(passing_side(route, target({3000.0, 500.0}, 0.0, 0.0), 5000.0), PassingSide::starboard);
  EXPECT_EQ(passing_side(route, target({3000.0, -500.0}, 0.0, 0.0), 5000.0), PassingSide::port);
  // A head-on target 300 m to port of the track, 10 kn southbound.
  EXPECT_EQ(passing_side(route, target({5000.0, -300.0}, 180.0, 10.0), 5000.0), PassingSide::port);
  // Already astern (least at the first knot), not passed by the end, or too far off: none.
  EXPECT_EQ(passing_side(route, target({-1000.0, 100.0}, 180.0, 5.0), 5000.0), PassingSide::none);
  EXPECT_EQ(passing_side(route, target({9000.0, 100.0}, 0.0, 0.0), 5000.0), PassingSide::none);
  EXPECT_EQ(passing_side(route, target({3000.0, 6000.0}, 0.0, 0.0), 5000.0), PassingSide::none);
}

TEST(Metrics, SideChangesCountChangesBetweenPlansSkippingNone) {
  using S = PassingSide;
  EXPECT_EQ(side_changes({}), 0);
  EXPECT_EQ(side_changes({S::port, S::port, S::none, S::port}), 0);
  EXPECT_EQ(side_changes({S::port, S::none, S::starboard, S::starboard, S::port}), 2);
  EXPECT_EQ(side_changes({S::none, S::starboard, S::port}), 1);
}

// A short closed loop: a crossing from port with a target that gives way, few replans, a small
// iteration budget. It reaches the goal without contact, the target's actual track is the one
// evaluated, and the run repeats itself exactly.
TEST(Simulate, SmallClosedLoopReachesTheGoalWithoutContact) {
  smooth::Problem sc =
      io::read_scenario(std::string(DQSD_MAPS) + "/simulate/crossing-port-give-way.yaml");
  SimulationOptions o;
  o.replan_interval_s = 300.0;
  o.iterations = 100;
  const SimulationResult r = simulate(sc, o);
  ASSERT_EQ(r.status, SimulationStatus::reached_goal);
  EXPECT_FALSE(r.contact);
  const motion::ShipState& last = r.own_track.back();
  EXPECT_LE((Eigen::Vector2d(last.x_W_m, last.y_W_m) - sc.goal.p_W).norm(), sc.goal.radius_m);
  EXPECT_GE(r.replans, 2);
  EXPECT_EQ(r.plans.size(), static_cast<std::size_t>(r.replans + 1));
  for (std::size_t i = 1; i < r.plans.size(); ++i)
    EXPECT_NEAR(r.plans[i].t_s, 300.0 * static_cast<double>(i), 1e-6);
  EXPECT_EQ(r.iterations, 100);
  // Clear: more than the two half lengths apart at every sailed state.
  ASSERT_TRUE(r.least_distance_m);
  EXPECT_GT(*r.least_distance_m, 0.5 * (sc.own.ship.particulars.length_m + 180.0));
  // The target acted and its track is what the evaluation read.
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].altered_at_s);
  ASSERT_FALSE(r.actual.targets[0].track.empty());
  EXPECT_NEAR(r.actual.targets[0].track.back().t_s, last.t_s, 1e-6);
  const double t_mid = 600.0;
  EXPECT_GT(std::abs(r.actual.targets[0].at(t_mid).psi_rad - sc.targets[0].course_rad), 0.1);
  ASSERT_EQ(r.evaluation.targets.size(), 1u);
  EXPECT_NEAR(r.evaluation.targets[0].dcpa_m, r.targets[0].least_distance_m, 30.0);
  EXPECT_NEAR(r.passage_ratio, r.passage_time_s / r.straight_time_s, 1e-12);
  // Deterministic: the same options give the same run.
  const SimulationResult again = simulate(sc, o);
  ASSERT_EQ(again.own_track.size(), r.own_track.size());
  EXPECT_EQ(again.own_track.back().x_W_m, last.x_W_m);
  EXPECT_EQ(again.own_track.back().y_W_m, last.y_W_m);
}

/// The farthest the sailed track strays from a plan's predicted trajectory over [0, until_s].
double strayed_m(const SimulationResult& r, std::size_t plan, double until_s) {
  double worst = 0.0;
  const plan::Trajectory& predicted = r.plans[plan].trajectory;
  for (const motion::ShipState& s : r.own_track) {
    if (s.t_s > until_s) break;
    // The predicted state at the same time (knots a propagation step apart), interpolated.
    std::size_t k = 1;
    while (k + 1 < predicted.size() && predicted[k].state.t_s < s.t_s) ++k;
    const motion::ShipState& a = predicted[k - 1].state;
    const motion::ShipState& b = predicted[k].state;
    const double w = std::clamp((s.t_s - a.t_s) / std::max(1e-9, b.t_s - a.t_s), 0.0, 1.0);
    const Eigen::Vector2d p((1 - w) * a.x_W_m + w * b.x_W_m, (1 - w) * a.y_W_m + w * b.y_W_m);
    worst = std::max(worst, (p - Eigen::Vector2d(s.x_W_m, s.y_W_m)).norm());
  }
  return worst;
}

// Plans are made for the ship that sails them (PlannerShip::sailed, the default): the MMG KVLCC2's
// linearised model, particulars and hull, which the result's scenario carries; with
// PlannerShip::scenario, for the scenario's own ship (another hull). The plan's legs are sailed as
// the planner sails them (its autopilot and wheel-over points, plan::course_orders_along): with the
// planner given the sailed ship, the first plan's predicted trajectory (its own model) and the
// track the MMG model sails along it part by less than a ship length in the first ten minutes of a
// 35° alteration, and by less than with the planner given the other hull.
TEST(Simulate, PlansAreMadeForTheShipThatSailsThem) {
  const smooth::Problem sc =
      io::read_scenario(std::string(DQSD_MAPS) + "/simulate/head-on-ignore.yaml");
  SimulationOptions o;
  o.replan_interval_s = 600.0;
  o.iterations = 100;
  o.time_limit_s = 700.0;
  const SimulationResult sailed = simulate(sc, o);
  EXPECT_EQ(sailed.planner_ship, PlannerShip::sailed);
  EXPECT_EQ(sailed.actual.own.ship.particulars.name, "kvlcc2-linearised");
  EXPECT_NEAR(sailed.actual.own.ship.particulars.length_m, 320.0, 1e-9);
  o.planner_ship = PlannerShip::scenario;
  const SimulationResult other = simulate(sc, o);
  EXPECT_EQ(other.actual.own.ship.particulars.name, sc.own.ship.particulars.name);
  ASSERT_FALSE(sailed.plans.empty());
  ASSERT_FALSE(other.plans.empty());
  ASSERT_TRUE(sailed.plans[0].adopted);
  // The first plan turns (the standard alteration for the head-on ship): the comparison is of a
  // turn.
  ASSERT_GE(sailed.plans[0].waypoints_W.size(), 3u);
  const double L = sailed.actual.own.ship.particulars.length_m;
  const double d_sailed = strayed_m(sailed, 0, 600.0), d_other = strayed_m(other, 0, 600.0);
  std::cout << "strayed from the first plan in 600 s: " << d_sailed << " m (planned for the ship "
            << "sailed), " << d_other << " m (for the scenario's)\n";
  EXPECT_LT(d_sailed, L);
  EXPECT_LT(d_sailed, d_other);
}

// Decision stability (issue #28 item 7) where the remaining route fails a check by a hair: on
// imazu-21 in the loop (defaults: 60 s replans, 200 iterations) the first plan's port alteration
// at 3/4 speed, re-sailed from the states reached, turned back toward ts3 a few seconds before she
// was past and clear, 28 min ahead, and the third replan took a starboard route instead: three
// passing-side changes. The remaining route with its hold a tenth or a quarter of a mile longer
// (replan_memory.cpp, held_longer) is kept instead: at most one.
TEST(Simulate, AReplanHoldsOnALittleLongerRatherThanTurnTheOtherWay) {
  const smooth::Problem sc = io::read_scenario(std::string(DQSD_MAPS) + "/imazu/imazu-21.yaml");
  SimulationOptions o;
  o.time_limit_s = 900.0;  // the decisions of the first quarter hour
  const SimulationResult r = simulate(sc, o);
  EXPECT_FALSE(r.contact);
  EXPECT_LE(r.passing_side_changes, 1);
}

// turn-toward: the target's course order changes at 420 s and she turns at 0.5°/s, so her course
// is 10° off the one seen at the 420 s plan 20 s later. With replan_on_manoeuvre a replan comes
// then, between the interval's plans at 420 and 480 s; without, every plan is on the minute.
TEST(Simulate, ATargetsTurnTriggersAReplanAtOnceWhenAsked) {
  const smooth::Problem sc =
      io::read_scenario(std::string(DQSD_MAPS) + "/simulate/turn-toward.yaml");
  SimulationOptions o;
  o.time_limit_s = 600.0;
  o.iterations = 500;
  const auto off_the_minute = [](const SimulationResult& r) {
    std::vector<double> t;
    for (const PlanRecord& p : r.plans)
      if (std::abs(std::remainder(p.t_s, 60.0)) > 1e-6) t.push_back(p.t_s);
    return t;
  };
  const SimulationResult plain = simulate(sc, o);
  EXPECT_EQ(plain.manoeuvre_replans, 0);
  EXPECT_TRUE(off_the_minute(plain).empty());
  o.replan_on_manoeuvre = true;
  const SimulationResult watched = simulate(sc, o);
  EXPECT_GE(watched.manoeuvre_replans, 1);
  const std::vector<double> t = off_the_minute(watched);
  ASSERT_FALSE(t.empty());
  EXPECT_GT(t.front(), 420.0);
  EXPECT_LT(t.front(), 450.0);  // 10° of her turn: 20 s after the order, and a step
}

TEST(Simulate, BadOptionsAreRefused) {
  smooth::Problem sc =
      io::read_scenario(std::string(DQSD_MAPS) + "/simulate/crossing-port-give-way.yaml");
  SimulationOptions o;
  o.replan_interval_s = 0.0;
  EXPECT_THROW(simulate(sc, o), std::invalid_argument);
  o = {};
  o.time_limit_s = -1.0;
  EXPECT_THROW(simulate(sc, o), std::invalid_argument);
}

}  // namespace
}  // namespace dqsd::sim
