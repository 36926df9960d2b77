#pragma once
// Chart areas in local metres: land, shoals and restricted areas, with holes.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/domain/polygon.hpp"
#include "dqsd/world/routeing.hpp"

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

/// What a chart read through GDAL held, and what was kept (io/chart.hpp); none for GeoJSON maps.
struct ChartSummary {
  std::string driver;             ///< GDAL's driver name: S57, ESRI Shapefile, GPKG, GeoJSON, …
  std::size_t datasets = 0;       ///< files read (the cells of a folder)
  std::size_t features_used = 0;  ///< features that became areas
  /// Other classes or layers, lines, depths at or below the safety depth.
  std::size_t features_ignored = 0;
  /// Areas entirely outside the scenario's extent: counted as read, not processed further.
  std::size_t features_outside = 0;
  std::size_t polygons_before = 0, positions_before = 0;  ///< as read
  std::size_t polygons_after = 0, positions_after = 0;    ///< clipped and simplified
  std::size_t polygons_dropped = 0;   ///< left invalid even after GEOS's MakeValid (not used)
  std::size_t routeing_features = 0;  ///< ships' routeing objects read (world/routeing.hpp)
  double safety_depth_m = 0.0;
  double simplify_m = 0.0;
};

struct Map {
  std::vector<MapPolygon> polygons;
  /// Ships' routeing objects (world/routeing.hpp): not obstacles, not in the collision world.
  std::vector<RouteingArea> routeing;
  /// What the reader noticed but did not reject (a lane without ORIENT, …), one line each,
  /// naming the file (cell) and the feature.
  std::vector<std::string> warnings;
  std::optional<ChartSummary> chart;
};

/// Exact point-in-area test (inside the outer ring and outside every hole).
bool contains(const MapPolygon& area, const Eigen::Vector2d& p_W);

}  // namespace dqsd::world
