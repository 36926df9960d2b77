// Scenario and GeoJSON readers: what is accepted, and what is rejected with which message.
#include "dqsd/io/scenario_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dqsd/io/geojson.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/validation.hpp"
#include "expect_error.hpp"

namespace dqsd::io {
namespace {

namespace fs = std::filesystem;

// One folder per test: CTest runs the tests of this file in parallel processes.
fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / "dqsd_scenario_test" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

// An island 0.01° (about 1.1 km) square east of the start.
const char* kIsland = R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "id": "rock", "properties": {"kind": "land"},
  "geometry": {"type": "Polygon", "coordinates": [[[103.82, 1.19], [103.83, 1.19], [103.83, 1.21], [103.82, 1.21], [103.82, 1.19]]]}}]})";

const char* kScenario = R"(name: test
map: island.geojson
own_ship:
  preset: esso-osaka
  start: {lat: 1.20, lon: 103.80, heading_deg: 90, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.3}
goal: {lat: 1.20, lon: 103.86, radius_m: 500}
conditions:
  visibility: 1.0
  wind: 0.2
  wave: 0.1
  congestion: 0.3
  schedule: [{t_s: 600, visibility: 0.4}]
  zones: [{name: fog, polygon: [[103.84, 1.18], [103.85, 1.18], [103.85, 1.22], [103.84, 1.22]], visibility: 0.1}]
targets:
  - {id: ferry-1, position: {lat: 1.25, lon: 103.84}, course_deg: 180, speed_kn: 14, length_m: 120, beam_m: 20}
  - {id: tanker, position: {lat: 1.15, lon: 103.84}, waypoints: [{lat: 1.18, lon: 103.85}], speed_kn: 10, preset: esso-osaka}
planner: {name: sst, time_s: 5, seed: 3}
smoothing: {enabled: false}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in text");
  return text.replace(at, from.size(), to);
}

void expect_rejected(const std::string& scenario, std::initializer_list<const char*> fragments,
                     const std::string& map = kIsland) {
  write("island.geojson", map);
  const std::string path = write("bad.yaml", scenario);
  try {
    read_scenario(path);
    ADD_FAILURE() << "accepted:\n" << scenario;
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* f : fragments) EXPECT_NE(what.find(f), std::string::npos) << what;
  }
}

TEST(Scenario, ReadsEveryDocumentedKey) {
  write("island.geojson", kIsland);
  const smooth::Problem s = read_scenario(write("ok.yaml", kScenario));
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.map.polygons.size(), 1u);
  EXPECT_NEAR(s.own.start_W.norm(), 0.0, 1e-9);  // origin defaults to the start
  EXPECT_NEAR(s.own.heading_rad, dqsd::units::kPi / 2, 1e-12);
  EXPECT_NEAR(s.goal.p_W.y(), 0.06 * 111320 * std::cos(dqsd::units::deg(1.2)), 30.0);
  EXPECT_NEAR(s.own.navigator.at(0).mental, -0.3, 1e-12);
  EXPECT_NEAR(s.conditions.at({0, 0}, 0).visibility, 1.0, 1e-12);
  EXPECT_NEAR(s.conditions.at({0, 0}, 700).visibility, 0.4, 1e-12);  // schedule
  const Eigen::Vector2d in_fog = s.projection.to_local({1.20, 103.845});
  EXPECT_NEAR(s.conditions.at(in_fog, 0).visibility, 0.1, 1e-12);  // zone
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_FALSE(s.targets[0].ship.has_value());
  EXPECT_TRUE(s.targets[1].ship.has_value());
  EXPECT_EQ(s.targets[1].waypoints_W.size(), 2u);
  EXPECT_EQ(s.planner.seed, 3u);
  EXPECT_FALSE(s.smoothing.enabled);
}

TEST(Scenario, ReadsTheSmoothingOptions) {
  write("island.geojson", kIsland);
  const smooth::Problem s = read_scenario(write(
      "smooth.yaml",
      replace(
          kScenario, "smoothing: {enabled: false}",
          "smoothing: {enabled: true, time_s: 2, max_knots: 50, knot_spacing_s: 15, substep_s: 2, "
          "w_rate: 0.5, trust_radius_m: 200, clearance_margin_m: 5, rounds: 2, max_iterations: 80, "
          "tolerance: 1e-5, max_deviation_m: 20}")));
  const smooth::SmoothingOptions& o = s.smoothing;
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.time_s, 2.0);
  EXPECT_EQ(o.max_knots, 50);
  EXPECT_EQ(o.knot_spacing_s, 15.0);
  EXPECT_EQ(o.substep_s, 2.0);
  EXPECT_EQ(o.w_rate, 0.5);
  EXPECT_EQ(o.trust_radius_m, 200.0);
  EXPECT_EQ(o.clearance_margin_m, 5.0);
  EXPECT_EQ(o.rounds, 2);
  EXPECT_EQ(o.max_iterations, 80);
  EXPECT_EQ(o.tolerance, 1e-5);
  EXPECT_EQ(o.max_deviation_m, 20.0);
  expect_rejected(replace(kScenario, "smoothing: {enabled: false}", "smoothing: {substep_s: -1}"),
                  {"smoothing.substep_s", "-1"});
  expect_rejected(replace(kScenario, "smoothing: {enabled: false}", "smoothing: {rounds: 0}"),
                  {"smoothing.rounds", "0"});
}

