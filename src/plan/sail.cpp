#include "dqsd/plan/sail.hpp"

#include <cmath>

#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/plan/verify.hpp"

namespace dqsd::plan {

const char* to_string(SailModel m) {
  return m == SailModel::own_model ? "own_model" : "mmg_reference";
}

std::vector<Eigen::Vector2d> route_waypoints(const Trajectory& route, double min_spacing_m) {
  std::vector<Eigen::Vector2d> wp;
  for (const auto& k : route) {
    const Eigen::Vector2d p(k.state.x_W_m, k.state.y_W_m);
    if (wp.empty() || (p - wp.back()).norm() >= min_spacing_m) wp.push_back(p);
  }
  if (!route.empty()) {
    const Eigen::Vector2d last(route.back().state.x_W_m, route.back().state.y_W_m);
    if ((last - wp.back()).norm() > 1e-9) wp.push_back(last);
  }
  return wp;
}

motion::TrackKeepingResult sail(const world::Scenario& sc, const Trajectory& route,
                                SailModel which) {
  if (route.size() < 2) return {};
  const std::vector<Eigen::Vector2d> wp = route_waypoints(route, sc.own.ship.particulars.length_m);
  if (wp.size() < 2) return {};
  return sail_waypoints(sc, route.front().state, wp, which);
}

motion::TrackKeepingResult sail_waypoints(const world::Scenario& sc, motion::ShipState start,
                                          const std::vector<Eigen::Vector2d>& wp, SailModel which) {
  if (wp.size() < 2) return {};
  const auto& part = sc.own.ship.particulars;
  motion::TrackKeepingOptions opt;
  opt.ship_length_m = part.length_m;
  opt.max_rudder_rad = part.rudder.max_rad;
  if (which == SailModel::own_model) {
    const motion::SwayYawModel model = own_model(sc, sc.own.speed_mps);
    const motion::StepFunction step = [&model](const motion::ShipState& s, double d, double dt) {
      return motion::rk4_step(model, s, d, dt);
    };
    return motion::keep_track(step, start, wp, opt);
  }
  const motion::MmgParameters p = motion::MmgParameters::kvlcc2();
  const motion::MmgModel mmg(p, motion::MmgModel::propeller_for_speed(p, start.u_mps));
  start.v_mps = start.r_radps = start.delta_rad = 0.0;
  opt.ship_length_m = p.L;
  const motion::StepFunction step = [&mmg](const motion::ShipState& s, double d, double dt) {
    return mmg.rk4_step(s, d, dt);
  };
  return motion::keep_track(step, start, wp, opt);
}

Trajectory to_trajectory(const motion::TrackKeepingResult& sailed) {
  Trajectory t;
  for (std::size_t i = 0; i < sailed.track.size(); ++i) {
    t.push_back({sailed.track[i], i < sailed.orders.size() ? sailed.orders[i] : 0.0});
  }
  return t;
}

}  // namespace dqsd::plan
