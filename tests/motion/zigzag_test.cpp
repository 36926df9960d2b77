// Zig-zag manoeuvres: reproducible, and overshoots rise with speed and rudder as expected.
#include "dqsd/motion/zigzag.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/io/ship_file.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {
namespace {

constexpr double kDeg = dqsd::units::kDegree_rad;
constexpr double kKnot = dqsd::units::kKnot_mps;

ZigZag run(const ship::Ship& s, double kn, double deg) {
  const SwayYawModel m(s, kn * kKnot, SwayYawModel::terms_for(s, kn * kKnot));
  return simulate_zigzag(m, deg * kDeg, deg * kDeg);
}

TEST(ZigZag, ReproducibleAndComplete) {
  const ship::Ship tanker = ship::preset("esso-osaka");
  const ZigZag a = run(tanker, 16, 10), b = run(tanker, 16, 10);
  ASSERT_TRUE(a.completed);
  EXPECT_EQ(a.overshoot1_rad, b.overshoot1_rad);
  EXPECT_EQ(a.overshoot2_rad, b.overshoot2_rad);
  EXPECT_GT(a.overshoot1_rad, 0.0);
  EXPECT_GT(a.initial_turning_time_s, 0.0);
}

TEST(ZigZag, OvershootsRiseWithSpeedAndRudder) {
  for (const ship::Ship& s :
       {ship::preset("esso-osaka"), io::read_ship_file(DQSD_TEST_DATA "/s175_clarke.yaml")}) {
    double last = 0.0;
    for (double kn : {6.0, 10.0, 14.0, 18.0}) {
      const ZigZag z = run(s, kn, 10);
      ASSERT_TRUE(z.completed) << s.particulars.name << " " << kn;
      EXPECT_GT(z.overshoot1_rad, last) << s.particulars.name << " " << kn << " kn";
      last = z.overshoot1_rad;
    }
    EXPECT_GT(run(s, 14, 20).overshoot1_rad, run(s, 14, 10).overshoot1_rad) << s.particulars.name;
  }
}

TEST(ZigZag, InitialTurningTimeShrinksWithSpeed) {
  // The heading change of ψ_s takes a fixed distance of travel in the non-dimensional model, so
  // less time at higher speed (the gear's fixed rate adds a little).
  const ship::Ship s = io::read_ship_file(DQSD_TEST_DATA "/s175_clarke.yaml");
  EXPECT_GT(run(s, 8, 10).initial_turning_time_s, run(s, 16, 10).initial_turning_time_s);
}

}  // namespace
}  // namespace dqsd::motion
