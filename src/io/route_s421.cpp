// IHO S-421 1.0.0 route plans in GML through libxml2. The names, nesting, types and ranges are
// those of the edition's XML application schema (S421.xsd, build 1.0.0-20200701, namespace
// http://www.iho.int/S421/gml/1.0) and the layout of CIRM's IEC 63173-1 test data sets: a
// DataSet of member (features) and imember (information types) elements, each holding one S421:
// element whose properties are unqualified (elementFormDefault="unqualified") and which refer to
// each other by xlink:href="#gml:id".
//
// Units: the schema's XtdType is annotated "Nautical miles" but ranges over [1, 10000) and the
// test data hold XTDLs of 500.0 and 1000.0, which are metres (500 nm would be absurd); the
// XTDLs are written and read as metres. Turn radius in nm (its annotation), depths in metres,
// speeds in knots (the S-421 product specification's units; the schema does not annotate them).
#include "dqsd/io/route_s421.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/iso8601.hpp"
#include "xml_document.hpp"

namespace dqsd::io {
namespace {

const char* kGml = "http://www.opengis.net/gml/3.2";
const char* kS100 = "http://www.iho.int/s100gml/1.0";
const char* kXlink = "http://www.w3.org/1999/xlink";
const std::string kRoles = "http://www.iho.int/S-421/gml/1.0/roles/";

using xml::depth_up;
using xml::number;

/// The schema's NonEmptyText (routeID, routeInfoName): letters, digits and dots, starting and
/// ending with a letter or digit, at least three characters.
std::string non_empty_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (alnum)
      out += c;
    else if (!out.empty() && out.back() != '.')
      out += '.';
  }
  while (!out.empty() && out.back() == '.') out.pop_back();
  if (out.empty()) return "dqsd.route";
  if (out.size() < 3) out += ".route";
  return out;
}

/// <name xlink:href="#id" xlink:arcrole="…/roles/role"/>
void reference(xml::Writer& x, const char* name, const std::string& id, const std::string& role) {
  x.start(name);
  x.attr("xlink:href", "#" + id);
  x.attr("xlink:arcrole", kRoles + role);
  x.end();
}

}  // namespace

