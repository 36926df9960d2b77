// Track-keeping: a straight line from an offset start, and a circle of feasible radius.
#include "dqsd/motion/track_keeping.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/io/ship_file.hpp"
#include "dqsd/motion/heading_autopilot.hpp"
#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {
namespace {

constexpr double kKnot = dqsd::units::kKnot_mps;

struct Case {
  ship::Ship ship;
  double speed_mps;
};

std::vector<Case> ships() {
  return {{ship::preset("esso-osaka"), 12 * kKnot},
          {io::read_ship_file(DQSD_TEST_DATA "/s175_clarke.yaml"), 16 * kKnot}};
}

TEST(TrackKeeping, ConvergesToAStraightLineFromAnOffset) {
  for (const Case& c : ships()) {
    const SwayYawModel m(c.ship, c.speed_mps, SwayYawModel::terms_for(c.ship, c.speed_mps));
    const StepFunction step = [&m](const ShipState& s, double d, double dt) {
      return rk4_step(m, s, d, dt);
    };
    ShipState s;
    s.u_mps = c.speed_mps;
    s.y_W_m = 300.0;  // 300 m east of a northbound line
    TrackKeepingOptions o;
    o.ship_length_m = c.ship.particulars.length_m;
    const TrackKeepingResult r = keep_track(step, s, {{0, 0}, {20000, 0}}, o);
    ASSERT_TRUE(r.completed) << c.ship.particulars.name;
    EXPECT_LE(r.max_cross_track_m, 1.05 * 300.0);  // the first sway is outwards, then it converges
    // In the last quarter of the line the ship sits on it.
    double late = 0.0;
    for (const auto& st : r.track) {
      if (st.x_W_m > 15000.0) late = std::max(late, std::abs(st.y_W_m));
    }
    EXPECT_LT(late, 5.0) << c.ship.particulars.name;
  }
}

// A first leg 60° off the heading (a replan's new leg, say): the pilot turns to the leg's course
// and keeps the line from where the turn ended, so the heading swings past the course by no more
// than the same autopilot's overshoot on a plain 60° heading order (the second method, below).
TEST(TrackKeeping, TurnsToANewLegWithoutSwingingBackToItsLine) {
  for (const Case& c : ships()) {
    const SwayYawModel m(c.ship, c.speed_mps, SwayYawModel::terms_for(c.ship, c.speed_mps));
    const StepFunction step = [&m](const ShipState& s, double d, double dt) {
      return rk4_step(m, s, d, dt);
    };
    TrackKeepingOptions o;
    o.ship_length_m = c.ship.particulars.length_m;
    const double course = dqsd::units::deg(60.0);
    ShipState s;
    s.u_mps = c.speed_mps;
    HeadingAutopilot pilot = HeadingAutopilot::for_ship(o.ship_length_m, s.u_mps, o.max_rudder_rad);
    pilot.kp = o.kp;
    double step_peak = 0.0;
    for (ShipState x = s; x.t_s < 1800.0;) {
      x = step(x, pilot.order(x, course), o.step_s);
      step_peak = std::max(step_peak, x.psi_rad);
    }
    const Eigen::Vector2d far = 20000.0 * Eigen::Vector2d(std::cos(course), std::sin(course));
    const TrackKeepingResult r = keep_track(step, s, {{0, 0}, far}, o);
    ASSERT_TRUE(r.completed) << c.ship.particulars.name;
    double peak = 0.0;
    for (const auto& st : r.track) peak = std::max(peak, st.psi_rad);
    // Steady on the line from the end of the turn (a little off the course from the start), and
    // past that heading by at most the step's overshoot and 3° (the line-of-sight correction as
    // she settles; steering for the line through the start swung a 60° alteration to 113°).
    const double last = r.track.back().psi_rad;
    EXPECT_NEAR(last, course, dqsd::units::deg(5.0)) << c.ship.particulars.name;
    EXPECT_LE(peak - last, step_peak - course + dqsd::units::deg(3.0)) << c.ship.particulars.name;
  }
}

TEST(TrackKeeping, FollowsACircleOfFeasibleRadius) {
  for (const Case& c : ships()) {
    const SwayYawModel m(c.ship, c.speed_mps, SwayYawModel::terms_for(c.ship, c.speed_mps));
    const StepFunction step = [&m](const ShipState& s, double d, double dt) {
      return rk4_step(m, s, d, dt);
    };
    const double R =
        6.0 * c.ship.particulars.length_m;  // well above the ~1.9 L steady radius at 35°
    std::vector<Eigen::Vector2d> wp;
    for (int i = 0; i <= 72; ++i) {
      const double a =
          dqsd::units::kPi * i / 72.0;  // a half circle, starboard turn, from (0, 0) heading north
      wp.emplace_back(R * std::sin(a), R * (1.0 - std::cos(a)));
    }
    ShipState s;
    s.u_mps = c.speed_mps;
    TrackKeepingOptions o;
    o.ship_length_m = c.ship.particulars.length_m;
    const TrackKeepingResult r = keep_track(step, s, wp, o);
    ASSERT_TRUE(r.completed) << c.ship.particulars.name;
    // Entering the circle from a straight approach costs a transient; afterwards it stays close.
    EXPECT_LT(r.max_cross_track_m, 1.0 * c.ship.particulars.length_m) << c.ship.particulars.name;
    double late = 0.0;
    for (const auto& st : r.track) {
      if (st.y_W_m > R) late = std::max(late, std::abs(std::hypot(st.x_W_m, st.y_W_m - R) - R));
    }
    EXPECT_LT(late, 0.25 * c.ship.particulars.length_m) << c.ship.particulars.name;
  }
}

TEST(TrackKeeping, TheMmgReferenceCanBeSailedToo) {
  const MmgParameters p = MmgParameters::kvlcc2();
  const double V = 15.5 * kKnot;
  const MmgModel m(p, MmgModel::propeller_for_speed(p, V));
  const StepFunction step = [&m](const ShipState& s, double d, double dt) {
    return m.rk4_step(s, d, dt);
  };
  ShipState s;
  s.u_mps = V;
  TrackKeepingOptions o;
  o.ship_length_m = p.L;
  const TrackKeepingResult r = keep_track(step, s, {{0, 0}, {8000, 0}, {8000, 8000}}, o);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(r.max_cross_track_m, 3.0 * p.L);  // at the 90° corner; the tanker turns on ~1.5 L
}

}  // namespace
}  // namespace dqsd::motion
