#include "dqsd/io/route_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/route_rtz.hpp"
#include "dqsd/io/route_s421.hpp"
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

namespace {

bool ends_with(const std::string& path, const std::string& tail) {
  if (path.size() <= tail.size()) return false;
  for (std::size_t i = 0; i < tail.size(); ++i) {
    const char c = path[path.size() - tail.size() + i];
    if (std::tolower(static_cast<unsigned char>(c)) != tail[i]) return false;
  }
  return true;
}

bool is_s421(const std::string& path) {
  return ends_with(path, ".gml") || ends_with(path, ".s421");
}

}  // namespace

bool is_exchange_route(const std::string& path) {
  return ends_with(path, ".rtz") || is_s421(path);
}

std::vector<RouteWaypoint> read_exchange_route(const std::string& path) {
  return is_s421(path) ? read_route_s421(path) : read_route_rtz(path);
}

std::vector<motion::ShipState> read_route(const std::string& path,
                                          const world::LocalProjection& projection,
                                          double speed_mps, double spacing_m) {
  if (!is_exchange_route(path)) return read_route_geojson(path, projection);
  const std::vector<RouteWaypoint> wps = read_exchange_route(path);
  bool all_etas = true;
  for (const RouteWaypoint& w : wps) all_etas = all_etas && w.eta_unix_s.has_value();
  std::vector<motion::ShipState> out;
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
    const Eigen::Vector2d a = projection.to_local(wps[i].position);
    const Eigen::Vector2d b = projection.to_local(wps[i + 1].position);
    const double length = (b - a).norm();
    double leg_s = length / speed_mps;
    if (all_etas) {
      leg_s = *wps[i + 1].eta_unix_s - *wps[i].eta_unix_s;
    } else if (wps[i].speed_kn && *wps[i].speed_kn > 0.0) {
      leg_s = length / (*wps[i].speed_kn * units::kKnot_mps);
    }
    if (!(leg_s > 0.0) && length > 0.0) {
      throw InputError(path, 0, "schedule", wps[i + 1].name,
                       "the ETAs do not increase along the route");
    }
    const double course = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing_m)));
    for (int k = (i == 0 ? 0 : 1); k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      motion::ShipState s;
      s.t_s = t + f * leg_s;
      s.x_W_m = a.x() + f * (b.x() - a.x());
      s.y_W_m = a.y() + f * (b.y() - a.y());
      s.psi_rad = course;
      s.u_mps = leg_s > 0.0 ? length / leg_s : speed_mps;
      out.push_back(s);
    }
    t += std::max(0.0, leg_s);
  }
  return out;
}

}  // namespace dqsd::io
