#include "dqsd/plan/trajectory.hpp"

#include <cmath>

#include "dqsd/units.hpp"

namespace dqsd::plan {

double path_length_m(const Trajectory& t) {
  double s = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    s += std::hypot(t[i].state.x_W_m - t[i - 1].state.x_W_m,
                    t[i].state.y_W_m - t[i - 1].state.y_W_m);
  }
  return s;
}

double duration_s(const Trajectory& t) {
  return t.empty() ? 0.0 : t.back().state.t_s - t.front().state.t_s;
}

std::vector<motion::ShipState> states_of(const Trajectory& t) {
  std::vector<motion::ShipState> out;
  out.reserve(t.size());
  for (const TrajectoryPoint& p : t) out.push_back(p.state);
  return out;
}

int rudder_reversals(const Trajectory& t) {
  constexpr double kDeadband_rad = units::kDegree_rad;  // orders within ±1° count as midships
  int reversals = 0, side = 0;
  for (const auto& p : t) {
    const int s = p.rudder_order_rad > kDeadband_rad    ? 1
                  : p.rudder_order_rad < -kDeadband_rad ? -1
                                                        : 0;
    if (s != 0) {
      if (side != 0 && s != side) ++reversals;
      side = s;
    }
  }
  return reversals;
}

}  // namespace dqsd::plan
