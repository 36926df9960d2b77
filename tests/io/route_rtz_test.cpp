// RTZ routes: what route_rtz writes has the 1.2 schema's element names, order, attributes and
// ranges (checked here on libxml2's tree, independently of dqsd's reader), reads back to the same
// waypoints, legs (XTDs, safety contour and depth, speeds), times and speeds, and hand-written
// files in the layouts of 1.0 and 1.1 still read.
#include "dqsd/io/route_rtz.hpp"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/scenario.hpp"
#include "expect_error.hpp"
#include "test_routes.hpp"

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / "dqsd_rtz_test";
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return (d / name).string();
}

std::vector<std::string> element_children(const xmlNode* n) {
  std::vector<std::string> out;
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) out.emplace_back(reinterpret_cast<const char*>(c->name));
  }
  return out;
}

std::string attr(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

const xmlNode* child(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(c->name)) == name)
      return c;
  }
  return nullptr;
}

TEST(Rtz, WrittenRouteHasTheSchemasElementsInOrderAndReadsBack) {
  const world::World w(read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml"));
  const plan::Trajectory route = dqsd::testing::l_shaped_route();
  RtzOptions o;
  o.route_name = "test <route> & co";  // escaped by the writer
  o.vessel_name = "esso-osaka";
  o.vessel_mmsi = 563000100;
  o.departure_unix_s = 1797370200.0;  // 2026-12-15T21:30:00Z
  const std::string text = route_rtz(w, route, o);
  const std::string path = write_temp("written.rtz", text);

  // The schema's structure, on libxml2's own tree.
  std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), "x.rtz", nullptr, 0), &xmlFreeDoc);
  ASSERT_TRUE(doc);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "route");
  ASSERT_TRUE(root->ns);
  EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.cirm.org/RTZ/1/2");
  EXPECT_EQ(attr(root, "version"), "1.2");
  EXPECT_EQ(element_children(root),
            (std::vector<std::string>{"routeInfo", "waypoints", "schedules"}));
  const xmlNode* info = child(root, "routeInfo");
  EXPECT_EQ(attr(info, "routeName"), o.route_name);
  EXPECT_EQ(attr(info, "vesselName"), "esso-osaka");
  EXPECT_EQ(attr(info, "vesselMMSI"), "563000100");
  const xmlNode* wps = child(root, "waypoints");
  const std::vector<plan::LegWaypoint> expected =
      plan::leg_waypoints(route, w.scenario().own.ship.particulars.length_m);
  ASSERT_GE(expected.size(), 3u);  // start, the turn, end
  int index = 0;
  for (const xmlNode* wp = wps->children; wp; wp = wp->next) {
    if (wp->type != XML_ELEMENT_NODE) continue;
    EXPECT_STREQ(reinterpret_cast<const char*>(wp->name), "waypoint");
    EXPECT_EQ(attr(wp, "id"), std::to_string(index + 1));
    const double radius = std::stod(attr(wp, "radius"));
    EXPECT_GE(radius, 0.0);
    EXPECT_LE(radius, 5.0);
    const std::vector<std::string> parts = index == 0 ? std::vector<std::string>{"position"}
                                                      : std::vector<std::string>{"position", "leg"};
    EXPECT_EQ(element_children(wp), parts);
    const xmlNode* pos = child(wp, "position");
    const world::GeoPoint g =
        w.scenario().projection.to_geo(expected[static_cast<std::size_t>(index)].p_W);
    EXPECT_NEAR(std::stod(attr(pos, "lat")), g.lat_deg, 1e-8);
    EXPECT_NEAR(std::stod(attr(pos, "lon")), g.lon_deg, 1e-8);
    if (const xmlNode* leg = child(wp, "leg")) {
      EXPECT_EQ(attr(leg, "geometryType"), "Loxodrome");
      for (const char* xtd : {"starboardXTD", "portsideXTD"}) {
        const double v = std::stod(attr(leg, xtd));
        EXPECT_GT(v, 0.0) << xtd;
        EXPECT_LT(v, 10.0) << xtd;
      }
      EXPECT_NEAR(std::stod(attr(leg, "speedMax")), 6.0 / dqsd::units::kKnot_mps, 0.05);
      // The 1.2 extensions: the own ship's safety depth (metres), rounded up to 0.1 m.
      const double sd = world::safety_depth_m(w.scenario().own);
      for (const char* depth : {"safetyContour", "safetyDepth"}) {
        const double v = std::stod(attr(leg, depth));
        EXPECT_GE(v, sd) << depth;
        EXPECT_LT(v, sd + 0.1 + 1e-9) << depth;
      }
    }
    ++index;
  }
  EXPECT_EQ(index, static_cast<int>(expected.size()));
  // The quarter circle's radius, 900 m = 0.486 nm, on the turn's waypoint (to a ship length's
  // window).
  const xmlNode* turn = wps->children;
  while (turn && (turn->type != XML_ELEMENT_NODE || attr(turn, "id") != "2")) turn = turn->next;
  ASSERT_TRUE(turn);
  EXPECT_NEAR(std::stod(attr(turn, "radius")), 900.0 / dqsd::units::kNauticalMile_m, 0.05);
  const xmlNode* schedule = child(child(root, "schedules"), "schedule");
  ASSERT_TRUE(schedule);
  EXPECT_EQ(element_children(schedule), std::vector<std::string>{"calculated"});

  // Read back by dqsd's reader: the same waypoints, legs, times and speeds.
  const std::vector<RouteWaypoint> back = read_route_rtz(path);
  ASSERT_EQ(back.size(), expected.size());
  const RoutePlan plan = route_plan(w, route, o);
  ASSERT_EQ(plan.waypoints.size(), back.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(back[i].leg.has_value(), i > 0);
    if (i == 0) continue;
    const RouteLeg &a = *plan.waypoints[i].leg, &b = *back[i].leg;
    ASSERT_TRUE(a.starboard_xtd_m && b.starboard_xtd_m && b.port_xtd_m);
    // Written in nm to 3 decimals: 0.0005 nm = 0.93 m.
    EXPECT_NEAR(*b.starboard_xtd_m, *a.starboard_xtd_m, 0.93);
    EXPECT_NEAR(*b.port_xtd_m, *a.port_xtd_m, 0.93);
    EXPECT_NEAR(*b.safety_contour_m, *a.safety_contour_m, 0.1);
    EXPECT_NEAR(*b.safety_depth_m, *a.safety_depth_m, 0.1);
    EXPECT_NEAR(*b.speed_min_kn, *a.speed_min_kn, 0.05);
    EXPECT_NEAR(*b.speed_max_kn, *a.speed_max_kn, 0.05);
    EXPECT_EQ(b.geometry, "Loxodrome");
  }
  for (std::size_t i = 0; i < back.size(); ++i) {
    const world::GeoPoint g = w.scenario().projection.to_geo(expected[i].p_W);
    EXPECT_NEAR(back[i].position.lat_deg, g.lat_deg, 1e-8);
    EXPECT_NEAR(back[i].position.lon_deg, g.lon_deg, 1e-8);
    ASSERT_TRUE(back[i].eta_unix_s);
    EXPECT_NEAR(*back[i].eta_unix_s, o.departure_unix_s + expected[i].t_s,
                0.5);  // written to the second
    ASSERT_TRUE(back[i].speed_kn);
    EXPECT_NEAR(*back[i].speed_kn, expected[i].speed_mps / dqsd::units::kKnot_mps, 0.05);
  }
  EXPECT_EQ(iso8601_utc(o.departure_unix_s), "2026-12-15T21:30:00Z");
}

