#pragma once
// Charts through GDAL/OGR (issue #16): an IHO S-57 ENC cell (`.000`, its `.001`… updates applied
// by GDAL's S57 driver), a folder of cells, or any OGR vector dataset (shapefile, GeoPackage,
// GeoJSON) with a layer mapping. Clipped to the scenario's extent and simplified before the convex
// decomposition. GDAL stays inside src/io/chart.cpp.
//
// S-57 by object class (IHO S-57 Appendix A object catalogue):
//   LNDARE                                  land
//   DEPARE, DRGARE with DRVAL1 < safety depth (or no DRVAL1)           shoal
//   OBSTRN, WRECKS, UWTROC with VALSOU < safety depth (or no VALSOU)   shoal; points are
//                                           buffered to a disk of point_buffer_m
//   RESARE, MIPARE                          restricted
// Ships' routeing objects (not obstacles; world/routeing.hpp), with ORIENT and TRAFIC:
//   TSSLPT tss_lane, TSSBND tss_boundary, TSEZNE separation_zone, TSSCRS tss_crossing,
//   TSSRON tss_roundabout, PRCARE precautionary_area, ISTZNE inshore_zone, FAIRWY fairway,
//   DWRTPT deep_water_route, RECTRC recommended_track, TWRTPT two_way_route
// Everything else (DEPCNT, COALNE, soundings, aids to navigation, …) is not geometry here.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dqsd/world/geo.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::io {

/// A non-S-57 layer that holds areas of one kind; `where` is an OGR attribute filter (SQL WHERE
/// syntax), empty for every feature of the layer.
struct ChartLayer {
  ChartLayer() = default;
  ChartLayer(std::string layer_name, world::AreaKind area_kind, std::string filter = {})
      : layer(std::move(layer_name)), kind(area_kind), where(std::move(filter)) {}
  ChartLayer(std::string layer_name, world::RouteingKind routeing_kind, std::string filter = {},
             std::string orientation = "ORIENT")
      : layer(std::move(layer_name)),
        where(std::move(filter)),
        routeing(routeing_kind),
        orientation_field(std::move(orientation)) {}

  std::string layer;
  world::AreaKind kind = world::AreaKind::land;
  std::string where;
  /// Set: the layer holds routeing objects of this kind instead of areas of `kind`.
  std::optional<world::RouteingKind> routeing;
  /// The field with a routeing object's orientation (degrees true, as S-57 ORIENT).
  std::string orientation_field = "ORIENT";
};

struct ChartOptions {
  double safety_depth_m = 0.0;  ///< depths shallower than this are shoal (S-57)
  double point_buffer_m =
      50.0;  ///< radius of a point hazard's disk (S-57 OBSTRN, WRECKS, UWTROC, LNDARE)
  double simplify_m = 0.0;  ///< Douglas-Peucker tolerance, topology preserved; 0: none
  /// The part of the chart kept, in local metres (lower and upper corners); none: all of it.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> clip_W;
  std::vector<ChartLayer> layers;  ///< required for non-S-57 datasets, not allowed for S-57
};

/// Reads the chart at `path` (a file or a folder of S-57 cells) into local metres. Unreadable
/// datasets, unknown layers or filters, a non-S-57 dataset without `layers`, or more than
/// 2 000 000 positions after clipping throw InputError naming `path` and the reason. The map's
/// `chart` summary has the counts before and after clipping and simplification.
world::Map read_chart(const std::string& path, const world::LocalProjection& projection,
                      const ChartOptions& options);

/// True if the path names a GeoJSON file (.geojson or .json): the project's own map format, with
/// a `kind` property per feature (io/geojson.hpp), read without GDAL.
bool is_geojson_map(const std::string& path);

}  // namespace dqsd::io
