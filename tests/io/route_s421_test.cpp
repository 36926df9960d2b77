// IHO S-421 1.0 route plans (GML): what route_s421 writes has the layout of the edition's schema
// and of CIRM's test data (checked on libxml2's tree, independently of dqsd's reader: namespaces,
// feature types, the order of a leg's properties, every xlink:href resolving); it reads back to
// the same waypoints, legs and schedule; it and a hand-written file in the published layout
// validate against the edition's schema (tests/data/s421/schema, libxml2's XML Schema validator,
// no network); the hand-written file reads; bad files are InputErrors naming the file, the element
// and the value.
#include "dqsd/io/route_s421.hpp"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/iso8601.hpp"
#include "dqsd/io/route_reader.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/scenario.hpp"
#include "expect_error.hpp"
#include "test_routes.hpp"

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;

const char* kXlink = "http://www.w3.org/1999/xlink";
const char* kGml = "http://www.opengis.net/gml/3.2";

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / "dqsd_s421_test";
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return (d / name).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string local(const xmlNode* n) {
  return reinterpret_cast<const char*>(n->name);
}

std::string ns(const xmlNode* n) {
  return n->ns ? reinterpret_cast<const char*>(n->ns->href) : "";
}

std::vector<const xmlNode*> elements(const xmlNode* n) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}

std::string prop(const xmlNode* n, const char* name, const char* in_ns) {
  xmlChar* v = xmlGetNsProp(n, reinterpret_cast<const xmlChar*>(name),
                            reinterpret_cast<const xmlChar*>(in_ns));
  if (!v) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

void collect(const xmlNode* n, std::set<std::string>* ids, std::vector<std::string>* hrefs) {
  for (const xmlNode* c = n; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (const std::string id = prop(c, "id", kGml); !id.empty()) ids->insert(id);
    if (const std::string h = prop(c, "href", kXlink); !h.empty()) hrefs->push_back(h);
    collect(c->children, ids, hrefs);
  }
}

/// libxml2's loader for the schema set: W3C's xml.xsd (imported by xlink.xsd) from the local
/// declaration of the XML namespace's attributes, any other http(s) resource refused.
xmlParserInputPtr local_only(const char* url, const char* id, xmlParserCtxtPtr ctxt) {
  const std::string u = url ? url : "";
  if (u == "http://www.w3.org/2001/xml.xsd") {
    const std::string stub = std::string(DQSD_TEST_DATA) + "/s421/schema/xml-namespace.xsd";
    return xmlNewInputFromFile(ctxt, stub.c_str());
  }
  if (u.rfind("http:", 0) == 0 || u.rfind("https:", 0) == 0) return nullptr;
  (void)id;
  return xmlNewInputFromFile(ctxt, url);
}

/// The problems XML Schema validation against S421.xsd finds in `text`, one per line; empty: valid.
std::string schema_problems(const std::string& text) {
  const xmlExternalEntityLoader previous = xmlGetExternalEntityLoader();
  xmlSetExternalEntityLoader(local_only);
  std::string problems;
  const std::string xsd = std::string(DQSD_TEST_DATA) + "/s421/schema/S421/S421.xsd";
  xmlSchemaParserCtxtPtr pc = xmlSchemaNewParserCtxt(xsd.c_str());
  xmlSchemaSetParserStructuredErrors(
      pc, [](void* out, xmlErrorPtr e) { *static_cast<std::string*>(out) += e->message; },
      &problems);
  xmlSchemaPtr schema = xmlSchemaParse(pc);
  xmlSchemaFreeParserCtxt(pc);
  xmlSetExternalEntityLoader(previous);
  if (!schema) return "the schema did not compile: " + problems;
  std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "x.gml", nullptr, XML_PARSE_NONET),
      &xmlFreeDoc);
  xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(schema);
  xmlSchemaSetValidStructuredErrors(
      vc,
      [](void* out, xmlErrorPtr e) {
        *static_cast<std::string*>(out) += std::to_string(e->line) + ": " + e->message;
      },
      &problems);
  const int rc = doc ? xmlSchemaValidateDoc(vc, doc.get()) : -1;
  xmlSchemaFreeValidCtxt(vc);
  xmlSchemaFree(schema);
  if (rc != 0 && problems.empty()) problems = "not valid (rc " + std::to_string(rc) + ")";
  return problems;
}

