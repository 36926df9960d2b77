#pragma once
// RTZ routes (Route Exchange Format 1.1 of IEC 61174:2015, namespace http://www.cirm.org/RTZ/1/1),
// the route file ECDIS and route-exchange software read. libxml2 writes and reads them (inside
// io/route_rtz.cpp only).
#include <optional>
#include <string>
#include <vector>

#include "dqsd/io/iso8601.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/geo.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::io {

struct RtzOptions {
  std::string route_name;
  std::string vessel_name;
  std::optional<std::uint32_t> vessel_mmsi;
  double departure_unix_s =
      0.0;  ///< the ETD at the first waypoint; the ETAs follow the route's times
};

/// The route as RTZ 1.1: routeInfo (route and vessel names), waypoints at the start, at every
/// course change of the sailed legs (plan::leg_waypoints, with the turn radius) and at the end,
/// each after the first with the leg that leads to it (planned speed range, geometryType
/// Loxodrome, starboardXTD = portsideXTD = half the least clearance the route keeps on the leg,
/// within the schema's (0, 10) nm), and a calculated schedule with the ETD, the ETAs and the
/// planned speed of each leg.
std::string route_rtz(const world::World& w, const plan::Trajectory& t, const RtzOptions& options);

/// One waypoint of a route read back.
struct RouteWaypoint {
  world::GeoPoint position;
  std::string name;
  std::optional<double> radius_nm;
  std::optional<double> eta_unix_s;  ///< the schedule's eta (or etd at the first waypoint)
  std::optional<double> speed_kn;    ///< the schedule's speed for the leg that starts here
};

/// Reads an RTZ file (1.0 or 1.1): the waypoints in file order and the first schedule's times
/// and speeds (calculated, else manual). Bad input (not XML, no route element, fewer than two
/// waypoints, a position out of range, a schedule naming an unknown waypoint) is an InputError
/// naming the file, line and element.
std::vector<RouteWaypoint> read_route_rtz(const std::string& path);

}  // namespace dqsd::io