std::string route_s421(const RoutePlan& p) {
  if (p.waypoints.size() < 2) throw std::invalid_argument("route_s421: fewer than two waypoints");
  const std::string name = non_empty_text(p.info.route_name);
  const std::size_t n = p.waypoints.size();
  const auto wp_id = [](std::size_t i) { return "RTE.WPT." + std::to_string(i + 1); };
  const auto leg_id = [](std::size_t i) { return "RTE.WPT.LEG." + std::to_string(i); };
  const auto element_id = [](std::size_t i) {
    return "RTE.SCHED.1.CAL.ELEMENT." + std::to_string(i + 1);
  };
  xml::Writer x;
  x.start("S421:DataSet");
  x.attr("xmlns:S421", kS421Namespace);
  x.attr("xmlns:gml", kGml);
  x.attr("xmlns:S100", kS100);
  x.attr("xmlns:xlink", kXlink);
  x.attr("gml:id", "DQSD." + name);
  {
    double lat0 = 90.0, lat1 = -90.0, lon0 = 180.0, lon1 = -180.0;
    for (const RouteWaypoint& r : p.waypoints) {
      lat0 = std::min(lat0, r.position.lat_deg);
      lat1 = std::max(lat1, r.position.lat_deg);
      lon0 = std::min(lon0, r.position.lon_deg);
      lon1 = std::max(lon1, r.position.lon_deg);
    }
    x.start("gml:boundedBy");
    x.start("gml:Envelope");
    x.attr("srsName", "EPSG:4326");
    x.element("gml:lowerCorner", number(lat0, 8) + " " + number(lon0, 8));
    x.element("gml:upperCorner", number(lat1, 8) + " " + number(lon1, 8));
    x.end();
    x.end();
  }
  // Route (a feature).
  x.start("member");
  x.start("S421:route");
  x.attr("gml:id", "RTE");
  x.element("routeFormatVersion", "1.0");
  x.element("routeID", name);
  x.element("routeEditionNo", "1");
  reference(x, "routeInfo", "RTE.INFO", "routeInfo");
  reference(x, "routeWaypoints", "RTE.WPTS", "routeWaypoints");
  reference(x, "routeSchedules", "RTE.SCHEDS", "routeSchedules");
  x.end();
  x.end();
  // RouteInfo (an information type).
  x.start("imember");
  x.start("S421:routeInfo");
  x.attr("gml:id", "RTE.INFO");
  x.element("routeInfoName", name);
  x.element("routeInfoAuthor", "dqsd");
  x.element("routeInfoStatus", "2");  // Planned
  if (!p.info.vessel_name.empty()) x.element("routeInfoVesselName", p.info.vessel_name);
  if (p.info.vessel_mmsi && *p.info.vessel_mmsi <= 999999999u) {
    std::ostringstream mmsi;
    mmsi << std::setw(9) << std::setfill('0') << *p.info.vessel_mmsi;
    x.element("routeInfoVesselMMSI", mmsi.str());  // MMSINumberText: nine digits
  }
  x.end();
  x.end();
  // RouteWaypoints and the waypoints, then their legs (features).
  x.start("member");
  x.start("S421:routeWaypoints");
  x.attr("gml:id", "RTE.WPTS");
  reference(x, "routeWaypointsCollection", "RTE", "routeWaypointsCollection");
  for (std::size_t i = 0; i < n; ++i)
    reference(x, "routeWaypoint", wp_id(i), "consistsOfRouteWaypoint");
  x.end();
  x.end();
  for (std::size_t i = 0; i < n; ++i) {
    const RouteWaypoint& r = p.waypoints[i];
    x.start("member");
    x.start("S421:routeWaypoint");
    x.attr("gml:id", wp_id(i));
    x.start("geometry");
    x.start("S100:pointProperty");
    x.start("S100:Point");
    x.attr("gml:id", wp_id(i) + ".PT");
    x.attr("srsName", "EPSG:4326");
    x.element("gml:pos", number(r.position.lat_deg, 8) + " " + number(r.position.lon_deg, 8));
    x.end();
    x.end();
    x.end();
    x.element("routeWaypointID", std::to_string(i + 1));
    x.element("routeWaypointName", r.name);
    // RadiusType: [0, 5.01) nm, two decimals; a wider turn is written as 5.
    x.element("routeWaypointTurnRadius", number(std::min(5.0, r.radius_nm.value_or(0.0)), 2));
    reference(x, "routeWaypointCollection", "RTE.WPTS", "routeWaypointCollection");
    if (r.leg) reference(x, "routeWaypointLeg", leg_id(i), "routeWaypointLeg");
    x.end();
    x.end();
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!p.waypoints[i].leg) continue;
    const RouteLeg& l = *p.waypoints[i].leg;
    x.start("member");
    x.start("S421:routeWaypointLeg");
    x.attr("gml:id", leg_id(i));
    // The schema's sequence: XTDLs, (check limits), safety contour and depth, geometry type, SOGs.
    // XtdType: [1, 10000) m; none (nothing limits the leg): omitted (the elements are optional).
    if (l.starboard_xtd_m)
      x.element("routeWaypointLegStarboardXTDL",
                number(std::clamp(*l.starboard_xtd_m, 1.0, 9999.9), 1));
    if (l.port_xtd_m)
      x.element("routeWaypointLegPortXTDL", number(std::clamp(*l.port_xtd_m, 1.0, 9999.9), 1));
    if (l.safety_contour_m)
      x.element("routeWaypointLegSafetyContour", depth_up(*l.safety_contour_m));
    if (l.safety_depth_m) x.element("routeWaypointLegSafetyDepth", depth_up(*l.safety_depth_m));
    x.element("routeWaypointLegGeometryType", l.geometry == "Orthodrome" ? "2" : "1");
    if (l.speed_min_kn && l.speed_max_kn) {
      x.element("routeWaypointLegSOGMin", number(*l.speed_min_kn, 2));
      x.element("routeWaypointLegSOGMax", number(*l.speed_max_kn, 2));
    }
    reference(x, "routeWaypointLegCollection", wp_id(i), "routeWaypointLegCollection");
    x.end();
    x.end();
  }
  // The schedule (information types).
  x.start("imember");
  x.start("S421:routeSchedules");
  x.attr("gml:id", "RTE.SCHEDS");
  reference(x, "routeSchedule", "RTE.SCHED.1", "routeSchedule");
  x.end();
  x.end();
  x.start("imember");
  x.start("S421:routeSchedule");
  x.attr("gml:id", "RTE.SCHED.1");
  x.element("routeScheduleID", "1");
  x.element("routeScheduleName", "dqsd plan");
  reference(x, "routeScheduleCollection", "RTE.SCHEDS", "routeScheduleCollection");
  reference(x, "routeScheduleCalculated", "RTE.SCHED.1.CAL", "routeScheduleCalculated");
  x.end();
  x.end();
  x.start("imember");
  x.start("S421:routeScheduleCalculated");
  x.attr("gml:id", "RTE.SCHED.1.CAL");
  reference(x, "routeScheduleCollection", "RTE.SCHED.1", "routeScheduleCollection");
  for (std::size_t i = 0; i < n; ++i)
    reference(x, "routeScheduleElement", element_id(i), "routeScheduleElement");
  x.end();
  x.end();
  for (std::size_t i = 0; i < n; ++i) {
    const RouteWaypoint& r = p.waypoints[i];
    x.start("imember");
    x.start("S421:routeScheduleElement");
    x.attr("gml:id", element_id(i));
    x.element("routeWaypointId", std::to_string(i + 1));
    if (r.speed_kn) x.element("routeScheduleElementPlanSOG", number(*r.speed_kn, 2));
    if (r.eta_unix_s)
      x.element(i == 0 ? "routeScheduleElementETD" : "routeScheduleElementETA",
                iso8601_utc(*r.eta_unix_s));
    reference(x, "routeScheduleElementCalculatedCollection", "RTE.SCHED.1.CAL",
              "routeScheduleElementCalculatedCollection");
    x.end();
    x.end();
  }
  x.end();  // DataSet
  return x.finish();
}

