#pragma once
// A planned trajectory: sampled states of the own ship with the rudder order held at each.
#include <optional>
#include <vector>

#include "dqsd/motion/ship_state.hpp"

namespace dqsd::plan {

/// One knot: the state and the rudder order held from this knot to the next.
struct TrajectoryPoint {
  motion::ShipState state;
  double rudder_order_rad = 0.0;
  /// The engine's speed order held from this knot, if the route gives one (plan/closed_loop.hpp);
  /// none: the service speed.
  std::optional<double> speed_order_mps = std::nullopt;
};

using Trajectory = std::vector<TrajectoryPoint>;

/// Length of the path through the knots, m.
double path_length_m(const Trajectory& t);
/// Time from the first to the last knot, s.
double duration_s(const Trajectory& t);
/// The states alone (e.g. for the COLREGs evaluation, colregs/evaluation.hpp).
std::vector<motion::ShipState> states_of(const Trajectory& t);
/// How often the rudder order changes side (port <-> starboard), ignoring orders within ±1°.
int rudder_reversals(const Trajectory& t);

}  // namespace dqsd::plan
