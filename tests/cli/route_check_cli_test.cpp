// Routeing objects and the ECDIS route check through the dqsd executable (issue #29): dqsd inspect
// counts them, dqsd inspect --route and dqsd colregs check hand-written routes that break each
// rule, dqsd plan --json reports the same check as inspect --route of the route it wrote, and bad
// orientations exit with 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using dqsd::testing::run_dqsd;

const std::string kTss = std::string(DQSD_MAPS) + "/strait-crossing-tss-s57.yaml";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dqsd_route_check_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// An RTZ 1.1 route through (lat, lon) waypoints, written as a navigator would enter it.
std::string write_rtz(const fs::path& dir, const std::string& name,
                      const std::vector<std::pair<double, double>>& wps) {
  const fs::path p = dir / (name + ".rtz");
  std::ofstream f(p);
  f << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<route xmlns=\"http://www.cirm.org/RTZ/1/1\" version=\"1.1\">\n"
    << "  <routeInfo routeName=\"" << name << "\"/>\n  <waypoints>\n";
  for (std::size_t i = 0; i < wps.size(); ++i) {
    f << "    <waypoint id=\"" << i + 1 << "\"><position lat=\"" << wps[i].first << "\" lon=\""
      << wps[i].second << "\"/></waypoint>\n";
  }
  f << "  </waypoints>\n</route>\n";
  return p.string();
}

std::map<std::string, int> counts_of(const nlohmann::json& route_check) {
  std::map<std::string, int> out;
  for (const auto& [k, v] : route_check["counts"].items()) out[k] = v.get<int>();
  return out;
}

TEST(CliRouteCheck, InspectCountsTheCellsRouteingObjects) {
  // charts/make_strait_tss_s57.py wrote two TSSLPT, one TSEZNE and one FAIRWY into the cell.
  const auto r = run_dqsd("inspect " + kTss + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["routeing"]["tss_lane"], 2);
  EXPECT_EQ(j["routeing"]["separation_zone"], 1);
  EXPECT_EQ(j["routeing"]["fairway"], 1);
  EXPECT_EQ(j["routeing"].size(), 3u);
  EXPECT_EQ(j["chart"]["routeing_features"], 4);
  // Not obstacles: the same land, shoal and restricted polygons as the cell without them.
  const auto plain = nlohmann::json::parse(
      run_dqsd("inspect " + std::string(DQSD_MAPS) + "/strait-crossing-s57.yaml --json").out);
  EXPECT_EQ(j["polygons"], plain["polygons"]);
  EXPECT_TRUE(plain["routeing"].empty());
  const auto text = run_dqsd("inspect " + kTss);
  EXPECT_NE(text.out.find("routeing objects (not obstacles): 4"), std::string::npos) << text.out;
}

