// RTZ 1.1 (IEC 61174:2015 Annex S) through libxml2: xmlTextWriter writes (escaping, well-formed
// by construction), the tree parser reads. Element order follows the schema: route = routeInfo,
// waypoints, schedules; waypoints = waypoint{2,}; waypoint = position, leg; schedules = schedule;
// schedule = calculated = scheduleElement*.
#include "dqsd/io/route_rtz.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlwriter.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "dqsd/io/input_error.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io {
namespace {

const char* kNamespace = "http://www.cirm.org/RTZ/1/1";

const xmlChar* X(const char* s) {
  return reinterpret_cast<const xmlChar*>(s);
}

std::string number(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

/// A thin RAII wrapper of xmlTextWriter into a memory buffer; every call checked.
class Writer {
 public:
  Writer() : buf_(xmlBufferCreate()), w_(buf_ ? xmlNewTextWriterMemory(buf_, 0) : nullptr) {
    if (!w_) throw std::runtime_error("libxml2: cannot create an XML writer");
    xmlTextWriterSetIndent(w_, 1);
    xmlTextWriterSetIndentString(w_, X("  "));
    check(xmlTextWriterStartDocument(w_, "1.0", "UTF-8", nullptr));
  }
  ~Writer() {
    if (w_) xmlFreeTextWriter(w_);
    if (buf_) xmlBufferFree(buf_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void start(const char* element) { check(xmlTextWriterStartElement(w_, X(element))); }
  void end() { check(xmlTextWriterEndElement(w_)); }
  void attr(const char* name, const std::string& value) {
    check(xmlTextWriterWriteAttribute(w_, X(name), X(value.c_str())));
  }
  std::string finish() {
    check(xmlTextWriterEndDocument(w_));
    xmlFreeTextWriter(w_);  // flushes into the buffer
    w_ = nullptr;
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buf_)),
                       static_cast<std::size_t>(xmlBufferLength(buf_)));
  }

 private:
  static void check(int rc) {
    if (rc < 0) throw std::runtime_error("libxml2: writing the RTZ document failed");
  }
  xmlBufferPtr buf_;
  xmlTextWriterPtr w_;
};

}  // namespace

std::string route_rtz(const world::World& w, const plan::Trajectory& t, const RtzOptions& o) {
  if (t.size() < 2) throw std::invalid_argument("route_rtz: a route needs at least two knots");
  const world::Scenario& sc = w.scenario();
  const double L = sc.own.ship.particulars.length_m;
  const std::vector<plan::LegWaypoint> wps = plan::leg_waypoints(t, L);
  // Per leg (from waypoint i-1 to i): the least clearance and the speed range sailed.
  struct LegFigures {
    double clearance_m = std::numeric_limits<double>::infinity();
    double speed_min = std::numeric_limits<double>::infinity(), speed_max = 0.0;
  };
  std::vector<LegFigures> legs(wps.size());
  for (const plan::TrajectoryPoint& k : t) {
    std::size_t i = 1;
    while (i + 1 < wps.size() && k.state.t_s > wps[i].t_s) ++i;
    world::OwnPose pose;
    pose.p_W = {k.state.x_W_m, k.state.y_W_m};
    pose.psi_rad = k.state.psi_rad;
    pose.speed_mps = k.state.u_mps;
    pose.rudder_order_rad = k.rudder_order_rad;
    pose.t_s = k.state.t_s;
    const double c = w.query(pose).min_clearance_m;
    if (std::isfinite(c)) legs[i].clearance_m = std::min(legs[i].clearance_m, c);
    legs[i].speed_min = std::min(legs[i].speed_min, k.state.u_mps);
    legs[i].speed_max = std::max(legs[i].speed_max, k.state.u_mps);
  }

  Writer x;
  x.start("route");
  x.attr("xmlns", kNamespace);
  x.attr("version", "1.1");
  x.start("routeInfo");
  x.attr("routeName", o.route_name);
  if (!o.vessel_name.empty()) x.attr("vesselName", o.vessel_name);
  if (o.vessel_mmsi) x.attr("vesselMMSI", std::to_string(*o.vessel_mmsi));
  x.end();
  x.start("waypoints");
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const world::GeoPoint g = sc.projection.to_geo(wps[i].p_W);
    x.start("waypoint");
    x.attr("id", std::to_string(i + 1));
    std::ostringstream name;
    name << "WP" << std::setfill('0') << std::setw(3) << i + 1;
    x.attr("name", name.str());
    // The schema's radius is 0-5 nm; a wider turn is written as 5.
    x.attr("radius", number(std::min(5.0, wps[i].turn_radius_m / units::kNauticalMile_m), 3));
    x.start("position");
    x.attr("lat", number(g.lat_deg, 8));
    x.attr("lon", number(g.lon_deg, 8));
    x.end();
    if (i > 0) {
      const LegFigures& f = legs[i];
      // Half the least clearance kept on the leg, on either side (the clearance is not split by
      // side), within the schema's XtdType [0, 10) nm and at least 0.01 nm.
      const double xtd_nm =
          std::isfinite(f.clearance_m)
              ? std::clamp(0.5 * f.clearance_m / units::kNauticalMile_m, 0.01, 9.99)
              : 9.99;
      x.start("leg");
      x.attr("starboardXTD", number(xtd_nm, 3));
      x.attr("portsideXTD", number(xtd_nm, 3));
      x.attr("geometryType", "Loxodrome");
      if (f.speed_max > 0.0) {
        x.attr("speedMin", number(f.speed_min / units::kKnot_mps, 1));
        x.attr("speedMax", number(f.speed_max / units::kKnot_mps, 1));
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
  const double t0 = t.front().state.t_s;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    x.start("scheduleElement");
    x.attr("waypointId", std::to_string(i + 1));
    const std::string when = iso8601_utc(o.departure_unix_s + wps[i].t_s - t0);
    x.attr(i == 0 ? "etd" : "eta", when);
    // The planned speed of the leg that starts here (the last waypoint: the arrival speed).
    x.attr("speed", number(wps[i].speed_mps / units::kKnot_mps, 1));
    x.end();
  }
  x.end();  // calculated
  x.end();  // schedule
  x.end();  // schedules
  x.end();  // route
  return x.finish();
}

namespace {

std::string name_of(const xmlNode* n) {
  return reinterpret_cast<const char*>(n->name);
}

std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, X(name));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

std::vector<const xmlNode*> children(const xmlNode* n, const char* name) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && name_of(c) == name) out.push_back(c);
  }
  return out;
}

}  // namespace

