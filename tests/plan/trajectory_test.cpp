// Trajectory metrics.
#include "dqsd/plan/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/units.hpp"

namespace dqsd::plan {
namespace {

TrajectoryPoint knot(double t, double x, double y, double order_deg) {
  TrajectoryPoint p;
  p.state.t_s = t;
  p.state.x_W_m = x;
  p.state.y_W_m = y;
  p.rudder_order_rad = dqsd::units::deg(order_deg);
  return p;
}

TEST(Trajectory, LengthDurationAndRudderReversals) {
  const Trajectory t{knot(0, 0, 0, 10), knot(10, 30, 40, 0.5), knot(20, 30, 100, -20),
                     knot(30, 30, 160, -5), knot(40, 30, 200, 15)};
  EXPECT_DOUBLE_EQ(path_length_m(t), 50.0 + 60.0 + 60.0 + 40.0);
  EXPECT_DOUBLE_EQ(duration_s(t), 40.0);
  EXPECT_EQ(rudder_reversals(t), 2);  // +10 -> (0.5 midships) -> -20 -> -5 -> +15
  EXPECT_EQ(rudder_reversals({}), 0);
}

}  // namespace
}  // namespace dqsd::plan