TEST(Scenario, ReadsTheColregsSection) {
  write("island.geojson", kIsland);
  const smooth::Problem s = read_scenario(write(
      "colregs.yaml",
      kScenario +
          std::string("colregs: {costs: false, activation_range_nm: 6, observation_range_nm: 10, "
                      "head_on_sector_deg: 6, risk_dcpa_nm: 1.5, risk_tcpa_min: 40, "
                      "safe_passing_nm: 0.8, apparent_course_change_deg: 20, "
                      "stand_on_action_range_nm: 3, w_port_turn: 50}\n")));
  const colregs::ColregsOptions& o = s.colregs;
  EXPECT_FALSE(o.costs);
  EXPECT_DOUBLE_EQ(o.activation_range_m, 6 * dqsd::units::kNauticalMile_m);
  EXPECT_DOUBLE_EQ(o.observation_range_m, 10 * dqsd::units::kNauticalMile_m);
  EXPECT_NEAR(o.head_on_sector_rad, dqsd::units::deg(6), 1e-12);
  EXPECT_DOUBLE_EQ(o.risk_dcpa_m, 1.5 * dqsd::units::kNauticalMile_m);
  EXPECT_DOUBLE_EQ(o.risk_tcpa_s, 2400.0);
  EXPECT_DOUBLE_EQ(o.safe_passing_m, 0.8 * dqsd::units::kNauticalMile_m);
  EXPECT_NEAR(o.apparent_course_change_rad, dqsd::units::deg(20), 1e-12);
  EXPECT_DOUBLE_EQ(o.stand_on_action_range_m, 3 * dqsd::units::kNauticalMile_m);
  EXPECT_EQ(o.w_port_turn, 50.0);
  EXPECT_EQ(o.w_stand_on, colregs::ColregsOptions{}.w_stand_on);
  expect_rejected(kScenario + std::string("colregs: {head_on_sector: 10}\n"),
                  {"colregs.head_on_sector", "unknown key"});
  expect_rejected(kScenario + std::string("colregs: {risk_dcpa_nm: -1}\n"),
                  {"colregs.risk_dcpa_nm", "-1"});
  expect_rejected(kScenario + std::string("colregs: {safe_passing_nm: 2}\n"),
                  {"colregs.safe_passing_nm", "risk_dcpa_nm"});
  expect_rejected(kScenario + std::string("colregs: {w_stand_on: .nan}\n"),
                  {"colregs.w_stand_on", "finite"});
}

// The Imazu problems as shipped: 1-3 targets each, every one passing the origin when the own ship
// would (6 nm at its 12 kn), as maps/imazu/generate_imazu.py says.
TEST(Scenario, ImazuProblemsMeetAtTheOrigin) {
  for (int n = 1; n <= 22; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "/imazu/imazu-%02d.yaml", n);
    const smooth::Problem s = read_scenario(std::string(DQSD_MAPS) + name);
    ASSERT_GE(s.targets.size(), 1u) << name;
    ASSERT_LE(s.targets.size(), 3u) << name;
    EXPECT_EQ(s.targets.size(), n <= 4 ? 1u : n <= 11 ? 2u : 3u) << name;
    const Eigen::Vector2d origin = 0.5 * (s.own.start_W + s.goal.p_W);
    const double t_meet = (origin - s.own.start_W).norm() / s.own.speed_mps;
    EXPECT_NEAR((origin - s.own.start_W).norm(), 6 * dqsd::units::kNauticalMile_m, 2.0) << name;
    for (const auto& t : s.targets)
      EXPECT_LT((t.at(t_meet).p_W - origin).norm(), 5.0) << name << " " << t.id;
  }
}

TEST(Scenario, UnknownKeysNameTheKeyAndLine) {
  expect_rejected(replace(kScenario, "name: test", "name: test\nplaner: {name: sst}"),
                  {"planer", "unknown key", ":2"});
  expect_rejected(replace(kScenario, "radius_m: 500", "radius_m: 500, radius_nm: 1"),
                  {"goal.radius_nm", "unknown key"});
}

TEST(Scenario, BadValuesNameTheKeyAndValue) {
  expect_rejected(replace(kScenario, "speed_kn: 12", "speed_kn: -3"),
                  {"own_ship.start.speed_kn", "-3"});
  expect_rejected(replace(kScenario, "lat: 1.20, lon: 103.86", "lat: 91, lon: 103.86"),
                  {"goal.lat", "91"});
  expect_rejected(replace(kScenario, "wind: 0.2", "wind: .nan"), {"conditions.wind", "finite"});
  expect_rejected(replace(kScenario, "skill: -0.2", "skill: 0.5"),
                  {"own_ship.navigator.skill", "0.5"});
  expect_rejected(replace(kScenario, "length_m: 120", "length_m: 0"), {"targets[0].length_m", "0"});
  expect_rejected(replace(kScenario, "radius_m: 500", "radius_m: abc"), {"goal.radius_m", "abc"});
  expect_rejected(replace(kScenario, "{name: sst, time_s: 5, seed: 3}", "{domain: squishy}"),
                  {"planner.domain", "squishy"});
  expect_rejected(replace(kScenario, "  preset: esso-osaka\n  start",
                          "  preset: esso-osaka\n  mmsi: 56300.5\n  start"),
                  {"own_ship.mmsi", "whole number"});
  expect_rejected(replace(kScenario, "  preset: esso-osaka\n  start",
                          "  preset: esso-osaka\n  mmsi: 0\n  start"),
                  {"own_ship.mmsi", "0"});
}

