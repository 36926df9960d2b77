// Convex decomposition and validity.
#include "dqsd/world/polygon_ops.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dqsd/units.hpp"

namespace dqsd::world {
namespace {

//   (0,4) +-----+ (4,4)
//         |  +--+ (4,3)   a "C" shape: non-convex, with a notch
//         |  +--+ (4,1)
//   (0,0) +-----+ (4,0)
MapPolygon c_shape() {
  return {
      "c", AreaKind::land, {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {4, 3}, {4, 4}, {0, 4}}, {}};
}

MapPolygon square_with_hole() {
  return {"donut",
          AreaKind::land,
          {{0, 0}, {10, 0}, {10, 10}, {0, 10}},
          {{{3, 3}, {3, 7}, {7, 7}, {7, 3}}}};
}

double total_area(const std::vector<domain::Polygon>& pieces) {
  double a = 0.0;
  for (const auto& p : pieces) a += domain::signed_area(p);
  return a;
}

void expect_exact_cover(const MapPolygon& area) {
  const auto pieces = convex_decomposition(area);
  double expected = domain::signed_area(area.outer);
  for (const auto& h : area.holes) expected -= std::abs(domain::signed_area(h));
  EXPECT_NEAR(total_area(pieces), expected, 1e-9);
  for (const auto& p : pieces) {
    EXPECT_TRUE(domain::is_convex(p));
    EXPECT_GT(domain::signed_area(p), 0.0);
  }
  // Random points: inside the area iff inside exactly one piece (pieces do not overlap).
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 11.0);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector2d q(u(rng), u(rng));
    int in = 0;
    for (const auto& p : pieces) in += domain::contains(p, q) ? 1 : 0;
    EXPECT_EQ(in, contains(area, q) ? 1 : 0) << q.transpose();
  }
}

TEST(ConvexDecomposition, NonConvexPolygonIsCoveredExactly) {
  expect_exact_cover(c_shape());
  EXPECT_LE(convex_decomposition(c_shape()).size(), 4u);  // triangles merged (6 triangles before)
}

TEST(ConvexDecomposition, HolesAreRespected) {
  expect_exact_cover(square_with_hole());
}

TEST(ConvexDecomposition, RandomStarShapedIslands) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> r(3.0, 5.0);
  for (int k = 0; k < 20; ++k) {
    MapPolygon a{"island", AreaKind::land, {}, {}};
    for (int i = 0; i < 16; ++i) {
      const double t = 2 * dqsd::units::kPi * i / 16;
      const double rr = r(rng);
      a.outer.emplace_back(5 + rr * std::cos(t), 5 + rr * std::sin(t));
    }
    expect_exact_cover(a);
  }
}

TEST(InvalidReason, DegenerateAndSelfIntersectingPolygons) {
  EXPECT_EQ(invalid_reason(c_shape()), "");
  EXPECT_EQ(invalid_reason(square_with_hole()), "");
  const MapPolygon bow_tie{"bow", AreaKind::land, {{0, 0}, {4, 0}, {0, 3}, {5, 5}}, {}};
  EXPECT_NE(invalid_reason(bow_tie).find("Self-intersection"), std::string::npos)
      << invalid_reason(bow_tie);
  const MapPolygon two{"two", AreaKind::land, {{0, 0}, {1, 1}}, {}};
  EXPECT_NE(invalid_reason(two), "");
  const MapPolygon flat{"flat", AreaKind::land, {{0, 0}, {1, 0}, {2, 0}}, {}};
  EXPECT_NE(invalid_reason(flat), "");
  const MapPolygon hole_outside{
      "h", AreaKind::land, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{{5, 5}, {5, 6}, {6, 6}}}};
  EXPECT_NE(invalid_reason(hole_outside), "");
}

}  // namespace
}  // namespace dqsd::world