namespace {

using xml::line_of;
using xml::name_of;

const xmlNode* descendant(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (name_of(c) == name) return c;
    if (const xmlNode* d = descendant(c, name)) return d;
  }
  return nullptr;
}

/// The features and information types of a dataset, and the checks that name them.
class Dataset {
 public:
  Dataset(std::string path, const xmlNode* root) : path_(std::move(path)) {
    for (const xmlNode* m = root->children; m; m = m->next) {
      if (m->type != XML_ELEMENT_NODE || (name_of(m) != "member" && name_of(m) != "imember"))
        continue;
      for (const xmlNode* f = m->children; f; f = f->next) {
        if (f->type != XML_ELEMENT_NODE || xml::namespace_of(f) != kS421Namespace) continue;
        by_type_[name_of(f)].push_back(f);
        const std::optional<std::string> id = xml::attribute(f, "id", kGml);
        if (id && !by_id_.emplace(*id, f).second)
          throw InputError(path_, line_of(f), label(f) + ".gml:id", *id, "used twice");
      }
    }
  }

  const std::string& path() const { return path_; }

  /// S421:type[gml:id], for messages.
  static std::string label(const xmlNode* f) {
    return name_of(f) + "[" + xml::attribute(f, "id", kGml).value_or("") + "]";
  }

  const std::vector<const xmlNode*>& of_type(const std::string& type) const {
    static const std::vector<const xmlNode*> none;
    const auto it = by_type_.find(type);
    return it == by_type_.end() ? none : it->second;
  }

  /// The feature of `type` that the property `prop` of `from` refers to; null if it does not
  /// resolve (or resolves to another type).
  const xmlNode* resolve(const xmlNode* from, const xmlNode* prop, const char* type) const {
    const std::optional<std::string> href = xml::attribute(prop, "href", kXlink);
    if (!href)
      throw InputError(path_, line_of(prop), label(from) + "." + name_of(prop), "",
                       "no xlink:href (inline objects are not read)");
    const std::string id = !href->empty() && (*href)[0] == '#' ? href->substr(1) : *href;
    const auto it = by_id_.find(id);
    return it != by_id_.end() && name_of(it->second) == type ? it->second : nullptr;
  }

  /// As resolve, but a reference that does not resolve is an InputError.
  const xmlNode* follow(const xmlNode* from, const xmlNode* prop, const char* type) const {
    const xmlNode* to = resolve(from, prop, type);
    if (!to)
      throw InputError(path_, line_of(prop), label(from) + "." + name_of(prop),
                       xml::attribute(prop, "href", kXlink).value_or(""),
                       std::string("no S421:") + type + " has this gml:id");
    return to;
  }

  /// The text of the property `name` of f, none when absent.
  static std::optional<std::string> text(const xmlNode* f, const char* name) {
    const xmlNode* e = xml::child(f, name);
    if (!e) return std::nullopt;
    return xml::text_of(e);
  }

