#include "dqsd/io/geojson.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/polygon_ops.hpp"

namespace dqsd::io {
namespace {

using nlohmann::json;

/// Limits that keep a huge or far-flung map a clear error rather than an out-of-memory or a
/// distorted chart: the azimuthal-equidistant projection (world/geo.hpp) is exact in range and
/// bearing from its origin only, and its scale across grows as ρ/sin ρ (0.4 % at 1000 km), so
/// every vertex must lie within kMaxRange_m of the origin.
constexpr double kMaxRange_m = 1000e3;
constexpr std::size_t kMaxVertices = 2000000;
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

struct Reader {
  const std::string& file;
  const world::LocalProjection& projection;
  std::size_t* vertices;

  [[noreturn]] void fail(const std::string& where, const std::string& value,
                         const std::string& problem) const {
    throw InputError(file, 0, where, value, problem);
  }

  domain::Polygon ring(const json& positions, const std::string& where) const {
    if (!positions.is_array()) fail(where, "", "a ring must be an array of [lon, lat] positions");
    domain::Polygon out;
    std::vector<world::GeoPoint> geo;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const json& p = positions[i];
      const std::string at = where + "[" + std::to_string(i) + "]";
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number()) {
        fail(at, p.dump(), "a position must be [lon, lat] numbers");
      }
      const double lon = p[0].get<double>(), lat = p[1].get<double>();
      if (!std::isfinite(lon) || std::abs(lon) > 180.0)
        fail(at, p.dump(), "longitude outside [-180, 180]");
      if (!std::isfinite(lat) || std::abs(lat) > 90.0)
        fail(at, p.dump(), "latitude outside [-90, 90]");
      if (!geo.empty() && geo.back().lat_deg == lat && geo.back().lon_deg == lon) {
        fail(at, p.dump(), "repeats the previous position");
      }
      if (!geo.empty() && std::abs(lon - geo.back().lon_deg) > 180.0) {
        fail(at, p.dump(),
             "the ring crosses the antimeridian (a longitude jump of more than 180°): split it at "
             "±180° into a MultiPolygon (RFC 7946 §3.1.9)");
      }
      if (++*vertices > kMaxVertices) {
        fail(at, p.dump(),
             "the map has more than " + std::to_string(kMaxVertices) + " positions (the limit)");
      }
      geo.push_back({lat, lon});
    }
    if (geo.size() < 4) fail(where, "", "a ring needs at least 4 positions (3 distinct, closed)");
    if (geo.front().lat_deg != geo.back().lat_deg || geo.front().lon_deg != geo.back().lon_deg) {
      fail(where, "", "the ring is not closed (its last position must equal its first)");
    }
    geo.pop_back();
    // Zero area in the file's own coordinates (exactly collinear positions stay exactly so there;
    // after projection they are off by the curvature of parallels).
    domain::Polygon lonlat;
    double perimeter = 0.0;
    for (const auto& g : geo) lonlat.emplace_back(g.lon_deg, g.lat_deg);
    for (std::size_t i = 0; i < lonlat.size(); ++i)
      perimeter += (lonlat[(i + 1) % lonlat.size()] - lonlat[i]).norm();
    if (std::abs(domain::signed_area(lonlat)) <= 1e-10 * perimeter * perimeter) {
      fail(where, "", "the ring has zero area");
    }
    for (const auto& g : geo) {
      out.push_back(projection.to_local(g));
      if (out.back().norm() > kMaxRange_m) {
        fail(where, "[" + std::to_string(g.lon_deg) + ", " + std::to_string(g.lat_deg) + "]",
             "a position " + std::to_string(static_cast<long>(out.back().norm() / 1000.0)) +
                 " km from the scenario's origin: a map must lie within " +
                 std::to_string(static_cast<long>(kMaxRange_m / 1000.0)) + " km of it");
      }
    }
    return out;
  }