TEST(Rtz, AHandWrittenFileInTheStandardsLayoutReads) {
  const std::vector<RouteWaypoint> r =
      read_route_rtz(std::string(DQSD_TEST_DATA) + "/rtz/hand-written-1.1.rtz");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].name, "Start");
  EXPECT_DOUBLE_EQ(r[1].position.lat_deg, 1.25);
  EXPECT_DOUBLE_EQ(r[1].position.lon_deg, 103.81);
  EXPECT_DOUBLE_EQ(*r[1].radius_nm, 0.8);
  EXPECT_FALSE(r[0].radius_nm);  // the default waypoint's radius is not copied in
  // The calculated schedule is preferred to the manual one.
  EXPECT_DOUBLE_EQ(*r[0].eta_unix_s, *parse_iso8601_utc("2026-12-15T08:00:00Z"));
  EXPECT_DOUBLE_EQ(*r[2].eta_unix_s, *parse_iso8601_utc("2026-12-15T08:56:00Z"));
  EXPECT_DOUBLE_EQ(*r[0].speed_kn, 12.0);
  EXPECT_FALSE(r[2].speed_kn);
  // The legs as written (the default waypoint's leg is not copied in).
  EXPECT_FALSE(r[0].leg);
  ASSERT_TRUE(r[1].leg);
  EXPECT_NEAR(*r[1].leg->starboard_xtd_m, 0.3 * dqsd::units::kNauticalMile_m, 1e-9);
  EXPECT_NEAR(*r[1].leg->port_xtd_m, 0.25 * dqsd::units::kNauticalMile_m, 1e-9);
  EXPECT_DOUBLE_EQ(*r[1].leg->speed_min_kn, 10.0);
  EXPECT_DOUBLE_EQ(*r[1].leg->speed_max_kn, 12.0);
  EXPECT_FALSE(r[1].leg->safety_contour_m);  // not in 1.1
  ASSERT_TRUE(r[2].leg);
  EXPECT_EQ(r[2].leg->geometry, "Orthodrome");
  EXPECT_FALSE(r[2].leg->starboard_xtd_m);
}

