// COLREGs: CPA against a closed form, the classification of each situation, the evaluation of
// hand-made routes (issue #14's four cases and more), and the rule costs' signs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/colregs/narrow_channel.hpp"
#include "dqsd/colregs/restricted_visibility.hpp"
#include "dqsd/colregs/rule_costs.hpp"
#include "dqsd/plan/problem.hpp"

namespace dqsd::colregs {
namespace {

using units::deg;
using world::Situation;
constexpr double NM = units::kNauticalMile_m;
constexpr double V = 12.0 * units::kKnot_mps;

world::TargetShip target(double x_nm, double y_nm, double course_deg, double speed_mps = V) {
  world::TargetShip t;
  t.id = "t";
  t.start_W = {x_nm * NM, y_nm * NM};
  t.course_rad = deg(course_deg);
  t.speed_mps = speed_mps;
  t.length_m = 200.0;
  t.beam_m = 32.0;
  return t;
}

/// The own ship from the origin at speed V, heading north, then each (time, heading) change
/// applied instantly; a state every 5 s for `duration_s`.
Track sail(std::vector<std::pair<double, double>> changes_deg, double duration_s = 3600.0,
           double speed = V) {
  Track out;
  motion::ShipState s;
  s.u_mps = speed;
  std::size_t next = 0;
  for (double t = 0.0; t <= duration_s; t += 5.0) {
    while (next < changes_deg.size() && changes_deg[next].first <= t)
      s.psi_rad = deg(changes_deg[next++].second);
    s.t_s = t;
    out.push_back(s);
    s.x_W_m += 5.0 * speed * std::cos(s.psi_rad);
    s.y_W_m += 5.0 * speed * std::sin(s.psi_rad);
  }
  return out;
}

// The COLREGs functions with the problem's own options (as the planner calls them).
Evaluation evaluate(const plan::Problem& sc, const Track& route) {
  return colregs::evaluate(sc, sc.colregs, route);
}
RuleCost rule_cost_rate(const plan::Problem& sc, const motion::ShipState& s) {
  return colregs::rule_cost_rate(sc, sc.colregs, s);
}
std::vector<world::Encounter> classify_all(const plan::Problem& sc, const Track& track) {
  return colregs::classify_all(sc, sc.colregs, track);
}

plan::Problem with(std::vector<world::TargetShip> targets) {
  plan::Problem sc;
  sc.targets = std::move(targets);
  for (std::size_t i = 0; i < sc.targets.size(); ++i) sc.targets[i].id = "t" + std::to_string(i);
  return sc;
}

std::vector<std::string> checks(const TargetEvaluation& t) {
  std::vector<std::string> out;
  for (const Check& c : t.reasons) out.push_back(c.check);
  return out;
}

bool has(const TargetEvaluation& t, const std::string& name) {
  const auto c = checks(t);
  return std::find(c.begin(), c.end(), name) != c.end();
}

TEST(Colregs, ClosestApproachMatchesTheClosedForm) {
  // Reciprocal courses 10 km apart with a 300 m offset, 5 m/s each: TCPA = 10 000 / 10, DCPA = 300.
  const Cpa c = closest_approach({0, 0}, {5, 0}, {10000, 300}, {-5, 0});
  EXPECT_NEAR(c.tcpa_s, 1000.0, 1e-9);
  EXPECT_NEAR(c.dcpa_m, 300.0, 1e-9);
  // Perpendicular at equal speed, the target 1 nm ahead of the crossing point: DCPA = 1/√2 nm.
  const Cpa p = closest_approach({0, 0}, {V, 0}, {5 * NM, -5.0 * NM + NM}, {0, V});
  EXPECT_NEAR(p.dcpa_m, NM / std::sqrt(2.0), 1e-6);
  const Cpa same = closest_approach({0, 0}, {V, 0}, {100, 50}, {V, 0});
  EXPECT_EQ(same.tcpa_s, 0.0);
  EXPECT_NEAR(same.dcpa_m, std::hypot(100.0, 50.0), 1e-12);
}

TEST(Colregs, RelativeBearingIsClockwiseFromTheBow) {
  EXPECT_NEAR(relative_bearing({0, 0}, 0.0, {1, 1}), deg(45),
              1e-12);  // NE of a ship heading N: starboard bow
  EXPECT_NEAR(relative_bearing({0, 0}, deg(90), {1, 0}), deg(-90),
              1e-12);  // N of a ship heading E: port beam
  EXPECT_NEAR(std::abs(relative_bearing({0, 0}, 0.0, {-1, 0})), units::kPi, 1e-12);
}

TEST(Colregs, EachSituationIsClassified) {
  const Track straight = sail({});
  const colregs::ColregsOptions o;
  const auto situation = [&](const world::TargetShip& t) {
    return classify(o, t, 0, straight).situation;
  };
  EXPECT_EQ(situation(target(12, 0, 180)), Situation::head_on);
  EXPECT_EQ(situation(target(6, 6, 270)), Situation::crossing_give_way);      // from starboard
  EXPECT_EQ(situation(target(6, -6, 90)), Situation::crossing_stand_on);      // from port
  EXPECT_EQ(situation(target(1.8, 0, 0, 0.7 * V)), Situation::overtaking);    // slower, ahead
  EXPECT_EQ(situation(target(-1.5, 0.1, 0, 1.5 * V)), Situation::overtaken);  // faster, astern
  EXPECT_EQ(situation(target(12, 3, 180)), Situation::none);                  // passes 3 nm off
  // On a collision course at the point (6, 0) nm, fine on the bow (6°) but 12° off reciprocal,
  // outside the head-on sector: a crossing.
  EXPECT_EQ(situation(target(6 + 6 * std::cos(deg(12)), 6 * std::sin(deg(12)), 180 + 12)),
            Situation::crossing_give_way);
  // Never within the activation range: none, and not in range.
  const world::Encounter far = classify(o, target(40, 40, 0), 0, straight);
  EXPECT_FALSE(far.in_range);
  EXPECT_EQ(far.situation, Situation::none);
}

// Classified where the risk is first seen and lasts within the observation range (12 nm), before
// the activation range (rule 14(c): the situation as it appeared, not as an early alteration
// made it); a risk that appears only inside the activation range is classified there.
TEST(Colregs, ClassifiedWhereTheRiskIsFirstSeen) {
  const world::Encounter e = classify({}, target(20, 0, 180), 0, sail({}, 7200.0));
  ASSERT_TRUE(e.in_range);
  // Closing at 2V from 20 nm: within 12 nm after 8 nm of closing, 20 min; states every 5 s.
  EXPECT_NEAR(e.t_activation_s, 8.0 * NM / (2.0 * V), 5.0);
  EXPECT_TRUE(e.before_activation);
  EXPECT_EQ(e.situation, Situation::head_on);
  EXPECT_NEAR(e.predicted_dcpa_m, 0.0, 1e-6);
  // A ship 6 nm ahead, 3 nm to starboard, on the reciprocal course (DCPA 3 nm: no risk) turns at
  // (5, 3) nm, at t = 5 min and 5 nm range, toward (4.125, 0) nm, where both arrive at t = 20.6
  // min (3.125 nm each): the risk appears inside the activation range and is classified there.
  world::TargetShip late = target(6, 3, 180);
  late.waypoints_W = {
      late.start_W, {5.0 * NM, 3.0 * NM}, {4.125 * NM, 0.0}, {3.25 * NM, -3.0 * NM}};
  const world::Encounter c = classify({}, late, 0, sail({}));
  ASSERT_TRUE(c.in_range);
  EXPECT_NEAR(c.t_activation_s, 300.0, 10.0);
  EXPECT_EQ(c.situation, Situation::crossing_give_way);
  EXPECT_LT(c.predicted_dcpa_m, 0.05 * NM);
}

TEST(Colregs, StraightThroughAHeadOnEncounterIsAViolation) {
  const Evaluation ev = evaluate(with({target(12, 0.05, 180)}), sail({}));
  ASSERT_EQ(ev.targets.size(), 1u);
  const TargetEvaluation& t = ev.targets[0];
  EXPECT_EQ(t.encounter.situation, Situation::head_on);
  EXPECT_EQ(t.verdict, Verdict::violation);
  EXPECT_TRUE(has(t, "action_not_apparent"));
  EXPECT_TRUE(has(t, "not_well_clear"));
  EXPECT_TRUE(has(t, "starboard_to_starboard"));  // 0.05 nm to starboard, held
  EXPECT_EQ(t.rules, (std::vector<int>{8, 14, 16}));
  ASSERT_TRUE(ev.compliance.has_value());
  EXPECT_EQ(*ev.compliance, 0.0);
}

TEST(Colregs, AnEarlyStarboardTurnOf30DegreesIsCompliant) {
  // The turn at 11.7 nm: by the activation range the risk is gone, so the evaluation looks back
  // to the first state with a risk (t = 0) and judges from there.
  const Evaluation ev = evaluate(with({target(12, 0, 180)}), sail({{60.0, 30.0}}));
  const TargetEvaluation& t = ev.targets[0];
  EXPECT_EQ(t.encounter.situation, Situation::head_on);
  EXPECT_TRUE(t.encounter.before_activation);
  EXPECT_EQ(t.verdict, Verdict::compliant) << (t.reasons.empty() ? "" : t.reasons[0].detail);
  EXPECT_GT(t.dcpa_m, 0.5 * NM);
  // The same turn at the activation range (a head-on target from farther away) is compliant too.
  const Evaluation at5 = evaluate(with({target(16, 0, 180)}), sail({{10.9 * NM / (2 * V), 30.0}}));
  EXPECT_EQ(at5.targets[0].encounter.situation, Situation::head_on);
  EXPECT_EQ(at5.targets[0].verdict, Verdict::compliant);
}

TEST(Colregs, APortTurnForACrossingShipOnTheStarboardBowIsAViolation) {
  const Evaluation ev = evaluate(with({target(6, 6, 270)}), sail({{60.0, -30.0}}));
  const TargetEvaluation& t = ev.targets[0];
  EXPECT_EQ(t.encounter.situation, Situation::crossing_give_way);
  EXPECT_EQ(t.verdict, Verdict::violation);
  EXPECT_TRUE(has(t, "turned_to_port"));
  // Turning to starboard instead, early and by 45°: it passes astern, compliant.
  const Evaluation good = evaluate(with({target(6, 6, 270)}), sail({{60.0, 45.0}, {1500.0, 0.0}}));
  EXPECT_EQ(good.targets[0].verdict, Verdict::compliant)
      << (good.targets[0].reasons.empty() ? "" : good.targets[0].reasons[0].detail);
  // Holding course and speed: the own ship crosses close ahead of it.
  const Evaluation ahead = evaluate(with({target(6, 6.3, 270)}), sail({}));
  EXPECT_TRUE(has(ahead.targets[0], "crossed_ahead"));
}

TEST(Colregs, AStandOnShipThatKeepsItsCourseIsCompliant) {
  // From port, crossing 1 nm ahead of the own ship's track point: DCPA 0.71 nm, a risk by the
  // 1 nm limit, but the other ship keeps clear of the own by more than 0.5 nm.
  const Evaluation ev = evaluate(with({target(5, -5 + 1, 90)}), sail({}));
  const TargetEvaluation& t = ev.targets[0];
  EXPECT_EQ(t.encounter.situation, Situation::crossing_stand_on);
  EXPECT_EQ(t.rules, (std::vector<int>{17}));
  EXPECT_EQ(t.verdict, Verdict::compliant) << (t.reasons.empty() ? "" : t.reasons[0].detail);
  // Turning away at 4 nm, before the rule 17(a)(ii) point: early.
  const double t_4nm = 1.3 * NM / (V * std::sqrt(2.0));  // ranges close at V√2 from 5.66 nm
  const Evaluation early = evaluate(with({target(5, -5 + 1, 90)}), sail({{t_4nm + 60.0, 40.0}}));
  EXPECT_TRUE(has(early.targets[0], "early_action"));
  // Keeping course into a collision with a ship that does not give way: rule 17(b).
  const Evaluation held = evaluate(with({target(6, -6, 90)}), sail({}));
  EXPECT_TRUE(has(held.targets[0], "close_quarters"));
}

// Rule 17(c): "not alter course to port for a vessel on her own port side". The ship from port
// crosses 1 nm ahead (bearing 0° at t = 1200 s, CPA 0.71 nm at 1350 s): a 30° turn to port at
// t = 1080 s, range 1.46 nm with the other ship 16° on the port bow, is one; the same turn at
// t = 1260 s, once it bears 14° on the starboard bow, turns away from it and is not (30°: free to
// act, a smaller departure would not be the substantial action rule 8(b) asks for).
TEST(Colregs, APortTurnCountsForAStandOnShipOnlyWhileTheOtherIsOnThePortSide) {
  const plan::Problem sc = with({target(5, -5 + 1, 90)});
  const Evaluation before = evaluate(sc, sail({{1080.0, -30.0}}));
  EXPECT_EQ(before.targets[0].encounter.situation, Situation::crossing_stand_on);
  EXPECT_TRUE(has(before.targets[0], "turned_to_port"));
  const Evaluation after = evaluate(sc, sail({{1260.0, -30.0}}));
  EXPECT_FALSE(has(after.targets[0], "turned_to_port"));
  EXPECT_EQ(after.targets[0].verdict, Verdict::compliant)
      << (after.targets[0].reasons.empty() ? "" : after.targets[0].reasons[0].detail);
}

TEST(Colregs, GivingWayToOneShipExcusesAStandOnChange) {
  // Head-on ahead and a ship from port: the starboard turn for the head-on one is not an early
  // action against the other.
  const plan::Problem sc = with({target(12, 0, 180), target(5, -5 + 1, 90)});
  const Evaluation ev = evaluate(sc, sail({{60.0, 30.0}}));
  ASSERT_EQ(ev.targets.size(), 2u);
  EXPECT_EQ(ev.targets[0].verdict, Verdict::compliant);
  EXPECT_FALSE(has(ev.targets[1], "early_action"));
}

TEST(Colregs, OvertakingMustPassWellClear) {
  const Evaluation close = evaluate(with({target(1.8, 0.2, 0, 0.7 * V)}), sail({}));
  EXPECT_EQ(close.targets[0].encounter.situation, Situation::overtaking);
  EXPECT_TRUE(has(close.targets[0], "not_well_clear"));
  const Evaluation wide =
      evaluate(with({target(1.8, 0.0, 0, 0.7 * V)}), sail({{30.0, 30.0}, {900.0, 0.0}}));
  EXPECT_EQ(wide.targets[0].verdict, Verdict::compliant);
}

TEST(Colregs, RuleCostsPointTheRightWay) {
  plan::Problem sc = with({target(8, 0, 180)});
  motion::ShipState s;
  s.u_mps = V;
  EXPECT_EQ(rule_cost_rate(sc, s).rate, 0.0);  // no encounters classified: no rule costs
  sc.encounters = classify_all(sc, sail({}));
  const RuleCost ahead = rule_cost_rate(sc, s);
  EXPECT_GT(ahead.collision_risk, 0.9);
  EXPECT_NEAR(ahead.not_apparent, 1.0, 1e-12);
  EXPECT_EQ(ahead.port_turn, 0.0);
  s.psi_rad = deg(-12);  // still a risk (DCPA 0.84 nm), 7° past the tolerance
  const RuleCost port = rule_cost_rate(sc, s);
  s.psi_rad = deg(12);
  const RuleCost starboard = rule_cost_rate(sc, s);
  EXPECT_GT(port.port_turn, 0.5);
  EXPECT_EQ(starboard.port_turn, 0.0);
  EXPECT_LT(starboard.not_apparent, ahead.not_apparent);
  EXPECT_GT(port.rate, starboard.rate);
  sc.colregs.costs = false;
  EXPECT_EQ(rule_cost_rate(sc, s).rate, 0.0);

  // Stand-on: a course change before the rule 17 point costs; none when holding course.
  plan::Problem so = with({target(5, -5 + 1, 90)});
  so.encounters = classify_all(so, sail({}));
  motion::ShipState h;
  h.u_mps = V;
  EXPECT_EQ(rule_cost_rate(so, h).stand_on, 0.0);
  h.psi_rad = deg(30);
  EXPECT_GT(rule_cost_rate(so, h).stand_on, 0.9);
  // Standing on (before the rule 17 point): the target is marked, so that the objective does not
  // defend the own domain against it; inside 2 nm it is not.
  EXPECT_EQ(rule_cost_rate(so, h).standing_on, 1u);
  motion::ShipState close = h;
  close.t_s = 1200.0;  // 0.4 nm apart
  close.x_W_m = V * close.t_s;
  close.psi_rad = 0.0;
  EXPECT_EQ(rule_cost_rate(so, close).standing_on, 0u);
}

TEST(Colregs, CrossingAheadCostsAndPassingAsternDoesNot) {
  plan::Problem sc = with({target(6, 6, 270)});
  sc.encounters = classify_all(sc, sail({}));
  ASSERT_EQ(sc.encounters[0].situation, Situation::crossing_give_way);
  motion::ShipState s;
  s.u_mps = V;
  s.psi_rad = deg(-10);  // heading to cross ahead of it
  EXPECT_GT(rule_cost_rate(sc, s).crossing_ahead, 0.0);
  s.psi_rad = deg(60);  // toward its stern
  EXPECT_EQ(rule_cost_rate(sc, s).crossing_ahead, 0.0);
}

TEST(Colregs, NominalTrackSailsTheWaypointsAtTheSpeed) {
  const Track t = nominal_track({{0, 0}, {1000, 0}, {1000, 1000}}, 10.0, 5.0, 10.0);
  ASSERT_GE(t.size(), 3u);
  EXPECT_NEAR(t.front().t_s, 5.0, 1e-12);
  EXPECT_NEAR(t.back().t_s - t.front().t_s, 200.0, 10.0);
  EXPECT_NEAR(t.back().y_W_m, 1000.0, 1e-9);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_NEAR(std::hypot(t[i].x_W_m - t[i - 1].x_W_m, t[i].y_W_m - t[i - 1].y_W_m), 100.0,
                1e-6 + 100.0 * (t[i].psi_rad != t[i - 1].psi_rad));
  }
}

// Rule 19: an encounter classified where the own ship is in a fog zone (visibility below 0.5) is a
// restricted-visibility one (no stand-on or give-way ship), remembering an overtaking geometry; the
// same encounters classified outside the zone, or in clear weather, are left as they are.
TEST(Colregs, InAFogZoneEncountersAreRestrictedVisibility) {
  const Track straight = sail({});
  plan::Problem sc =
      with({target(12, 0, 180), target(6, -6, 90), target(1.8, 0, 0, 0.7 * V), target(12, 3, 180)});
  // A fog bank over the first 8 nm of the track (x north, y east), 2 nm either side.
  world::ConditionZone fog;
  fog.name = "fog";
  fog.polygon_W = {Eigen::Vector2d(-NM, -2 * NM), Eigen::Vector2d(8 * NM, -2 * NM),
                   Eigen::Vector2d(8 * NM, 2 * NM), Eigen::Vector2d(-NM, 2 * NM)};
  fog.values.visibility = 0.1;
  sc.conditions.zones = {fog};
  const auto all = classify_all(sc, straight);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].situation, Situation::restricted_visibility);  // was head-on
  EXPECT_EQ(all[1].situation, Situation::restricted_visibility);  // was crossing, stand-on
  EXPECT_EQ(all[2].situation, Situation::restricted_visibility);  // was overtaking
  EXPECT_FALSE(all[0].own_overtaking);
  EXPECT_TRUE(all[2].own_overtaking);
  EXPECT_EQ(all[3].situation, Situation::none);  // no risk stays none
  EXPECT_EQ(world::role_of(all[0].situation), world::OwnRole::avoid);
  // The zone's visibility at the threshold: not restricted (below, strictly).
  sc.conditions.zones[0].values.visibility = 0.5;
  EXPECT_EQ(classify_all(sc, straight)[0].situation, Situation::head_on);
  // Clear weather.
  sc.conditions.zones.clear();
  EXPECT_EQ(classify_all(sc, straight)[1].situation, Situation::crossing_stand_on);
}