  world::MapPolygon polygon(const json& rings, const std::string& id, world::AreaKind kind,
                            const std::string& where) const {
    if (!rings.is_array() || rings.empty()) fail(where, "", "a Polygon needs at least one ring");
    world::MapPolygon area;
    area.id = id;
    area.kind = kind;
    area.outer = ring(rings[0], where + ".coordinates[0]");
    if (domain::signed_area(area.outer) < 0.0) std::reverse(area.outer.begin(), area.outer.end());
    for (std::size_t h = 1; h < rings.size(); ++h) {
      domain::Polygon hole = ring(rings[h], where + ".coordinates[" + std::to_string(h) + "]");
      if (domain::signed_area(hole) > 0.0) std::reverse(hole.begin(), hole.end());
      area.holes.push_back(std::move(hole));
    }
    const std::string reason = world::invalid_reason(area);
    if (!reason.empty()) fail(where, id, "invalid polygon: " + reason);
    return area;
  }
};

/// The feature's kind: an obstacle (land, shoal, restricted) or a routeing object.
struct FeatureKind {
  std::optional<world::AreaKind> area;
  std::optional<world::RouteingKind> routeing;
};

FeatureKind kind_of(const json& props, const Reader& r, const std::string& where) {
  constexpr const char* kKinds =
      "land, shoal or restricted, or a routeing kind (tss_lane, separation_zone, tss_crossing, "
      "tss_roundabout, precautionary_area, inshore_zone, fairway, deep_water_route, "
      "two_way_route, recommended_track, tss_boundary)";
  if (!props.is_object() || !props.contains("kind") || !props["kind"].is_string()) {
    r.fail(where + ".properties.kind", "", std::string("required: ") + kKinds);
  }
  const std::string k = props["kind"].get<std::string>();
  if (k == "land") return {world::AreaKind::land, std::nullopt};
  if (k == "shoal") return {world::AreaKind::shoal, std::nullopt};
  if (k == "restricted") return {world::AreaKind::restricted, std::nullopt};
  if (const auto rk = world::routeing_kind_from(k)) return {std::nullopt, rk};
  r.fail(where + ".properties.kind", k, std::string("expected ") + kKinds);
}

/// A line's positions in local metres (tracks and boundaries).
std::vector<Eigen::Vector2d> line_of(const json& positions, const Reader& r,
                                     const std::string& where) {
  if (!positions.is_array() || positions.size() < 2)
    r.fail(where, "", "a LineString needs at least 2 positions");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const json& p = positions[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      r.fail(at, p.dump(), "a position must be [lon, lat] numbers");
    const double lon = p[0].get<double>(), lat = p[1].get<double>();
    if (!std::isfinite(lon) || std::abs(lon) > 180.0 || !std::isfinite(lat) || std::abs(lat) > 90.0)
      r.fail(at, p.dump(), "a position outside |lon| <= 180, |lat| <= 90");
    out.push_back(r.projection.to_local({lat, lon}));
  }
  return out;
}

/// The routeing attributes of a feature: orientation_deg (a true bearing in [0, 360), the
/// general direction of traffic as S-57 ORIENT) and two_way.
void routeing_attributes(const json& props, world::RouteingKind kind, const std::string& id,
                         const Reader& r, const std::string& where, world::RouteingArea& a) {
  if (props.contains("orientation_deg")) {
    const json& v = props["orientation_deg"];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0 ||
        v.get<double>() >= 360.0) {
      r.fail(where + ".properties.orientation_deg", v.dump(),
             "feature '" + id + "': an orientation must be a bearing in [0, 360) degrees");
    }
    a.orientation_rad = v.get<double>() * units::kDegree_rad;
  }
  if (props.contains("two_way")) {
    if (!props["two_way"].is_boolean())
      r.fail(where + ".properties.two_way", props["two_way"].dump(), "expected true or false");
    a.two_way = props["two_way"].get<bool>();
  }
  // Rule 9 fairways carry traffic both ways unless the chart gives a one-way direction.
  if (kind == world::RouteingKind::fairway && !a.orientation_rad) a.two_way = true;
  if (kind == world::RouteingKind::two_way_route) a.two_way = true;
}

