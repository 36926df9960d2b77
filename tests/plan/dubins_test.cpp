// The project's Dubins curves (src/plan/dubins.hpp): the chosen word reaches the goal pose, is
// never shorter than the straight distance, and equals it for poses on one line.
#include "dubins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dqsd/units.hpp"

namespace dqsd::plan::detail {
namespace {

TEST(Dubins, ShortestWordEndsAtTheGoalPose) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a{1000 * u(rng), 1000 * u(rng), dqsd::units::kPi * u(rng)};
    Pose2 b{1000 * u(rng), 1000 * u(rng), dqsd::units::kPi * u(rng)};
    if (i % 4 == 0)
      b.theta = std::atan2(b.y - a.y, b.x - a.x);  // along the line: OMPL's abort case
    const double rho = 50.0 + 200.0 * std::abs(u(rng));
    const DubinsPath p = shortest_dubins(a, b, rho);
    ASSERT_TRUE(p.valid);
    const Pose2 e = dubins_point(a, p, rho, p.total() * rho);
    EXPECT_NEAR(e.x, b.x, 1e-6);
    EXPECT_NEAR(e.y, b.y, 1e-6);
    EXPECT_NEAR(std::remainder(e.theta - b.theta, 2 * dqsd::units::kPi), 0.0, 1e-9);
    EXPECT_GE(p.total() * rho, std::hypot(b.x - a.x, b.y - a.y) - 1e-6);
  }
}

TEST(Dubins, PosesOnOneLineAreJoinedByTheStraight) {
  const Pose2 a{0.0, 0.0, 0.3}, b{1000.0 * std::cos(0.3), 1000.0 * std::sin(0.3), 0.3};
  const DubinsPath p = shortest_dubins(a, b, 400.0);
  EXPECT_NEAR(p.total() * 400.0, 1000.0, 1e-6);
}

// A U-turn to the pose beside: half a circle each way is impossible closer than 2 rho, so the
// length is at least π rho.
TEST(Dubins, UTurnIsAtLeastHalfACircle) {
  const Pose2 a{0.0, 0.0, 0.0}, b{0.0, 100.0, dqsd::units::kPi};
  const DubinsPath p = shortest_dubins(a, b, 200.0);
  EXPECT_GE(p.total(), dqsd::units::kPi - 1e-9);
}

}  // namespace
}  // namespace dqsd::plan::detail
