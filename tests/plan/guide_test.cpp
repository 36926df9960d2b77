// The chart-wide guide against closed forms: a square island passed over its top, with a
// clearance that is tiny (the path touches the corners) and one that is large (it wraps arcs).
#include "dqsd/plan/guide.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/units.hpp"

namespace dqsd::plan {
namespace {

using Vec = Eigen::Vector2d;

// A square island of half-size a about the origin (outer ring counter-clockwise).
world::Map square(double a) {
  world::Map m;
  world::MapPolygon p;
  p.id = "island";
  p.outer = {Vec(-a, -a), Vec(a, -a), Vec(a, a), Vec(-a, a)};
  m.polygons.push_back(p);
  return m;
}

double seg_point(const Vec& p, const Vec& a, const Vec& b) {
  const Vec d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// The smallest distance from the guide's legs to the island's corners and, by sampling, its edges.
double clearance_of(const GuideResult& g, double a) {
  double best = INFINITY;
  const std::vector<Vec> sq = {Vec(-a, -a), Vec(a, -a), Vec(a, a), Vec(-a, a)};
  for (std::size_t i = 1; i < g.waypoints_W.size(); ++i) {
    for (int k = 0; k <= 2000; ++k) {
      const Vec p = g.waypoints_W[i - 1] + (k / 2000.0) * (g.waypoints_W[i] - g.waypoints_W[i - 1]);
      for (std::size_t j = 0; j < 4; ++j)
        best = std::min(best, seg_point(p, sq[j], sq[(j + 1) % 4]));
    }
  }
  return best;
}

// Shortest path from (-D, 0) to (D, 0) over a square of half-size a with clearance rho: the
// tangent from the start to the circle of radius rho about the corner (-a, a), the arc to the top,
// the top edge (2a), and the same mirrored. Tangent length sqrt(|PC|² - rho²); the arc turns from
// the tangent's direction, atan2(a, D - a) + asin(rho / |PC|), to horizontal.
double over_the_top(double D, double a, double rho) {
  const double pc = std::hypot(D - a, a);
  const double tangent = std::sqrt(pc * pc - rho * rho);
  const double turn = std::atan2(a, D - a) + std::asin(rho / pc);
  return 2.0 * (tangent + rho * turn) + 2.0 * a;
}

TEST(Guide, TinyClearanceTouchesTheCorners) {
  const double a = 1000.0, D = 5000.0, r = 0.01;
  const GuideResult g = shortest_clear_path(square(a), {-D, 0.0}, {D, 0.0}, r);
  ASSERT_TRUE(g.found) << g.reason;
  // Start -> (-a, a) -> (a, a) -> goal (or the mirror image below).
  const double polygonal = 2.0 * std::hypot(D - a, a) + 2.0 * a;
  EXPECT_NEAR(g.length_m, polygonal, 10.0 * r);
  EXPECT_GE(clearance_of(g, a), r * (1.0 - 1e-4));
}

TEST(Guide, LargeClearanceWrapsTheCornersBetweenTheClosedForms) {
  const double a = 1000.0, D = 5000.0, r = 400.0;
  const GuideResult g = shortest_clear_path(square(a), {-D, 0.0}, {D, 0.0}, r);
  ASSERT_TRUE(g.found) << g.reason;
  // The guide's corner vertices circumscribe the arcs (at most 45° each): it is no shorter than
  // the true path at r and no longer than the true path at r / cos(22.5°), which contains it.
  EXPECT_GE(g.length_m, over_the_top(D, a, r) - 1e-6);
  EXPECT_LE(g.length_m, over_the_top(D, a, r / std::cos(dqsd::units::kPi / 8.0)) + 1e-6);
  EXPECT_GE(clearance_of(g, a), r * (1.0 - 1e-4));
  EXPECT_EQ(g.clearance_m, r);
}

TEST(Guide, OpenWaterIsOneLeg) {
  const GuideResult g = shortest_clear_path(square(100.0), {5000.0, 0.0}, {5000.0, 9000.0}, 50.0);
  ASSERT_TRUE(g.found);
  ASSERT_EQ(g.waypoints_W.size(), 2u);
  EXPECT_NEAR(g.length_m, 9000.0, 1e-9);
}

TEST(Guide, GoalInALakeOrTooNarrowAPassageIsNotFound) {
  world::Map m;
  world::MapPolygon ring;
  ring.id = "ring";
  ring.outer = {Vec(-3000, -3000), Vec(3000, -3000), Vec(3000, 3000), Vec(-3000, 3000)};
  ring.holes = {
      {Vec(-1000, -1000), Vec(-1000, 1000), Vec(1000, 1000), Vec(1000, -1000)}};  // clockwise
  m.polygons.push_back(ring);
  GuideResult g = shortest_clear_path(m, {0.0, 0.0}, {9000.0, 0.0}, 10.0);
  EXPECT_FALSE(g.found);
  EXPECT_FALSE(g.reason.empty());
  // Two islands 200 m apart: a channel that 90 m of clearance passes and 110 m does not.
  world::Map two;
  world::MapPolygon w = ring, e = ring;
  w.holes.clear();
  e.holes.clear();
  w.outer = {Vec(-5000, -5000), Vec(-100, -5000), Vec(-100, 5000), Vec(-5000, 5000)};
  e.outer = {Vec(100, -5000), Vec(5000, -5000), Vec(5000, 5000), Vec(100, 5000)};
  two.polygons = {w, e};
  // Start and goal far outside the islands' north-south span are joined around them; inside the
  // channel's latitude band, with the islands reaching far, only the channel is short.
  g = shortest_clear_path(two, {0.0, -4000.0}, {0.0, 4000.0}, 90.0);
  ASSERT_TRUE(g.found);
  EXPECT_NEAR(g.length_m, 8000.0, 1e-6);
  g = shortest_clear_path(two, {0.0, -6000.0}, {0.0, 6000.0}, 110.0);
  ASSERT_TRUE(g.found);
  EXPECT_GT(g.length_m, 12000.0 + 1000.0);  // around an island, not through the channel
}

TEST(Guide, StartInsideAnAreaIsNotFound) {
  const GuideResult g = shortest_clear_path(square(1000.0), {0.0, 0.0}, {5000.0, 0.0}, 10.0);
  EXPECT_FALSE(g.found);
  EXPECT_NE(g.reason.find("start"), std::string::npos);
}

}  // namespace
}  // namespace dqsd::plan

// --- rules 9 and 10 (issue #29): the guide through a traffic separation scheme and a fairway ---

namespace dqsd::plan {
namespace {

world::RouteingArea routeing(world::RouteingKind kind, domain::Polygon outer,
                             std::optional<double> orientation_deg = std::nullopt) {
  world::RouteingArea a;
  a.id = world::to_string(kind);
  a.kind = kind;
  a.outer = std::move(outer);
  if (orientation_deg) a.orientation_rad = units::deg(*orientation_deg);
  return a;
}

domain::Polygon rect(double x0, double x1, double y0, double y1) {  // north [x0,x1], east [y0,y1]
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A two-lane scheme east-west, 10 km long: the eastbound lane (090) north 0..2000 m, a separation
// zone 2000..2500 m, the westbound lane (270) 2500..4500 m; open sea round it.
world::Map two_lane_scheme() {
  world::Map m;
  m.routeing.push_back(routeing(world::RouteingKind::tss_lane, rect(0, 2000, 0, 10000), 90.0));
  m.routeing.push_back(routeing(world::RouteingKind::separation_zone, rect(2000, 2500, 0, 10000)));
  m.routeing.push_back(routeing(world::RouteingKind::tss_lane, rect(2500, 4500, 0, 10000), 270.0));
  return m;
}

// Every waypoint strictly between the ends lies in [x0, x1] north, and the legs never run inside
// the separation zone: the zone's x-range is 2000..2500 and every leg is checked at 200 points.
void expect_in_lane(const GuideResult& g, double x0, double x1) {
  ASSERT_TRUE(g.found) << g.reason;
  ASSERT_GE(g.waypoints_W.size(), 3u);  // the straight line (along the zone) is not allowed
  for (std::size_t i = 1; i + 1 < g.waypoints_W.size(); ++i) {
    EXPECT_GE(g.waypoints_W[i].x(), x0) << i;
    EXPECT_LE(g.waypoints_W[i].x(), x1) << i;
    EXPECT_GE(g.waypoints_W[i].y(), 0.0) << i;
    EXPECT_LE(g.waypoints_W[i].y(), 10000.0) << i;
  }
  for (std::size_t i = 1; i < g.waypoints_W.size(); ++i) {
    for (int k = 0; k <= 200; ++k) {
      const Vec p = g.waypoints_W[i - 1] + (k / 200.0) * (g.waypoints_W[i] - g.waypoints_W[i - 1]);
      const bool in_zone = p.x() > 2000.0 && p.x() < 2500.0 && p.y() > 0.0 && p.y() < 10000.0;
      EXPECT_FALSE(in_zone) << "leg " << i << " at " << p.transpose();
    }
  }
}

// From 3 km west of the scheme to 3 km east of it on the zone's axis (x = 2250): eastbound, the
// guide runs in the eastbound lane (x 0..2000); westbound, in the westbound lane (2500..4500). With
// no routeing objects the same ends give the straight line (two waypoints).
TEST(GuideRouteing, ThroughATwoLaneSchemeItFollowsTheLaneOfItsDirection) {
  const world::Map m = two_lane_scheme();
  const Vec west(2250, -3000), east(2250, 13000);
  expect_in_lane(shortest_clear_path(m, west, east, 100.0), 0.0, 2000.0);
  expect_in_lane(shortest_clear_path(m, east, west, 100.0), 2500.0, 4500.0);
  const GuideResult open = shortest_clear_path(world::Map{}, west, east, 100.0);
  ASSERT_TRUE(open.found);
  EXPECT_EQ(open.waypoints_W.size(), 2u);
}

// Crossing the scheme from south to north at right angles is the straight line, allowed.
TEST(GuideRouteing, CrossingASchemeAtRightAnglesIsStraight) {
  const GuideResult g =
      shortest_clear_path(two_lane_scheme(), Vec(-3000, 5000), Vec(7500, 5000), 100.0);
  ASSERT_TRUE(g.found);
  EXPECT_EQ(g.waypoints_W.size(), 2u);
}

// A two-way fairway north −1000..1000 m, east 0..10 km (its axis east-west, centreline x = 0):
// eastbound the guide keeps to the south half (starboard), westbound to the north half.
TEST(GuideRouteing, InAFairwayItKeepsToTheStarboardHalf) {
  world::Map m;
  m.routeing.push_back(routeing(world::RouteingKind::fairway, rect(-1000, 1000, 0, 10000)));
  const Vec west(0, -3000), east(0, 13000);
  for (const bool eastbound : {true, false}) {
    const GuideResult g = eastbound ? shortest_clear_path(m, west, east, 100.0)
                                    : shortest_clear_path(m, east, west, 100.0);
    ASSERT_TRUE(g.found);
    ASSERT_GE(g.waypoints_W.size(), 3u);
    for (std::size_t i = 1; i < g.waypoints_W.size(); ++i) {
      for (int k = 0; k <= 200; ++k) {
        const Vec p =
            g.waypoints_W[i - 1] + (k / 200.0) * (g.waypoints_W[i] - g.waypoints_W[i - 1]);
        if (p.y() <= 0.0 || p.y() >= 10000.0) continue;  // outside the fairway
        if (eastbound) {
          EXPECT_LE(p.x(), 0.0) << "leg " << i << " at " << p.transpose();
        } else {
          EXPECT_GE(p.x(), 0.0) << "leg " << i << " at " << p.transpose();
        }
      }
    }
  }
}

}  // namespace
}  // namespace dqsd::plan
