#pragma once
// RTZ routes (Route Exchange Format of IEC 61174, schema 1.2, namespace
// http://www.cirm.org/RTZ/1/2), the route file ECDIS and route-exchange software read. libxml2
// writes and reads them (inside io/ only). Files of schema 1.0 and 1.1 read too.
#include <string>
#include <vector>

#include "dqsd/io/iso8601.hpp"
#include "dqsd/io/route_plan.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::io {

using RtzOptions = RoutePlanOptions;

/// The route plan (io/route_plan.hpp) as RTZ 1.2: routeInfo (route and vessel names), the
/// waypoints (radius within the schema's [0, 5] nm), each after the first with its leg:
/// starboardXTD, portsideXTD (nm, within the schema's (0, 10); 9.99 when nothing limits them),
/// safetyContour and safetyDepth (m, the 1.2 extensions; rounded up to 0.1 m), geometryType
/// Loxodrome, speedMin and speedMax (kn); and a calculated schedule with the ETD, the ETAs and the
/// planned speed of each leg.
std::string route_rtz(const RoutePlan& plan);
/// route_rtz(route_plan(w, t, options)).
std::string route_rtz(const world::World& w, const plan::Trajectory& t, const RtzOptions& options);

/// Reads an RTZ file (1.0, 1.1 or 1.2): the waypoints in file order with their legs
/// (starboardXTD, portsideXTD, safetyContour, safetyDepth, speedMin, speedMax, geometryType; the
/// default waypoint's are not copied in) and the first schedule's times and speeds (calculated,
/// else manual). Bad input (not XML, no route element, fewer than two waypoints, a position out of
/// range, a number that is not one, an unknown geometryType, a schedule naming an unknown
/// waypoint) is an InputError naming the file, line, element and value.
std::vector<RouteWaypoint> read_route_rtz(const std::string& path);

}  // namespace dqsd::io