TEST(S421, WrittenRouteHasThePublishedLayoutAndReadsBack) {
  const world::World w(read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml"));
  const plan::Trajectory route = dqsd::testing::l_shaped_route();
  RoutePlanOptions o;
  o.route_name = "test <route> & co";
  o.vessel_name = "esso-osaka";
  o.vessel_mmsi = 563000100;
  o.departure_unix_s = 1797370200.0;  // 2026-12-15T21:30:00Z
  const RoutePlan plan = route_plan(w, route, o);
  ASSERT_GE(plan.waypoints.size(), 3u);  // start, the turn, end
  const std::string text = route_s421(plan);
  const std::string path = write_temp("written.s421.gml", text);

  std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "x.gml", nullptr, 0), &xmlFreeDoc);
  ASSERT_TRUE(doc);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  EXPECT_EQ(local(root), "DataSet");
  EXPECT_EQ(ns(root), "http://www.iho.int/S421/gml/1.0");
  std::map<std::string, int> count;
  std::map<std::string, std::string> holder;  // feature type -> member or imember
  const std::vector<const xmlNode*> top = elements(root);
  ASSERT_FALSE(top.empty());
  EXPECT_EQ(local(top[0]), "boundedBy");
  EXPECT_EQ(ns(top[0]), kGml);
  std::vector<const xmlNode*> legs, points;
  for (std::size_t i = 1; i < top.size(); ++i) {
    const std::vector<const xmlNode*> f = elements(top[i]);
    ASSERT_EQ(f.size(), 1u) << local(top[i]);
    EXPECT_EQ(ns(f[0]), "http://www.iho.int/S421/gml/1.0");
    EXPECT_EQ(ns(top[i]), "");  // unqualified (elementFormDefault="unqualified")
    ++count[local(f[0])];
    holder[local(f[0])] = local(top[i]);
    if (local(f[0]) == "routeWaypointLeg") legs.push_back(f[0]);
    if (local(f[0]) == "routeWaypoint") points.push_back(f[0]);
  }
  const int n = static_cast<int>(plan.waypoints.size());
  EXPECT_EQ(count["route"], 1);
  EXPECT_EQ(count["routeInfo"], 1);
  EXPECT_EQ(count["routeWaypoints"], 1);
  EXPECT_EQ(count["routeWaypoint"], n);
  EXPECT_EQ(count["routeWaypointLeg"], n - 1);
  EXPECT_EQ(count["routeSchedules"], 1);
  EXPECT_EQ(count["routeSchedule"], 1);
  EXPECT_EQ(count["routeScheduleCalculated"], 1);
  EXPECT_EQ(count["routeScheduleElement"], n);
  // Features in <member>, information types in <imember> (the schema's substitution groups).
  for (const char* f : {"route", "routeWaypoints", "routeWaypoint", "routeWaypointLeg"})
    EXPECT_EQ(holder[f], "member") << f;
  for (const char* f : {"routeInfo", "routeSchedules", "routeSchedule", "routeScheduleCalculated",
                        "routeScheduleElement"})
    EXPECT_EQ(holder[f], "imember") << f;
  // A leg's properties in the schema's sequence.
  std::vector<std::string> names;
  for (const xmlNode* c : elements(legs.front())) names.push_back(local(c));
  EXPECT_EQ(names, (std::vector<std::string>{
                       "routeWaypointLegStarboardXTDL", "routeWaypointLegPortXTDL",
                       "routeWaypointLegSafetyContour", "routeWaypointLegSafetyDepth",
                       "routeWaypointLegGeometryType", "routeWaypointLegSOGMin",
                       "routeWaypointLegSOGMax", "routeWaypointLegCollection"}));
  // A waypoint's: geometry first, a gml:pos of two numbers inside S100:pointProperty/S100:Point.
  names.clear();
  for (const xmlNode* c : elements(points[1])) names.push_back(local(c));
  EXPECT_EQ(names, (std::vector<std::string>{"geometry", "routeWaypointID", "routeWaypointName",
                                             "routeWaypointTurnRadius", "routeWaypointCollection",
                                             "routeWaypointLeg"}));
  const xmlNode* pp = elements(elements(points[1])[0])[0];
  EXPECT_EQ(local(pp), "pointProperty");
  EXPECT_EQ(ns(pp), "http://www.iho.int/s100gml/1.0");
  EXPECT_EQ(local(elements(elements(pp)[0])[0]), "pos");
  // Every reference resolves; every gml:id is unique (a set would hide duplicates: count them).
  std::set<std::string> ids;
  std::vector<std::string> hrefs;
  collect(root, &ids, &hrefs);
  for (const std::string& h : hrefs) {
    ASSERT_EQ(h[0], '#') << h;
    EXPECT_TRUE(ids.count(h.substr(1))) << h;
  }
  EXPECT_EQ(text.find("gml:id=\"RTE.WPT.2\""), text.rfind("gml:id=\"RTE.WPT.2\""));
  // The route name restricted to the schema's NonEmptyText.
  EXPECT_NE(text.find("<routeID>test.route.co</routeID>"), std::string::npos);

  // Valid against the edition's schema (names, order, types, ranges, references' form).
  EXPECT_EQ(schema_problems(text), "");

  // Read back: positions to 1e-7 degrees, legs, speeds, times.
  const std::vector<RouteWaypoint> back = read_route_s421(path);
  ASSERT_EQ(back.size(), plan.waypoints.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    SCOPED_TRACE(i);
    const RouteWaypoint &a = plan.waypoints[i], &b = back[i];
    EXPECT_NEAR(b.position.lat_deg, a.position.lat_deg, 1e-7);
    EXPECT_NEAR(b.position.lon_deg, a.position.lon_deg, 1e-7);
    EXPECT_EQ(b.name, a.name);
    EXPECT_NEAR(*b.radius_nm, std::min(5.0, *a.radius_nm), 0.005);
    EXPECT_NEAR(*b.eta_unix_s, *a.eta_unix_s, 0.5);  // written to the second
    EXPECT_NEAR(*b.speed_kn, *a.speed_kn, 0.005);
    ASSERT_EQ(b.leg.has_value(), i > 0);
    if (i == 0) continue;
    const RouteLeg &la = *a.leg, &lb = *b.leg;
    ASSERT_TRUE(la.starboard_xtd_m && lb.starboard_xtd_m && lb.port_xtd_m);
    EXPECT_NEAR(*lb.starboard_xtd_m, *la.starboard_xtd_m, 0.05);
    EXPECT_NEAR(*lb.port_xtd_m, *la.port_xtd_m, 0.05);
    EXPECT_GE(*lb.safety_depth_m, *la.safety_depth_m);  // rounded up
    EXPECT_NEAR(*lb.safety_depth_m, *la.safety_depth_m, 0.1);
    EXPECT_NEAR(*lb.safety_contour_m, world::safety_depth_m(w.scenario().own), 0.1);
    EXPECT_NEAR(*lb.speed_min_kn, *la.speed_min_kn, 0.005);
    EXPECT_NEAR(*lb.speed_max_kn, 6.0 / dqsd::units::kKnot_mps, 0.005);
    EXPECT_EQ(lb.geometry, "Loxodrome");
  }
  // The quarter circle's 900 m radius on the turn's waypoint (to a ship length's window).
  EXPECT_NEAR(*back[1].radius_nm, 900.0 / dqsd::units::kNauticalMile_m, 0.05);
  EXPECT_EQ(iso8601_utc(*back[0].eta_unix_s), "2026-12-15T21:30:00Z");
}

