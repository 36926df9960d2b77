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