// Behaviours of the simulator (docs/simulate.md): read with their values, in SI units.
TEST(Scenario, ReadsTheTargetsBehaviours) {
  const std::string base = replace(kScenario, "length_m: 120, beam_m: 20}",
                                   "length_m: 120, beam_m: 20, behaviour: BEHAVIOUR}");
  write("island.geojson", kIsland);
  const auto read = [&](const std::string& behaviour) {
    return read_scenario(write("b.yaml", replace(base, "BEHAVIOUR", behaviour))).targets[0];
  };
  EXPECT_EQ(read_scenario(write("k.yaml", kScenario)).targets[0].behaviour.kind,
            world::BehaviourKind::keep);
  EXPECT_EQ(read("ignore").behaviour.kind, world::BehaviourKind::ignore);
  const world::TargetShip g = read("give_way");
  EXPECT_EQ(g.behaviour.kind, world::BehaviourKind::give_way);
  EXPECT_NEAR(g.behaviour.alteration_rad, units::deg(40.0), 1e-12);
  EXPECT_NEAR(read("{kind: give_way, alteration_deg: 60}").behaviour.alteration_rad,
              units::deg(60.0), 1e-12);
  const world::TargetShip t = read("{kind: turn, at_s: 600, course_deg: 270}");
  EXPECT_EQ(t.behaviour.kind, world::BehaviourKind::turn);
  EXPECT_DOUBLE_EQ(t.behaviour.at_s, 600.0);
  EXPECT_NEAR(t.behaviour.course_rad, units::deg(270.0), 1e-12);
  EXPECT_NEAR(t.course_rad, units::deg(180.0), 1e-12);  // the course until then
  const world::TargetShip sl = read("{kind: slow, at_s: 0, speed_kn: 4}");
  EXPECT_DOUBLE_EQ(sl.behaviour.at_s, 0.0);
  EXPECT_NEAR(sl.behaviour.speed_mps, 4.0 * units::kKnot_mps, 1e-12);
  // A route: the first point is the start, its speed the speed there, the course toward the next.
  const std::string route_target =
      "  - {id: ais, length_m: 100, beam_m: 18, behaviour: {kind: route, route: ["
      "{position: {lat: 1.25, lon: 103.84}, speed_kn: 10}, "
      "{position: {lat: 1.24, lon: 103.84}, speed_kn: 6}]}}\n";
  const smooth::Problem sc =
      read_scenario(write("r.yaml", replace(kScenario, "targets:\n", "targets:\n" + route_target)));
  const world::TargetShip& r = sc.targets[0];
  EXPECT_EQ(r.behaviour.kind, world::BehaviourKind::route);
  ASSERT_EQ(r.behaviour.route.size(), 2u);
  EXPECT_EQ(r.start_W, r.behaviour.route[0].p_W);
  EXPECT_NEAR(r.speed_mps, 10.0 * units::kKnot_mps, 1e-12);
  EXPECT_NEAR(r.behaviour.route[1].speed_mps, 6.0 * units::kKnot_mps, 1e-12);
  EXPECT_NEAR(std::abs(r.course_rad), units::kPi, 1e-4);  // due south (to the projection)
  EXPECT_NEAR(r.behaviour.route[1].p_W.x() - r.behaviour.route[0].p_W.x(), -0.01 * 110574.0, 20.0);
}

TEST(Scenario, BadBehavioursNameTheFileLineKeyAndValue) {
  // The first target is on line 16 of kScenario.
  const std::string base = replace(kScenario, "length_m: 120, beam_m: 20}",
                                   "length_m: 120, beam_m: 20, behaviour: BEHAVIOUR}");
  const auto with = [&](const std::string& b) { return replace(base, "BEHAVIOUR", b); };
  expect_rejected(with("zigzag"),
                  {"bad.yaml:16", "targets[0].behaviour", "'zigzag'", "unknown behaviour"});
  expect_rejected(with("{kind: wander}"),
                  {"bad.yaml:16", "targets[0].behaviour.kind", "'wander'", "unknown behaviour"});
  expect_rejected(with("{kind: turn, course_deg: 90}"),
                  {"bad.yaml:16", "targets[0].behaviour.at_s", "turn", "required"});
  expect_rejected(with("turn"), {"bad.yaml:16", "targets[0].behaviour", "needs its keys"});
  expect_rejected(with("{kind: slow, at_s: 60}"),
                  {"bad.yaml:16", "targets[0].behaviour.speed_kn", "required"});
  expect_rejected(with("{kind: turn, at_s: -5, course_deg: 90}"),
                  {"bad.yaml:16", "targets[0].behaviour.at_s", "'-5'", "in the past"});
  expect_rejected(with("{kind: slow, at_s: 10, speed_kn: -1}"),
                  {"bad.yaml:16", "targets[0].behaviour.speed_kn", "'-1'", "[0, 50] kn"});
  expect_rejected(with("{kind: turn, at_s: 10, course_deg: 90, speed_kn: 3}"),
                  {"bad.yaml:16", "targets[0].behaviour.speed_kn", "unknown key"});
  expect_rejected(
      with("{kind: route, route: [{position: {lat: 1.25, lon: 103.84}, speed_kn: 10}]}"),
      {"bad.yaml:16", "targets[0].behaviour.route", "1 point", "at least two"});
  // A route target (no position of its own) whose second point is too fast.
  expect_rejected(replace(kScenario, "targets:\n",
                          "targets:\n  - {id: ais, length_m: 100, beam_m: 18, behaviour: {kind: "
                          "route, route: [{position: {lat: 1.25, lon: 103.84}, speed_kn: 10}, "
                          "{position: {lat: 1.24, lon: 103.84}, speed_kn: 60}]}}\n"),
                  {"bad.yaml:16", "targets[0].behaviour.route[1].speed_kn", "'60'", "[0, 50] kn"});
  expect_rejected(with("{kind: route, route: [{position: {lat: 1.25, lon: 103.84}, speed_kn: 10}, "
                       "{position: {lat: 1.24, lon: 103.84}, speed_kn: 6}]}"),
                  {"bad.yaml:16", "targets[0].position", "with behaviour route"});
}

