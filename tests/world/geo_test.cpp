// The local projection against geodesic distances (GeographicLib's Geodesic, WGS84).
#include "dqsd/world/geo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dqsd::world {
namespace {

TEST(LocalProjection, DistanceFromTheOriginIsTheGeodesicDistance) {
  const LocalProjection proj({1.2, 103.8});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  for (int i = 0; i < 200; ++i) {
    const GeoPoint p{1.2 + d(rng), 103.8 + d(rng)};
    EXPECT_NEAR(proj.to_local(p).norm(), geodesic_distance_m(proj.origin(), p), 1e-6);
  }
}

TEST(LocalProjection, KnownDistancesOnTheEllipsoid) {
  // One degree of latitude at the equator is 110 574.4 m and one degree of longitude 111 319.5 m
  // on WGS84 (meridian and equatorial arc lengths).
  const LocalProjection equator({0.0, 0.0});
  EXPECT_NEAR(equator.to_local({1.0, 0.0}).x(), 110574.4, 0.1);
  EXPECT_NEAR(equator.to_local({0.0, 1.0}).y(), 111319.5, 0.1);
  EXPECT_NEAR(equator.to_local({0.0, 1.0}).x(), 0.0, 1e-6);  // x north, y east
}

TEST(LocalProjection, PairwiseDistancesWithinAScenarioAreNearlyExact) {
  // Away from the origin the azimuthal equidistant projection distorts a little: within 30 km
  // of it, distances between points agree with the geodesic to 1e-5 relative.
  const LocalProjection proj({1.2, 103.8});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.27, 0.27);
  for (int i = 0; i < 200; ++i) {
    const GeoPoint a{1.2 + d(rng), 103.8 + d(rng)}, b{1.2 + d(rng), 103.8 + d(rng)};
    const double s = geodesic_distance_m(a, b);
    EXPECT_NEAR((proj.to_local(a) - proj.to_local(b)).norm() / s, 1.0, 1e-5);
  }
}

TEST(LocalProjection, RoundTripAndTheAntimeridian) {
  const LocalProjection proj({-17.0, 179.9});
  const GeoPoint east{-17.0, -179.9};  // 0.2° east across the antimeridian
  const Eigen::Vector2d p = proj.to_local(east);
  EXPECT_GT(p.y(), 21000.0);
  EXPECT_LT(p.y(), 21400.0);
  const GeoPoint back = proj.to_geo(p);
  EXPECT_NEAR(back.lat_deg, east.lat_deg, 1e-9);
  EXPECT_NEAR(back.lon_deg, east.lon_deg, 1e-9);
}

}  // namespace
}  // namespace dqsd::world