void read_feature(const json& f, std::size_t index, const Reader& r, world::Map& map) {
  const std::string where = "features[" + std::to_string(index) + "]";
  if (!f.is_object() || f.value("type", "") != "Feature")
    r.fail(where + ".type", "", "expected a Feature");
  const json props = f.contains("properties") ? f["properties"] : json::object();
  std::string id = "feature-" + std::to_string(index);
  if (f.contains("id") && (f["id"].is_string() || f["id"].is_number())) {
    id = f["id"].is_string() ? f["id"].get<std::string>() : f["id"].dump();
  } else if (props.is_object() && props.contains("name") && props["name"].is_string()) {
    id = props["name"].get<std::string>();
  }
  const FeatureKind kind = kind_of(props, r, where);
  if (!f.contains("geometry") || !f["geometry"].is_object())
    r.fail(where + ".geometry", "", "required");
  const json& g = f["geometry"];
  const std::string type = g.value("type", "");
  if (!g.contains("coordinates")) r.fail(where + ".geometry.coordinates", "", "required");
  // Obstacles are polygons; routeing objects are polygons or, for tracks and boundaries, lines.
  const auto add = [&](const world::MapPolygon& p) {
    if (kind.area) {
      map.polygons.push_back(p);
      return;
    }
    world::RouteingArea a;
    a.id = p.id;
    a.kind = *kind.routeing;
    a.outer = p.outer;
    a.holes = p.holes;
    routeing_attributes(props, a.kind, id, r, where, a);
    map.routeing.push_back(std::move(a));
  };
  const world::AreaKind as_area = kind.area.value_or(world::AreaKind::restricted);
  const bool line_ok = kind.routeing && (*kind.routeing == world::RouteingKind::recommended_track ||
                                         *kind.routeing == world::RouteingKind::tss_boundary);
  if (type == "Polygon") {
    add(r.polygon(g["coordinates"], id, as_area, where + ".geometry"));
  } else if (type == "MultiPolygon") {
    const json& parts = g["coordinates"];
    if (!parts.is_array())
      r.fail(where + ".geometry.coordinates", "", "expected an array of polygons");
    for (std::size_t p = 0; p < parts.size(); ++p) {
      add(r.polygon(parts[p], id + "#" + std::to_string(p), as_area,
                    where + ".geometry.coordinates[" + std::to_string(p) + "]"));
    }
  } else if (type == "LineString" && line_ok) {
    world::RouteingArea a;
    a.id = id;
    a.kind = *kind.routeing;
    a.line = line_of(g["coordinates"], r, where + ".geometry.coordinates");
    routeing_attributes(props, a.kind, id, r, where, a);
    map.routeing.push_back(std::move(a));
  } else {
    r.fail(where + ".geometry.type", type,
           line_ok ? "expected Polygon, MultiPolygon or LineString"
                   : "expected Polygon or MultiPolygon");
  }
}

}  // namespace

namespace {

world::Map parse_checked(const std::string& text, const std::string& file,
                         const world::LocalProjection& projection) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers out of range (406)
    throw InputError(file, 0, "", "", std::string("not valid JSON: ") + e.what());
  }
  std::size_t vertices = 0;
  const Reader r{file, projection, &vertices};
  world::Map map;
  const std::string type = root.is_object() ? root.value("type", "") : "";
  if (type == "FeatureCollection") {
    if (!root.contains("features") || !root["features"].is_array())
      r.fail("features", "", "required array");
    for (std::size_t i = 0; i < root["features"].size(); ++i)
      read_feature(root["features"][i], i, r, map);
  } else if (type == "Feature") {
    read_feature(root, 0, r, map);
  } else {
    r.fail("type", type, "not GeoJSON: expected a FeatureCollection or a Feature");
  }
  return map;
}

}  // namespace

world::Map parse_geojson_map(const std::string& text, const std::string& file,
                             const world::LocalProjection& projection) {
  try {
    return parse_checked(text, file, projection);
  } catch (const json::exception& e) {
    // A member of an unexpected JSON type somewhere the reader did not test for it first.
    throw InputError(file, 0, "", "", std::string("unexpected GeoJSON content: ") + e.what());
  }
}

world::Map read_geojson_map(const std::string& path, const world::LocalProjection& projection) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "", "map file not found or not readable");
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxFileBytes) {
    throw InputError(
        path, 0, "", std::to_string(bytes) + " bytes",
        "the map file is larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB (the limit)");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_geojson_map(ss.str(), path, projection);
}

}  // namespace dqsd::io
