#include "dqsd/io/route_reader.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io {

std::vector<motion::ShipState> read_route_geojson(const std::string& path,
                                                  const world::LocalProjection& projection) {
  using nlohmann::json;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "", "cannot open the route file");
  std::stringstream text;
  text << in.rdbuf();
  json doc;
  try {
    doc = json::parse(text.str());
  } catch (const json::exception& e) {
    throw InputError(path, 0, "", "", std::string("not JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("type", "") != "FeatureCollection" ||
      !doc.contains("features") || !doc["features"].is_array()) {
    throw InputError(path, 0, "type", "",
                     "expected a GeoJSON FeatureCollection (a route.geojson of dqsd plan)");
  }
  const json* route = nullptr;
  std::string where;
  for (std::size_t i = 0; i < doc["features"].size(); ++i) {
    const json& f = doc["features"][i];
    if (f.is_object() && f.contains("properties") && f["properties"].is_object() &&
        f["properties"].value("kind", "") == "route") {
      route = &f;
      where = "features[" + std::to_string(i) + "]";
      break;
    }
  }
  if (!route)
    throw InputError(path, 0, "features", "", "no feature with properties.kind = \"route\"");
  const json& g = (*route).value("geometry", json());
  if (!g.is_object() || g.value("type", "") != "LineString" || !g.contains("coordinates") ||
      !g["coordinates"].is_array()) {
    throw InputError(path, 0, where + ".geometry", "", "expected a LineString");
  }
  const json& coords = g["coordinates"];
  const json& props = (*route)["properties"];
  const auto column = [&](const char* key) -> const json& {
    if (!props.contains(key) || !props[key].is_array() || props[key].size() != coords.size()) {
      throw InputError(
          path, 0, where + ".properties." + key, "",
          "expected an array of numbers, one per position (" + std::to_string(coords.size()) + ")");
    }
    return props[key];
  };
  const json &ts = column("t_s"), &hdg = column("heading_deg"), &kn = column("speed_kn");
  std::vector<motion::ShipState> out;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    const json& p = coords[i];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number()) {
      throw InputError(path, 0, where + ".geometry.coordinates" + at, p.dump(),
                       "a position must be [lon, lat] numbers");
    }
    const double lon = p[0].get<double>(), lat = p[1].get<double>();
    if (!std::isfinite(lon) || std::abs(lon) > 180.0 || !std::isfinite(lat) ||
        std::abs(lat) > 90.0) {
      throw InputError(path, 0, where + ".geometry.coordinates" + at, p.dump(),
                       "longitude or latitude out of range");
    }
    for (const auto& [key, col] : {std::pair<const char*, const json*>{"t_s", &ts},
                                   {"heading_deg", &hdg},
                                   {"speed_kn", &kn}}) {
      if (!(*col)[i].is_number() || !std::isfinite((*col)[i].get<double>())) {
        throw InputError(path, 0, where + ".properties." + key + at, (*col)[i].dump(),
                         "expected a finite number");
      }
    }
    motion::ShipState s;
    s.t_s = ts[i].get<double>();
    if (!out.empty() && s.t_s <= out.back().t_s) {
      throw InputError(path, 0, where + ".properties.t_s" + at, ts[i].dump(),
                       "times must increase");
    }
    const Eigen::Vector2d q = projection.to_local({lat, lon});
    s.x_W_m = q.x();
    s.y_W_m = q.y();
    s.psi_rad = units::deg(hdg[i].get<double>());
    s.u_mps = kn[i].get<double>() * units::kKnot_mps;
    if (s.u_mps < 0.0)
      throw InputError(path, 0, where + ".properties.speed_kn" + at, kn[i].dump(), "must be >= 0");
    out.push_back(s);
  }
  if (out.size() < 2)
    throw InputError(path, 0, where + ".geometry.coordinates", "",
                     "a route needs at least 2 positions");
  return out;
}

}  // namespace dqsd::io
