#pragma once
// Trajectories for the route writers' tests (io/route_rtz_test, io/route_s421_test).
#include <cmath>

#include "dqsd/plan/trajectory.hpp"
#include "dqsd/units.hpp"

namespace dqsd::testing {

/// An L-shaped route sailed at 6 m/s: 3 km north, a quarter circle of 900 m radius to starboard,
/// 3 km east; knots every 10 s with heading and speed.
inline plan::Trajectory l_shaped_route() {
  plan::Trajectory t;
  const double V = 6.0, R = 900.0;
  double s = 0.0;
  const double s1 = 3000.0, s2 = s1 + 0.5 * dqsd::units::kPi * R, s3 = s2 + 3000.0;
  for (double time = 0.0; s <= s3; time += 10.0, s = V * time) {
    plan::TrajectoryPoint k;
    k.state.t_s = time;
    k.state.u_mps = V;
    if (s <= s1) {
      k.state.x_W_m = s;
      k.state.psi_rad = 0.0;
    } else if (s <= s2) {
      const double a = (s - s1) / R;
      k.state.x_W_m = s1 + R * std::sin(a);
      k.state.y_W_m = R * (1.0 - std::cos(a));
      k.state.psi_rad = a;
    } else {
      k.state.x_W_m = s1 + R;
      k.state.y_W_m = R + (s - s2);
      k.state.psi_rad = 0.5 * dqsd::units::kPi;
    }
    t.push_back(k);
  }
  return t;
}

}  // namespace dqsd::testing