TEST(Rtz, Rtz10AndRtz12FilesRead) {
  // RTZ 1.0 (its namespace, no schedules) and 1.2 with the leg extensions, written by hand.
  const std::string v10 = write_temp(
      "v10.rtz",
      "<?xml version=\"1.0\"?>\n<route xmlns=\"http://www.cirm.org/RTZ/1/0\" version=\"1.0\">\n"
      "<routeInfo routeName=\"old\"/>\n<waypoints>\n"
      "<waypoint id=\"1\" name=\"A\"><position lat=\"1.2\" lon=\"103.8\"/></waypoint>\n"
      "<waypoint id=\"2\" name=\"B\"><position lat=\"1.3\" lon=\"103.8\"/>"
      "<leg starboardXTD=\"0.1\" portsideXTD=\"0.2\"/></waypoint>\n"
      "</waypoints></route>\n");
  const std::vector<RouteWaypoint> a = read_route_rtz(v10);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].name, "B");
  EXPECT_DOUBLE_EQ(a[1].position.lat_deg, 1.3);
  EXPECT_NEAR(*a[1].leg->port_xtd_m, 0.2 * dqsd::units::kNauticalMile_m, 1e-9);
  EXPECT_FALSE(a[1].eta_unix_s);
  const std::string v12 = write_temp(
      "v12.rtz",
      "<?xml version=\"1.0\"?>\n<route xmlns=\"http://www.cirm.org/RTZ/1/2\" version=\"1.2\">\n"
      "<routeInfo routeName=\"new\"/>\n<waypoints>\n"
      "<waypoint id=\"1\"><position lat=\"1.2\" lon=\"103.8\"/></waypoint>\n"
      "<waypoint id=\"2\"><position lat=\"1.3\" lon=\"103.8\"/>"
      "<leg starboardXTD=\"0.2\" portsideXTD=\"0.1\" safetyContour=\"30.0\" safetyDepth=\"35.5\" "
      "geometryType=\"Orthodrome\" speedMin=\"13\" speedMax=\"15\" draughtForward=\"6.27\" "
      "staticUKC=\"8.0\"/></waypoint>\n</waypoints></route>\n");
  const std::vector<RouteWaypoint> b = read_route_rtz(v12);
  ASSERT_TRUE(b[1].leg);
  EXPECT_DOUBLE_EQ(*b[1].leg->safety_contour_m, 30.0);
  EXPECT_DOUBLE_EQ(*b[1].leg->safety_depth_m, 35.5);
  EXPECT_DOUBLE_EQ(*b[1].leg->speed_min_kn, 13.0);
  EXPECT_DOUBLE_EQ(*b[1].leg->speed_max_kn, 15.0);
  EXPECT_EQ(b[1].leg->geometry, "Orthodrome");
}

