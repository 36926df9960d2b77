// The ECDIS route check (colregs/route_check.hpp) on hand-made areas in local metres (x north,
// y east). Every expected length and angle is worked out by hand in the comments from the
// rectangles' corners and the legs' ends, not by the code under test.
#include "dqsd/colregs/route_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dqsd::colregs {
namespace {

using Vec = Eigen::Vector2d;
using world::RouteingKind;

/// The rectangle north in [x0, x1], east in [y0, y1], counter-clockwise in (x, y).
domain::Polygon rect(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

world::RouteingArea area(const std::string& id, RouteingKind kind, domain::Polygon outer,
                         std::optional<double> orientation_deg = std::nullopt,
                         bool two_way = false) {
  world::RouteingArea a;
  a.id = id;
  a.kind = kind;
  a.outer = std::move(outer);
  if (orientation_deg) a.orientation_rad = units::deg(*orientation_deg);
  a.two_way = two_way;
  return a;
}

/// A leg from `from` on a true course of `course_deg` for `length_m`.
std::vector<Vec> leg(Vec from, double course_deg, double length_m) {
  const double c = units::deg(course_deg);
  return {from, from + length_m * Vec(std::cos(c), std::sin(c))};
}

std::vector<RouteFinding> findings(const world::Map& m, const std::vector<Vec>& wps) {
  const RouteCheck rc = check_route(m, wps);
  EXPECT_EQ(rc.legs.size(), wps.size() - 1);
  std::vector<RouteFinding> out;
  for (const auto& l : rc.legs) out.insert(out.end(), l.findings.begin(), l.findings.end());
  return out;
}

/// An eastbound lane (orientation 090) 2 km wide (north 0..2000 m) and 10 km long (east 0..10 km).
world::Map eastbound_lane() {
  world::Map m;
  m.routeing.push_back(area("lane-east", RouteingKind::tss_lane, rect(0, 2000, 0, 10000), 90.0));
  return m;
}

TEST(RouteCheck, ALegAlongItsLaneIsLawfulAndOneTheWrongWayIsNot) {
  const world::Map m = eastbound_lane();
  // East along the lane's middle, from 1 km before it to 1 km past it: 10 km inside, all lawful.
  RouteCheck rc = check_route(m, leg({1000, -1000}, 90.0, 12000));
  ASSERT_EQ(rc.legs.size(), 1u);
  EXPECT_TRUE(rc.legs[0].findings.empty());
  EXPECT_NEAR(rc.lane_length_m, 10000.0, 1e-6);
  EXPECT_NEAR(rc.lane_lawful_length_m, 10000.0, 1e-6);
  EXPECT_EQ(rc.failed_legs, 0u);
  // West along it (course 270, 180° from the lane's direction): wrong way for the 10 km inside.
  rc = check_route(m, leg({1000, 11000}, 270.0, 12000));
  ASSERT_EQ(rc.legs[0].findings.size(), 1u);
  const RouteFinding& f = rc.legs[0].findings[0];
  EXPECT_EQ(f.check, "wrong_way_in_lane");
  EXPECT_EQ(f.area_id, "lane-east");
  EXPECT_EQ(f.area_kind, "tss_lane");
  EXPECT_NEAR(f.length_m, 10000.0, 1e-6);
  ASSERT_TRUE(f.angle_deg);
  EXPECT_NEAR(*f.angle_deg, 180.0, 1e-9);
  EXPECT_EQ(rc.failed_legs, 1u);
  EXPECT_NEAR(rc.lane_lawful_length_m, 0.0, 1e-9);
  ASSERT_EQ(rc.counts.size(), 6u);
  EXPECT_EQ(rc.counts[0].first, "wrong_way_in_lane");
  EXPECT_EQ(rc.counts[0].second, 1u);
}

TEST(RouteCheck, TheLaneTolerancesAre25DegreesAlongAnd90PlusMinus25Across) {
  const world::Map m = eastbound_lane();
  // Legs through the lane's centre (1000, 5000) on each course; the lane's direction is 090, so
  // the angle to it is |course − 90|: 065 and 115 are 25° (along: lawful), 060 and 120 are 30°
  // (wrong way), 040 is 50° (neither along nor across: wrong way), 020 is 70° = 90 − 20 (crossing:
  // lawful), 000 and 180 are 90° (crossing), 155 is 65° = 90 − 25 (crossing), 160 is 70°; 225 is
  // 135° (wrong way), 270 is 180° (the reverse).
  const Vec centre(1000, 5000);
  const auto through = [&](double course_deg) {
    const double c = units::deg(course_deg);
    const Vec d(std::cos(c), std::sin(c));
    return std::vector<Vec>{centre - 3000.0 * d, centre + 3000.0 * d};
  };
  for (double lawful : {65.0, 115.0, 90.0, 20.0, 0.0, 180.0, 155.0, 160.0}) {
    EXPECT_TRUE(findings(m, through(lawful)).empty()) << lawful;
  }
  for (double wrong : {60.0, 120.0, 40.0, 45.0, 225.0, 270.0}) {
    const auto f = findings(m, through(wrong));
    ASSERT_EQ(f.size(), 1u) << wrong;
    EXPECT_EQ(f[0].check, "wrong_way_in_lane") << wrong;
  }
  // At 045 the leg is inside for the lane's 2 km width over sin 45°: 2000 √2 = 2828.427 m.
  const auto f45 = findings(m, through(45.0));
  ASSERT_EQ(f45.size(), 1u);
  EXPECT_NEAR(f45[0].length_m, 2000.0 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(*f45[0].angle_deg, 45.0, 1e-9);
}

TEST(RouteCheck, ASeparationZoneMayOnlyBeCrossed) {
  world::Map m;
  // A zone 500 m wide (north 2000..2500) along the lanes (east 0..10 km): its long axis is 090.
  m.routeing.push_back(area("zone", RouteingKind::separation_zone, rect(2000, 2500, 0, 10000)));
  // Along it at its middle: 10 km inside.
  auto f = findings(m, leg({2250, -1000}, 90.0, 12000));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].check, "in_separation_zone");
  EXPECT_NEAR(f[0].length_m, 10000.0, 1e-6);
  EXPECT_NEAR(*f[0].angle_deg, 0.0, 1e-9);
  // Across it at right angles (course 000), and at 90 − 25 = 65° to its axis (course 025): lawful.
  EXPECT_TRUE(findings(m, leg({1000, 5000}, 0.0, 3000)).empty());
  EXPECT_TRUE(findings(m, leg({1000, 5000}, 25.0, 3000)).empty());
  // At course 030 the angle to the axis is 60°: not a crossing; inside for 500 / cos 30° m.
  f = findings(m, leg({1000, 5000}, 30.0, 3000));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].check, "in_separation_zone");
  EXPECT_NEAR(f[0].length_m, 500.0 / std::cos(units::deg(30.0)), 1e-6);
  EXPECT_NEAR(*f[0].angle_deg, 60.0, 1e-6);
  // A leg that ends on the zone's edge (north 2000) is not in it.
  EXPECT_TRUE(findings(m, leg({1000, 5000}, 0.0, 1000.0)).empty());
}

