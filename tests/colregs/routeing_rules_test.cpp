// Rules 9 and 10 as objective rates (colregs/routeing_rules.hpp) on hand-made areas in local
// metres (x north, y east). Each expected rate is worked out in the comment from the area, the
// heading and the documented weights, not by the code under test.
#include "dqsd/colregs/routeing_rules.hpp"

#include <gtest/gtest.h>

namespace dqsd::colregs {
namespace {

using Vec = Eigen::Vector2d;
using world::RouteingKind;

domain::Polygon rect(double x0, double x1, double y0, double y1) {  // north [x0,x1], east [y0,y1]
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

world::RouteingArea area(RouteingKind kind, domain::Polygon outer,
                         std::optional<double> orientation_deg = std::nullopt,
                         bool two_way = false) {
  world::RouteingArea a;
  a.id = world::to_string(kind);
  a.kind = kind;
  a.outer = std::move(outer);
  if (orientation_deg) a.orientation_rad = units::deg(*orientation_deg);
  a.two_way = two_way;
  return a;
}

const Vec kFarGoal(1e6, 1e6);

RouteingRate at(const world::RouteingIndex& idx, Vec p, double heading_deg, Vec goal = kFarGoal) {
  return routeing_rate(idx, p, units::deg(heading_deg), goal);
}

// An eastbound lane (090) north 0..2000 m, east 0..10 km; the ship in its middle.
TEST(RouteingRules, ALaneCostsTheWrongWayAndNotTheRightWay) {
  const world::RouteingIndex idx({area(RouteingKind::tss_lane, rect(0, 2000, 0, 10000), 90.0)});
  const RouteingWeights w;
  const Vec mid(1000, 5000);
  EXPECT_EQ(at(idx, mid, 90.0).rate, 0.0);   // along
  EXPECT_EQ(at(idx, mid, 110.0).rate, 0.0);  // 20° off: the general direction (≤ 25°)
  EXPECT_EQ(at(idx, mid, 270.0).wrong_way, w.wrong_way);  // against the traffic
  EXPECT_EQ(at(idx, mid, 270.0).rate, w.wrong_way);
  EXPECT_EQ(at(idx, mid, 45.0).wrong_way, w.wrong_way);   // 45° off: neither along nor crossing
  EXPECT_EQ(at(idx, mid, 130.0).wrong_way, w.wrong_way);  // joining or leaving at 40°
  // Crossing at right angles (north, 000°): no cost; at 20° off the right angle (020°: 70° to the
  // lane's direction), crossing_angle · (20/25)² = 0.64.
  EXPECT_EQ(at(idx, mid, 0.0).rate, 0.0);
  EXPECT_NEAR(at(idx, mid, 20.0).crossing_angle, w.crossing_angle * 0.64, 1e-12);
  EXPECT_NEAR(at(idx, mid, 20.0).rate, w.crossing_angle * 0.64, 1e-12);
  // Outside the lane and more than the rule 10(h) margin (1 852 m) from it nothing, whatever the
  // heading; beyond its ends nothing either (a ship that leaves at the termination, 10(b)(iii)).
  EXPECT_EQ(at(idx, Vec(4000, 5000), 270.0).rate, 0.0);
  EXPECT_EQ(at(idx, Vec(1000, -10), 270.0).rate, 0.0);
}

TEST(RouteingRules, ASeparationZoneMayOnlyBeCrossed) {
  const world::RouteingIndex idx({area(RouteingKind::separation_zone, rect(2000, 2500, 0, 10000))});
  const RouteingWeights w;
  const Vec in(2250, 5000);
  EXPECT_EQ(at(idx, in, 90.0).separation_zone, w.separation_zone);  // along its axis (east)
  EXPECT_EQ(at(idx, in, 270.0).rate, w.separation_zone);
  EXPECT_EQ(at(idx, in, 45.0).rate, w.separation_zone);  // 45° off the right angle
  EXPECT_EQ(at(idx, in, 0.0).rate, 0.0);                 // crossing north at right angles
  EXPECT_EQ(at(idx, in, 180.0).rate, 0.0);               // and south
  // Beside it, out of the scheme and along it: rule 10(h) (the next test), nothing else.
  EXPECT_EQ(at(idx, Vec(1990, 5000), 90.0).rate, w.near_scheme);
  EXPECT_EQ(at(idx, Vec(1990, 5000), 0.0).rate, 0.0);
}

// Rule 10(h): a vessel not using a scheme avoids it "by as wide a margin as is practicable". The
// eastbound lane (north 0..2000 m, east 0..10 km) with a separation zone north of it (2000..2500):
// outside both, within 1 852 m of either and beside it (east 0..10 km), on a heading within 25° of
// the axis either way, `near_scheme`; across it, farther off, beyond its ends, or inside it
// (using the scheme) not. A fairway is no scheme.
TEST(RouteingRules, BesideASchemeAndNotInItCostsUnlessAcrossOrFarOff) {
  const world::RouteingIndex idx(
      {area(RouteingKind::tss_lane, rect(0, 2000, 0, 10000), 90.0),
       area(RouteingKind::separation_zone, rect(2000, 2500, 0, 10000)),
       area(RouteingKind::fairway, rect(-9000, -8000, 0, 10000), 90.0, /*two_way=*/true)});
  const RouteingWeights w;
  const Vec south(-1000, 5000);  // 1 000 m south of the lane
  EXPECT_EQ(at(idx, south, 90.0).near_scheme, w.near_scheme);
  EXPECT_EQ(at(idx, south, 90.0).rate, w.near_scheme);
  EXPECT_EQ(at(idx, south, 270.0).rate, w.near_scheme);            // the other way along it
  EXPECT_EQ(at(idx, south, 110.0).rate, w.near_scheme);            // 20° off the axis
  EXPECT_EQ(at(idx, south, 135.0).rate, 0.0);                      // leaving it at 45°
  EXPECT_EQ(at(idx, south, 0.0).rate, 0.0);                        // heading to cross it
  EXPECT_EQ(at(idx, Vec(-1800, 5000), 90.0).rate, w.near_scheme);  // inside the margin
  EXPECT_EQ(at(idx, Vec(-1900, 5000), 90.0).rate, 0.0);            // outside it
  EXPECT_EQ(at(idx, Vec(4000, 5000), 90.0).rate, w.near_scheme);   // 1 500 m north of the zone
  EXPECT_EQ(at(idx, Vec(-1000, 10500), 90.0).rate, 0.0);           // beyond the lane's end
  EXPECT_EQ(at(idx, Vec(1000, 5000), 90.0).rate, 0.0);             // in the lane: using it
  EXPECT_EQ(at(idx, Vec(-7000, 5000), 90.0).rate, 0.0);            // 1 000 m from the fairway only
  // The margin is the weights': at 500 m, the point 1 000 m off pays nothing.
  RouteingWeights narrow;
  narrow.scheme_margin_m = 500.0;
  EXPECT_EQ(routeing_rate(idx, south, units::deg(90.0), kFarGoal, narrow).rate, 0.0);
}

TEST(RouteingRules, ALaneWithoutOrientationMayOnlyBeCrossed) {
  const world::RouteingIndex idx({area(RouteingKind::tss_lane, rect(0, 2000, 0, 10000))});
  EXPECT_EQ(at(idx, Vec(1000, 5000), 90.0).wrong_way, RouteingWeights{}.wrong_way);
  EXPECT_EQ(at(idx, Vec(1000, 5000), 0.0).rate, 0.0);
}

// A two-way fairway north −1000..1000 m, east 0..10 km (no orientation: its long axis, east-west;
// the centreline x = 0). Heading east, starboard is south (x < 0); heading west it is north.
TEST(RouteingRules, InAFairwayThePortHalfCostsForTheDirectionSailed) {
  const world::RouteingIndex idx({area(RouteingKind::fairway, rect(-1000, 1000, 0, 10000))});
  const RouteingWeights w;
  EXPECT_EQ(at(idx, Vec(-500, 5000), 90.0).rate, 0.0);
  EXPECT_EQ(at(idx, Vec(500, 5000), 90.0).port_half, w.port_half);
  EXPECT_EQ(at(idx, Vec(500, 5000), 270.0).rate, 0.0);
  EXPECT_EQ(at(idx, Vec(-500, 5000), 270.0).rate, w.port_half);
  EXPECT_EQ(at(idx, Vec(-500, 5000), 100.0).rate, 0.0);  // 10° off the axis, on its starboard half
  EXPECT_EQ(at(idx, Vec(500, 5000), 0.0).rate, 0.0);     // crossing at right angles (rule 9)
  EXPECT_EQ(at(idx, Vec(500, 5000), 45.0).oblique, w.oblique);  // neither along nor across
}

TEST(RouteingRules, InshoreZonesUnlessBoundThereAndPrecautionaryAreas) {
  const world::RouteingIndex idx(
      {area(RouteingKind::inshore_zone, rect(0, 1000, 0, 10000)),
       area(RouteingKind::precautionary_area, rect(5000, 6000, 0, 1000))});
  const RouteingWeights w;
  EXPECT_EQ(at(idx, Vec(500, 5000), 90.0).inshore_zone, w.inshore_zone);
  EXPECT_EQ(at(idx, Vec(500, 5000), 90.0, Vec(500, 9000)).rate, 0.0);  // the goal is in it
  EXPECT_EQ(at(idx, Vec(5500, 500), 33.0).precautionary, w.precautionary);
  EXPECT_EQ(at(idx, Vec(5500, 500), 33.0).rate, w.precautionary);
}

// The search's hard constraint: against the flow (more than 115° off the lane's 090) is refused;
// 110° off (a turn sweeping through the wrong-way band) and crossing are priced, not refused; a
// two-way fairway and the water outside the lane have no flow to be against.
TEST(RouteingRules, AgainstTheTrafficOfALaneIsRefused) {
  const world::RouteingIndex idx(
      {area(RouteingKind::tss_lane, rect(0, 2000, 0, 10000), 90.0),
       area(RouteingKind::fairway, rect(5000, 7000, 0, 10000), 90.0, /*two_way=*/true)});
  const auto against = [&](Vec p, double heading_deg) {
    return against_traffic(idx, p, units::deg(heading_deg));
  };
  EXPECT_TRUE(against(Vec(1000, 5000), 270.0));
  EXPECT_TRUE(against(Vec(1000, 5000), 210.0));   // 120° off
  EXPECT_FALSE(against(Vec(1000, 5000), 200.0));  // 110° off
  EXPECT_FALSE(against(Vec(1000, 5000), 0.0));    // crossing
  EXPECT_FALSE(against(Vec(1000, 5000), 90.0));
  EXPECT_FALSE(against(Vec(3000, 5000), 270.0));  // outside
  EXPECT_FALSE(against(Vec(6000, 5000), 270.0));  // two-way
}

TEST(RouteingRules, NoAreasNoCost) {
  const world::RouteingIndex idx(std::vector<world::RouteingArea>{});
  EXPECT_TRUE(idx.empty());
  EXPECT_EQ(at(idx, Vec(0, 0), 0.0).rate, 0.0);
}

}  // namespace
}  // namespace dqsd::colregs
