// Charts through GDAL/OGR (io/chart.hpp). Each feature's geometry is taken to WGS 84 longitude and
// latitude (GDAL's coordinate transformation when the layer has another CRS), then to local metres
// (world::LocalProjection, OGR X = north, Y = east); point hazards become disks; then clipped to
// the scenario's extent, simplified with the topology preserved (GEOS through OGR), repaired by
// MakeValid where simplification or the source left a ring invalid, and turned into MapPolygons.
#include "dqsd/io/chart.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>

#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/polygon_ops.hpp"

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;
using GeometryPtr = std::unique_ptr<OGRGeometry, decltype(&OGRGeometryFactory::destroyGeometry)>;

constexpr std::size_t kMaxPositions = 2000000;  // as for GeoJSON maps (io/geojson.cpp)
constexpr int kBufferQuadrantSegments = 8;      // a point hazard's disk: a 32-gon

void register_drivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

/// GDAL's messages are collected, not printed (library code does not print), for the errors here.
struct QuietGdal {
  QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

std::string gdal_message() {
  const std::string m = CPLGetLastErrorMsg();
  return m.empty() ? "" : " (GDAL: " + m + ")";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The S-57 kind of a feature of object class `layer`, none if it is not an area here.
std::optional<world::AreaKind> s57_kind(const std::string& layer, const OGRFeature& f,
                                        double safety_depth_m) {
  // A depth attribute shallower than the safety depth, or absent (unknown), makes a hazard.
  const auto shallower = [&](const char* field) {
    const int i = f.GetFieldIndex(field);
    return i < 0 || !f.IsFieldSetAndNotNull(i) || f.GetFieldAsDouble(i) < safety_depth_m;
  };
  if (layer == "LNDARE") return world::AreaKind::land;
  if (layer == "DEPARE" || layer == "DRGARE") {
    return shallower("DRVAL1") ? std::optional(world::AreaKind::shoal) : std::nullopt;
  }
  if (layer == "OBSTRN" || layer == "WRECKS" || layer == "UWTROC") {
    return shallower("VALSOU") ? std::optional(world::AreaKind::shoal) : std::nullopt;
  }
  if (layer == "RESARE" || layer == "MIPARE") return world::AreaKind::restricted;
  return std::nullopt;
}

/// The routeing object of S-57 object class `layer` (IHO S-57 Appendix A, ships' routeing
/// measures), none if it is not one.
std::optional<world::RouteingKind> s57_routeing(const std::string& layer) {
  using K = world::RouteingKind;
  if (layer == "TSSLPT") return K::tss_lane;
  if (layer == "TSSBND") return K::tss_boundary;
  if (layer == "TSEZNE") return K::separation_zone;
  if (layer == "TSSCRS") return K::tss_crossing;
  if (layer == "TSSRON") return K::tss_roundabout;
  if (layer == "PRCARE") return K::precautionary_area;
  if (layer == "ISTZNE") return K::inshore_zone;
  if (layer == "FAIRWY") return K::fairway;
  if (layer == "DWRTPT") return K::deep_water_route;
  if (layer == "RECTRC") return K::recommended_track;
  if (layer == "TWRTPT") return K::two_way_route;
  return std::nullopt;
}

/// Turns a layer's geometries into WGS 84 longitude/latitude, or does nothing if they already are.
class ToLonLat {
 public:
  explicit ToLonLat(const OGRSpatialReference* source) {
    wgs84_.SetWellKnownGeogCS("WGS84");
    wgs84_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (source && !source->IsSame(&wgs84_))
      transform_.reset(OGRCreateCoordinateTransformation(source, &wgs84_));
  }
  bool needed() const { return transform_ != nullptr; }
  OGRCoordinateTransformation* get() const { return transform_.get(); }

 private:
  OGRSpatialReference wgs84_;
  std::unique_ptr<OGRCoordinateTransformation> transform_;
};

struct Reader {
  const std::string& path;
  const world::LocalProjection& projection;
  const ChartOptions& options;
  world::ChartSummary summary;
  world::Map map;
  std::size_t features_in_extent = 0;  ///< of any class, with a geometry

  [[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& value,
                         const std::string& what) const {
    throw InputError(file, 0, key, value, what);
  }

  Eigen::Vector2d local(double lon, double lat, const std::string& file,
                        const std::string& id) const {
    if (!std::isfinite(lon) || !std::isfinite(lat) || std::abs(lon) > 180.0 ||
        std::abs(lat) > 90.0) {
      fail(file, "map", id,
           "a position outside |lon| <= 180, |lat| <= 90 (is the layer's CRS set?)");
    }
    return projection.to_local({lat, lon});
  }

  /// The geometry's areas in local metres, appended to `out`; false if it has none (lines).
  bool add_local(const OGRGeometry& g, bool buffer_points, OGRMultiPolygon& out,
                 const std::string& file, const std::string& id) {
    switch (wkbFlatten(g.getGeometryType())) {
      case wkbPolygon: {
        const OGRPolygon& poly = *g.toPolygon();
        OGRPolygon local_poly;
        for (int r = -1; r < poly.getNumInteriorRings(); ++r) {
          const OGRLinearRing* ring = r < 0 ? poly.getExteriorRing() : poly.getInteriorRing(r);
          if (!ring) continue;
          OGRLinearRing lr;
          for (int i = 0; i < ring->getNumPoints(); ++i) {
            const Eigen::Vector2d p = local(ring->getX(i), ring->getY(i), file, id);
            lr.addPoint(p.x(), p.y());
          }
          summary.positions_before += static_cast<std::size_t>(ring->getNumPoints());
          local_poly.addRing(&lr);
        }
        ++summary.polygons_before;
        out.addGeometry(&local_poly);
        return true;
      }
      case wkbPoint: {
        if (!buffer_points || options.point_buffer_m <= 0.0) return false;
        const OGRPoint& pt = *g.toPoint();
        const Eigen::Vector2d p = local(pt.getX(), pt.getY(), file, id);
        const OGRPoint lp(p.x(), p.y());
        GeometryPtr disk(lp.Buffer(options.point_buffer_m, kBufferQuadrantSegments),
                         OGRGeometryFactory::destroyGeometry);
        if (!disk || wkbFlatten(disk->getGeometryType()) != wkbPolygon) return false;
        ++summary.polygons_before;
        ++summary.positions_before;
        out.addGeometry(disk.get());
        return true;
      }
      case wkbMultiPolygon:
      case wkbMultiPoint:
      case wkbGeometryCollection: {
        bool any = false;
        const OGRGeometryCollection& c = *g.toGeometryCollection();
        for (int i = 0; i < c.getNumGeometries(); ++i)
          any = add_local(*c.getGeometryRef(i), buffer_points, out, file, id) || any;
        return any;
      }
      default:
        return false;  // lines (coastlines, contours) are not areas
    }
  }

  /// A feature's lon/lat envelope grown by the point buffer (a disk around a point just outside
  /// the extent may reach into it).
  OGREnvelope envelope_with_buffer(OGREnvelope e) const {
    const double mid_lat = 0.5 * (e.MinY + e.MaxY) * units::kDegree_rad;
    const double dlat = options.point_buffer_m / 100000.0;  // 1° of latitude is more than 110 km
    const double dlon = dlat / std::max(std::cos(mid_lat), 0.01);
    e.MinX -= dlon, e.MaxX += dlon, e.MinY -= dlat, e.MaxY += dlat;
    return e;
  }

  /// Counts a geometry's areas as read (polygons_before, positions_before); false if it has none.
  bool count_areas(const OGRGeometry& g) {
    switch (wkbFlatten(g.getGeometryType())) {
      case wkbPolygon: {
        const OGRPolygon& poly = *g.toPolygon();
        for (int r = -1; r < poly.getNumInteriorRings(); ++r) {
          const OGRLinearRing* ring = r < 0 ? poly.getExteriorRing() : poly.getInteriorRing(r);
          if (ring) summary.positions_before += static_cast<std::size_t>(ring->getNumPoints());
        }
        ++summary.polygons_before;
        return true;
      }
      case wkbPoint:
        if (options.point_buffer_m <= 0.0) return false;
        ++summary.polygons_before;
        ++summary.positions_before;
        return true;
      case wkbMultiPolygon:
      case wkbMultiPoint:
      case wkbGeometryCollection: {
        bool any = false;
        const OGRGeometryCollection& c = *g.toGeometryCollection();
        for (int i = 0; i < c.getNumGeometries(); ++i)
          any = count_areas(*c.getGeometryRef(i)) || any;
        return any;
      }
      default:
        return false;
    }
  }

  /// Clips, simplifies and repairs one feature's areas and adds them to the map.
  void add_areas(OGRMultiPolygon& areas, world::AreaKind kind, const std::string& id) {
    GeometryPtr g(areas.clone(), OGRGeometryFactory::destroyGeometry);
    if (!g->IsValid()) g.reset(g->MakeValid());
    if (g && options.clip_W) {
      const auto& [lo, hi] = *options.clip_W;
      OGRLinearRing ring;
      ring.addPoint(lo.x(), lo.y());
      ring.addPoint(hi.x(), lo.y());
      ring.addPoint(hi.x(), hi.y());
      ring.addPoint(lo.x(), hi.y());
      ring.closeRings();
      OGRPolygon box;
      box.addRing(&ring);
      g.reset(g->Intersection(&box));
    }
    if (g && options.simplify_m > 0.0 && !g->IsEmpty())
      g.reset(g->SimplifyPreserveTopology(options.simplify_m));
    if (g && !g->IsEmpty() && !g->IsValid()) g.reset(g->MakeValid());
    if (!g || g->IsEmpty()) return;
    int part = 0;
    collect(*g, kind, id, &part);
  }

  /// The polygons of a processed geometry; a feature's second and later parts are "id#k".
  void collect(const OGRGeometry& g, world::AreaKind kind, const std::string& id, int* part) {
    const auto type = wkbFlatten(g.getGeometryType());
    if (type == wkbMultiPolygon || type == wkbGeometryCollection) {
      const OGRGeometryCollection& c = *g.toGeometryCollection();
      for (int i = 0; i < c.getNumGeometries(); ++i) collect(*c.getGeometryRef(i), kind, id, part);
      return;
    }
    if (type != wkbPolygon) return;  // points or lines left by the clipping
    const OGRPolygon& poly = *g.toPolygon();
    world::MapPolygon mp;
    mp.kind = kind;
    mp.id = *part == 0 ? id : id + "#" + std::to_string(*part);
    ++*part;
    for (int r = -1; r < poly.getNumInteriorRings(); ++r) {
      const OGRLinearRing* ring = r < 0 ? poly.getExteriorRing() : poly.getInteriorRing(r);
      domain::Polygon pts;
      for (int i = 0; i < ring->getNumPoints(); ++i) {
        const Eigen::Vector2d p(ring->getX(i), ring->getY(i));
        if (pts.empty() || p != pts.back()) pts.push_back(p);
      }
      if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
      if (pts.size() < 3) continue;
      const double area = domain::signed_area(pts);
      if ((r < 0) != (area > 0.0)) std::reverse(pts.begin(), pts.end());  // outer CCW, holes CW
      (r < 0 ? mp.outer : mp.holes.emplace_back()) = std::move(pts);
    }
    if (mp.outer.size() < 3) return;
    if (!world::invalid_reason(mp).empty()) {
      ++summary.polygons_dropped;
      return;
    }
    summary.positions_after += mp.outer.size();
    for (const auto& h : mp.holes) summary.positions_after += h.size();
    ++summary.polygons_after;
    map.polygons.push_back(std::move(mp));
  }

  /// A routeing feature (world/routeing.hpp): its attributes, and its areas or lines in local
  /// metres, unclipped (they are not obstacles and are few). ORIENT (S-57 attribute, degrees
  /// true) outside [0, 360) is bad input; a lane (TSSLPT) without it is kept as one that may only
  /// be crossed, with a warning. TRAFIC (S-57: 1 inbound, 2 outbound, 3 one-way, 4 two-way).
  void add_routeing(const OGRFeature& f, const OGRGeometry& lonlat, world::RouteingKind kind,
                    const std::string& file, const std::string& layer, const std::string& id,
                    const std::string& orient_field) {
    world::RouteingArea proto;
    proto.kind = kind;
    const int oi = f.GetFieldIndex(orient_field.c_str());
    if (oi >= 0 && f.IsFieldSetAndNotNull(oi)) {
      const double deg = f.GetFieldAsDouble(oi);
      if (!std::isfinite(deg) || deg < 0.0 || deg >= 360.0) {
        fail(file, layer + "." + orient_field, f.GetFieldAsString(oi),
             "feature " + id + ": an orientation must be a bearing in [0, 360) degrees");
      }
      proto.orientation_rad = deg * units::kDegree_rad;
    } else if (kind == world::RouteingKind::tss_lane) {
      map.warnings.push_back(file + ": " + layer + " feature " + id + " has no " + orient_field +
                             ": treated as a lane that may only be crossed");
    }
    const int ti = f.GetFieldIndex("TRAFIC");
    const int trafic = ti >= 0 && f.IsFieldSetAndNotNull(ti) ? f.GetFieldAsInteger(ti) : 0;
    proto.two_way =
        trafic == 4 || kind == world::RouteingKind::two_way_route ||
        (kind == world::RouteingKind::fairway && trafic != 1 && trafic != 2 && trafic != 3);
    int part = 0;
    add_routeing_parts(lonlat, proto, file, id, &part);
    ++summary.routeing_features;
  }

  void add_routeing_parts(const OGRGeometry& g, const world::RouteingArea& proto,
                          const std::string& file, const std::string& id, int* part) {
    const auto next = [&] {
      world::RouteingArea a = proto;
      a.id = *part == 0 ? id : id + "#" + std::to_string(*part);
      ++*part;
      return a;
    };
    switch (wkbFlatten(g.getGeometryType())) {
      case wkbPolygon: {
        const OGRPolygon& poly = *g.toPolygon();
        world::RouteingArea a = next();
        for (int r = -1; r < poly.getNumInteriorRings(); ++r) {
          const OGRLinearRing* ring = r < 0 ? poly.getExteriorRing() : poly.getInteriorRing(r);
          if (!ring) continue;
          domain::Polygon pts;
          for (int i = 0; i < ring->getNumPoints(); ++i) {
            const Eigen::Vector2d p = local(ring->getX(i), ring->getY(i), file, id);
            if (pts.empty() || p != pts.back()) pts.push_back(p);
          }
          if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
          if (pts.size() < 3) continue;
          if ((r < 0) != (domain::signed_area(pts) > 0.0)) std::reverse(pts.begin(), pts.end());
          (r < 0 ? a.outer : a.holes.emplace_back()) = std::move(pts);
        }
        if (a.is_area()) map.routeing.push_back(std::move(a));
        return;
      }
      case wkbLineString: {
        const OGRLineString& ls = *g.toLineString();
        world::RouteingArea a = next();
        for (int i = 0; i < ls.getNumPoints(); ++i)
          a.line.push_back(local(ls.getX(i), ls.getY(i), file, id));
        if (a.line.size() >= 2) map.routeing.push_back(std::move(a));
        return;
      }
      case wkbMultiPolygon:
      case wkbMultiLineString:
      case wkbGeometryCollection: {
        const OGRGeometryCollection& c = *g.toGeometryCollection();
        for (int i = 0; i < c.getNumGeometries(); ++i)
          add_routeing_parts(*c.getGeometryRef(i), proto, file, id, part);
        return;
      }
      default:
        return;  // a point (a precautionary area's symbol): no extent to check a route against
    }
  }

  /// The extent as a longitude/latitude box (its corners' bounds), for "is anything there".
  std::optional<OGREnvelope> extent_lonlat() const {
    if (!options.clip_W) return std::nullopt;
    const auto& [lo, hi] = *options.clip_W;
    OGREnvelope e;
    for (const Eigen::Vector2d& c :
         {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
      const world::GeoPoint g = projection.to_geo(c);
      e.Merge(g.lon_deg, g.lat_deg);
    }
    return e;
  }

  void read_layer(OGRLayer& layer, const std::string& file, bool s57, const ChartLayer* rule) {
    const ToLonLat to_lonlat(layer.GetSpatialRef());
    const std::string name = layer.GetName();
    const std::optional<OGREnvelope> extent = extent_lonlat();
    layer.ResetReading();
    for (auto& feature : layer) {
      const OGRGeometry* g = feature->GetGeometryRef();
      if (!g) {
        ++summary.features_ignored;
        continue;
      }
      GeometryPtr lonlat(g->clone(), OGRGeometryFactory::destroyGeometry);
      if (to_lonlat.needed() && lonlat->transform(to_lonlat.get()) != OGRERR_NONE) {
        fail(file, "map", name,
             "cannot transform the layer's coordinates to WGS 84" + gdal_message());
      }
      OGREnvelope envelope;
      lonlat->getEnvelope(&envelope);
      if (!extent || envelope.Intersects(*extent)) ++features_in_extent;
      std::string id = name + ":" + std::to_string(feature->GetFID());
      if (s57) {
        const int lnam = feature->GetFieldIndex("LNAM");
        if (lnam >= 0 && feature->IsFieldSetAndNotNull(lnam))
          id = name + ":" + feature->GetFieldAsString(lnam);
      }
      const std::optional<world::RouteingKind> routeing = rule  ? rule->routeing
                                                          : s57 ? s57_routeing(name)
                                                                : std::nullopt;
      if (routeing) {
        if (extent && !envelope.Intersects(*extent)) {
          ++summary.features_outside;
        } else {
          add_routeing(*feature, *lonlat, *routeing, file, name, id,
                       rule ? rule->orientation_field : "ORIENT");
        }
        continue;
      }
      const std::optional<world::AreaKind> kind =
          rule ? std::optional(rule->kind) : s57_kind(name, *feature, options.safety_depth_m);
      if (!kind) {
        ++summary.features_ignored;
        continue;
      }
      if (extent && !envelope_with_buffer(envelope).Intersects(*extent)) {
        // Outside the extent: counted as read, not projected, buffered nor clipped.
        if (count_areas(*lonlat)) {
          ++summary.features_outside;
        } else {
          ++summary.features_ignored;
        }
        continue;
      }
      OGRMultiPolygon areas;
      // Point hazards and islets are disks; a point in a mapped layer too.
      if (!add_local(*lonlat, true, areas, file, id)) {
        ++summary.features_ignored;
        continue;
      }
      ++summary.features_used;
      add_areas(areas, *kind, id);
    }
  }

  void read_dataset(const std::string& file) {
    GDALDatasetUniquePtr ds(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds) fail(file, "map", "", "GDAL cannot open it as a vector dataset" + gdal_message());
    const std::string driver = ds->GetDriverName();
    const bool s57 = driver == "S57";
    if (summary.driver.empty()) summary.driver = driver;
    ++summary.datasets;
    if (s57 && !options.layers.empty()) {
      fail(file, "layers", "", "an S-57 cell is read by object class: remove the layers mapping");
    }
    if (s57) {
      for (OGRLayer* layer : ds->GetLayers()) read_layer(*layer, file, true, nullptr);
      return;
    }
    if (options.layers.empty()) {
      std::string names;
      for (OGRLayer* layer : ds->GetLayers())
        names += (names.empty() ? "" : ", ") + std::string(layer->GetName());
      fail(file, "layers", "",
           "a " + driver +
               " dataset needs a layers mapping (layer, kind, where); its layers: " + names);
    }
    for (std::size_t i = 0; i < options.layers.size(); ++i) {
      const ChartLayer& rule = options.layers[i];
      const std::string at = "layers[" + std::to_string(i) + "]";
      OGRLayer* layer = ds->GetLayerByName(rule.layer.c_str());
      if (!layer) fail(file, at + ".layer", rule.layer, "no such layer in the dataset");
      if (layer->SetAttributeFilter(rule.where.empty() ? nullptr : rule.where.c_str()) !=
          OGRERR_NONE) {
        fail(file, at + ".where", rule.where, "not a valid attribute filter" + gdal_message());
      }
      read_layer(*layer, file, false, &rule);
      layer->SetAttributeFilter(nullptr);
    }
  }
};

/// The files to read: the path itself, or every S-57 cell (*.000) below a folder, sorted.
std::vector<std::string> datasets_of(const std::string& path) {
  if (!fs::is_directory(path)) return {path};
  std::vector<std::string> cells;
  for (const auto& e : fs::recursive_directory_iterator(path)) {
    if (e.is_regular_file() && lower(e.path().extension().string()) == ".000")
      cells.push_back(e.path().string());
  }
  std::sort(cells.begin(), cells.end());
  if (cells.empty())
    throw InputError(path, 0, "map", "", "a folder with no S-57 cells (*.000) in it");
  return cells;
}

}  // namespace

bool is_geojson_map(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  return ext == ".geojson" || ext == ".json";
}

world::Map read_chart(const std::string& path, const world::LocalProjection& projection,
                      const ChartOptions& options) {
  if (!fs::exists(path)) throw InputError(path, 0, "map", "", "chart not found");
  register_drivers();
  const QuietGdal quiet;
  Reader r{path, projection, options, {}, {}, 0};
  r.summary.safety_depth_m = options.safety_depth_m;
  r.summary.simplify_m = options.simplify_m;
  for (const std::string& file : datasets_of(path)) r.read_dataset(file);
  if (r.features_in_extent == 0) {
    throw InputError(path, 0, "map", "",
                     options.clip_W
                         ? "no chart feature lies inside the scenario's extent (start, "
                           "goal and targets plus chart.margin_m): a chart of other waters?"
                         : "the chart has no features with a geometry");
  }
  if (r.summary.positions_after > kMaxPositions) {
    throw InputError(path, 0, "map", std::to_string(r.summary.positions_after),
                     "more than 2000000 positions after clipping and simplification");
  }
  r.map.chart = r.summary;
  return std::move(r.map);
}

}  // namespace dqsd::io
