// Contract tests for the planning layer's seams (issue #33 item 6): the one objective
// (plan::cost_rate, plan/objective.hpp), the dense re-check (plan::verify) against clearances known
// in closed form, and the OMPL state conversion pair (src/plan/ompl_problem.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/rule_costs.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"
#include "ompl_problem.hpp"
#include "route_repair.hpp"
#include "rule_manoeuvres.hpp"

namespace dqsd::plan {
namespace {

smooth::Problem head_on() {
  return io::read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml");
}

/// The own ship at p_W, heading psi, at the service speed, with rudder angle delta, at time t.
motion::ShipState own_at(const world::Scenario& sc, Eigen::Vector2d p_W, double psi, double delta,
                         double t = 0.0) {
  motion::ShipState s;
  s.t_s = t;
  s.x_W_m = p_W.x();
  s.y_W_m = p_W.y();
  s.psi_rad = psi;
  s.u_mps = sc.own.speed_mps;
  s.delta_rad = delta;
  return s;
}

/// A head-on encounter with the scenario's one target, referred to the own start (what the
/// planner's classification along its guide gives for open-sea-head-on: rule 14).
world::Encounter head_on_encounter(const world::Scenario& sc) {
  world::Encounter e;
  e.target = 0;
  e.situation = world::Situation::head_on;
  e.in_range = true;
  e.reference_course_rad = sc.own.heading_rad;
  e.reference_speed_mps = sc.own.speed_mps;
  e.reference_x_W_m = sc.own.start_W.x();
  e.reference_y_W_m = sc.own.start_W.y();
  return e;
}

// --- cost_rate: cost = ∫ (w_time + w_domain · Σ degrees + w_rudder · (δ/δ_max)² + rules) dt ----

// Far from every ship and area the rate is w_time plus the rudder term, exactly; at δ = 0 it is
// w_time; the rudder term is even in δ and grows with |δ| (documented: (δ/δ_max)²).
TEST(CostRate, AloneItIsTimePlusTheRudderSquare) {
  smooth::Problem sc = head_on();
  sc.targets.clear();
  const world::World w(sc);
  const auto& p = sc.planner;
  const double dmax = sc.own.ship.particulars.rudder.max_rad;
  const CostRate at_zero = cost_rate(w, sc, own_at(sc, sc.own.start_W, 0.0, 0.0));
  EXPECT_EQ(at_zero.rate, p.w_time);
  EXPECT_EQ(at_zero.sum_of_degrees, 0.0);
  EXPECT_EQ(at_zero.max_degree, 0.0);
  EXPECT_EQ(at_zero.rules, 0.0);  // no encounters: no COLREGs terms
  double last = at_zero.rate;
  for (double f : {0.1, 0.25, 0.5, 0.75, 1.0}) {
    const CostRate c = cost_rate(w, sc, own_at(sc, sc.own.start_W, 0.0, f * dmax));
    const CostRate mirrored = cost_rate(w, sc, own_at(sc, sc.own.start_W, 0.0, -f * dmax));
    EXPECT_DOUBLE_EQ(c.rate, p.w_time + p.w_rudder * f * f) << f;
    EXPECT_EQ(c.rate, mirrored.rate) << f;
    EXPECT_GT(c.rate, last) << f;
    last = c.rate;
  }
}

// A state in an eastbound lane (world/routeing.hpp) heading the wrong way pays the rule 10(b)(i)
// rate (colregs/routeing_rules.hpp: 100 per second against w_time = 1); the right way, nothing
// more than time and rudder.
TEST(CostRate, InALaneTheWrongWayCostsAndTheRightWayDoesNot) {
  smooth::Problem sc = head_on();
  sc.targets.clear();
  world::RouteingArea lane;
  lane.id = "lane";
  lane.kind = world::RouteingKind::tss_lane;
  lane.orientation_rad = units::deg(90.0);  // eastbound
  const Eigen::Vector2d c = sc.own.start_W;
  lane.outer = {c + Eigen::Vector2d(-1000, -5000), c + Eigen::Vector2d(1000, -5000),
                c + Eigen::Vector2d(1000, 5000), c + Eigen::Vector2d(-1000, 5000)};
  sc.map.routeing.push_back(lane);
  const world::World w(sc);
  const double east = units::deg(90.0), west = units::deg(270.0);
  const CostRate right = cost_rate(w, sc, own_at(sc, c, east, 0.0));
  const CostRate wrong = cost_rate(w, sc, own_at(sc, c, west, 0.0));
  EXPECT_EQ(right.routeing, 0.0);
  EXPECT_EQ(right.rate, sc.planner.w_time);
  EXPECT_EQ(wrong.routeing, 100.0 * sc.planner.w_time);
  EXPECT_EQ(wrong.rate, sc.planner.w_time + 100.0 * sc.planner.w_time);
  // Outside the lane the heading does not matter.
  const Eigen::Vector2d out = c + Eigen::Vector2d(3000, 0);
  EXPECT_EQ(cost_rate(w, sc, own_at(sc, out, west, 0.0)).rate, sc.planner.w_time);
}

// Rule 10(a): a scheme "does not relieve any vessel of her obligation under any other rule". While
// a give-way encounter is open (the head-on ship 3 km ahead, before her CPA) a heading 45° off the
// eastbound lane, a substantial alteration under rule 8(b), pays no rule 10(b)(i) rate; the same
// state without the encounter pays the 100 per second, and against the lane's traffic (270°) it
// pays them with the encounter too.
TEST(CostRate, GivingWayInALaneExcusesTheLanesDirectionButNotSailingAgainstIt) {
  smooth::Problem sc = head_on();
  sc.encounters = {head_on_encounter(sc)};
  const Eigen::Vector2d p = sc.targets[0].at(600.0).p_W - Eigen::Vector2d(3000.0, 0.0);
  world::RouteingArea lane;
  lane.id = "lane";
  lane.kind = world::RouteingKind::tss_lane;
  lane.orientation_rad = units::deg(90.0);  // eastbound
  lane.outer = {p + Eigen::Vector2d(-1000, -5000), p + Eigen::Vector2d(1000, -5000),
                p + Eigen::Vector2d(1000, 5000), p + Eigen::Vector2d(-1000, 5000)};
  sc.map.routeing.push_back(lane);
  const double w_time = sc.planner.w_time;
  const motion::ShipState oblique = own_at(sc, p, units::deg(45.0), 0.0, 600.0);
  ASSERT_TRUE(colregs::rule_cost_rate(sc, sc.colregs, oblique).giving_way);
  const world::World with(sc);
  EXPECT_EQ(cost_rate(with, sc, oblique).routeing, 0.0);
  EXPECT_EQ(cost_rate(with, sc, own_at(sc, p, units::deg(270.0), 0.0, 600.0)).routeing,
            100.0 * w_time);
  smooth::Problem alone = sc;
  alone.encounters.clear();
  const world::World without(alone);
  EXPECT_FALSE(colregs::rule_cost_rate(alone, alone.colregs, oblique).giving_way);
  EXPECT_EQ(cost_rate(without, alone, oblique).routeing, 100.0 * w_time);
}

// Near the target the terms add up: the rate is w_time + w_domain · Σ degrees (the world's own
// intrusion report at the objective's pose) + w_rudder (δ/δ_max)² + the rule costs
// (colregs::rule_cost_rate), each computed here independently of cost_rate.
TEST(CostRate, TheTermsAddUpAsDocumented) {
  smooth::Problem sc = head_on();
  sc.encounters = {head_on_encounter(sc)};
  const world::World w(sc);
  const auto& p = sc.planner;
  const double dmax = sc.own.ship.particulars.rudder.max_rad;
  const Eigen::Vector2d target_W = sc.targets[0].at(600.0).p_W;
  int with_domain = 0, with_rules = 0;
  for (double ahead_m : {3000.0, 1500.0, 800.0}) {
    for (double psi_deg : {0.0, -20.0, 20.0}) {
      for (double f : {0.0, 0.4, -0.7}) {
        const motion::ShipState s = own_at(sc, target_W - Eigen::Vector2d(ahead_m, 150.0),
                                           units::deg(psi_deg), f * dmax, 600.0);
        const CostRate c = cost_rate(w, sc, s);
        const world::IntrusionReport rep = w.intrusions(objective_pose(sc.planner, s));
        const colregs::RuleCost rules = colregs::rule_cost_rate(sc, sc.colregs, s);
        ASSERT_EQ(rules.standing_on, 0u);  // give-way: every intrusion counts
        const double expected =
            p.w_time + p.w_domain * rep.sum_of_degrees() + p.w_rudder * f * f + rules.rate;
        EXPECT_NEAR(c.rate, expected, 1e-12 * expected) << ahead_m << " " << psi_deg << " " << f;
        EXPECT_EQ(c.sum_of_degrees, rep.sum_of_degrees());
        EXPECT_EQ(c.max_degree, rep.max_degree());
        EXPECT_EQ(c.rules, rules.rate);
        with_domain += c.sum_of_degrees > 0.0 ? 1 : 0;
        with_rules += c.rules > 0.0 ? 1 : 0;
      }
    }
  }
  // The sums were not all of zeros.
  EXPECT_GT(with_domain, 0);
  EXPECT_GT(with_rules, 0);
}

// The domains are evaluated with δ₀ = the evasive rudder, never the rudder of the moment: only
// the rudder term changes with the state's δ. With w_domain = 0 the domain term is zero (and not
// evaluated); the rate grows with w_domain, linearly.
TEST(CostRate, TheDomainTermIgnoresTheRudderOfTheMomentAndScalesWithItsWeight) {
  smooth::Problem sc = head_on();
  const double dmax = sc.own.ship.particulars.rudder.max_rad;
  const Eigen::Vector2d target_W = sc.targets[0].at(600.0).p_W;
  const Eigen::Vector2d p_W = target_W - Eigen::Vector2d(800.0, 150.0);
  const world::World w(sc);
  const CostRate straight = cost_rate(w, sc, own_at(sc, p_W, 0.0, 0.0, 600.0));
  ASSERT_GT(straight.sum_of_degrees, 0.0) << "the test's pose must be inside a domain";
  for (double f : {0.2, 0.6, 1.0}) {
    const CostRate c = cost_rate(w, sc, own_at(sc, p_W, 0.0, f * dmax, 600.0));
    EXPECT_EQ(c.sum_of_degrees, straight.sum_of_degrees) << f;
    EXPECT_NEAR(c.rate - straight.rate, sc.planner.w_rudder * f * f, 1e-9) << f;
  }
  double last = -1.0;
  for (double wd : {0.0, 300.0, 600.0, 1200.0}) {
    smooth::Problem weighted = sc;
    weighted.planner.w_domain = wd;
    const CostRate c =
        cost_rate(world::World(weighted), weighted, own_at(sc, p_W, 0.0, 0.0, 600.0));
    if (wd == 0.0) {
      EXPECT_EQ(c.rate, sc.planner.w_time);
      EXPECT_EQ(c.sum_of_degrees, 0.0);
    } else {
      EXPECT_NEAR(c.rate, sc.planner.w_time + wd * straight.sum_of_degrees, 1e-9 * c.rate);
    }
    EXPECT_GT(c.rate, last) << wd;
    last = c.rate;
  }
}

// --- verify against clearances in closed form -------------------------------------------------

/// Open sea with one square island east of the track x ≥ 0, y = 0 (heading north): its west face
/// at y = west_m, from x = south_m to x = south_m + side_m; the goal far to the north.
smooth::Problem past_an_island(double west_m, double south_m, double side_m) {
  smooth::Problem sc = head_on();
  sc.targets.clear();
  sc.own.start_W = {0.0, 0.0};
  sc.own.heading_rad = 0.0;
  sc.goal.p_W = {50000.0, 0.0};
  world::MapPolygon island;
  island.id = "island";
  island.kind = world::AreaKind::land;
  // Counter-clockwise in (x, y) (positive shoelace area), as world::MapPolygon asks.
  island.outer = {{south_m, west_m},
                  {south_m + side_m, west_m},
                  {south_m + side_m, west_m + side_m},
                  {south_m, west_m + side_m}};
  sc.map.polygons = {island};
  return sc;
}

/// Sails the scenario's start straight ahead (rudder amidships) for duration_s.
VerifyResult straight_ahead(const smooth::Problem& sc, double duration_s) {
  const world::World w(sc);
  return verify(w, sc, start_state(sc), {{0.0, duration_s, std::nullopt, std::nullopt}});
}

double max_abs_y(const Trajectory& t) {
  double m = 0.0;
  for (const auto& k : t) m = std::max(m, std::abs(k.state.y_W_m));
  return m;
}

// Alongside the island's west face the hull (a rectangle L × B about the ship's position) is
// B/2 from the track: the least clearance is west_m - B/2, to the metre's millionth.
TEST(VerifyClosedForm, PassingASquareIslandAlongsideClearsByItsDistanceLessHalfTheBeam) {
  const double west_m = 400.0;
  const smooth::Problem sc = past_an_island(west_m, 3000.0, 1000.0);
  const double B = sc.own.ship.particulars.beam_m;
  const VerifyResult r = straight_ahead(sc, 1200.0);  // about 7.4 km at 12 kn: past the island
  ASSERT_GT(r.trajectory.back().state.x_W_m, 4000.0 + sc.own.ship.particulars.length_m);
  ASSERT_LT(max_abs_y(r.trajectory), 1e-9) << "rudder amidships must sail straight";
  EXPECT_TRUE(r.clear) << r.contact_id;
  EXPECT_NEAR(r.min_clearance_m, west_m - 0.5 * B, 1e-6);
}

// Stopping short of the island: the nearest points are the hull's starboard bow corner and the
// island's south-west corner, hypot(south - (x_end + L/2), west - B/2) apart.
TEST(VerifyClosedForm, StoppingShortClearsByTheCornerToCornerDistance) {
  const double west_m = 300.0, south_m = 6000.0;
  const smooth::Problem sc = past_an_island(west_m, south_m, 1000.0);
  const double L = sc.own.ship.particulars.length_m, B = sc.own.ship.particulars.beam_m;
  const VerifyResult r = straight_ahead(sc, 600.0);
  const double x_end = r.trajectory.back().state.x_W_m;
  ASSERT_LT(x_end + 0.5 * L, south_m);
  ASSERT_LT(max_abs_y(r.trajectory), 1e-9);
  EXPECT_TRUE(r.clear);
  EXPECT_NEAR(r.min_clearance_m, std::hypot(south_m - (x_end + 0.5 * L), west_m - 0.5 * B), 1e-6);
}

// An island across the track: contact, with its id, and the contact time when the bow reaches
// its south face (x = south - L/2), to within one check's travel.
TEST(VerifyClosedForm, AnIslandAcrossTheTrackIsAContactWhereTheBowReachesIt) {
  const double south_m = 3000.0;
  const smooth::Problem sc = past_an_island(-500.0, south_m, 1000.0);
  const double L = sc.own.ship.particulars.length_m;
  const VerifyResult r = straight_ahead(sc, 1200.0);
  EXPECT_FALSE(r.clear);
  EXPECT_EQ(r.contact_id, "island");
  ASSERT_TRUE(r.contact_time_s.has_value());
  // The state at the contact time: its bow is at the face, at most one check spacing past it.
  double x_at_contact = NAN;
  for (const auto& k : r.trajectory) {
    if (k.state.t_s <= *r.contact_time_s) x_at_contact = k.state.x_W_m;
  }
  ASSERT_FALSE(std::isnan(x_at_contact));
  EXPECT_GE(x_at_contact + 0.5 * L, south_m - 1e-9);
  EXPECT_LE(x_at_contact + 0.5 * L, south_m + dense_check_spacing_m(sc) + 1e-9);
  EXPECT_EQ(r.min_clearance_m, 0.0);
}

// --- the OMPL state conversion pair --------------------------------------------------------------

detail::SpaceBounds wide_bounds() {
  detail::SpaceBounds b;
  b.lo_W = {-1e5, -1e5};
  b.hi_W = {1e5, 1e5};
  b.max_time_s = 1e5;
  b.max_rudder_rad = units::deg(35.0);
  b.max_speed_mps = 10.0;
  return b;
}

// ShipState -> OMPL state -> ShipState gives every field back exactly (the heading as its
// equivalent in (-π, π], which SO(2) keeps); and OMPL state -> ShipState -> OMPL state is the same
// OMPL state.
TEST(OmplConversion, ShipStateRoundTripIsExact) {
  const detail::ob::StateSpacePtr space = detail::make_state_space(wide_bounds(), 325.0);
  detail::ob::State* s = space->allocState();
  detail::ob::State* back = space->allocState();
  for (double psi : {0.0, 1.0, -2.5, 3.0, 7.0, -4.0}) {
    motion::ShipState ship;
    ship.t_s = 1234.5;
    ship.x_W_m = -8123.25;
    ship.y_W_m = 40321.125;
    ship.psi_rad = psi;
    ship.u_mps = 6.17;
    ship.v_mps = -0.31;
    ship.r_radps = 0.0042;
    ship.delta_rad = -0.2;
    detail::from_ship_state(ship, s);
    const motion::ShipState again = detail::to_ship_state(s);
    EXPECT_EQ(again.t_s, ship.t_s);
    EXPECT_EQ(again.x_W_m, ship.x_W_m);
    EXPECT_EQ(again.y_W_m, ship.y_W_m);
    EXPECT_EQ(again.u_mps, ship.u_mps);
    EXPECT_EQ(again.v_mps, ship.v_mps);
    EXPECT_EQ(again.r_radps, ship.r_radps);
    EXPECT_EQ(again.delta_rad, ship.delta_rad);
    EXPECT_EQ(again.psi_rad, std::remainder(psi, 2.0 * units::kPi)) << psi;
    EXPECT_GT(again.psi_rad, -units::kPi);
    EXPECT_LE(again.psi_rad, units::kPi);
    EXPECT_NEAR(std::cos(again.psi_rad), std::cos(psi), 1e-12);
    EXPECT_NEAR(std::sin(again.psi_rad), std::sin(psi), 1e-12);
    // And back: the OMPL state made from the ShipState read from s equals s.
    detail::from_ship_state(again, back);
    EXPECT_TRUE(space->equalStates(s, back)) << psi;
  }
  space->freeState(s);
  space->freeState(back);
}

// --- the ranking of routes (route_repair.hpp): one total order ---------------------------------

detail::Route ranked(double cost, double rule_cost, int violations) {
  detail::Route r;
  r.status = PlanStatus::exact;
  r.check.cost = cost;
  r.check.rule_cost = rule_cost;
  r.violations = violations;
  return r;
}

// Three routes like those imazu-04 offered the planner (seed 1, at 6deab61: total costs 15825,
// 61628 and 21586 and durations 4927, 3872 and 5927 s as measured; the split of each cost into
// rule rates and the rest is made up here so that the rest is the duration): a lawful stand-on
// alteration, an unlawful fast route (one failed check, large rule rates) and a slowed unlawful
// route (one failed check, small rule rates). The old ranking (fewer failed checks first unless
// 900 s slower per check, else the cost with its rule rates) preferred lawful over slow, fast
// over lawful and slow over fast: a cycle, so the pick depended on the order the candidates came
// in. The rank is the cost without the rule rates plus 900 s per failed check: fast 4772, lawful
// 4927, slow 6827, whatever the order of comparison.
TEST(RouteRanking, IsATotalOrderOnTheObjectiveWithoutRulesPlusAPricePerFailedCheck) {
  const double price = 900.0;
  const detail::Route lawful = ranked(15825.0, 15825.0 - 4927.0, 0);
  const detail::Route fast = ranked(61628.0, 61628.0 - 3872.0, 1);
  const detail::Route slow = ranked(21586.0, 21586.0 - 5927.0, 1);
  EXPECT_DOUBLE_EQ(detail::ranked_cost(lawful, price), 4927.0);
  EXPECT_DOUBLE_EQ(detail::ranked_cost(fast, price), 3872.0 + 900.0);
  EXPECT_DOUBLE_EQ(detail::ranked_cost(slow, price), 5927.0 + 900.0);
  EXPECT_TRUE(detail::cheaper(fast, lawful, price));
  EXPECT_TRUE(detail::cheaper(lawful, slow, price));
  EXPECT_TRUE(detail::cheaper(fast, slow, price));
  EXPECT_FALSE(detail::cheaper(slow, fast, price));
  EXPECT_FALSE(detail::cheaper(lawful, fast, price));
  EXPECT_FALSE(detail::cheaper(slow, lawful, price));
  // A failed check costs its price, no more: 901 s of extra time buys one check less, 899 s not.
  EXPECT_TRUE(detail::cheaper(ranked(1000.0 + 899.0, 0.0, 0), ranked(1000.0, 0.0, 1), price));
  EXPECT_FALSE(detail::cheaper(ranked(1000.0 + 901.0, 0.0, 0), ranked(1000.0, 0.0, 1), price));
}

// verify's rule_cost is the COLREGs rates' share of its cost: integrated alike, so that the cost
// without it is the objective of time, domains and rudder. On the head-on scenario sailed
// straight at the target the rule rates are positive; without encounters they are zero.
TEST(VerifyRuleCost, IsTheRuleRatesShareOfTheCost) {
  smooth::Problem sc = head_on();
  sc.encounters = {head_on_encounter(sc)};
  const std::vector<ControlSegment> straight = {{0.0, 600.0, 0.0, std::nullopt}};
  const motion::ShipState s0 = own_at(sc, sc.own.start_W, sc.own.heading_rad, 0.0);
  const world::World with(sc);
  const VerifyResult r = verify(with, sc, s0, straight);
  EXPECT_GT(r.rule_cost, 0.0);
  EXPECT_LT(r.rule_cost, r.cost);
  sc.encounters.clear();
  const world::World without(sc);
  const VerifyResult q = verify(without, sc, s0, straight);
  EXPECT_EQ(q.rule_cost, 0.0);
  // Same trajectory, same checks: the costs differ by the rule share only.
  EXPECT_NEAR(r.cost - r.rule_cost, q.cost, 1e-6 * q.cost);
}

// The passing shortfall (route_repair.cpp): sailing the head-on scenario straight, offset to
// starboard so that the target passes at d, prices each judged pass at 1 below the safe passing
// distance s and at 0.5 clamp((1.25 - d / s) / 0.25, 0, 1) from it on: half a price at s, 0 at
// 1.25 s and beyond. The least distance d is measured here from the trajectory and the target's
// straight track, apart from the evaluation.
TEST(PassingShortfall, RampsFromTheSafePassingDistanceToAQuarterBeyond) {
  smooth::Problem sc = head_on();
  sc.encounters = {head_on_encounter(sc)};
  const double s = sc.colregs.safe_passing_m;
  const Eigen::Vector2d ahead(std::cos(sc.own.heading_rad), std::sin(sc.own.heading_rad));
  const Eigen::Vector2d starboard(-ahead.y(), ahead.x());
  for (double offset_nm : {0.6, 1.1, 1.2, 1.6}) {
    const Eigen::Vector2d p0 = sc.own.start_W + offset_nm * units::kNauticalMile_m * starboard;
    const std::vector<ControlSegment> straight = {{0.0, 3600.0, sc.own.heading_rad, std::nullopt}};
    const world::World w(sc);
    const VerifyResult r = verify(w, sc, own_at(sc, p0, sc.own.heading_rad, 0.0), straight);
    double d = INFINITY;
    for (const auto& k : r.trajectory) {
      const world::TargetPose tp = sc.targets[0].at(k.state.t_s);
      d = std::min(d, (tp.p_W - Eigen::Vector2d(k.state.x_W_m, k.state.y_W_m)).norm());
    }
    double shortfall = -1.0;
    detail::violations_of(sc, sc.colregs, r, &shortfall);
    const double want = d < s ? 1.0 : 0.5 * std::clamp((1.25 - d / s) / 0.25, 0.0, 1.0);
    EXPECT_NEAR(shortfall, want, 0.05) << offset_nm << " nm offset, least distance " << d << " m";
  }
}

// The rule 8(e) manoeuvre (rule_manoeuvres.hpp): for a ship crossing from starboard the own ship
// keeps the guide's course at half speed and then takes up the service speed again, without a
// turn. Checked apart from the planner's past-and-clear test: sailed at constant half speed from
// the slowing point, at the point where speed is taken up again the target has crossed the own
// track line ahead to the port side, and at the service speed from there the own ship crosses the
// target's track astern of her (the corpus README's reading of past and clear for a crossing).
TEST(RuleManoeuvres, ACrossingShipFromStarboardIsLetPastAtHalfSpeedWithoutATurn) {
  smooth::Problem sc =
      io::read_scenario(std::string(DQSD_MAPS) + "/open-sea-crossing-starboard.yaml");
  const colregs::ColregsOptions o = sc.colregs;
  GuideResult guide;
  guide.found = true;
  guide.waypoints_W = {sc.own.start_W, sc.goal.p_W};
  const colregs::Track nominal =
      colregs::nominal_track(guide.waypoints_W, sc.own.speed_mps, 0.0, 5.0);
  sc.encounters = colregs::classify_all(sc, o, nominal);
  ASSERT_EQ(sc.encounters.size(), 1u);
  ASSERT_EQ(sc.encounters[0].situation, world::Situation::crossing_give_way);
  const double half = 0.5 * sc.own.speed_mps;
  const auto all = detail::rule_manoeuvres(sc, o, guide, nominal, 1000.0, nullptr, {half});
  const auto without = detail::rule_manoeuvres(sc, o, guide, nominal, 1000.0, nullptr, {});
  for (const auto& m : without) EXPECT_TRUE(m.leg_speeds_mps.empty());
  const Eigen::Vector2d dir = (guide.waypoints_W[1] - guide.waypoints_W[0]).normalized();
  int straight = 0;
  for (const auto& m : all) {
    if (m.leg_speeds_mps.empty()) continue;
    ASSERT_EQ(m.leg_speeds_mps.size() + 1, m.waypoints_W.size());
    bool on_line = true;
    for (const auto& w : m.waypoints_W) {
      const Eigen::Vector2d d = w - guide.waypoints_W[0];
      on_line = on_line && std::abs(d.x() * dir.y() - d.y() * dir.x()) < 1.0;
    }
    if (!on_line) continue;  // an alteration held at half speed
    ++straight;
    // Waypoints: start, [slowing point], resume point, goal; the half-speed leg ends at the resume
    // point.
    const std::size_t k = m.waypoints_W.size() - 2;
    EXPECT_DOUBLE_EQ(m.leg_speeds_mps[k - 1], half);
    EXPECT_DOUBLE_EQ(m.leg_speeds_mps.back(), sc.own.speed_mps);
    const Eigen::Vector2d slow_from = m.waypoints_W[k - 1], resume = m.waypoints_W[k];
    const double t_slow = (slow_from - sc.own.start_W).norm() / sc.own.speed_mps;
    const double held = (resume - slow_from).norm();
    const double t_resume = t_slow + held / half;
    const Eigen::Vector2d rel = sc.targets[0].at(t_resume).p_W - resume;
    EXPECT_LT(dir.x() * rel.y() - dir.y() * rel.x(), 0.0)
        << "resume after " << held << " m: the target is still to starboard";
    // Then at the service speed on the same course the own ship crosses the target's track astern
    // of her: where the own ship meets her track line, the target is ahead of that point.
    const world::TargetShip& tg = sc.targets[0];
    const Eigen::Vector2d tdir(std::cos(tg.course_rad), std::sin(tg.course_rad));
    double side_before = 0.0;
    for (double t = 0.0; t < 3600.0; t += 1.0) {
      const Eigen::Vector2d own = resume + t * sc.own.speed_mps * dir;
      const Eigen::Vector2d d = own - tg.at(t_resume + t).p_W;
      const double side = d.x() * tdir.y() - d.y() * tdir.x();
      if (side_before != 0.0 && (side > 0.0) != (side_before > 0.0)) {
        EXPECT_LT(d.dot(tdir), 0.0) << "the own ship crosses ahead of the target at t = " << t;
        break;
      }
      side_before = side;
    }
  }
  EXPECT_GE(straight, 1) << all.size() << " manoeuvres, none at half speed on the guide's course";
}

}  // namespace
}  // namespace dqsd::plan