// Rule 19(d)(i) in the rule costs: with a ship fine on the bow in fog, heading 20° to port of the
// reference course costs, 20° to starboard does not.
TEST(Colregs, InFogAPortTurnForAShipAheadCosts) {
  plan::Problem sc = with({target(8, 0.05, 180)});
  sc.conditions.base.visibility = 0.1;
  sc.encounters = classify_all(sc, sail({}));
  ASSERT_EQ(sc.encounters[0].situation, Situation::restricted_visibility);
  motion::ShipState port, starboard;
  port.u_mps = starboard.u_mps = V;
  port.psi_rad = -deg(20);
  starboard.psi_rad = deg(20);
  EXPECT_GT(rule_cost_rate(sc, port).port_turn, 0.0);
  EXPECT_EQ(rule_cost_rate(sc, starboard).port_turn, 0.0);
}

}  // namespace
}  // namespace dqsd::colregs

namespace dqsd::colregs {
namespace {

// A replan starts from a state the own ship reached by altering; judged afresh from there, the
// head-on ship is no longer in risk of collision and turning straight back looks lawful. With the
// encounter held as first classified (world::HeldEncounter, what Planner::replan carries), the
// remainder is judged as the whole passage is: the turn back at about 4 nm, before the other ship
// is past and clear, is resumed_before_clear in both.
TEST(Colregs, HeldEncounterJudgesARemainderAsTheWholePassage) {
  // Head-on at 8 nm, reciprocal courses 0.05 nm apart; the own ship alters 40° to starboard at
  // 300 s and turns back to north at 600 s, when the other ship is still about 4 nm ahead.
  plan::Problem sc = with({target(8.0, 0.05, 180.0)});
  const Track whole = sail({{300.0, 40.0}, {600.0, 0.0}});
  const Evaluation all = evaluate(sc, whole);
  ASSERT_EQ(all.targets[0].encounter.situation, Situation::head_on);
  EXPECT_TRUE(has(all.targets[0], "resumed_before_clear")) << checks(all.targets[0]).size();
  // The remainder from 500 s (on the altered course).
  Track rest;
  for (const auto& s : whole)
    if (s.t_s >= 500.0) rest.push_back(s);
  const Evaluation fresh = evaluate(sc, rest);
  EXPECT_NE(fresh.targets[0].encounter.situation, Situation::head_on);
  EXPECT_FALSE(has(fresh.targets[0], "resumed_before_clear"));
  sc.held_encounters = {{"t0", all.targets[0].encounter}};
  const Evaluation held = evaluate(sc, rest);
  EXPECT_EQ(held.targets[0].encounter.situation, Situation::head_on);
  EXPECT_EQ(held.targets[0].encounter.reference_course_rad,
            all.targets[0].encounter.reference_course_rad);
  EXPECT_TRUE(has(held.targets[0], "resumed_before_clear"));
  // The held encounter is for that target only (by id): another id is classified afresh.
  sc.held_encounters = {{"someone-else", all.targets[0].encounter}};
  EXPECT_NE(evaluate(sc, rest).targets[0].encounter.situation, Situation::head_on);
}

// Rule 8(d)'s return is judged from the course held, not from a swing past it: head-on at 8 nm,
// the own ship swinging to 25° for 30 s (an autopilot's overshoot past a new leg) and settling on
// 8° has not come back from an alteration of 25° (kHeldCourse_s, one minute); holding the 25° for
// two minutes and then steering 8° has, before the other ship is past and clear.
TEST(Colregs, AReturnIsJudgedFromTheCourseHeldNotFromAnOvershoot) {
  const plan::Problem sc = with({target(8.0, 0.05, 180.0)});
  const Evaluation swing = evaluate(sc, sail({{300.0, 25.0}, {330.0, 8.0}}));
  ASSERT_EQ(swing.targets[0].encounter.situation, Situation::head_on);
  EXPECT_FALSE(has(swing.targets[0], "resumed_before_clear"));
  const Evaluation held = evaluate(sc, sail({{300.0, 25.0}, {420.0, 8.0}}));
  EXPECT_TRUE(has(held.targets[0], "resumed_before_clear"));
}

// The rest of a passage that begins already altered (a replan's, the encounter held) acted before
// it began, and is not late for that action: head-on at 8 nm, the own ship altering 40° to
// starboard at 300 s and holding it, in time for the whole passage. Its rest from half of
// late_action_tcpa_s before the CPA predicted at activation is the same action: no late_action.
// The rest of a passage that keeps the original course until then and alters there is late.
TEST(Colregs, HeldRemainderThatBeginsAlteredIsNotLate) {
  plan::Problem sc = with({target(8.0, 0.05, 180.0)});
  const Track whole = sail({{300.0, 40.0}});
  const Evaluation all = evaluate(sc, whole);
  ASSERT_EQ(all.targets[0].encounter.situation, Situation::head_on);
  EXPECT_FALSE(has(all.targets[0], "late_action"));
  const double t_cpa =
      all.targets[0].encounter.t_activation_s + all.targets[0].encounter.predicted_tcpa_s;
  const double t_rest = 5.0 * std::floor((t_cpa - 0.5 * sc.colregs.late_action_tcpa_s) / 5.0);
  ASSERT_GT(t_rest, 310.0);
  sc.held_encounters = {{"t0", all.targets[0].encounter}};
  Track rest;
  for (const auto& s : whole)
    if (s.t_s >= t_rest) rest.push_back(s);
  EXPECT_FALSE(has(evaluate(sc, rest).targets[0], "late_action"));
  Track late_rest;
  for (const auto& s : sail({{t_rest + 5.0, 40.0}}))
    if (s.t_s >= t_rest) late_rest.push_back(s);
  EXPECT_TRUE(has(evaluate(sc, late_rest).targets[0], "late_action"));
}

// The place in a channel (narrow_channel.hpp) against the rectangle's closed form: a channel 1 nm
// wide along 030°, a ship 0.2 nm to the east-south-east of its centreline (perpendicular to it, on
// the starboard side for a ship heading 030°): offset +0.2 nm heading 030°, −0.2 nm heading 210°,
// half-width 0.5 nm either way; along within 45° of the axis, not at 080°; nothing outside it.
TEST(NarrowChannel, PlaceIsTheRectanglesClosedForm) {
  const double a = units::deg(30.0);
  const Eigen::Vector2d d(std::cos(a), std::sin(a)), starboard(-d.y(), d.x());
  const Eigen::Vector2d c(1000.0, -500.0);
  world::RouteingArea f;
  f.id = "C1";
  f.kind = world::RouteingKind::fairway;
  f.two_way = true;
  for (const auto& [along, across] : {std::pair{-5.0, -0.5}, {5.0, -0.5}, {5.0, 0.5}, {-5.0, 0.5}})
    f.outer.push_back(c + along * NM * d + across * NM * starboard);
  if (domain::signed_area(f.outer) < 0.0) std::reverse(f.outer.begin(), f.outer.end());
  world::Map map;
  map.routeing.push_back(f);
  const Eigen::Vector2d p = c + 1.0 * NM * d + 0.2 * NM * starboard;
  const auto north = channel_place(map, p, a, units::deg(45.0));
  ASSERT_TRUE(north);
  EXPECT_NEAR(north->offset_m, 0.2 * NM, 1e-6);
  EXPECT_NEAR(north->half_width_m, 0.5 * NM, 1e-6);
  EXPECT_TRUE(north->along);
  const auto south = channel_place(map, p, a + units::kPi, units::deg(45.0));
  ASSERT_TRUE(south);
  EXPECT_NEAR(south->offset_m, -0.2 * NM, 1e-6);
  EXPECT_TRUE(south->along);
  const auto across = channel_place(map, p, a + units::deg(50.0), units::deg(45.0));
  ASSERT_TRUE(across);
  EXPECT_FALSE(across->along);
  EXPECT_FALSE(channel_place(map, c + 0.6 * NM * starboard, a, units::deg(45.0)));
}

}  // namespace
}  // namespace dqsd::colregs
