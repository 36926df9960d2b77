#pragma once
// The route plan that the route-exchange files carry (RTZ, io/route_rtz.hpp; IHO S-421,
// io/route_s421.hpp): waypoints at the course changes of a planned trajectory, the leg that leads
// to each (cross-track limits, safety contour and depth, speed range) and the calculated schedule;
// and the same read back from a file. One set of figures for both formats, in SI units and
// degrees, so that the two files of one plan say the same.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/geo.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::io {

/// The leg that leads to a waypoint (RTZ <leg>, S-421 RouteWaypointLeg).
struct RouteLeg {
  /// Cross-track distance limits to starboard and port, m (none: not given, or unbounded).
  std::optional<double> starboard_xtd_m, port_xtd_m;
  std::optional<double> safety_contour_m, safety_depth_m;  ///< m
  std::optional<double> speed_min_kn, speed_max_kn;
  std::string geometry;  ///< "Loxodrome", "Orthodrome", or empty when not given
};

/// One waypoint of a route.
struct RouteWaypoint {
  world::GeoPoint position;
  std::string name;
  std::optional<double> radius_nm;   ///< the turn radius
  std::optional<double> eta_unix_s;  ///< the schedule's eta (or etd at the first waypoint)
  std::optional<double> speed_kn;    ///< the schedule's speed for the leg that starts here
  std::optional<RouteLeg> leg;       ///< the leg that leads here (none at the first waypoint)
};

struct RoutePlanOptions {
  std::string route_name;
  std::string vessel_name;
  std::optional<std::uint32_t> vessel_mmsi;
  double departure_unix_s =
      0.0;  ///< the ETD at the first waypoint; the ETAs follow the route's times
};

struct RoutePlan {
  RoutePlanOptions info;
  std::vector<RouteWaypoint> waypoints;
};

/// The plan of a trajectory: waypoints at the start, at every course change of the sailed legs
/// (plan::leg_waypoints, with the turn radius) and at the end, named WP001…; each after the first
/// with the leg that leads to it: geometry Loxodrome; starboard and port XTD both half the least
/// clearance the route keeps on the leg (world::World::query; the clearance is not split by side;
/// none when nothing is in range); safety contour and safety depth both the own ship's safety
/// depth (world::safety_depth_m: own_ship.safety_depth_m, else the draught plus the default
/// under-keel clearance), the depth the chart's shoal areas were drawn for; the speed range sailed
/// on the leg. The schedule: the ETD, the ETAs (departure + the route's times) and the planned
/// speed of the leg that starts at each waypoint.
RoutePlan route_plan(const world::World& w, const plan::Trajectory& t,
                     const RoutePlanOptions& options);

}  // namespace dqsd::io