  /// The property `name` of f as a number >= lower, none when absent.
  std::optional<double> number(const xmlNode* f, const char* name, double lower = 0.0) const {
    const xmlNode* e = xml::child(f, name);
    if (!e) return std::nullopt;
    const std::string v = xml::text_of(e);
    const double d = xml::number(path_, e, label(f) + "." + name, v);
    if (d < lower)
      throw InputError(path_, line_of(e), label(f) + "." + name, v,
                       "must be >= " + std::to_string(lower));
    return d;
  }

  /// The property `name` of f as a positive integer (the schema's PositiveInteger), required.
  long positive_integer(const xmlNode* f, const char* name) const {
    const xmlNode* e = xml::child(f, name);
    if (!e) throw InputError(path_, line_of(f), label(f) + "." + name, "", "missing (required)");
    const std::string v = xml::text_of(e);
    const double d = xml::number(path_, e, label(f) + "." + name, v);
    if (d < 1.0 || d != std::floor(d) || d > 1e9)
      throw InputError(path_, line_of(e), label(f) + "." + name, v, "not a positive integer");
    return static_cast<long>(d);
  }

 private:
  std::string path_;
  std::map<std::string, std::vector<const xmlNode*>> by_type_;
  std::map<std::string, const xmlNode*> by_id_;
};

/// The position of a RouteWaypoint: geometry / S100:pointProperty / S100:Point / gml:pos, "lat
/// lon" in EPSG:4326 (the axis order of EPSG:4326 and of the test data).
world::GeoPoint position_of(const Dataset& d, const xmlNode* wp) {
  const std::string where = Dataset::label(wp) + ".geometry";
  const xmlNode* geometry = xml::child(wp, "geometry");
  const xmlNode* point = geometry ? descendant(geometry, "Point") : nullptr;
  const xmlNode* pos = point ? xml::child(point, "pos") : nullptr;
  if (!pos)
    throw InputError(d.path(), line_of(geometry ? geometry : wp), where, "",
                     "missing coordinates (geometry/S100:pointProperty/S100:Point/gml:pos)");
  if (const auto srs = xml::attribute(point, "srsName");
      srs && srs->find("4326") == std::string::npos)
    throw InputError(d.path(), line_of(point), where + ".srsName", *srs,
                     "only EPSG:4326 positions are read");
  std::istringstream in(xml::text_of(pos));
  std::vector<std::string> parts;
  for (std::string s; in >> s;) parts.push_back(s);
  if (parts.size() != 2)
    throw InputError(d.path(), line_of(pos), where + ".pos", xml::text_of(pos),
                     "expected two numbers, latitude and longitude");
  world::GeoPoint g;
  g.lat_deg = xml::number(d.path(), pos, where + ".pos", parts[0]);
  g.lon_deg = xml::number(d.path(), pos, where + ".pos", parts[1]);
  if (std::abs(g.lat_deg) > 90.0)
    throw InputError(d.path(), line_of(pos), where + ".pos", parts[0],
                     "latitude outside [-90, 90]");
  if (std::abs(g.lon_deg) > 180.0)
    throw InputError(d.path(), line_of(pos), where + ".pos", parts[1],
                     "longitude outside [-180, 180]");
  return g;
}

RouteLeg leg_of(const Dataset& d, const xmlNode* leg) {
  RouteLeg l;
  l.starboard_xtd_m = d.number(leg, "routeWaypointLegStarboardXTDL");
  l.port_xtd_m = d.number(leg, "routeWaypointLegPortXTDL");
  l.safety_contour_m = d.number(leg, "routeWaypointLegSafetyContour");
  l.safety_depth_m = d.number(leg, "routeWaypointLegSafetyDepth");
  l.speed_min_kn = d.number(leg, "routeWaypointLegSOGMin");
  l.speed_max_kn = d.number(leg, "routeWaypointLegSOGMax");
  if (const auto g = Dataset::text(leg, "routeWaypointLegGeometryType")) {
    if (*g == "1")
      l.geometry = "Loxodrome";
    else if (*g == "2")
      l.geometry = "Orthodrome";
    else
      throw InputError(d.path(), line_of(xml::child(leg, "routeWaypointLegGeometryType")),
                       Dataset::label(leg) + ".routeWaypointLegGeometryType", *g,
                       "expected 1 (Loxodrome) or 2 (Orthodrome)");
  }
  return l;
}

}  // namespace