TEST(RouteCheck, OnATwoWayFairwayKeepToTheStarboardHalf) {
  world::Map m;
  // A two-way fairway without an orientation, north 0..2000, east 20..30 km: its axis is east-west
  // (the rectangle's long side), its centreline north = 1000.
  m.routeing.push_back(
      area("fairway", RouteingKind::fairway, rect(0, 2000, 20000, 30000), std::nullopt, true));
  // Eastbound (090) the starboard side is south: north 500 is on it, north 1500 is not.
  RouteCheck rc = check_route(m, leg({500, 19000}, 90.0, 12000));
  EXPECT_TRUE(rc.legs[0].findings.empty());
  EXPECT_NEAR(rc.fairway_length_m, 10000.0, 1e-6);
  EXPECT_NEAR(rc.fairway_starboard_length_m, 10000.0, 1e-6);
  auto f = findings(m, leg({1500, 19000}, 90.0, 12000));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].check, "port_side_of_fairway");
  EXPECT_NEAR(f[0].length_m, 10000.0, 1e-6);
  // Westbound (270) the starboard side is north: north 1500 is on it.
  EXPECT_TRUE(findings(m, leg({1500, 31000}, 270.0, 12000)).empty());
  // From (500, 20000) to (1500, 30000), eastbound: the centreline is crossed half way, so half of
  // the √(1000² + 10000²) = 10049.876 m inside is on the port half. Angle to the axis:
  // atan(1000/10000) = 5.711°, along.
  rc = check_route(m, {{500, 20000}, {1500, 30000}});
  ASSERT_EQ(rc.legs[0].findings.size(), 1u);
  EXPECT_NEAR(rc.legs[0].findings[0].length_m, 0.5 * std::hypot(1000.0, 10000.0), 1e-6);
  EXPECT_NEAR(*rc.legs[0].findings[0].angle_deg, units::to_deg(std::atan(0.1)), 1e-6);
  // Across it at right angles: no side to keep; at 45° to its axis: a crossing angle finding.
  EXPECT_TRUE(findings(m, leg({-1000, 25000}, 0.0, 4000)).empty());
  f = findings(m, leg({-1000, 25000}, 45.0, 4000));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].check, "crossing_angle");
  EXPECT_NEAR(*f[0].angle_deg, 45.0, 1e-6);
}

TEST(RouteCheck, ALaneWithoutADirectionMayOnlyBeCrossed) {
  world::Map m;
  m.routeing.push_back(area("lane-no-orient", RouteingKind::tss_lane, rect(0, 2000, 0, 10000)));
  EXPECT_TRUE(findings(m, leg({-1000, 5000}, 0.0, 4000)).empty());  // across
  auto f = findings(m, leg({1000, -1000}, 90.0, 12000));            // along either way
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].check, "crossing_angle");
  f = findings(m, leg({1000, 11000}, 270.0, 12000));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].check, "crossing_angle");
}