TEST(Scenario, TextInMemoryReadsAsTheFileAndNamesItsSource) {
  const std::string dir = temp_dir().string();
  write("island.geojson", kIsland);
  const smooth::Problem from_file = read_scenario(write("ok.yaml", kScenario));
  const smooth::Problem from_text = read_scenario_text(kScenario, "<dict>", dir);
  EXPECT_EQ(from_text.source, "<dict>");
  EXPECT_EQ(from_text.goal.p_W, from_file.goal.p_W);
  EXPECT_EQ(from_text.map.polygons.size(), from_file.map.polygons.size());
  ASSERT_EQ(from_text.targets.size(), 2u);
  EXPECT_EQ(from_text.targets[1].waypoints_W, from_file.targets[1].waypoints_W);
  // JSON is YAML: the Python binding's dicts arrive this way.
  const smooth::Problem json = read_scenario_text(
      R"({"name": "j", "own_ship": {"start": {"lat": 1.2, "lon": 103.8, "heading_deg": 0, "speed_kn": 10}},
          "goal": {"lat": 1.25, "lon": 103.8, "radius_m": 400}})",
      "<dict>", dir);
  EXPECT_NEAR(json.goal.radius_m, 400.0, 0.0);
  try {
    read_scenario_text(replace(kScenario, "radius_m: 500", "radius_m: -1"), "<dict>", dir);
    ADD_FAILURE() << "a negative goal radius was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("<dict>"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal.radius_m"), std::string::npos) << e.what();
  }
  EXPECT_ERROR(read_scenario_text("name: [unclosed", "<dict>", dir), InputError, "<dict>:1",
               "not valid YAML");
}

TEST(Scenario, OwnShipMmsiIsRead) {
  write("island.geojson", kIsland);
  const smooth::Problem s =
      read_scenario(write("ok.yaml", replace(kScenario, "  preset: esso-osaka\n  start",
                                             "  preset: esso-osaka\n  mmsi: 563000100\n  start")));
  ASSERT_TRUE(s.own.mmsi);
  EXPECT_EQ(*s.own.mmsi, 563000100u);
}

// The shipped real-coast scenario: Natural Earth land through GDAL's layers: mapping, and its
// traffic from the AIS file it names, dead-reckoned to its time:.
TEST(Scenario, TimeAndAisKeysGiveTheTrafficAtThatTime) {
  const smooth::Problem s = read_scenario(std::string(DQSD_MAPS) + "/gibraltar-strait.yaml");
  ASSERT_TRUE(s.time_unix_s);
  EXPECT_EQ(*s.time_unix_s, 1797494400.0);  // 2026-12-17T08:00:00Z
  ASSERT_TRUE(s.map.chart);
  EXPECT_EQ(s.map.chart->driver, "GeoJSON");
  EXPECT_EQ(s.map.polygons.size(), 2u);  // Europe and Africa, clipped to the box
  // Five vessels besides the own ship's !AIVDO; the ferry's report was 2 s before time:.
  ASSERT_EQ(s.targets.size(), 5u);
  const world::TargetShip* ferry = nullptr;
  for (const auto& t : s.targets)
    if (t.id == "ESTRECHO EXPRESS (242000400)") ferry = &t;
  ASSERT_NE(ferry, nullptr);
  const double v = 15.0 * dqsd::units::kKnot_mps, course = dqsd::units::deg(30.0);
  const Eigen::Vector2d reported = s.projection.to_local({35.8517, -5.7125});
  const Eigen::Vector2d expected =
      reported + 2.0 * v * Eigen::Vector2d(std::cos(course), std::sin(course));
  EXPECT_NEAR((ferry->start_W - expected).norm(), 0.0, 0.5);  // the encoder's rounding: 0.19 m
  EXPECT_NEAR(ferry->speed_mps, v, 0.01 * dqsd::units::kKnot_mps);
  EXPECT_EQ(ferry->length_m, 100.0);  // A + B of its type 5 report
  EXPECT_EQ(ferry->beam_m, 20.0);     // C + D
}