std::vector<RouteWaypoint> read_route_rtz(const std::string& path) {
  std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      &xmlFreeDoc);
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    throw InputError(path, e ? e->line : 0, "", "",
                     std::string("not a well-formed XML file") +
                         (e && e->message ? std::string(": ") + e->message : ""));
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  const auto line = [](const xmlNode* n) { return static_cast<int>(xmlGetLineNo(n)); };
  if (!root || name_of(root) != "route")
    throw InputError(path, root ? line(root) : 0, "route", "", "the root element is not <route>");
  const auto number_of = [&](const xmlNode* n, const char* field, const std::string& v) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d)) {
      throw InputError(path, line(n), name_of(n) + "." + field, v, "not a number");
    }
    return d;
  };
  const std::vector<const xmlNode*> lists = children(root, "waypoints");
  if (lists.size() != 1)
    throw InputError(path, line(root), "route.waypoints", "", "expected exactly one <waypoints>");
  std::vector<RouteWaypoint> out;
  std::map<long, std::size_t> by_id;
  for (const xmlNode* wp : children(lists[0], "waypoint")) {
    RouteWaypoint r;
    const std::optional<std::string> id = attribute(wp, "id");
    if (!id)
      throw InputError(path, line(wp), "waypoint.id", "", "missing (required by the schema)");
    const double idv = number_of(wp, "id", *id);
    if (idv < 0 || idv != std::floor(idv))
      throw InputError(path, line(wp), "waypoint.id", *id, "not a non-negative integer");
    if (!by_id.emplace(static_cast<long>(idv), out.size()).second)
      throw InputError(path, line(wp), "waypoint.id", *id, "used twice");
    r.name = attribute(wp, "name").value_or("");
    if (const auto radius = attribute(wp, "radius")) r.radius_nm = number_of(wp, "radius", *radius);
    const std::vector<const xmlNode*> pos = children(wp, "position");
    if (pos.size() != 1)
      throw InputError(path, line(wp), "waypoint.position", *id, "expected exactly one <position>");
    const std::optional<std::string> lat = attribute(pos[0], "lat"), lon = attribute(pos[0], "lon");
    if (!lat || !lon) throw InputError(path, line(pos[0]), "position", *id, "needs lat and lon");
    r.position.lat_deg = number_of(pos[0], "lat", *lat);
    r.position.lon_deg = number_of(pos[0], "lon", *lon);
    if (std::abs(r.position.lat_deg) > 90.0)
      throw InputError(path, line(pos[0]), "position.lat", *lat, "outside [-90, 90]");
    if (std::abs(r.position.lon_deg) > 180.0)
      throw InputError(path, line(pos[0]), "position.lon", *lon, "outside [-180, 180]");
    out.push_back(r);
  }
  if (out.size() < 2)
    throw InputError(path, line(lists[0]), "waypoints", std::to_string(out.size()),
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
        throw InputError(path, line(e), "scheduleElement.waypointId", "",
                         "missing (required by the schema)");
      const auto it = by_id.find(static_cast<long>(number_of(e, "waypointId", *wid)));
      if (it == by_id.end())
        throw InputError(path, line(e), "scheduleElement.waypointId", *wid,
                         "no waypoint has this id");
      RouteWaypoint& r = out[it->second];
      for (const char* key : {"eta", "etd"}) {
        const std::optional<std::string> when = attribute(e, key);
        if (!when || r.eta_unix_s) continue;
        r.eta_unix_s = parse_iso8601_utc(*when);
        if (!r.eta_unix_s)
          throw InputError(path, line(e), std::string("scheduleElement.") + key, *when,
                           "not an ISO 8601 date-time");
      }
      if (const auto speed = attribute(e, "speed")) r.speed_kn = number_of(e, "speed", *speed);
    }
    break;
  }
  return out;
}

}  // namespace dqsd::io