TEST(RouteCheck, SafetyContourAndSpecifiedAreas) {
  world::Map m;
  world::MapPolygon shoal{"bank", world::AreaKind::shoal, rect(-500, 500, 4000, 5000), {}};
  world::MapPolygon anchorage{
      "anchorage", world::AreaKind::restricted, rect(-500, 500, 8000, 9000), {}};
  m.polygons = {shoal, anchorage};
  m.routeing.push_back(
      area("precautionary", RouteingKind::precautionary_area, rect(-500, 500, 12000, 13000)));
  m.routeing.push_back(area("itz", RouteingKind::inshore_zone, rect(-500, 500, 15000, 16000)));
  // East along north 0 from east 0 to 20 km: 1000 m in each of the four areas.
  const RouteCheck rc = check_route(m, {{0, 0}, {0, 20000}});
  ASSERT_EQ(rc.legs[0].findings.size(), 4u);
  EXPECT_EQ(rc.legs[0].findings[0].check, "safety_contour_crossed");
  EXPECT_EQ(rc.legs[0].findings[0].area_id, "bank");
  EXPECT_EQ(rc.legs[0].findings[1].check, "specified_area_entered");
  EXPECT_EQ(rc.legs[0].findings[1].area_id, "anchorage");
  EXPECT_EQ(rc.legs[0].findings[2].area_id, "precautionary");
  EXPECT_EQ(rc.legs[0].findings[3].area_id, "itz");
  for (const auto& f : rc.legs[0].findings) EXPECT_NEAR(f.length_m, 1000.0, 1e-6) << f.area_id;
  EXPECT_EQ(rc.counts[4].first, "safety_contour_crossed");
  EXPECT_EQ(rc.counts[4].second, 1u);
  EXPECT_EQ(rc.counts[5].second, 3u);
  // 600 m north of them all: nothing.
  EXPECT_TRUE(findings(m, {{600, 0}, {600, 20000}}).empty());
  // Two legs, the second into the shoal: only the second fails.
  const RouteCheck two = check_route(m, {{600, 0}, {600, 4500}, {0, 4500}});
  ASSERT_EQ(two.legs.size(), 2u);
  EXPECT_TRUE(two.legs[0].findings.empty());
  ASSERT_EQ(two.legs[1].findings.size(), 1u);
  EXPECT_NEAR(two.legs[1].findings[0].length_m, 500.0, 1e-6);  // north 500 down to 0
  EXPECT_NEAR(two.legs[1].course_rad, units::kPi, 1e-12);      // south: 180°
  EXPECT_EQ(two.failed_legs, 1u);
}

TEST(RouteCheck, InsideIntervalsHonourHoles) {
  // A 10 m square with a 2 m hole in its middle; a segment along y = 5 from x = −1 to 11 (12 m)
  // is inside from x = 0 to 4 and from 6 to 10: t in [1/12, 5/12] and [7/12, 11/12].
  const auto in =
      inside_intervals(rect(0, 10, 0, 10), {{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}, {-1, 5}, {11, 5});
  ASSERT_EQ(in.size(), 2u);
  EXPECT_NEAR(in[0].first, 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(in[0].second, 5.0 / 12.0, 1e-12);
  EXPECT_NEAR(in[1].first, 7.0 / 12.0, 1e-12);
  EXPECT_NEAR(in[1].second, 11.0 / 12.0, 1e-12);
  // Wholly inside, and wholly outside.
  EXPECT_EQ(inside_intervals(rect(0, 10, 0, 10), {}, {1, 1}, {2, 2}).size(), 1u);
  EXPECT_TRUE(inside_intervals(rect(0, 10, 0, 10), {}, {11, 1}, {12, 2}).empty());
}

TEST(RouteCheck, AnAreasLongAxisAndCentroid) {
  // A 2 km x 10 km rectangle: its centroid is its middle and its long axis runs east (±y).
  const world::AreaAxis a =
      world::area_axis(area("r", RouteingKind::fairway, rect(0, 2000, 20000, 30000)));
  EXPECT_NEAR(a.centroid_W.x(), 1000.0, 1e-6);
  EXPECT_NEAR(a.centroid_W.y(), 25000.0, 1e-6);
  EXPECT_NEAR(std::abs(a.axis_W.y()), 1.0, 1e-9);
  // A 10 km x 1 km rectangle along 045 (corners by hand): its long axis is ±(√½, √½).
  const double s = std::sqrt(0.5);
  const domain::Polygon diag{{0, 0},
                             {10000 * s, 10000 * s},
                             {10000 * s - 1000 * s, 10000 * s + 1000 * s},
                             {-1000 * s, 1000 * s}};
  const world::AreaAxis b = world::area_axis(area("d", RouteingKind::fairway, diag));
  EXPECT_NEAR(std::abs(b.axis_W.x()), s, 1e-9);
  EXPECT_NEAR(std::abs(b.axis_W.y()), s, 1e-9);
  EXPECT_GT(b.axis_W.x() * b.axis_W.y(), 0.0);
}

}  // namespace
}  // namespace dqsd::colregs