TEST(Scenario, BadTimeAndAisKeysNameTheKey) {
  const std::string sample = std::string(DQSD_MAPS) + "/ais/open-sea-traffic.nmea";
  expect_rejected(replace(kScenario, "name: test", "name: test\ntime: yesterday"),
                  {"time", "yesterday", "ISO 8601"});
  expect_rejected(replace(kScenario, "name: test", "name: test\nais: {file: nowhere.nmea}"),
                  {"ais.file", "nowhere.nmea", "not found"});
  expect_rejected(
      replace(kScenario, "name: test", "name: test\nais: {file: " + sample + ", rnage_nm: 3}"),
      {"ais.rnage_nm", "unknown key"});
  expect_rejected(
      replace(kScenario, "name: test", "name: test\nais: {file: " + sample + ", range_nm: -3}"),
      {"ais.range_nm", "-3"});
  // A file of nothing usable names the AIS file.
  const std::string junk = write("junk.nmea", "hello\n");
  expect_rejected(replace(kScenario, "name: test", "name: test\nais: {file: " + junk + "}"),
                  {"junk.nmea", "no usable AIS position report"});
  // replace: true leaves only the AIS targets (the sample's three, its own ship's !AIVDO aside).
  write("island.geojson", kIsland);
  const smooth::Problem added = read_scenario(
      write("added.yaml", replace(kScenario, "name: test",
                                  "name: test\ntime: 2026-12-15T21:30:00Z\nais: {file: " + sample +
                                      ", range_nm: 30}")));
  const smooth::Problem replaced = read_scenario(write(
      "replaced.yaml", replace(kScenario, "name: test",
                               "name: test\ntime: 2026-12-15T21:30:00Z\nais: {file: " + sample +
                                   ", range_nm: 30, replace: true}")));
  EXPECT_EQ(added.targets.size(), replaced.targets.size() + 2u);
  EXPECT_EQ(replaced.targets.size(), 3u);
}

TEST(Scenario, StartOnLandGoalOnLandAndMissingMap) {
  expect_rejected(replace(kScenario, "lat: 1.20, lon: 103.80, heading_deg",
                          "lat: 1.20, lon: 103.825, heading_deg"),
                  {"own_ship.start", "rock"});
  expect_rejected(replace(kScenario, "lat: 1.20, lon: 103.86", "lat: 1.20, lon: 103.825"),
                  {"goal", "rock"});
  expect_rejected(replace(kScenario, "map: island.geojson", "map: nowhere.geojson"),
                  {"map", "nowhere.geojson"});
}

TEST(GeoJson, RejectsDegenerateGeometryWithTheFeatureNamed) {
  const world::LocalProjection proj({1.2, 103.8});
  const auto rejected = [&](const std::string& text, const char* fragment) {
    try {
      parse_geojson_map(text, "m.geojson", proj);
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.geojson"), std::string::npos) << e.what();
    }
  };
  const std::string head =
      R"({"type": "Feature", "properties": {"kind": "land"}, "geometry": {"type": "Polygon", "coordinates": [)";
  rejected(head + R"([[103.8, 1.2], [103.81, 1.2], [103.8, 1.2]]]}})", "at least 4");
  rejected(head + R"([[103.8, 1.2], [103.81, 1.2], [103.81, 1.21], [103.8, 1.21]]]}})",
           "not closed");
  rejected(
      head + R"([[103.8, 1.2], [103.81, 1.21], [103.81, 1.2], [103.8, 1.215], [103.8, 1.2]]]}})",
      "Self-intersection");
  rejected(
      head + R"([[103.8, 1.2], [103.81, 1.2], [103.81, 1.2], [103.81, 1.21], [103.8, 1.2]]]}})",
      "repeats");
  rejected(head + R"([[103.8, 1.2], [193.81, 1.2], [103.81, 1.21], [103.8, 1.2]]]}})", "longitude");
  rejected(head + R"([[103.8, 1.2], [103.81, 1.2], [103.82, 1.2], [103.8, 1.2]]]}})", "zero area");
  rejected(
      R"({"type": "Feature", "properties": {"kind": "lava"}, "geometry": {"type": "Point", "coordinates": [1, 2]}})",
      "lava");
  rejected(R"({"hello": "world"})", "not GeoJSON");
  rejected("{not json", "not valid JSON");
}

