#pragma once
// Reading a route back (dqsd colregs): the "route" LineString of a route.geojson that dqsd plan
// wrote, with its per-vertex t_s, heading_deg and speed_kn (io/route_writer.hpp).
#include <string>
#include <vector>

#include "dqsd/motion/ship_state.hpp"
#include "dqsd/world/geo.hpp"

namespace dqsd::io {

/// The route's states in the projection's local frame (x north, y east): time, position, heading
/// and the speed as surge (the sway is not written). Bad input: an InputError naming the field.
std::vector<motion::ShipState> read_route_geojson(const std::string& path,
                                                  const world::LocalProjection& projection);

}  // namespace dqsd::io
