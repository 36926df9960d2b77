// The rules' decision points (colregs/decision_points.hpp) against geometry worked by hand: the
// own ship at the origin heading north at 12 kn unless a test says otherwise.
#include "dqsd/colregs/decision_points.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dqsd::colregs {
namespace {

using units::deg;
using world::Situation;
constexpr double NM = units::kNauticalMile_m;
constexpr double V = 12.0 * units::kKnot_mps;

motion::ShipState own_at(double x_nm, double y_nm, double heading_deg, double speed = V) {
  motion::ShipState s;
  s.x_W_m = x_nm * NM;
  s.y_W_m = y_nm * NM;
  s.psi_rad = deg(heading_deg);
  s.u_mps = speed;
  return s;
}

world::TargetPose pose(double x_nm, double y_nm, double course_deg, double speed = V) {
  world::TargetPose p;
  p.p_W = {x_nm * NM, y_nm * NM};
  p.psi_rad = deg(course_deg);
  p.speed_mps = speed;
  return p;
}

// Reciprocal courses, the target 0.5 nm to port of the own track:
//   1 nm ahead:            closing                         -> not past and clear
//   abeam (0, -0.5):       TCPA = 0, not opening           -> not past and clear
//   0.3 nm astern, port:   opening and abaft the beam      -> past and clear, though 0.58 nm off
TEST(DecisionPoints, HeadOnIsPastAndClearOnceAbaftTheBeamAndOpening) {
  const colregs::ColregsOptions o;
  EXPECT_FALSE(past_and_clear(o, own_at(0, 0, 0), pose(1.0, -0.5, 180)));
  EXPECT_FALSE(past_and_clear(o, own_at(0, 0, 0), pose(0.0, -0.5, 180)));
  EXPECT_TRUE(past_and_clear(o, own_at(0, 0, 0), pose(-0.3, -0.5, 180)));
}

// Forward of the beam and opening (a faster ship ahead drawing away, TCPA < 0): past and clear at
// 2.24 nm (beyond safe_passing_m = 1 nm), not at 0.58 nm.
TEST(DecisionPoints, ForwardOfTheBeamItTakesTheSafePassingDistance) {
  const colregs::ColregsOptions o;
  EXPECT_TRUE(past_and_clear(o, own_at(0, 0, 0), pose(2.0, -1.0, 0, 2.0 * V)));
  EXPECT_FALSE(past_and_clear(o, own_at(0, 0, 0), pose(0.3, -0.5, 0, 2.0 * V)));
  colregs::ColregsOptions wide;
  wide.safe_passing_m = 3.0 * NM;
  wide.risk_dcpa_m = 3.0 * NM;
  EXPECT_FALSE(past_and_clear(wide, own_at(0, 0, 0), pose(2.0, -1.0, 0, 2.0 * V)));
}

// Bow crossing in closed form: the target at the origin heading east (course 090) at V, the own
// ship 2 nm north of it heading south at V. Relative motion (-V south, -V west) meets the target's
// line (x = 0) after 2 nm / V, 2 nm west of it: 2 nm astern. Heading south-east at √2 V... the
// own ship at (2, 4) heading 225° at √2 V: relative velocity (-V, -2V) meets x = 0 at y = 4 - 4 =
// 0 nm: on the target itself; at (2, 5): 1 nm ahead.
TEST(DecisionPoints, BowCrossingMatchesTheClosedForm) {
  const Eigen::Vector2d v_t(0.0, V);
  const BowCrossing astern =
      bow_crossing(Eigen::Vector2d(2.0 * NM, 0.0), Eigen::Vector2d(-V, 0.0) - v_t, deg(90));
  ASSERT_TRUE(astern.crosses);
  EXPECT_NEAR(astern.range_ahead_m, -2.0 * NM, 1e-6);
  const BowCrossing ahead =
      bow_crossing(Eigen::Vector2d(2.0 * NM, 5.0 * NM), Eigen::Vector2d(-V, -V) - v_t, deg(90));
  ASSERT_TRUE(ahead.crosses);
  EXPECT_NEAR(ahead.range_ahead_m, 1.0 * NM, 1e-6);
  // Moving away from the line: no crossing.
  EXPECT_FALSE(
      bow_crossing(Eigen::Vector2d(2.0 * NM, 0.0), Eigen::Vector2d(V, 0.0), deg(90)).crosses);
}

// A crossing from starboard that has crossed ahead to the port side of the reference course 000
// (target 1 nm north, 0.5 nm west, heading west). Coming back to 330 past a 12-kn target: the
// relative velocity V (0.87, 0.50) meets the target's line (x = 1 nm) after 1.15 nm of relative
// motion, 0.5 + 0.58 = 1.08 nm astern of her: allowed. Past a 6-kn target, 300 has the relative
// velocity V (0.50, -0.37): the line is met after 2 nm / V, 0.5 - 0.73 = 0.23 nm ahead of her
// bow: not allowed; 340, V (0.94, 0.16): 0.67 nm astern: allowed. Not while the target is still
// on the starboard side, and never head-on before past and clear.
TEST(DecisionPoints, ACrossingMayBeResumedTowardTheSternNeverTheBow) {
  const colregs::ColregsOptions o;
  world::Encounter crossing;
  crossing.situation = Situation::crossing_give_way;
  const world::TargetPose crossed = pose(1.0, -0.5, 270);
  EXPECT_TRUE(may_resume(o, crossing, own_at(0, 0, 330), crossed));
  const BowCrossing b =
      bow_crossing(Eigen::Vector2d(-NM, 0.5 * NM),
                   V * Eigen::Vector2d(std::cos(deg(330)), std::sin(deg(330)) + 1.0), deg(270));
  EXPECT_NEAR(b.range_ahead_m, -(0.5 + 0.5 / std::cos(deg(30))) * NM, 1e-6);
  const world::TargetPose slow = pose(1.0, -0.5, 270, 0.5 * V);
  EXPECT_FALSE(may_resume(o, crossing, own_at(0, 0, 300), slow));
  EXPECT_TRUE(may_resume(o, crossing, own_at(0, 0, 340), slow));
  EXPECT_FALSE(may_resume(o, crossing, own_at(0, 0, 330), pose(1.0, 0.5, 270)));
  world::Encounter head_on = crossing;
  head_on.situation = Situation::head_on;
  EXPECT_FALSE(may_resume(o, head_on, own_at(0, 0, 330), pose(1.0, -0.5, 180)));
}

// Rule 17(a)(ii) on the kept track: a crossing ship from port on a collision course (CPA 0 at
// (5 nm, 0) after 25 min) becomes "evidently not acting" at 3 nm; one that passes 1.5 nm ahead
// never does. The own ship's own departure does not enter: the function sees only the encounter.
TEST(DecisionPoints, FreeToActOnTheKeptTrackWithinTheActionRange) {
  const colregs::ColregsOptions o;
  world::Encounter e;
  e.situation = Situation::crossing_stand_on;
  e.reference_course_rad = 0.0;
  e.reference_speed_mps = V;
  const double t_cpa = 5.0 * NM / V;
  world::TargetShip t;
  t.start_W = {5.0 * NM, -5.0 * NM};
  t.course_rad = deg(90);
  t.speed_mps = V;
  // Range on the kept track: √2 · V · (t_cpa - t); 3 nm at t = t_cpa - 3/(√2 V) nm.
  const double t_3nm = t_cpa - 3.0 * NM / (std::sqrt(2.0) * V);
  EXPECT_FALSE(free_to_act(o, e, t.at(t_3nm - 30.0), t_3nm - 30.0));
  EXPECT_TRUE(free_to_act(o, e, t.at(t_3nm + 30.0), t_3nm + 30.0));
  world::TargetShip clear = t;
  clear.start_W.x() += 1.5 * std::sqrt(2.0) * NM;  // its track 1.5·√2 nm north: CPA 1.5 nm
  for (double s = 0.0; s < t_cpa; s += 30.0) EXPECT_FALSE(free_to_act(o, e, clear.at(s), s)) << s;
  // From a later reference (the encounter judged from t = 600 s at the kept position) the same.
  world::Encounter later = e;
  later.reference_time_s = 600.0;
  later.reference_x_W_m = 600.0 * V;
  EXPECT_TRUE(free_to_act(o, later, t.at(t_3nm + 30.0), t_3nm + 30.0));
}

}  // namespace
}  // namespace dqsd::colregs