// Ships' routeing objects in a GeoJSON map (issue #29): kept apart from the obstacles, with their
// orientation (a true bearing in degrees → radians) and traffic; bad orientations name the feature.
TEST(GeoJson, RouteingKindsAreReadApartFromTheObstacles) {
  const world::LocalProjection proj({1.2, 103.8});
  const auto feature = [](const std::string& id, const std::string& props,
                          const std::string& geometry) {
    return R"({"type": "Feature", "id": ")" + id + R"(", "properties": {)" + props +
           R"(}, "geometry": )" + geometry + "}";
  };
  const std::string box =
      R"({"type": "Polygon", "coordinates": [[[103.80, 1.20], [103.82, 1.20], [103.82, 1.21], [103.80, 1.21], [103.80, 1.20]]]})";
  const std::string line =
      R"({"type": "LineString", "coordinates": [[103.80, 1.20], [103.85, 1.20]]})";
  const world::Map m = parse_geojson_map(
      R"({"type": "FeatureCollection", "features": [)" + feature("rock", R"("kind": "land")", box) +
          "," + feature("lane", R"("kind": "tss_lane", "orientation_deg": 270)", box) + "," +
          feature("zone", R"("kind": "separation_zone")", box) + "," +
          feature("fw", R"("kind": "fairway")", box) + "," +
          feature("fw1", R"("kind": "fairway", "orientation_deg": 0)", box) + "," +
          feature("dw", R"("kind": "deep_water_route", "orientation_deg": 90, "two_way": true)",
                  box) +
          "," + feature("track", R"("kind": "recommended_track", "orientation_deg": 90.5)", line) +
          "," + feature("pa", R"("kind": "precautionary_area")", box) + "," +
          feature("itz", R"("kind": "inshore_zone")", box) + "]}",
      "r.geojson", proj);
  ASSERT_EQ(m.polygons.size(), 1u);
  EXPECT_EQ(m.polygons[0].id, "rock");
  ASSERT_EQ(m.routeing.size(), 8u);
  const auto& lane = m.routeing[0];
  EXPECT_EQ(lane.kind, world::RouteingKind::tss_lane);
  EXPECT_EQ(lane.id, "lane");
  ASSERT_TRUE(lane.orientation_rad);
  EXPECT_NEAR(*lane.orientation_rad, 1.5 * dqsd::units::kPi, 1e-12);
  EXPECT_FALSE(lane.two_way);
  EXPECT_EQ(lane.outer, m.polygons[0].outer);  // projected as an obstacle's ring is
  EXPECT_EQ(m.routeing[1].kind, world::RouteingKind::separation_zone);
  EXPECT_FALSE(m.routeing[1].orientation_rad);
  // A fairway without an orientation is two-way; with one it is one-way along it.
  EXPECT_TRUE(m.routeing[2].two_way);
  EXPECT_FALSE(m.routeing[3].two_way);
  EXPECT_NEAR(*m.routeing[3].orientation_rad, 0.0, 1e-12);
  EXPECT_TRUE(m.routeing[4].two_way);
  // A track is a line: 0.05° of longitude at 1.2° N east of the origin.
  const auto& track = m.routeing[5];
  EXPECT_FALSE(track.is_area());
  ASSERT_EQ(track.line.size(), 2u);
  EXPECT_NEAR(track.line[1].y(), 0.05 * 111320.0 * std::cos(dqsd::units::deg(1.2)), 10.0);
  EXPECT_NEAR(*track.orientation_rad, dqsd::units::deg(90.5), 1e-12);
  EXPECT_EQ(m.routeing[6].kind, world::RouteingKind::precautionary_area);
  EXPECT_EQ(m.routeing[7].kind, world::RouteingKind::inshore_zone);

  const auto rejected = [&](const std::string& props, const std::string& geometry,
                            std::initializer_list<const char*> fragments) {
    try {
      parse_geojson_map(feature("lane-x", props, geometry), "bad.geojson", proj);
      ADD_FAILURE() << "accepted " << props;
    } catch (const InputError& e) {
      for (const char* f : fragments)
        EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << f << ": " << e.what();
    }
  };
  for (const char* bad : {"360", "-0.5", "720", "\"north\"", "null"}) {
    rejected(std::string(R"("kind": "tss_lane", "orientation_deg": )") + bad, box,
             {"bad.geojson", "features[0].properties.orientation_deg", "lane-x", "[0, 360)"});
  }
  rejected(R"("kind": "fairway", "two_way": "yes")", box, {"two_way", "true or false"});
  rejected(R"("kind": "tss_lane")", line, {"geometry.type", "LineString"});
  rejected(R"("kind": "tss_lanes")", box, {"tss_lanes", "tss_lane"});
}

TEST(GeoJson, EmptyMapIsOpenSeaAndMultiPolygonsWithHolesAreRead) {
  const world::LocalProjection proj({1.2, 103.8});
  EXPECT_TRUE(parse_geojson_map(R"({"type": "FeatureCollection", "features": []})", "e", proj)
                  .polygons.empty());
  const world::Map m =
      parse_geojson_map(R"({"type": "Feature", "id": "pair", "properties": {"kind": "shoal"},
    "geometry": {"type": "MultiPolygon", "coordinates": [
      [[[103.80, 1.20], [103.82, 1.20], [103.82, 1.22], [103.80, 1.22], [103.80, 1.20]],
       [[103.805, 1.205], [103.805, 1.215], [103.815, 1.215], [103.815, 1.205], [103.805, 1.205]]],
      [[[103.90, 1.20], [103.91, 1.20], [103.91, 1.21], [103.90, 1.20]]]]}})",
                        "mp", proj);
  ASSERT_EQ(m.polygons.size(), 2u);
  EXPECT_EQ(m.polygons[0].id, "pair#0");
  EXPECT_EQ(m.polygons[0].holes.size(), 1u);
  EXPECT_EQ(m.polygons[1].kind, world::AreaKind::shoal);
  EXPECT_GT(domain::signed_area(m.polygons[0].outer), 0.0);     // outer counter-clockwise
  EXPECT_LT(domain::signed_area(m.polygons[0].holes[0]), 0.0);  // holes clockwise
}

}  // namespace
}  // namespace dqsd::io