TEST(S421, AHandWrittenFileInThePublishedLayoutReads) {
  const std::string path = std::string(DQSD_TEST_DATA) + "/s421/hand-written-1.0.s421.gml";
  EXPECT_EQ(schema_problems(slurp(path)), "");
  // The validator does reject: a turn radius beyond the schema's [0, 5.01) nm, a leg property out
  // of the schema's sequence.
  std::string wide = slurp(path);
  wide.replace(wide.find("<routeWaypointTurnRadius>0.8<"), 29, "<routeWaypointTurnRadius>6.8<");
  EXPECT_NE(schema_problems(wide).find("routeWaypointTurnRadius"), std::string::npos);
  std::string order = slurp(path);
  const std::string note = "<routeWaypointLegNote>hand-written</routeWaypointLegNote>";
  order.erase(order.find(note), note.size());
  order.insert(order.find("<routeWaypointLegStarboardXTDL>"), note);
  EXPECT_NE(schema_problems(order).find("routeWaypointLeg"), std::string::npos);

  EXPECT_TRUE(is_exchange_route(path));
  const std::vector<RouteWaypoint> r = read_exchange_route(path);
  ASSERT_EQ(r.size(), 3u);
  // The collection's order, not the file's (End is first in the file).
  EXPECT_EQ(r[0].name, "Start");
  EXPECT_EQ(r[1].name, "Turn");
  EXPECT_EQ(r[2].name, "End");
  EXPECT_DOUBLE_EQ(r[1].position.lat_deg, 1.25);
  EXPECT_DOUBLE_EQ(r[1].position.lon_deg, 103.81);
  EXPECT_DOUBLE_EQ(*r[1].radius_nm, 0.8);
  EXPECT_FALSE(r[0].leg);
  ASSERT_TRUE(r[1].leg);
  EXPECT_DOUBLE_EQ(*r[1].leg->starboard_xtd_m, 550.0);
  EXPECT_DOUBLE_EQ(*r[1].leg->port_xtd_m, 460.0);
  EXPECT_DOUBLE_EQ(*r[1].leg->safety_contour_m, 15.0);
  EXPECT_DOUBLE_EQ(*r[1].leg->safety_depth_m, 12.5);
  EXPECT_DOUBLE_EQ(*r[1].leg->speed_min_kn, 10.0);
  EXPECT_DOUBLE_EQ(*r[1].leg->speed_max_kn, 12.0);
  EXPECT_EQ(r[1].leg->geometry, "Loxodrome");
  ASSERT_TRUE(r[2].leg);
  EXPECT_EQ(r[2].leg->geometry, "Orthodrome");
  EXPECT_FALSE(r[2].leg->starboard_xtd_m);
  // The calculated schedule is preferred to the manual one; an ETA without a zone is UTC.
  EXPECT_DOUBLE_EQ(*r[0].eta_unix_s, *parse_iso8601_utc("2026-12-15T08:00:00Z"));
  EXPECT_DOUBLE_EQ(*r[1].eta_unix_s, *parse_iso8601_utc("2026-12-15T08:28:00Z"));
  EXPECT_DOUBLE_EQ(*r[2].eta_unix_s, *parse_iso8601_utc("2026-12-15T08:56:00Z"));
  EXPECT_DOUBLE_EQ(*r[0].speed_kn, 12.0);
  EXPECT_FALSE(r[2].speed_kn);

  // References of the collection that do not resolve (as in CIRM's GBASIC test data): the
  // waypoints in the file's order.
  std::string text = slurp(path);
  for (const char* id : {"10", "11", "12"}) {
    const std::string from = std::string("#R1.WPT.") + id +
                             "\" xlink:arcrole=\"http://www.iho.int/"
                             "S-421/gml/1.0/roles/consistsOf";
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << id;
    text.replace(at, 8, "#R1.WPTS.WP.");
  }
  const std::vector<RouteWaypoint> f = read_route_s421(write_temp("dangling.s421.gml", text));
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].name, "End");
  EXPECT_EQ(f[1].name, "Start");
}

