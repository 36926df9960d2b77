// DNV maritime-schema traffic situations (io/traffic_situation.hpp): what the reader builds, the
// Imazu problems in both formats, bad input by JSON pointer, and the situation output layout.
#include "dqsd/io/traffic_situation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace {

using dqsd::io::InputError;
using nlohmann::json;
constexpr double kKnot = dqsd::units::kKnot_mps;

/// A situation of our own: an own ship sailing south-west, a crossing target with a two-leg route
/// (the second leg's speed given both as leg.sog and as leg.data.sog, which takes priority), and
/// a target with one waypoint at its start (constant course).
json situation() {
  return json::parse(R"({
    "version": "0.2.0",
    "title": "test crossing",
    "startTime": "2025-06-15T08:30:00Z",
    "ownShip": {
      "static": {"id": 1, "mmsi": 219000606, "name": "OWN",
                 "dimensions": {"length": 180.0, "width": 32.0, "draught": 11.0}},
      "initial": {"position": {"lat": 58.60, "lon": 10.60}, "sog": 12.0, "cog": 199.0,
                  "heading": 200.0, "navStatus": "Under way using engine"},
      "waypoints": [{"position": {"lat": 58.60, "lon": 10.60}},
                    {"position": {"lat": 58.50, "lon": 10.55}, "turnRadius": 0.3,
                     "leg": {"starboardXtd": 0.1, "portsideXtd": 0.1, "data": {"sog": {"value": 10.0}}}},
                    {"position": {"lat": 58.40, "lon": 10.50}, "leg": {"sog": 9.0}}]
    },
    "targetShips": [
      {"static": {"id": 7, "name": "CROSSER", "dimensions": {"a": 110.0, "b": 40.0, "c": 12.0, "d": 12.0}},
       "initial": {"position": {"lat": 58.52, "lon": 10.45}, "sog": 14.0, "cog": 100.0, "heading": 100.0},
       "waypoints": [{"position": {"lat": 58.52, "lon": 10.45}},
                     {"position": {"lat": 58.51, "lon": 10.60}, "leg": {"sog": 14.0}},
                     {"position": {"lat": 58.45, "lon": 10.70},
                      "leg": {"sog": 6.0, "data": {"sog": {"value": 8.0, "interpMethod": "linear"}}}}]},
      {"static": {"id": 8},
       "initial": {"position": {"lat": 58.45, "lon": 10.40}, "sog": 5.0, "cog": 45.0},
       "waypoints": [{"position": {"lat": 58.45, "lon": 10.40}}]}
    ]
  })");
}

dqsd::io::TrafficSituation read(const json& j) {
  return dqsd::io::read_traffic_situation_text(j.dump(), "test.json");
}

