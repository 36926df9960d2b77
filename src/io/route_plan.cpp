#include "dqsd/io/route_plan.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "dqsd/plan/route_quality.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::io {

RoutePlan route_plan(const world::World& w, const plan::Trajectory& t,
                     const RoutePlanOptions& options) {
  if (t.size() < 2) throw std::invalid_argument("route_plan: a route needs at least two knots");
  const world::Scenario& sc = w.scenario();
  const std::vector<plan::LegWaypoint> wps =
      plan::leg_waypoints(t, sc.own.ship.particulars.length_m);
  // Per leg (from waypoint i-1 to i): the least clearance and the speed range sailed.
  struct LegFigures {
    double clearance_m = std::numeric_limits<double>::infinity();
    double speed_min = std::numeric_limits<double>::infinity(), speed_max = 0.0;
  };
  std::vector<LegFigures> legs(wps.size());
  for (const plan::TrajectoryPoint& k : t) {
    std::size_t i = 1;
    while (i + 1 < wps.size() && k.state.t_s > wps[i].t_s) ++i;
    world::OwnPose pose;
    pose.p_W = {k.state.x_W_m, k.state.y_W_m};
    pose.psi_rad = k.state.psi_rad;
    pose.speed_mps = k.state.u_mps;
    pose.rudder_order_rad = k.rudder_order_rad;
    pose.t_s = k.state.t_s;
    const double c = w.query(pose).min_clearance_m;
    if (std::isfinite(c)) legs[i].clearance_m = std::min(legs[i].clearance_m, c);
    legs[i].speed_min = std::min(legs[i].speed_min, k.state.u_mps);
    legs[i].speed_max = std::max(legs[i].speed_max, k.state.u_mps);
  }
  const double safety_depth = world::safety_depth_m(sc.own);
  RoutePlan p;
  p.info = options;
  const double t0 = t.front().state.t_s;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    RouteWaypoint r;
    r.position = sc.projection.to_geo(wps[i].p_W);
    std::ostringstream name;
    name << "WP" << std::setfill('0') << std::setw(3) << i + 1;
    r.name = name.str();
    r.radius_nm = wps[i].turn_radius_m / units::kNauticalMile_m;
    r.eta_unix_s = options.departure_unix_s + wps[i].t_s - t0;
    // The planned speed of the leg that starts here (the last waypoint: the arrival speed).
    r.speed_kn = wps[i].speed_mps / units::kKnot_mps;
    if (i > 0) {
      const LegFigures& f = legs[i];
      RouteLeg leg;
      leg.geometry = "Loxodrome";
      if (std::isfinite(f.clearance_m)) {
        leg.starboard_xtd_m = 0.5 * f.clearance_m;
        leg.port_xtd_m = 0.5 * f.clearance_m;
      }
      leg.safety_contour_m = safety_depth;
      leg.safety_depth_m = safety_depth;
      if (f.speed_max > 0.0) {
        leg.speed_min_kn = f.speed_min / units::kKnot_mps;
        leg.speed_max_kn = f.speed_max / units::kKnot_mps;
      }
      r.leg = leg;
    }
    p.waypoints.push_back(r);
  }
  return p;
}

}  // namespace dqsd::io
