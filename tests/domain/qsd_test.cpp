// QSD geometry, eq. (1)-(3).
#include "dqsd/domain/qsd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dqsd/domain/qsd_polygon.hpp"
#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace dqsd::domain {
namespace {

const Radii kRadii{900.0, 500.0, 400.0, 300.0};

//            +x (fore, 900)
//              |
//  port 300 ---o--- starb 400 (+y)
//              |
//            aft 500
TEST(Qsd, AxisPointsLieOnTheBoundary) {
  for (double k : {1.0, 1.5, 2.0, 4.0}) {
    const Qsd q(kRadii, k);
    EXPECT_NEAR(q.f({900.0, 0.0}), 1.0, 1e-12);
    EXPECT_NEAR(q.f({-500.0, 0.0}), 1.0, 1e-12);
    EXPECT_NEAR(q.f({0.0, 400.0}), 1.0, 1e-12);
    EXPECT_NEAR(q.f({0.0, -300.0}), 1.0, 1e-12);
    EXPECT_TRUE(q.contains({899.0, 0.0}));
    EXPECT_FALSE(q.contains({901.0, 0.0}));
    EXPECT_TRUE(q.contains({-499.0, 0.0}));
    EXPECT_FALSE(q.contains({-501.0, 0.0}));
    EXPECT_TRUE(q.contains({0.0, 399.0}));
    EXPECT_FALSE(q.contains({0.0, 401.0}));
    EXPECT_TRUE(q.contains({0.0, -299.0}));
    EXPECT_FALSE(q.contains({0.0, -301.0}));
  }
}

TEST(Qsd, EqualRadiiWithK2IsTheCircle) {
  const Qsd q({100.0, 100.0, 100.0, 100.0}, 2.0);
  EXPECT_NEAR(q.f({60.0, 80.0}), 1.0, 1e-12);  // 3-4-5 triangle on the circle
  EXPECT_NEAR(q.area_m2(), dqsd::units::kPi * 100.0 * 100.0, 1e-9);
}

TEST(Qsd, GaugeIsHomogeneousOfDegreeOne) {
  const Qsd q(kRadii, 1.7);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1500.0, 1500.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    for (double s : {0.25, 0.5, 2.0, 3.0}) {
      EXPECT_NEAR(q.gauge(s * p), s * q.gauge(p), 1e-9 * std::max(1.0, s * q.gauge(p)));
    }
  }
}

TEST(Qsd, FastContainmentAgreesWithTheDefinition) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1200.0, 1200.0);
  for (double k : {1.0, 1.2, 1.8816, 3.0}) {
    const Qsd q(kRadii, k);
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector2d p(u(rng), u(rng));
      const double f = q.f(p);
      if (std::abs(f - 1.0) < 1e-12) continue;  // exactly on the boundary: either answer
      EXPECT_EQ(q.contains(p), f <= 1.0) << p.transpose() << " k=" << k;
    }
  }
}

TEST(Qsd, IntrusionDegreeIsOneAtTheShipZeroOutsideAndMonotoneAlongRays) {
  const Qsd q(kRadii, 1.4);
  EXPECT_DOUBLE_EQ(q.intrusion_degree({0.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(q.intrusion_degree({2000.0, 0.0}), 0.0);
  EXPECT_NEAR(q.intrusion_degree({450.0, 0.0}), 0.5, 1e-12);  // half way to R_fore
  for (int a = 0; a < 72; ++a) {
    const Eigen::Vector2d dir(std::cos(a * dqsd::units::kPi / 36),
                              std::sin(a * dqsd::units::kPi / 36));
    double last = 1.0;
    for (double s = 0.0; s < 1500.0; s += 10.0) {
      const double d = q.intrusion_degree(s * dir);
      EXPECT_LE(d, last + 1e-15);
      EXPECT_GE(d, 0.0);
      last = d;
    }
  }
}

TEST(Qsd, PolygonVerticesLieOnTheBoundaryAndThePolygonIsConvex) {
  for (double k : {1.0, 1.2, 1.8816, 2.0, 5.0}) {
    const Qsd q(kRadii, k);
    for (int n : {4, 8, 36, 64, 257}) {
      const Polygon poly = q.boundary_polygon(n);
      ASSERT_EQ(static_cast<int>(poly.size()), n);
      for (const auto& v : poly) EXPECT_NEAR(q.f(v), 1.0, 1e-9);
      EXPECT_TRUE(is_convex(poly)) << "k=" << k << " n=" << n;
      EXPECT_GT(signed_area(poly), 0.0);
    }
  }
}

TEST(Qsd, InscribedPolygonAreaConvergesToTheGammaFunctionArea) {
  // Independent check of area_m2(): the inscribed polygon's shoelace area approaches it from
  // below as the vertex count grows.
  for (double k : {1.0, 1.5, 2.0, 3.0}) {
    const Qsd q(kRadii, k);
    double previous_error = 1e30;
    for (int n : {64, 256, 1024, 4096}) {
      const double error = q.area_m2() - signed_area(q.boundary_polygon(n));
      EXPECT_GE(error, -1e-6);
      EXPECT_LT(error, previous_error + 1e-9);
      previous_error = error;
    }
    EXPECT_LT(previous_error / q.area_m2(), 1e-4) << "k=" << k;
  }
}

TEST(Qsd, RejectsBadParameters) {
  EXPECT_ERROR(Qsd({-1.0, 1.0, 1.0, 1.0}, 2.0), std::invalid_argument, "fore_m", "got -1");
  EXPECT_ERROR(Qsd({1.0, 0.0, 1.0, 1.0}, 2.0), std::invalid_argument, "aft_m", "got 0");
  EXPECT_ERROR(Qsd({1.0, 1.0, NAN, 1.0}, 2.0), std::invalid_argument, "starb_m", "nan");
  EXPECT_ERROR(Qsd(kRadii, 0.9), std::invalid_argument, "shape index k", "got 0.9");
  EXPECT_ERROR(Qsd(kRadii, INFINITY), std::invalid_argument, "shape index k", "got inf");
  EXPECT_ERROR(Qsd(kRadii, 2.0).boundary_polygon(3), std::invalid_argument, "at least 4 vertices",
               "got 3");
  try {
    Qsd({1.0, 1.0, 1.0, -5.0}, 2.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("port_m"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("-5"), std::string::npos);
  }
}

TEST(Polygon, ShoelaceConvexityAndContainmentOnASquare) {
  const Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signed_area(square), 4.0);
  EXPECT_TRUE(is_convex(square));
  EXPECT_TRUE(contains(square, {1, 1}));
  EXPECT_FALSE(contains(square, {3, 1}));
  const Polygon dart{{0, 0}, {2, 1}, {4, 0}, {2, 3}};
  EXPECT_FALSE(is_convex(dart));
  const Polygon hull = hull_rectangle(300.0, 50.0);
  EXPECT_DOUBLE_EQ(signed_area(hull), 15000.0);
}

// The gauge's least value over a triangle against dense sampling of its edges.
TEST(QsdPolygon, MinFOverPolygonMatchesDenseSampling) {
  const Qsd q({900, 500, 400, 300}, 1.6);
  const Polygon tri{{600, 100}, {1000, 500}, {700, 600}};
  double dense = INFINITY;
  for (std::size_t i = 0; i < 3; ++i) {
    for (int k = 0; k <= 100000; ++k) {
      dense = std::min(dense, q.f(tri[i] + (k / 100000.0) * (tri[(i + 1) % 3] - tri[i])));
    }
  }
  EXPECT_NEAR(min_f_over_polygon(q, tri), dense, 1e-8);
}

}  // namespace
}  // namespace dqsd::domain