namespace dqsd::io {
namespace {

// Regression tests for inputs the fuzzers found (tests/data/fuzz/).
TEST(FuzzRegression, GeoJsonNumberOverflowIsAnInputError) {
  // A coordinate "103.83e60383": nlohmann throws out_of_range (406), not parse_error.
  std::ifstream in(DQSD_TEST_DATA "/fuzz/geojson-number-overflow.json");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_ERROR(parse_geojson_map(ss.str(), "f.geojson", world::LocalProjection({1.2, 103.8})),
               InputError, "f.geojson", "number overflow");
}

TEST(FuzzRegression, UnexpectedJsonTypesAreInputErrors) {
  const world::LocalProjection p({1.2, 103.8});
  EXPECT_ERROR(parse_geojson_map(R"({"type": 5})", "f", p), InputError,
               "unexpected GeoJSON content", "must be string");
  EXPECT_ERROR(
      parse_geojson_map(
          R"({"type": "Feature", "properties": {"kind": "land"}, "geometry": {"type": ["Polygon"], "coordinates": []}})",
          "f", p),
      InputError, "unexpected GeoJSON content", "is array");
  EXPECT_ERROR(
      parse_geojson_map(
          R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": 3, "geometry": {}}]})",
          "f", p),
      InputError, "'features[0].properties.kind'", "land, shoal or restricted");
}

TEST(FuzzRegression, YamlMappingAsAKeyIsAnInputError) {
  write("island.geojson", kIsland);
  const std::string path = write("mapkey.yaml", std::string(kScenario) + "? [a, b]\n: 1\n");
  EXPECT_ERROR(read_scenario(path), InputError, "mapkey.yaml:20");
}

}  // namespace
}  // namespace dqsd::io