bool any_note(const std::vector<std::string>& notes, const std::string& part) {
  for (const auto& n : notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

TEST(TrafficSituation, BuildsTheOwnShipGoalAndTargetRoutes) {
  const dqsd::io::TrafficSituation s = read(situation());
  const dqsd::smooth::Problem& sc = s.problem;
  EXPECT_EQ(sc.name, "test crossing");
  ASSERT_TRUE(sc.time_unix_s);
  EXPECT_DOUBLE_EQ(*sc.time_unix_s, 1749976200.0);                  // 2025-06-15T08:30:00Z
  EXPECT_NEAR(sc.own.start_W.norm(), 0.0, 1e-6);                    // the origin: the own start
  EXPECT_NEAR(sc.own.heading_rad, dqsd::units::deg(200.0), 1e-12);  // heading, not cog
  EXPECT_NEAR(sc.own.speed_mps, 12.0 * kKnot, 1e-12);
  EXPECT_EQ(sc.own.mmsi, 219000606u);
  // The goal: the last waypoint, 0.2° of latitude south (about 22.3 km) and 0.1° of longitude
  // west (about 5.8 km at 58.5° N).
  EXPECT_NEAR(sc.goal.p_W.x(), -0.2 * 111400.0, 0.01 * 22280.0);
  EXPECT_NEAR(sc.goal.p_W.y(), -0.1 * 111400.0 * std::cos(dqsd::units::deg(58.5)), 0.01 * 5820.0);
  EXPECT_GT(sc.goal.radius_m, 0.0);
  // The preset nearest 180 m, named in a note with the situation's dimensions.
  EXPECT_TRUE(any_note(s.notes, "length 180.0 m")) << s.notes.front();
  EXPECT_TRUE(any_note(s.notes, "the preset nearest in length"));
  EXPECT_TRUE(any_note(s.notes, "1 intermediate own waypoint"));

  ASSERT_EQ(sc.targets.size(), 2u);
  const auto& t = sc.targets[0];
  EXPECT_EQ(t.id, "7");
  EXPECT_DOUBLE_EQ(t.length_m, 150.0);  // a + b
  EXPECT_DOUBLE_EQ(t.beam_m, 24.0);     // c + d
  ASSERT_EQ(t.behaviour.kind, dqsd::world::BehaviourKind::route);
  ASSERT_EQ(t.behaviour.route.size(), 3u);  // the initial position is the first waypoint
  EXPECT_NEAR(t.behaviour.route[0].speed_mps, 14.0 * kKnot, 1e-12);
  EXPECT_NEAR(t.behaviour.route[1].speed_mps, 8.0 * kKnot, 1e-12);  // data.sog over leg.sog
  EXPECT_NEAR(t.behaviour.route[2].speed_mps, 8.0 * kKnot, 1e-12);  // the arriving leg's
  EXPECT_NEAR((t.behaviour.route[0].p_W - t.start_W).norm(), 0.0, 1e-9);
  const Eigen::Vector2d d = t.behaviour.route[1].p_W - t.behaviour.route[0].p_W;
  EXPECT_NEAR(t.course_rad, std::atan2(d.y(), d.x()), 1e-12);
  // The planner's prediction follows the legs at their speeds: at waypoint 1 after the first leg
  // at 14 kn, then 10 minutes along the second leg at 8 kn.
  const double t1 = d.norm() / (14.0 * kKnot);
  EXPECT_NEAR((t.at(t1).p_W - t.behaviour.route[1].p_W).norm(), 0.0, 1e-6);
  const Eigen::Vector2d leg2 = t.behaviour.route[2].p_W - t.behaviour.route[1].p_W;
  const dqsd::world::TargetPose later = t.at(t1 + 600.0);
  EXPECT_NEAR((later.p_W - t.behaviour.route[1].p_W).norm(), 8.0 * kKnot * 600.0, 1e-6);
  EXPECT_NEAR(later.psi_rad, std::atan2(leg2.y(), leg2.x()), 1e-9);
  EXPECT_NEAR(later.speed_mps, 8.0 * kKnot, 1e-12);
  const auto& k = sc.targets[1];  // one waypoint: constant course and speed, the default size
  EXPECT_EQ(k.behaviour.kind, dqsd::world::BehaviourKind::keep);
  EXPECT_NEAR(k.course_rad, dqsd::units::deg(45.0), 1e-12);
  EXPECT_NEAR(k.speed_mps, 5.0 * kKnot, 1e-12);
  EXPECT_TRUE(any_note(s.notes, "target 8: no length or width"));
}

TEST(TrafficSituation, WithoutInitialStartsAtTheFirstWaypointTowardTheNext) {
  json j = situation();
  j["ownShip"].erase("initial");
  j["ownShip"]["waypoints"][1]["leg"]["data"]["sog"]["value"] = 11.0;
  const dqsd::io::TrafficSituation s = read(j);
  const auto& sc = s.problem;
  const Eigen::Vector2d wp1 = sc.projection.to_local({58.50, 10.55});
  EXPECT_NEAR(sc.own.heading_rad, std::atan2(wp1.y(), wp1.x()), 1e-12);
  EXPECT_NEAR(sc.own.speed_mps, 11.0 * kKnot, 1e-12);  // the first leg's
  EXPECT_TRUE(any_note(s.notes, "no initial heading or cog"));
}

TEST(TrafficSituation, UnknownKeysAreAllowedByTheSchemaAndNoted) {
  json j = situation();
  j["ownShip"]["initial"]["rateOfTurn"] = 1.0;
  j["vendorData"] = {{"x", 1}};
  const dqsd::io::TrafficSituation s = read(j);
  EXPECT_TRUE(any_note(s.notes, "/ownShip/initial/rateOfTurn"));
  EXPECT_TRUE(any_note(s.notes, "/vendorData"));
}

struct BadCase {
  std::string name;
  std::function<void(json&)> edit;
  std::vector<const char*> says;
};

TEST(TrafficSituation, SchemaViolationsNameThePointerAndTheValue) {
  const std::vector<BadCase> cases = {
      {"missing version", [](json& j) { j.erase("version"); }, {"/version", "required"}},
      {"missing static id",
       [](json& j) { j["ownShip"]["static"].erase("id"); },
       {"/ownShip/static/id", "required"}},
      {"missing waypoints",
       [](json& j) { j["targetShips"][1].erase("waypoints"); },
       {"/targetShips/1/waypoints", "required"}},
      {"empty waypoints",
       [](json& j) { j["ownShip"]["waypoints"] = json::array(); },
       {"/ownShip/waypoints", "at least 1"}},
      {"sog a string",
       [](json& j) { j["ownShip"]["initial"]["sog"] = "fast"; },
       {"/ownShip/initial/sog", "\"fast\"", "expected a number"}},
      {"latitude out of range",
       [](json& j) { j["ownShip"]["waypoints"][2]["position"]["lat"] = 91.5; },
       {"/ownShip/waypoints/2/position/lat", "91.5", "[-90, 90]"}},
      {"latitude missing",
       [](json& j) { j["targetShips"][0]["initial"]["position"].erase("lat"); },
       {"/targetShips/0/initial/position/lat", "required"}},
      {"negative cog",
       [](json& j) { j["targetShips"][1]["initial"]["cog"] = -5; },
       {"/targetShips/1/initial/cog", "-5", "[0, 360]"}},
      {"fractional id",
       [](json& j) { j["targetShips"][0]["static"]["id"] = 1.5; },
       {"/targetShips/0/static/id", "1.5", "integer"}},
      {"zero length",
       [](json& j) { j["targetShips"][0]["static"]["dimensions"]["length"] = 0; },
       {"/targetShips/0/static/dimensions/length", "0", "(0,"}},
      {"bad start time",
       [](json& j) { j["startTime"] = "yesterday"; },
       {"/startTime", "yesterday"}},
      {"target too fast",
       [](json& j) { j["targetShips"][0]["initial"]["sog"] = 80.0; },
       {"/targetShips/0/initial/sog", "80", "50 kn"}},
      {"own ship too fast (dqsd's check)",
       [](json& j) { j["ownShip"]["initial"]["sog"] = 80.0; },
       {"/ownShip/initial/sog", "80", "own_ship.start.speed_kn"}},
      {"target leg too fast",
       [](json& j) { j["targetShips"][0]["waypoints"][1]["leg"]["sog"] = 70.0; },
       {"/targetShips/0/waypoints/1/leg/sog", "50 kn"}},
      {"target on the own ship",
       [](json& j) {
         j["targetShips"][1]["initial"]["position"] = {{"lat", 58.60}, {"lon", 10.60}};
         j["targetShips"][1]["waypoints"][0]["position"] = {{"lat", 58.60}, {"lon", 10.60}};
       },
       {"/targetShips/1"}},
      {"duplicate id",
       [](json& j) { j["targetShips"][1]["static"]["id"] = 7; },
       {"/targetShips/1/static/id", "duplicate"}},
      {"no speed",
       [](json& j) { j["targetShips"][1]["initial"].erase("sog"); },
       {"/targetShips/1/initial/sog", "no speed"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    json j = situation();
    c.edit(j);
    try {
      read(j);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("test.json"), std::string::npos) << what;
      for (const char* part : c.says)
        EXPECT_NE(what.find(part), std::string::npos) << part << ": " << what;
    }
  }
}

TEST(TrafficSituation, NotJsonNaNAndOverflowAreInputErrors) {
  // NaN is no JSON number: a parse error with its line.
  std::string text = situation().dump(2);
  const std::size_t at = text.find("58.6");
  std::string nan = text;
  nan.replace(at, 4, "NaN");
  EXPECT_ERROR(dqsd::io::read_traffic_situation_text(nan, "nan.json"), InputError, "nan.json",
               "not valid JSON", "line ");
  std::string huge = text;
  huge.replace(at, 4, "1e999");  // beyond a double: nlohmann's overflow, not infinity
  EXPECT_ERROR(dqsd::io::read_traffic_situation_text(huge, "huge.json"), InputError, "huge.json",
               "not valid JSON", "1e999");
  EXPECT_ERROR(dqsd::io::read_traffic_situation_text("[1, 2]", "array.json"), InputError,
               "array.json", "TrafficSituation");
  EXPECT_ERROR(dqsd::io::read_traffic_situation("/nonexistent/situation.json"), InputError,
               "/nonexistent/situation.json", "not found");
}

/// Each Imazu problem's JSON gives the ships of its YAML (within the files' 7 decimals of a
/// degree, about a centimetre, and the course that two rounded waypoints give).
TEST(TrafficSituation, ImazuJsonGivesTheShipsOfItsYaml) {
  for (int n = 1; n <= 22; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "/imazu/imazu-%02d", n);
    SCOPED_TRACE(name);
    const std::string base = std::string(DQSD_MAPS) + name;
    const dqsd::smooth::Problem y = dqsd::io::read_scenario(base + ".yaml");
    std::vector<std::string> notes;
    const dqsd::smooth::Problem j = dqsd::io::read_scenario(base + ".json", &notes);
    EXPECT_FALSE(notes.empty());
    EXPECT_EQ(j.name, y.name);
    EXPECT_EQ(j.own.ship.particulars.name, y.own.ship.particulars.name);
    EXPECT_NEAR((j.own.start_W - y.own.start_W).norm(), 0.0, 0.05);
    EXPECT_NEAR(j.own.heading_rad, y.own.heading_rad, 1e-9);
    EXPECT_NEAR(j.own.speed_mps, y.own.speed_mps, 1e-9);
    EXPECT_NEAR((j.goal.p_W - y.goal.p_W).norm(), 0.0, 0.05);
    EXPECT_DOUBLE_EQ(j.goal.radius_m, y.goal.radius_m);
    ASSERT_EQ(j.targets.size(), y.targets.size());
    for (std::size_t i = 0; i < y.targets.size(); ++i) {
      const auto &a = j.targets[i], &b = y.targets[i];
      EXPECT_NEAR((a.start_W - b.start_W).norm(), 0.0, 0.05) << i;
      EXPECT_NEAR(std::remainder(a.course_rad - b.course_rad, 2 * M_PI), 0.0, 1e-5) << i;
      EXPECT_NEAR(a.speed_mps, b.speed_mps, 1e-9) << i;
      EXPECT_DOUBLE_EQ(a.length_m, b.length_m);
      EXPECT_DOUBLE_EQ(a.beam_m, b.beam_m);
      // Where they are half an hour on (the route's constant speed, the YAML's straight course).
      EXPECT_NEAR((a.at(1800.0).p_W - b.at(1800.0).p_W).norm(), 0.0, 1.0) << i;
    }
  }
}

/// Every node of a situation replaced by a value of each JSON type, or removed: the reader either
/// reads it or throws InputError, never anything else (a cheap, deterministic cousin of the
/// libFuzzer targets in tests/fuzz).
TEST(TrafficSituation, AnyNodeOfAnyTypeGivesAnInputErrorOrAScenario) {
  const json base = situation();
  const json flat = base.flatten();  // leaves by pointer
  std::vector<json::json_pointer> nodes;
  for (auto it = flat.begin(); it != flat.end(); ++it) {
    json::json_pointer p(it.key());
    while (!p.empty()) {  // each leaf and every object or array above it
      if (std::find(nodes.begin(), nodes.end(), p) == nodes.end()) nodes.push_back(p);
      p = p.parent_pointer();
    }
  }
  const std::vector<json> values = {nullptr, "x",   json::array(), json::object(), -1, 0,
                                    1.5,     1e308, true};
  int read_ok = 0, refused = 0;
  for (const auto& p : nodes) {
    for (std::size_t v = 0; v <= values.size(); ++v) {
      json j = base;
      if (v == values.size())
        j[p.parent_pointer()].is_object() ? (void)j[p.parent_pointer()].erase(p.back())
                                          : (void)(j[p] = nullptr);
      else
        j[p] = values[v];
      try {
        read(j);
        ++read_ok;
      } catch (const InputError&) {
        ++refused;
      } catch (const std::exception& e) {
        ADD_FAILURE() << p.to_string() << " = "
                      << (v < values.size() ? values[v].dump() : "removed") << ": " << e.what();
      }
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(read_ok, 100);
}

TEST(TrafficSituation, DispatchIsByTheFileName) {
  EXPECT_TRUE(dqsd::io::is_traffic_situation_file("a/b.json"));
  EXPECT_TRUE(dqsd::io::is_traffic_situation_file("B.JSON"));
  EXPECT_FALSE(dqsd::io::is_traffic_situation_file("a.yaml"));
  EXPECT_FALSE(dqsd::io::is_traffic_situation_file("json"));
}

TEST(SituationOutput, BadOutputFilesNameThePointer) {
  const std::string dir = ::testing::TempDir() + "situation_output_test";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/out.json";
  std::ofstream(path) << R"({"version": "0.2.0", "systemUnderTest": {"eventData": [{"time": "t",
      "waypoints": [{"position": {"lat": 1.0, "lon": 200.0}}]}]}})";
  EXPECT_ERROR(dqsd::io::read_situation_output(path), InputError, "out.json",
               "/systemUnderTest/eventData/0/waypoints/0/position/lon", "200");
  std::ofstream(path) << R"({"version": "0.2.0"})";
  EXPECT_ERROR(dqsd::io::read_situation_output(path), InputError, "/systemUnderTest", "required");
}

}  // namespace
