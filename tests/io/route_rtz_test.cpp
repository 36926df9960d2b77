// RTZ 1.1 routes: what route_rtz writes has the schema's element names, order, attributes and
// ranges (checked here on libxml2's tree, independently of dqsd's reader), reads back to the same
// waypoints, times and speeds, and a hand-written file in the standard's layout reads.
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
#include "expect_error.hpp"

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / "dqsd_rtz_test";
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return (d / name).string();
}

/// An L-shaped route sailed at 6 m/s: 3 km north, a quarter circle of 900 m radius to starboard,
/// 3 km east; knots every 10 s with heading and speed.
plan::Trajectory l_shaped_route() {
  plan::Trajectory t;
  const double V = 6.0, R = 900.0;
  double s = 0.0;
  const double s1 = 3000.0, s2 = s1 + 0.5 * dqsd::units::kPi * R, s3 = s2 + 3000.0;
  for (double time = 0.0; s <= s3; time += 10.0, s = V * time) {
    plan::TrajectoryPoint k;
    k.state.t_s = time;
    k.state.u_mps = V;
    if (s <= s1) {
      k.state.x_W_m = s;
      k.state.psi_rad = 0.0;
    } else if (s <= s2) {
      const double a = (s - s1) / R;
      k.state.x_W_m = s1 + R * std::sin(a);
      k.state.y_W_m = R * (1.0 - std::cos(a));
      k.state.psi_rad = a;
    } else {
      k.state.x_W_m = s1 + R;
      k.state.y_W_m = R + (s - s2);
      k.state.psi_rad = 0.5 * dqsd::units::kPi;
    }
    t.push_back(k);
  }
  return t;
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
  const plan::Trajectory route = l_shaped_route();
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
  EXPECT_STREQ(reinterpret_cast<const char*>(root->ns->href), "http://www.cirm.org/RTZ/1/1");
  EXPECT_EQ(attr(root, "version"), "1.1");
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

  // Read back by dqsd's reader: the same waypoints, times and speeds.
  const std::vector<RouteWaypoint> back = read_route_rtz(path);
  ASSERT_EQ(back.size(), expected.size());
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
  EXPECT_ERROR(read_route_rtz("/no/such/file.rtz"), InputError, "/no/such/file.rtz");
}

}  // namespace
}  // namespace dqsd::io
