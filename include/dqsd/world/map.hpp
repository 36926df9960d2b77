#pragma once
// Chart areas in local metres: land, shoals and restricted areas, with holes.
#include <string>
#include <vector>

#include "dqsd/domain/polygon.hpp"

namespace dqsd::world {

enum class AreaKind { land, shoal, restricted };
const char* to_string(AreaKind kind);

/// One polygon of a map (a GeoJSON Polygon, or one part of a MultiPolygon), in the world frame W.
/// The outer ring is counter-clockwise in (x, y) (positive shoelace area), holes clockwise; no ring
/// repeats its first vertex.
struct MapPolygon {
  std::string id;
  AreaKind kind = AreaKind::land;
  domain::Polygon outer;
  std::vector<domain::Polygon> holes;
};

struct Map {
  std::vector<MapPolygon> polygons;
};

/// Exact point-in-area test (inside the outer ring and outside every hole).
bool contains(const MapPolygon& area, const Eigen::Vector2d& p_W);

}  // namespace dqsd::world
