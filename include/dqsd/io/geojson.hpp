#pragma once
// GeoJSON maps (RFC 7946): Polygon and MultiPolygon features with property kind: land | shoal |
// restricted, projected to local metres.
#include <string>

#include "dqsd/world/geo.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::io {

/// Reads a FeatureCollection (or a single Feature). Every ring must be closed, have at least three
/// distinct positions, no repeated consecutive position, finite coordinates with |lat| <= 90 and
/// |lon| <= 180, and form a valid polygon (no self-intersection, holes inside the shell).
/// Feature ids: the feature's "id", else properties.name, else "feature-N". Errors throw
/// InputError naming the file, the feature and the problem.
world::Map read_geojson_map(const std::string& path, const world::LocalProjection& projection);

/// The same from a string (the file name is used in messages only).
world::Map parse_geojson_map(const std::string& text, const std::string& file,
                             const world::LocalProjection& projection);

}  // namespace dqsd::io