// The cell's scheme (make_strait_tss_s57.py): lanes between 103.83 and 103.88 E, eastbound (090)
// at 1.1800-1.1975 N, westbound (270) at 1.2025-1.2200 N, the separation zone between them; a
// two-way fairway on axis 090 at 103.92-104.02 E, 1.182-1.218 N (centreline 1.200 N); the
// anchorage (restricted) at 1.1765-1.1891 N, 104.025-104.052 E; the middle bank (shoal) at
// 1.2015-1.2133 N, 103.892-103.906 E.
TEST(CliRouteCheck, HandWrittenRoutesThatBreakEachRuleAndOneThatBreaksNone) {
  const fs::path dir = temp_dir("rules");
  struct Case {
    std::string name;
    std::vector<std::pair<double, double>> wps;
    std::map<std::string, int> expected;  // the checks that fail; every other count is 0
  };
  const std::vector<Case> cases = {
      // East at 1.192 N: in the eastbound lane, then on the fairway's starboard (southern) half.
      {"lawful", {{1.192, 103.80}, {1.192, 104.10}}, {}},
      // The same line sailed west: the wrong way in the eastbound lane, and the fairway's port
      // half (for a westbound ship the starboard half is the northern one).
      {"westbound",
       {{1.192, 104.10}, {1.192, 103.80}},
       {{"wrong_way_in_lane", 1}, {"port_side_of_fairway", 1}}},
      // East at 1.2005 N: along the separation zone, and north of the fairway's centreline.
      {"zone",
       {{1.2005, 103.80}, {1.2005, 104.10}},
       {{"in_separation_zone", 1}, {"port_side_of_fairway", 1}}},
      // Across the fairway on course 045 (as far north as east): 45° to its axis.
      {"oblique", {{1.190, 103.93}, {1.210, 103.95}}, {{"crossing_angle", 1}}},
      // Over the middle bank, clear of the scheme and the fairway.
      {"bank", {{1.195, 103.899}, {1.220, 103.899}}, {{"safety_contour_crossed", 1}}},
      // Through the anchorage, east of the fairway.
      {"anchorage", {{1.183, 104.022}, {1.183, 104.060}}, {{"specified_area_entered", 1}}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string rtz = write_rtz(dir, c.name, c.wps);
    const auto r = run_dqsd("inspect " + kTss + " --route " + rtz + " --json", false);
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    const auto counts = counts_of(j["route_check"]);
    ASSERT_EQ(counts.size(), 6u);
    for (const auto& [check, n] : counts) {
      const auto e = c.expected.find(check);
      EXPECT_EQ(n, e == c.expected.end() ? 0 : e->second) << check;
    }
    EXPECT_EQ(j["route_check"]["legs_checked"], 1);
    EXPECT_EQ(j["route_check"]["failed_legs"], c.expected.empty() ? 0 : 1);
  }
  // The lawful route: 5 km in the eastbound lane (103.83-103.88 E at 1.192 N is 0.05° of
  // longitude, 5.565 km), all of it lawful, and 11.13 km in the fairway (0.10°), all starboard.
  const auto lawful = nlohmann::json::parse(
      run_dqsd("inspect " + kTss + " --route " + (dir / "lawful.rtz").string() + " --json", false)
          .out)["route_check"];
  EXPECT_NEAR(lawful["lane_length_m"].get<double>(), 0.05 * 111320.0, 0.005 * 5566.0);
  EXPECT_DOUBLE_EQ(lawful["lane_lawful_length_m"].get<double>(),
                   lawful["lane_length_m"].get<double>());
  EXPECT_NEAR(lawful["fairway_length_m"].get<double>(), 0.10 * 111320.0, 0.005 * 11132.0);
  EXPECT_DOUBLE_EQ(lawful["fairway_starboard_length_m"].get<double>(),
                   lawful["fairway_length_m"].get<double>());
  // The text report names the leg, the rule broken and the area (the cell's LNAM).
  const auto text =
      run_dqsd("inspect " + kTss + " --route " + (dir / "westbound.rtz").string(), false);
  EXPECT_NE(text.out.find("leg 0 (course "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("wrong_way_in_lane in tss_lane 'TSSLPT:"), std::string::npos) << text.out;
}

TEST(CliRouteCheck, PlanReportsTheCheckOfTheRouteItWroteAndColregsAgrees) {
  const std::string out = (temp_dir("plan") / "run").string();
  const auto p = run_dqsd(
      "plan " + kTss + " --iterations 3000 --no-smooth --no-track --json --out " + out, false);
  ASSERT_EQ(p.code, 0) << p.out;
  const auto planned = nlohmann::json::parse(p.out);
  ASSERT_TRUE(planned.contains("route_check"));
  const auto& rc = planned["route_check"];
  EXPECT_GE(rc["legs_checked"].get<int>(), 1);
  EXPECT_EQ(rc["legs"].size(), rc["legs_checked"].get<std::size_t>());
  for (const char* route : {"/route.geojson", "/route.rtz"}) {
    SCOPED_TRACE(route);
    const auto i = nlohmann::json::parse(
        run_dqsd("inspect " + kTss + " --route " + out + route + " --json", false).out);
    EXPECT_EQ(counts_of(i["route_check"]), counts_of(rc));
  }
  const auto c = nlohmann::json::parse(
      run_dqsd("colregs " + out + "/route.geojson --scenario " + kTss + " --json", false).out);
  EXPECT_EQ(counts_of(c["route_check"]), counts_of(rc));
}

TEST(CliRouteCheck, AnOrientationOutsideZeroTo360ExitsWith2NamingTheFileAndFeature) {
  const fs::path dir = temp_dir("orientation");
  for (const char* bad : {"360", "-1", "\"east\""}) {
    SCOPED_TRACE(bad);
    std::ofstream(dir / "tss.geojson")
        << R"({"type": "FeatureCollection", "features": [{"type": "Feature", "id": "lane-a",
              "properties": {"kind": "tss_lane", "orientation_deg": )"
        << bad << R"(}, "geometry": {"type": "Polygon", "coordinates":
              [[[103.83, 1.18], [103.88, 1.18], [103.88, 1.19], [103.83, 1.19], [103.83, 1.18]]]}}]})";
    std::ofstream(dir / "s.yaml") << "name: t\nrouteing: tss.geojson\n"
                                  << "own_ship: {preset: esso-osaka, start: {lat: 1.2, lon: "
                                     "103.8, heading_deg: 90, speed_kn: 12}}\n"
                                  << "goal: {lat: 1.2, lon: 103.9, radius_m: 500}\n";
    const auto r = run_dqsd("inspect " + (dir / "s.yaml").string());
    EXPECT_EQ(r.code, 2) << r.out;
    for (const char* s :
         {"tss.geojson", "features[0].properties.orientation_deg", "lane-a", "[0, 360)"}) {
      EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
    }
  }
}