std::vector<RouteWaypoint> read_route_s421(const std::string& path) {
  const xml::Document doc = xml::parse_file(path);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root || name_of(root) != "DataSet")
    throw InputError(path, root ? line_of(root) : 0, "DataSet", root ? name_of(root) : "",
                     "the root element is not an S-421 <DataSet>");
  if (xml::namespace_of(root) != kS421Namespace)
    throw InputError(path, line_of(root), "DataSet", xml::namespace_of(root),
                     std::string("not in the S-421 1.0 namespace ") + kS421Namespace);
  const Dataset d(path, root);
  const std::vector<const xmlNode*>& routes = d.of_type("route");
  if (routes.empty())
    throw InputError(path, line_of(root), "S421:route", "", "the dataset has no route feature");
  const xmlNode* route = routes.front();
  // The waypoints' collection and order.
  const xmlNode* collection = nullptr;
  if (const xmlNode* prop = xml::child(route, "routeWaypoints"))
    collection = d.follow(route, prop, "routeWaypoints");
  else if (!d.of_type("routeWaypoints").empty())
    collection = d.of_type("routeWaypoints").front();
  std::vector<const xmlNode*> order;
  if (collection) {
    for (const xmlNode* prop : xml::children(collection, "routeWaypoint")) {
      const xmlNode* wp = d.resolve(collection, prop, "routeWaypoint");
      if (!wp) {
        order.clear();
        break;
      }
      order.push_back(wp);
    }
  }
  if (order.empty()) order = d.of_type("routeWaypoint");
  std::vector<RouteWaypoint> out;
  std::map<long, std::size_t> by_id;
  for (const xmlNode* wp : order) {
    RouteWaypoint r;
    r.position = position_of(d, wp);
    const long id = d.positive_integer(wp, "routeWaypointID");
    if (!by_id.emplace(id, out.size()).second)
      throw InputError(path, line_of(xml::child(wp, "routeWaypointID")),
                       Dataset::label(wp) + ".routeWaypointID", std::to_string(id), "used twice");
    r.name = Dataset::text(wp, "routeWaypointName").value_or("");
    r.radius_nm = d.number(wp, "routeWaypointTurnRadius");
    if (const xmlNode* prop = xml::child(wp, "routeWaypointLeg"))
      r.leg = leg_of(d, d.follow(wp, prop, "routeWaypointLeg"));
    out.push_back(r);
  }
  if (out.size() < 2)
    throw InputError(path, line_of(collection ? collection : route), "S421:routeWaypoint",
                     std::to_string(out.size()), "a route needs at least two waypoints");
  // The first schedule: calculated if present, else manual.
  const xmlNode* schedules = nullptr;
  if (const xmlNode* prop = xml::child(route, "routeSchedules"))
    schedules = d.follow(route, prop, "routeSchedules");
  else if (!d.of_type("routeSchedules").empty())
    schedules = d.of_type("routeSchedules").front();
  const xmlNode* first = schedules ? xml::child(schedules, "routeSchedule") : nullptr;
  const xmlNode* schedule = first ? d.follow(schedules, first, "routeSchedule") : nullptr;
  const xmlNode* part = nullptr;
  if (schedule) {
    if (const xmlNode* prop = xml::child(schedule, "routeScheduleCalculated"))
      part = d.follow(schedule, prop, "routeScheduleCalculated");
    else if (const xmlNode* manual = xml::child(schedule, "routeScheduleManual"))
      part = d.follow(schedule, manual, "routeScheduleManual");
  }
  if (!part) return out;
  for (const xmlNode* prop : xml::children(part, "routeScheduleElement")) {
    const xmlNode* e = d.follow(part, prop, "routeScheduleElement");
    const long wid = d.positive_integer(e, "routeWaypointId");
    const auto it = by_id.find(wid);
    if (it == by_id.end())
      throw InputError(path, line_of(xml::child(e, "routeWaypointId")),
                       Dataset::label(e) + ".routeWaypointId", std::to_string(wid),
                       "no routeWaypoint has this routeWaypointID");
    RouteWaypoint& r = out[it->second];
    for (const char* key : {"routeScheduleElementETA", "routeScheduleElementETD"}) {
      const std::optional<std::string> when = Dataset::text(e, key);
      if (!when || r.eta_unix_s) continue;
      r.eta_unix_s = parse_iso8601_utc(*when);
      if (!r.eta_unix_s)
        throw InputError(path, line_of(xml::child(e, key)), Dataset::label(e) + "." + key, *when,
                         "not an ISO 8601 date-time");
    }
    if (const auto sog = d.number(e, "routeScheduleElementPlanSOG")) r.speed_kn = *sog;
  }
  return out;
}

}  // namespace dqsd::io
