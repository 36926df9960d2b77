// RTZ 1.2 (IEC 61174 route exchange; schema revision 1.2 of CIRM, which adds safetyContour,
// safetyDepth and other leg attributes to 1.1) through libxml2: xmlTextWriter writes, the tree
// parser reads. Element order follows the schema: route = routeInfo, waypoints, schedules;
// waypoints = waypoint{2,}; waypoint = position, leg; schedules = schedule; schedule = calculated
// = scheduleElement*. Units as the schema's annotations: XTD and radius in nm, safety contour and
// depth in metres, speeds in knots.
#include "dqsd/io/route_rtz.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"
#include "xml_document.hpp"

namespace dqsd::io {
namespace {

const char* kNamespace = "http://www.cirm.org/RTZ/1/2";

using xml::depth_up;
using xml::number;

}  // namespace

std::string route_rtz(const RoutePlan& p) {
  if (p.waypoints.size() < 2) throw std::invalid_argument("route_rtz: fewer than two waypoints");
  xml::Writer x;
  x.start("route");
  x.attr("xmlns", kNamespace);
  x.attr("version", "1.2");
  x.start("routeInfo");
  x.attr("routeName", p.info.route_name);
  if (!p.info.vessel_name.empty()) x.attr("vesselName", p.info.vessel_name);
  if (p.info.vessel_mmsi) x.attr("vesselMMSI", std::to_string(*p.info.vessel_mmsi));
  x.end();
  x.start("waypoints");
  for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
    const RouteWaypoint& r = p.waypoints[i];
    x.start("waypoint");
    x.attr("id", std::to_string(i + 1));
    x.attr("name", r.name);
    // The schema's radius is 0-5 nm; a wider turn is written as 5.
    if (r.radius_nm) x.attr("radius", number(std::min(5.0, *r.radius_nm), 3));
    x.start("position");
    x.attr("lat", number(r.position.lat_deg, 8));
    x.attr("lon", number(r.position.lon_deg, 8));
    x.end();
    if (r.leg) {
      const RouteLeg& l = *r.leg;
      // The schema's XtdType is [0, 10) nm: at least 0.01 nm, at most 9.99 (also when unbounded).
      const auto xtd = [](const std::optional<double>& m) {
        return number(m ? std::clamp(*m / units::kNauticalMile_m, 0.01, 9.99) : 9.99, 3);
      };
      x.start("leg");
      x.attr("starboardXTD", xtd(l.starboard_xtd_m));
      x.attr("portsideXTD", xtd(l.port_xtd_m));
      if (l.safety_contour_m) x.attr("safetyContour", depth_up(*l.safety_contour_m));
      if (l.safety_depth_m) x.attr("safetyDepth", depth_up(*l.safety_depth_m));
      if (!l.geometry.empty()) x.attr("geometryType", l.geometry);
      if (l.speed_min_kn && l.speed_max_kn) {
        x.attr("speedMin", number(*l.speed_min_kn, 1));
        x.attr("speedMax", number(*l.speed_max_kn, 1));
      }
      x.end();
    }
    x.end();
  }
  x.end();  // waypoints
  x.start("schedules");
  x.start("schedule");
  x.attr("id", "1");
  x.attr("name", "dqsd plan");
  x.start("calculated");
  for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
    const RouteWaypoint& r = p.waypoints[i];
    x.start("scheduleElement");
    x.attr("waypointId", std::to_string(i + 1));
    if (r.eta_unix_s) x.attr(i == 0 ? "etd" : "eta", iso8601_utc(*r.eta_unix_s));
    if (r.speed_kn) x.attr("speed", number(*r.speed_kn, 1));
    x.end();
  }
  x.end();  // calculated
  x.end();  // schedule
  x.end();  // schedules
  x.end();  // route
  return x.finish();
}

std::string route_rtz(const world::World& w, const plan::Trajectory& t, const RtzOptions& o) {
  return route_rtz(route_plan(w, t, o));
}