namespace dqsd::io {
namespace {

// The ranges have one home (each options struct's layer): a scenario built in memory is refused
// with the same key as its file would be.
TEST(OptionRanges, AnInMemoryScenarioIsRefusedAsItsFileWouldBe) {
  expect_rejected(
      replace(kScenario, "{name: sst, time_s: 5, seed: 3}", "{name: sst, w_domain: -1}"),
      {"planner.w_domain", "-1", "must be in ["});
  write("island.geojson", kIsland);
  smooth::Problem sc = read_scenario(write("ok.yaml", kScenario));
  EXPECT_TRUE(smooth::validate(sc).empty());
  sc.planner.w_domain = -1.0;
  sc.colregs.safe_passing_m = 2.0 * sc.colregs.risk_dcpa_m;
  sc.targets[0].length_m = 0.0;
  const std::vector<world::OptionProblem> problems = smooth::validate(sc);
  ASSERT_EQ(problems.size(), 3u);  // in the file's order: targets, planner, colregs, smoothing
  EXPECT_EQ(problems[0].key, "targets[0].length_m");
  EXPECT_EQ(problems[0].value, "0");
  EXPECT_EQ(problems[1].key, "planner.w_domain");
  EXPECT_EQ(problems[1].value, "-1");
  EXPECT_EQ(problems[2].key, "colregs.safe_passing_nm");
  try {
    plan::Planner planner(sc);
    ADD_FAILURE() << "the planner accepted a negative weight";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("planner.w_domain = -1: must be in ["), std::string::npos) << what;
    EXPECT_NE(what.find("targets[0].length_m = 0: must be > 0"), std::string::npos) << what;
  }
}

// Each options struct validates itself, keyed as its section in a file.
TEST(OptionRanges, EachOptionsStructReportsEveryProblemOfItsSection) {
  EXPECT_TRUE(plan::validate(plan::PlannerOptions{}).empty());
  EXPECT_TRUE(smooth::validate(smooth::SmoothingOptions{}).empty());
  EXPECT_TRUE(colregs::validate(colregs::ColregsOptions{}).empty());

  plan::PlannerOptions p;
  p.name.clear();
  p.time_s = 0.0;
  p.autopilot_rudder_rad = 60.0 * units::kDegree_rad;
  const std::vector<world::OptionProblem> pp = plan::validate(p);
  ASSERT_EQ(pp.size(), 3u);
  EXPECT_EQ(pp[0].key, "planner.name");
  EXPECT_EQ(world::to_string(pp[1]), "planner.time_s = 0: must be > 0");
  EXPECT_EQ(pp[2].key, "planner.autopilot_rudder_deg");
  EXPECT_EQ(pp[2].value, "60");  // in the file's unit

  smooth::SmoothingOptions s;
  s.rounds = 0;
  s.max_knots = 3;
  s.knot_spacing_s = 0.0;  // 0 means "derived from the ship": not a problem
  const std::vector<world::OptionProblem> sp = smooth::validate(s);
  ASSERT_EQ(sp.size(), 2u);
  EXPECT_EQ(sp[0].key, "smoothing.max_knots");
  EXPECT_EQ(sp[1].key, "smoothing.rounds");

  colregs::ColregsOptions c;
  c.risk_tcpa_s = -60.0;
  c.observation_range_m = 0.5 * c.activation_range_m;  // in range, below the activation range
  const std::vector<world::OptionProblem> cp = colregs::validate(c);
  ASSERT_EQ(cp.size(), 2u);
  EXPECT_EQ(world::to_string(cp[0]),
            "colregs.risk_tcpa_min = -1: must be in [0.100000, 1440.000000]");
  EXPECT_EQ(cp[1].key, "colregs.observation_range_nm");
  EXPECT_EQ(cp[1].problem, "must not be below activation_range_nm");

  // The planner's name is checked where the planners are known.
  write("island.geojson", kIsland);
  smooth::Problem sc = read_scenario(write("ok.yaml", kScenario));
  EXPECT_TRUE(plan::scenario_problems(sc).empty());
  sc.planner.name = "rrt-connect";
  const std::vector<world::OptionProblem> np = plan::scenario_problems(sc);
  ASSERT_EQ(np.size(), 1u);
  EXPECT_EQ(world::to_string(np[0]),
            "planner.name = rrt-connect: is not one of sst, rrt, kpiece, est, pdst");
}

// The reader reports every value's problem of a file at once, each with its line, in the file's
// order: its own range checks, smooth::validate's and the planner's name alike.
TEST(Scenario, EveryValueProblemIsReportedAtOnceWithItsLine) {
  std::string text = replace(kScenario, "speed_kn: 12", "speed_kn: -3");              // line 5
  text = replace(text, "skill: -0.2", "skill: 0.5");                                  // line 6
  text = replace(text, "wind: 0.2", "wind: .nan");                                    // line 10
  text = replace(text, "length_m: 120", "length_m: 0");                               // line 16
  text = replace(text, "{name: sst, time_s: 5, seed: 3}", "{name: rrtx, seed: -1}");  // line 18
  text = replace(text, "{enabled: false}", "{enabled: false, round: 2}");             // line 19
  text += "colregs: {risk_dcpa_nm: 0.5, safe_passing_nm: 1}\n";                       // line 20
  write("island.geojson", kIsland);
  const std::string path = write("many.yaml", text);
  try {
    read_scenario(path);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    std::vector<std::string> fields;
    std::vector<int> lines;
    for (const InputError::Problem& p : e.problems()) {
      fields.push_back(p.field);
      lines.push_back(p.line);
    }
    EXPECT_EQ(fields, (std::vector<std::string>{
                          "own_ship.start.speed_kn", "own_ship.navigator.skill", "conditions.wind",
                          "targets[0].length_m", "planner.seed", "planner.name", "smoothing.round",
                          "colregs.safe_passing_nm"}));
    EXPECT_EQ(lines, (std::vector<int>{5, 6, 10, 16, 18, 18, 19, 20}));
    EXPECT_EQ(e.problems()[0].value, "-3");  // as the file writes it
    const std::string what = e.what();
    for (const std::string& line :
         {path + ":5: 'own_ship.start.speed_kn' = '-3': must be in (0",
          path + ":18: 'planner.name' = 'rrtx': is not one of sst",
          path + ":20: 'colregs.safe_passing_nm' = '1': must not exceed risk_dcpa_nm"}) {
      EXPECT_NE(what.find(line), std::string::npos) << what;
    }
    EXPECT_EQ(e.line(), 5);  // the first problem's
  }
  // A default the file does not write is named with the line of the section that would hold it.
  try {
    read_scenario(write("default.yaml", kScenario + std::string("colregs: {risk_dcpa_nm: 0.2}\n")));
    ADD_FAILURE() << "a safe passing distance beyond the risk distance was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.field(), "colregs.safe_passing_nm");
    EXPECT_EQ(e.value(), "1");  // the default, in the file's unit
    EXPECT_EQ(e.line(), 20);
  }
  // A problem of structure stops the reading where it is: only it is reported.
  text = replace(text, "radius_m: 500", "radius_m: [500]");
  try {
    read_scenario(write("many.yaml", text));
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.field(), "goal.radius_m");
  }
}

TEST(OptionRanges, EveryShippedScenarioAndTheDefaultsAreValid) {
  std::vector<fs::path> files;
  for (const char* dir : {"", "/simulate"}) {
    for (const auto& entry : fs::directory_iterator(std::string(DQSD_MAPS) + dir))
      files.push_back(entry.path());
  }
  for (const fs::path& path : files) {
    if (path.extension() != ".yaml") continue;
    const auto entry = fs::directory_entry(path);
    const smooth::Problem sc = read_scenario(entry.path().string());
    for (const auto& p : smooth::validate(sc))
      ADD_FAILURE() << entry.path() << ": " << world::to_string(p);
  }
  // A unit that does not divide exactly (degrees) is not refused at its bound.
  smooth::Problem sc;
  sc.own.speed_mps = 6.0;
  sc.goal.radius_m = 500.0;
  sc.own.ship.particulars.length_m = 100.0;
  sc.own.ship.particulars.beam_m = 16.0;
  sc.planner.evasive_rudder_rad = dqsd::units::deg(45.0);
  sc.colregs.overtaking_sector_rad = dqsd::units::kPi;
  EXPECT_TRUE(smooth::validate(sc).empty());
  sc.planner.evasive_rudder_rad = dqsd::units::deg(46.0);
  ASSERT_EQ(smooth::validate(sc).size(), 1u);
  EXPECT_EQ(smooth::validate(sc)[0].key, "planner.evasive_rudder_deg");
}

}  // namespace
}  // namespace dqsd::io