TEST(S421, BadFilesAreInputErrorsNamingTheElementAndValue) {
  const std::string good = slurp(std::string(DQSD_TEST_DATA) + "/s421/hand-written-1.0.s421.gml");
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    if (at == std::string::npos) throw std::runtime_error("test set-up: '" + from + "' not found");
    return s.replace(at, from.size(), to);
  };
  const auto rejected = [](const std::string& name, const std::string& text,
                           std::initializer_list<const char*> fragments) {
    const std::string path = write_temp(name, text);
    try {
      read_route_s421(path);
      ADD_FAILURE() << "accepted: " << name;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      for (const char* f : fragments) EXPECT_NE(what.find(f), std::string::npos) << what;
    }
  };
  rejected("notxml.gml", "this is not <xml", {"well-formed"});
  rejected("root.gml", "<?xml version=\"1.0\"?><route/>", {"DataSet"});
  rejected("namespace.gml",
           edited("xmlns:S421=\"http://www.iho.int/S421/gml/1.0\"",
                  "xmlns:S421=\"http://www.iho.int/S421/gml/2.0\""),
           {"DataSet", "http://www.iho.int/S421/gml/2.0", "namespace"});
  rejected("nopos.gml", edited("<gml:pos>1.250000 103.810000</gml:pos>", ""),
           {"routeWaypoint[R1.WPT.11].geometry", "missing coordinates"});
  rejected("nan.gml", edited("1.250000 103.810000", "NaN 103.810000"),
           {"routeWaypoint[R1.WPT.11].geometry.pos", "NaN", "not a number"});
  rejected("onecoord.gml", edited("1.250000 103.810000", "1.25"),
           {"routeWaypoint[R1.WPT.11].geometry.pos", "1.25", "two numbers"});
  rejected("lat.gml", edited("1.250000 103.810000", "95.0 103.81"),
           {"routeWaypoint[R1.WPT.11].geometry.pos", "95.0", "latitude"});
  rejected("srs.gml",
           edited("gml:id=\"R1.WPT.11.PT\" srsName=\"EPSG:4326\"",
                  "gml:id=\"R1.WPT.11.PT\" srsName=\"EPSG:3395\""),
           {"srsName", "EPSG:3395"});
  rejected("comma.gml",
           edited("<routeWaypointLegSafetyDepth>12.5<", "<routeWaypointLegSafetyDepth>12,5<"),
           {"routeWaypointLeg[R1.LEG.11].routeWaypointLegSafetyDepth", "12,5", "not a number"});
  rejected("negxtd.gml",
           edited("<routeWaypointLegPortXTDL>460.0<", "<routeWaypointLegPortXTDL>-460<"),
           {"routeWaypointLeg[R1.LEG.11].routeWaypointLegPortXTDL", "-460"});
  rejected("geometry.gml",
           edited("<routeWaypointLegGeometryType>2<", "<routeWaypointLegGeometryType>3<"),
           {"routeWaypointLegGeometryType", "3", "Loxodrome"});
  rejected("legref.gml", edited("xlink:href=\"#R1.LEG.12\"", "xlink:href=\"#R1.LEG.99\""),
           {"routeWaypoint[R1.WPT.12].routeWaypointLeg", "#R1.LEG.99"});
  rejected("dupid.gml",
           edited("<routeWaypointID>11</routeWaypointID>", "<routeWaypointID>10</routeWaypointID>"),
           {"routeWaypointID", "10", "used twice"});
  rejected(
      "id.gml",
      edited("<routeWaypointID>11</routeWaypointID>", "<routeWaypointID>1.5</routeWaypointID>"),
      {"routeWaypoint[R1.WPT.11].routeWaypointID", "1.5", "positive integer"});
  rejected("eta.gml", edited("2026-12-15T08:28:00Z", "half past eight"),
           {"routeScheduleElementETA", "half past eight", "ISO 8601"});
  rejected("schedwp.gml",
           edited("<routeWaypointId>12</routeWaypointId>", "<routeWaypointId>7</routeWaypointId>"),
           {"routeScheduleElement[R1.SCHED.1.CAL.3].routeWaypointId", "7"});
  std::string no_route = edited("<S421:route gml:id=\"R1\">", "<S421:notaroute gml:id=\"R1\">");
  no_route.replace(no_route.find("</S421:route>"), 13, "</S421:notaroute>");
  rejected("noroute.gml", no_route, {"no route feature"});
  EXPECT_ERROR(read_route_s421("/no/such/file.s421.gml"), InputError, "/no/such/file.s421.gml");
}

}  // namespace
}  // namespace dqsd::io
