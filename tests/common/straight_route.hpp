#pragma once
// A route for the output tests (pictures, the replay) that do not judge it: the own ship sailed
// straight from its start at its service speed with the rudder amidships, one knot per 20 s.
#include "dqsd/motion/propagate.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::testing {

inline plan::Trajectory straight_route(const world::World& w, int knots) {
  plan::Trajectory route;
  motion::ShipState s;
  s.x_W_m = w.scenario().own.start_W.x();
  s.y_W_m = w.scenario().own.start_W.y();
  s.psi_rad = w.scenario().own.heading_rad;
  s.u_mps = w.scenario().own.speed_mps;
  const motion::SwayYawModel model = plan::own_model(w.scenario(), s.u_mps);
  for (int i = 0; i < knots; ++i) {
    route.push_back({s, 0.0});
    s = motion::propagate(model, s, 0.0, 20.0, 1.0);
  }
  return route;
}

}  // namespace dqsd::testing