std::vector<RouteWaypoint> read_route_rtz(const std::string& path) {
  using xml::attribute;
  using xml::children;
  using xml::line_of;
  using xml::name_of;
  const xml::Document doc = xml::parse_file(path);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root || name_of(root) != "route")
    throw InputError(path, root ? line_of(root) : 0, "route", "",
                     "the root element is not <route>");
  const auto number_of = [&](const xmlNode* n, const char* field, const std::string& v) {
    return xml::number(path, n, name_of(n) + "." + field, v);
  };
  const std::vector<const xmlNode*> lists = children(root, "waypoints");
  if (lists.size() != 1)
    throw InputError(path, line_of(root), "route.waypoints", "",
                     "expected exactly one <waypoints>");
  std::vector<RouteWaypoint> out;
  std::map<long, std::size_t> by_id;
  for (const xmlNode* wp : children(lists[0], "waypoint")) {
    RouteWaypoint r;
    const std::optional<std::string> id = attribute(wp, "id");
    if (!id)
      throw InputError(path, line_of(wp), "waypoint.id", "", "missing (required by the schema)");
    const double idv = number_of(wp, "id", *id);
    if (idv < 0 || idv != std::floor(idv))
      throw InputError(path, line_of(wp), "waypoint.id", *id, "not a non-negative integer");
    if (!by_id.emplace(static_cast<long>(idv), out.size()).second)
      throw InputError(path, line_of(wp), "waypoint.id", *id, "used twice");
    r.name = attribute(wp, "name").value_or("");
    if (const auto radius = attribute(wp, "radius")) r.radius_nm = number_of(wp, "radius", *radius);
    const std::vector<const xmlNode*> pos = children(wp, "position");
    if (pos.size() != 1)
      throw InputError(path, line_of(wp), "waypoint.position", *id,
                       "expected exactly one <position>");
    const std::optional<std::string> lat = attribute(pos[0], "lat"), lon = attribute(pos[0], "lon");
    if (!lat || !lon) throw InputError(path, line_of(pos[0]), "position", *id, "needs lat and lon");
    r.position.lat_deg = number_of(pos[0], "lat", *lat);
    r.position.lon_deg = number_of(pos[0], "lon", *lon);
    if (std::abs(r.position.lat_deg) > 90.0)
      throw InputError(path, line_of(pos[0]), "position.lat", *lat, "outside [-90, 90]");
    if (std::abs(r.position.lon_deg) > 180.0)
      throw InputError(path, line_of(pos[0]), "position.lon", *lon, "outside [-180, 180]");
    if (const xmlNode* leg = xml::child(wp, "leg")) {
      RouteLeg l;
      const auto non_negative = [&](const char* key, double scale) -> std::optional<double> {
        const std::optional<std::string> v = attribute(leg, key);
        if (!v) return std::nullopt;
        const double d = number_of(leg, key, *v);
        if (d < 0.0) throw InputError(path, line_of(leg), std::string("leg.") + key, *v, "< 0");
        return d * scale;
      };
      l.starboard_xtd_m = non_negative("starboardXTD", units::kNauticalMile_m);
      l.port_xtd_m = non_negative("portsideXTD", units::kNauticalMile_m);
      l.safety_contour_m = non_negative("safetyContour", 1.0);
      l.safety_depth_m = non_negative("safetyDepth", 1.0);
      l.speed_min_kn = non_negative("speedMin", 1.0);
      l.speed_max_kn = non_negative("speedMax", 1.0);
      l.geometry = attribute(leg, "geometryType").value_or("");
      if (!l.geometry.empty() && l.geometry != "Loxodrome" && l.geometry != "Orthodrome")
        throw InputError(path, line_of(leg), "leg.geometryType", l.geometry,
                         "expected Loxodrome or Orthodrome");
      r.leg = l;
    }
    out.push_back(r);
  }
  if (out.size() < 2)
    throw InputError(path, line_of(lists[0]), "waypoints", std::to_string(out.size()),
                     "a route needs at least two waypoints");
  // The first schedule: calculated if present, else manual.
  for (const xmlNode* schedules : children(root, "schedules")) {
    const std::vector<const xmlNode*> list = children(schedules, "schedule");
    if (list.empty()) break;
    std::vector<const xmlNode*> parts = children(list[0], "calculated");
    if (parts.empty()) parts = children(list[0], "manual");
    if (parts.empty()) break;
    for (const xmlNode* e : children(parts[0], "scheduleElement")) {
      const std::optional<std::string> wid = attribute(e, "waypointId");
      if (!wid)
        throw InputError(path, line_of(e), "scheduleElement.waypointId", "",
                         "missing (required by the schema)");
      const auto it = by_id.find(static_cast<long>(number_of(e, "waypointId", *wid)));
      if (it == by_id.end())
        throw InputError(path, line_of(e), "scheduleElement.waypointId", *wid,
                         "no waypoint has this id");
      RouteWaypoint& r = out[it->second];
      for (const char* key : {"eta", "etd"}) {
        const std::optional<std::string> when = attribute(e, key);
        if (!when || r.eta_unix_s) continue;
        r.eta_unix_s = parse_iso8601_utc(*when);
        if (!r.eta_unix_s)
          throw InputError(path, line_of(e), std::string("scheduleElement.") + key, *when,
                           "not an ISO 8601 date-time");
      }
      if (const auto speed = attribute(e, "speed")) r.speed_kn = number_of(e, "speed", *speed);
    }
    break;
  }
  return out;
}

}  // namespace dqsd::io