TEST(CliRouteCheck, ALaneWithoutAnOrientationIsNamedInAWarningAndMayOnlyBeCrossed) {
  // A GeoJSON dataset read through GDAL with a layers: mapping (GDAL names its layer "tss"): a
  // rock, and a lane without the orientation field.
  const fs::path dir = temp_dir("warning");
  std::ofstream(dir / "tss.geojson")
      << R"({"type": "FeatureCollection", "name": "tss", "features": [
  {"type": "Feature", "properties": {"type": "rock"}, "geometry": {"type": "Polygon", "coordinates":
    [[[103.95, 1.25], [103.96, 1.25], [103.96, 1.26], [103.95, 1.26], [103.95, 1.25]]]}},
  {"type": "Feature", "properties": {"type": "lane"}, "geometry": {"type": "Polygon", "coordinates":
    [[[103.83, 1.18], [103.88, 1.18], [103.88, 1.19], [103.83, 1.19], [103.83, 1.18]]]}}]})";
  std::ofstream(dir / "s.yaml")
      << "name: t\nmap: tss.geojson\n"
      << "layers: [{layer: tss, kind: land, where: \"type = 'rock'\"}, "
         "{layer: tss, kind: tss_lane, where: \"type = 'lane'\"}]\n"
      << "own_ship: {preset: esso-osaka, start: {lat: 1.2, lon: 103.8, heading_deg: 90, "
         "speed_kn: 12}}\n"
      << "goal: {lat: 1.2, lon: 103.9, radius_m: 500}\n";
  const auto r = run_dqsd("inspect " + (dir / "s.yaml").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* s : {"warning: ", "tss.geojson", "has no ORIENT", "may only be crossed"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  // Along it (east at 1.185 N): a crossing-angle finding; across it (north): none.
  const std::string along = write_rtz(dir, "along", {{1.185, 103.80}, {1.185, 103.90}});
  const std::string across = write_rtz(dir, "across", {{1.17, 103.85}, {1.20, 103.85}});
  const auto a = nlohmann::json::parse(
      run_dqsd("inspect " + (dir / "s.yaml").string() + " --route " + along + " --json", false)
          .out);
  EXPECT_EQ(counts_of(a["route_check"])["crossing_angle"], 1);
  const auto c = nlohmann::json::parse(
      run_dqsd("inspect " + (dir / "s.yaml").string() + " --route " + across + " --json", false)
          .out);
  EXPECT_EQ(c["route_check"]["failed_legs"], 0);
}

// Rules 9 and 10 in the planner (issue #29 items 2, 3): the planned routes keep the floors on the
// shipped schemes (seed 1, 3000 iterations): no metre in a separation zone, at least 95 % of the
// length in lanes lawful, at least 90 % of the length in a fairway on its starboard half. At the
// commit before the planner used the lanes, the first sailed 1 554 m along the separation zone.
TEST(CliRouteCheck, PlannedRoutesKeepTheLanesAndTheFairwaysStarboardHalf) {
  for (const std::string& scenario : {kTss, std::string(DQSD_MAPS) + "/narrow-channel.yaml"}) {
    SCOPED_TRACE(scenario);
    const std::string out = (temp_dir("floors") / fs::path(scenario).stem()).string();
    const auto p =
        run_dqsd("plan " + scenario +
                     " --seed 1 --iterations 3000 --no-smooth --no-track --json --out " + out,
                 false);
    ASSERT_EQ(p.code, 0) << p.out;
    const auto rc = nlohmann::json::parse(p.out)["route_check"];
    EXPECT_EQ(rc["separation_zone_length_m"].get<double>(), 0.0);
    EXPECT_GE(rc["lane_lawful_length_m"].get<double>(), 0.95 * rc["lane_length_m"].get<double>());
    EXPECT_GT(rc["fairway_length_m"].get<double>(), 1000.0);  // it does sail the fairway
    EXPECT_GE(rc["fairway_starboard_length_m"].get<double>(),
              0.90 * rc["fairway_length_m"].get<double>());
    EXPECT_EQ(rc["counts"]["wrong_way_in_lane"], 0);
  }
}

}  // namespace
