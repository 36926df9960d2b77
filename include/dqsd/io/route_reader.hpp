#pragma once
// Reading a route back (dqsd colregs): the "route" LineString of a route.geojson that dqsd plan
// wrote, with its per-vertex t_s, heading_deg and speed_kn (io/route_writer.hpp).
#include <string>
#include <vector>

#include "dqsd/io/route_plan.hpp"
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/world/geo.hpp"

namespace dqsd::io {

/// The route's states in the projection's local frame (x north, y east): time, position, heading
/// and the speed as surge (the sway is not written). Bad input: an InputError naming the field.
std::vector<motion::ShipState> read_route_geojson(const std::string& path,
                                                  const world::LocalProjection& projection);

/// True if the path names a route-exchange file by its extension: RTZ (.rtz) or IHO S-421 GML
/// (.gml, as route.s421.gml, or .s421), case-insensitive.
bool is_exchange_route(const std::string& path);

/// The waypoints of a route-exchange file: read_route_rtz or read_route_s421 by the extension.
std::vector<RouteWaypoint> read_exchange_route(const std::string& path);

/// A route file of any kind as states: a route.geojson as above, or an RTZ or S-421 file whose
/// legs are sailed straight (rhumb lines are straight in the local frame to well under a metre
/// over a scenario's extent) with a state every spacing_m, the heading the leg's course and the
/// times from the schedule's ETAs when every waypoint has one, else from its leg speeds, else
/// from speed_mps.
std::vector<motion::ShipState> read_route(const std::string& path,
                                          const world::LocalProjection& projection,
                                          double speed_mps, double spacing_m);

}  // namespace dqsd::io
