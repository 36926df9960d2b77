#pragma once
// IHO S-421 route plans (Route Plan based on S-100, edition 1.0.0, the IEC 63173-1 Ed.1 route
// exchange that follows RTZ), in their GML encoding: namespace http://www.iho.int/S421/gml/1.0,
// GML 3.2, the S-100 GML profile's points. The layout followed is the edition's XML application
// schema (S421.xsd, build 1.0.0-20200701) and CIRM's test data sets for IEC 63173-1
// (RTE-TEST-GBASIC/GFULL.s421.gml), as mirrored in github.com/ChristianDenker/s421
// (S-421_Ver05/); see docs/route-exchange.md. libxml2 writes and reads them (inside io/ only).
#include <string>
#include <vector>

#include "dqsd/io/route_plan.hpp"

namespace dqsd::io {

/// The S-421 1.0 namespace.
inline constexpr const char* kS421Namespace = "http://www.iho.int/S421/gml/1.0";

/// The route plan as an S-421 DataSet: gml:boundedBy; the features Route, RouteWaypoints, one
/// RouteWaypoint per waypoint (geometry as S100:Point "lat lon" in EPSG:4326, ID, name, turn
/// radius in nm within the schema's [0, 5.01)), one RouteWaypointLeg per leg
/// (routeWaypointLegStarboardXTDL / PortXTDL in metres within [1, 10000), SafetyContour,
/// SafetyDepth in metres rounded up to 0.1, GeometryType 1 = Loxodrome, SOGMin / SOGMax in knots);
/// the information types RouteInfo (name, status 2 = Planned, vessel name and MMSI),
/// RouteSchedules, RouteSchedule, RouteScheduleCalculated and one RouteScheduleElement per
/// waypoint (PlanSOG in knots, ETD at the first, ETA at the others); linked by xlink:href as the
/// test data are. routeID and routeInfoName are the route name restricted to the schema's
/// NonEmptyText pattern (letters, digits and dots).
std::string route_s421(const RoutePlan& plan);

/// Reads an S-421 1.0 GML dataset: the route's waypoints in the order of its RouteWaypoints
/// collection (when every reference resolves; else the RouteWaypoint features in file order), each
/// with the leg it references, and the first schedule's calculated elements (else its manual ones)
/// matched by routeWaypointId. Bad input (not XML, another root or namespace, no route, fewer than
/// two waypoints, missing or malformed coordinates, a number that is not one or out of range, a
/// reference that does not resolve, a duplicate ID, a bad date-time) is an InputError naming the
/// file, line, element and value.
std::vector<RouteWaypoint> read_route_s421(const std::string& path);

}  // namespace dqsd::io