TEST(Rtz, BadFilesAreInputErrorsNamingTheElement) {
  const auto rejected = [](const std::string& name, const std::string& text,
                           std::initializer_list<const char*> fragments) {
    const std::string path = write_temp(name, text);
    try {
      read_route_rtz(path);
      ADD_FAILURE() << "accepted: " << name;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      for (const char* f : fragments) EXPECT_NE(what.find(f), std::string::npos) << what;
    }
  };
  const std::string head =
      "<?xml version=\"1.0\"?>\n<route xmlns=\"http://www.cirm.org/RTZ/1/1\" version=\"1.1\">\n"
      "<routeInfo routeName=\"x\"/>\n<waypoints>\n";
  const std::string wp1 = "<waypoint id=\"1\"><position lat=\"1.2\" lon=\"103.8\"/></waypoint>\n";
  const std::string wp2 = "<waypoint id=\"2\"><position lat=\"1.3\" lon=\"103.8\"/></waypoint>\n";
  rejected("notxml.rtz", "this is not <xml", {"well-formed"});
  rejected("gpx.rtz", "<?xml version=\"1.0\"?><gpx/>", {"<route>"});
  rejected("one.rtz", head + wp1 + "</waypoints></route>", {"at least two waypoints"});
  rejected(
      "lat.rtz",
      head + wp1 +
          "<waypoint id=\"2\"><position lat=\"95\" lon=\"103.8\"/></waypoint></waypoints></route>",
      {"position.lat", "95"});
  rejected(
      "noid.rtz",
      head + wp1 + "<waypoint><position lat=\"1.3\" lon=\"103.8\"/></waypoint></waypoints></route>",
      {"waypoint.id", "missing"});
  rejected("dup.rtz", head + wp1 + wp1 + "</waypoints></route>", {"waypoint.id", "used twice"});
  rejected(
      "sched.rtz",
      head + wp1 + wp2 +
          "</waypoints><schedules><schedule id=\"1\"><calculated><scheduleElement waypointId=\"7\" "
          "eta=\"2026-12-15T08:00:00Z\"/></calculated></schedule></schedules></route>",
      {"scheduleElement.waypointId", "7"});
  rejected(
      "eta.rtz",
      head + wp1 + wp2 +
          "</waypoints><schedules><schedule id=\"1\"><calculated><scheduleElement waypointId=\"1\" "
          "eta=\"tomorrow\"/></calculated></schedule></schedules></route>",
      {"scheduleElement.eta", "tomorrow"});
  const std::string leg_head =
      head + wp1 + "<waypoint id=\"2\"><position lat=\"1.3\" lon=\"103.8\"/>";
  rejected("contour.rtz", leg_head + "<leg safetyContour=\"deep\"/></waypoint></waypoints></route>",
           {"leg.safetyContour", "deep", "not a number"});
  rejected("nan.rtz", leg_head + "<leg starboardXTD=\"NaN\"/></waypoint></waypoints></route>",
           {"leg.starboardXTD", "NaN"});
  rejected("negdepth.rtz", leg_head + "<leg safetyDepth=\"-3\"/></waypoint></waypoints></route>",
           {"leg.safetyDepth", "-3"});
  rejected("geom.rtz", leg_head + "<leg geometryType=\"Spiral\"/></waypoint></waypoints></route>",
           {"leg.geometryType", "Spiral"});
  EXPECT_ERROR(read_route_rtz("/no/such/file.rtz"), InputError, "/no/such/file.rtz");
}

}  // namespace
}  // namespace dqsd::io
