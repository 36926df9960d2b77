// The dqsd executable: golden keys, exit codes and messages.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "test_tier.hpp"

namespace {

using CliRun = dqsd::testing::CommandResult;
using dqsd::testing::run_dqsd;

TEST(CliDomain, JsonHasExactlyTheDocumentedKeys) {
  const CliRun r = run_dqsd("domain --speed-kn 16 --rudder-deg 35 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const std::vector<std::string> keys = {"R_fore_m",
                                         "R_aft_m",
                                         "R_starb_m",
                                         "R_port_m",
                                         "C",
                                         "k",
                                         "K_per_s",
                                         "T1_s",
                                         "T2_s",
                                         "T3_s",
                                         "course_stable",
                                         "advance_m",
                                         "turning_diameter_m",
                                         "t1_s",
                                         "method"};
  EXPECT_EQ(j.size(), keys.size());
  for (const auto& k : keys) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_FALSE(j["course_stable"].get<bool>());  // the Table 1 tanker (docs/design.md §5.7)
  EXPECT_NEAR(j["t1_s"].get<double>(), 12.20, 0.005);
  EXPECT_NEAR(j["C"].get<double>(), 0.614389, 1e-6);  // default Ω = (1, 0, 0, 0)
  EXPECT_NEAR(j["k"].get<double>(), 1.0, 1e-12);      // default Ξ = (0, 0, 0)
  EXPECT_NEAR(j["R_fore_m"].get<double>(), 304.8 + j["advance_m"].get<double>(), 1e-9);
}

TEST(CliDomain, HumanAndEnvironmentOptionsReachTheModel) {
  const CliRun r =
      run_dqsd("domain --speed-kn 15 --rudder-deg 20 --human -0.2,-0.2,-0.2 --env 0,1,1,1 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["k"].get<double>(), 1.198738, 1e-6);
  EXPECT_NEAR(j["C"].get<double>(), 1.385611, 1e-6);
}

TEST(CliDomain, ReadableTableByDefault) {
  const CliRun r = run_dqsd("domain --speed-kn 16 --rudder-deg 10");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("esso-osaka"), std::string::npos);
  EXPECT_NE(r.out.find("fore"), std::string::npos);
}

TEST(CliDomain, BadInputExitsWith2AndNamesTheOptionAndValue) {
  struct Case {
    const char* args;
    std::vector<const char*> fragments;
  };
  const Case cases[] = {
      {"domain --speed-kn -3 --rudder-deg 10", {"--speed-kn", "-3"}},
      {"domain --speed-kn nan --rudder-deg 10", {"--speed-kn"}},
      {"domain --speed-kn 10 --rudder-deg 10 --human 0.5,0,0", {"--human", "skill", "0.5"}},
      {"domain --speed-kn 10 --rudder-deg 10 --env 1,0,2,0", {"--env", "wave", "2"}},
      {"domain --speed-kn 10 --rudder-deg 50", {"--rudder-deg", "50"}},
      {"domain --speed-kn 10 --rudder-deg 10 --alpha 0", {"--alpha", "0"}},
      {"domain --speed-kn 10 --rudder-deg 10 --ship nosuchship", {"--ship", "nosuchship"}},
      {"domain --speed-kn 10", {"--rudder-deg"}},
      {"domain --speed-kn 10 --rudder-deg 10 --human 1,2", {"--human"}},
      {"domain --speed-kn 10 --rudder-deg 10 --bogus", {"--bogus"}},
  };
  for (const Case& c : cases) {
    const CliRun r = run_dqsd(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    for (const char* f : c.fragments)
      EXPECT_NE(r.out.find(f), std::string::npos) << c.args << "\n" << r.out;
  }
}

// An option not given is absent (std::optional), so that no value given stands for "not given":
// a negative seed or iteration count and a NaN time are refused, not ignored.
TEST(CliPlan, CommandLineNumbersOutOfRangeExitWith2AndNameTheOption) {
  struct Case {
    const char* args;
    std::vector<const char*> fragments;
  };
  const Case cases[] = {
      {"plan --seed -1", {"--seed = -1", "must be in [0, 4294967295]"}},
      {"plan --seed 4294967296", {"--seed = 4294967296"}},
      {"plan --iterations -3", {"--iterations = -3", "must be in [1, 1e9]"}},
      {"plan --iterations 0", {"--iterations = 0"}},
      {"plan --time nan", {"--time", "must be > 0 s"}},
      {"plan --time -5", {"--time", "must be > 0 s"}},
      {"maneuver turn --rudder-deg 10", {"--speed-kn is required"}},
      {"maneuver zigzag --speed-kn 12", {"--rudder-deg is required"}},
      {"maneuver compare --speed-kn nan", {"--speed-kn = nan"}},
  };
  for (const Case& c : cases) {
    const CliRun r = run_dqsd(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    for (const char* f : c.fragments)
      EXPECT_NE(r.out.find(f), std::string::npos) << c.args << "\n" << r.out;
  }
}

TEST(CliDomain, ShipFileWithANegativeFieldExitsWith2) {
  const std::string path = "/tmp/dqsd_cli_bad_ship.yaml";
  FILE* f = fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs(
      "name: bad\nlength_m: -175\nbeam_m: 25\ndraft_m: 9\ndisplacement_m3: 20000\n"
      "block_coefficient: 0.6\ndesign_speed_kn: 20\nrudder: {area_m2: 30, max_deg: 35, "
      "rate_deg_s: 3, time_constant_s: 2.5}\nderivatives: {method: clarke1983}\n",
      f);
  fclose(f);
  const CliRun r = run_dqsd("domain --speed-kn 10 --rudder-deg 10 --ship " + path);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("length_m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-175"), std::string::npos) << r.out;
}

TEST(CliHelp, DocumentsEveryOption) {
  const CliRun top = run_dqsd("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("domain"), std::string::npos);
  const CliRun r = run_dqsd("domain --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt :
       {"--ship", "--speed-kn", "--rudder-deg", "--human", "--env", "--alpha", "--json"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string fresh_dir(const std::string& name) {
  const std::string d = "/tmp/dqsd_cli_" + name;
  std::system(("rm -rf " + d).c_str());
  return d;
}

TEST(CliPlan, WritesTheRouteFilesAndAJsonSummary) {
  const std::string out = fresh_dir("plan_ok");
  const CliRun r =
      run_dqsd("plan " + std::string(DQSD_MAPS) +
               "/open-sea-head-on.yaml --iterations 30000 --first-solution --json --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"status", "planner", "seed", "planning_time_s", "cost", "duration_s",
                        "length_m", "min_clearance_m", "max_intrusion_degree", "output_dir"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["status"], "exact");
  EXPECT_EQ(j["output_dir"], out);
  const auto geo = nlohmann::json::parse(std::ifstream(out + "/route.geojson"));
  const auto& route = geo["features"][0];
  EXPECT_EQ(route["geometry"]["type"], "LineString");
  const std::size_t n = route["geometry"]["coordinates"].size();
  for (const char* k : {"t_s", "speed_kn", "rudder_deg", "heading_deg", "R_fore_m", "C", "k"}) {
    EXPECT_EQ(route["properties"][k].size(), n) << k;
  }
  EXPECT_GT(geo["features"].size(), 1u);  // domain polygons
  std::ifstream gpx(out + "/route.gpx");
  const std::string g((std::istreambuf_iterator<char>(gpx)), std::istreambuf_iterator<char>());
  EXPECT_NE(g.find("<gpx version=\"1.1\""), std::string::npos);
  EXPECT_NE(g.find("<rtept"), std::string::npos);
  std::ifstream csv(out + "/trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,lat_deg,lon_deg", 0), 0u);
  const std::string rtz = slurp(out + "/route.rtz");
  EXPECT_NE(rtz.find("<route xmlns=\"http://www.cirm.org/RTZ/1/2\" version=\"1.2\">"),
            std::string::npos)
      << rtz;
  EXPECT_NE(rtz.find("<scheduleElement waypointId=\"1\" etd="), std::string::npos) << rtz;
  EXPECT_NE(rtz.find(" safetyContour=\""), std::string::npos) << rtz;
  const std::string s421 = slurp(out + "/route.s421.gml");
  EXPECT_NE(s421.find("<S421:DataSet xmlns:S421=\"http://www.iho.int/S421/gml/1.0\""),
            std::string::npos)
      << s421;
  EXPECT_NE(s421.find("<routeWaypointLegStarboardXTDL>"), std::string::npos) << s421;
}

TEST(CliPlan, NeverWritesIntoANonEmptyDirectoryWithoutForce) {
  const std::string out = fresh_dir("plan_exists");
  std::system(("mkdir -p " + out + " && echo mine > " + out + "/notes.txt").c_str());
  const CliRun r = run_dqsd("plan " + std::string(DQSD_MAPS) +
                            "/open-sea-head-on.yaml --iterations 100 --out " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  std::ifstream notes(out + "/notes.txt");
  std::string line;
  std::getline(notes, line);
  EXPECT_EQ(line, "mine");
}

TEST(CliPlan, StartOnLandGoalOnLandAndUnreachableGoal) {
  const std::string dir = fresh_dir("plan_bad");
  std::system(("mkdir -p " + dir + " && cp " DQSD_TEST_DATA "/closed-bay.* " + dir).c_str());
  const std::string base = dir + "/closed-bay.yaml";
  // Start on the ring of land (4.5 km south of its centre) and goal on it.
  std::system(("sed 's/^  start: {lat: [0-9.]*/  start: {lat: 1.2593/' " + base + " > " + dir +
               "/start-on-land.yaml")
                  .c_str());
  std::system(("sed 's/^goal: {lat: [0-9.]*/goal: {lat: 1.2593/' " + base + " > " + dir +
               "/goal-on-land.yaml")
                  .c_str());
  CliRun r = run_dqsd("plan " + dir + "/start-on-land.yaml --out " + dir + "/o1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("own_ship.start"), std::string::npos) << r.out;
  r = run_dqsd("plan " + dir + "/goal-on-land.yaml --out " + dir + "/o2");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("goal"), std::string::npos) << r.out;
  r = run_dqsd("plan " + base + " --iterations 3000 --json --out " + dir + "/o3");
  EXPECT_EQ(r.code, 1) << r.out;
  // Unreachable on the chart: said so on stderr (merged into r.out here), without any sampling.
  EXPECT_NE(r.out.find("dqsd plan: no route (unreachable)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot be reached on the chart"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"unreachable\""), std::string::npos) << r.out;
}

TEST(CliInspect, CountsAndAPoseReport) {
  CliRun r = run_dqsd("inspect " + std::string(DQSD_MAPS) + "/archipelago.yaml --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["polygons"]["land"].get<int>() + j["polygons"]["shoal"].get<int>(), 30);
  EXPECT_TRUE(j["start_clear"].get<bool>());
  EXPECT_TRUE(j["goal_clear"].get<bool>());
  r = run_dqsd("inspect " + std::string(DQSD_MAPS) +
               "/strait-crossing.yaml --at-time 600 --pose 1.2,103.84,90 --speed-kn 12 "
               "--rudder-deg 10 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.contains("hull_contact"));
  EXPECT_TRUE(j.contains("min_clearance_m"));
  EXPECT_TRUE(j["intrusions"].is_array());
  r = run_dqsd("inspect " + std::string(DQSD_MAPS) +
               "/strait-crossing.yaml --at-time 0 --pose 95,103.84,90");
  EXPECT_EQ(r.code, 2) << r.out;
  r = run_dqsd("inspect /nonexistent.yaml");
  EXPECT_EQ(r.code, 2) << r.out;
}

}  // namespace

namespace {

TEST(CliManeuver, TurnAndZigZagJsonKeys) {
  CliRun r = run_dqsd("maneuver turn --speed-kn 16 --rudder-deg 35 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"advance_m", "transfer_m", "tactical_diameter_m", "steady_diameter_m"})
    EXPECT_TRUE(j.contains(k)) << k;
  // IMO MSC.137(76) for the default tanker at 16 kn and 35°.
  EXPECT_LE(j["advance_m"].get<double>(), 4.5 * 304.8);
  EXPECT_LE(j["tactical_diameter_m"].get<double>(), 5.0 * 304.8);
  r = run_dqsd(
      "maneuver zigzag --speed-kn 16 --rudder-deg 10 --json --csv /tmp/dqsd_cli_zigzag.csv");
  ASSERT_EQ(r.code, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  for (const char* k : {"overshoot1_deg", "overshoot2_deg", "initial_turning_time_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  std::ifstream csv("/tmp/dqsd_cli_zigzag.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,heading_deg", 0), 0u);
  EXPECT_EQ(run_dqsd("maneuver spin --speed-kn 16 --rudder-deg 10").code, 2);
  EXPECT_EQ(run_dqsd("maneuver turn --speed-kn 0 --rudder-deg 10").code, 2);
}

// The surge model's quantities: 90° before 180°, and the steady speed below the approach speed
// (with the surge held it stays at the approach speed, up to the drift).
TEST(CliManeuver, TurnReportsTimesAndSpeedLoss) {
  CliRun r = run_dqsd("maneuver turn --speed-kn 16 --rudder-deg 35 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["time_to_90_s"].get<double>(), 0.0);
  EXPECT_GT(j["time_to_180_s"].get<double>(), j["time_to_90_s"].get<double>());
  EXPECT_GT(j["speed_loss_ratio"].get<double>(), 0.0);
  EXPECT_LT(j["speed_loss_ratio"].get<double>(), 0.9);
  EXPECT_EQ(j["surge"], "free");
  r = run_dqsd("maneuver turn --speed-kn 16 --rudder-deg 35 --json --held-speed");
  ASSERT_EQ(r.code, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["speed_loss_ratio"].get<double>(), 0.99);
  EXPECT_EQ(j["surge"], "held");
}

// Never a silent zero: a turn that does not come round in the simulated time exits 1 and says which
// heading change it missed; a ship whose rudder turns it to port is refused with exit 2.
TEST(CliManeuver, TurnThatDoesNotComeRoundOrWrongRudderSignIsNotReportedAsZero) {
  CliRun r = run_dqsd("maneuver turn --speed-kn 16 --rudder-deg 35 --max-time-s 60 --json");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("did not reach a heading change of 90 deg"), std::string::npos) << r.out;
  r = run_dqsd("maneuver turn --speed-kn 16 --rudder-deg 35 --max-time-s 240");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("did not reach a heading change of 180 deg"), std::string::npos) << r.out;
  std::ifstream in(DQSD_TEST_DATA "/explicit_ship.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"Ydelta: -0.06", "Ydelta: 0.06"},
        {"Ndelta: 0.03", "Ndelta: -0.03"}}) {
    text.replace(text.find(from), from.size(), to);
  }
  const std::string path = "/tmp/dqsd_cli_wrong_rudder.yaml";
  std::ofstream(path) << text;
  r = run_dqsd("maneuver turn --speed-kn 15 --rudder-deg 35 --ship " + path);
  EXPECT_EQ(r.code, 2) << r.out;
  for (const char* f : {path.c_str(), "Ydelta", "Ndelta", "to port", "starboard"}) {
    EXPECT_NE(r.out.find(f), std::string::npos) << f << "\n" << r.out;
  }
}

}  // namespace

namespace {

TEST(CliPlan, SameSeedAndBudgetGiveByteIdenticalFiles) {
  const std::string a = fresh_dir("det_a"), b = fresh_dir("det_b");
  // The RTZ schedule's departure is an input (default: the time of planning), fixed here. The
  // fast tier (sanitizers) plans with a quarter of the budget and without smoothing: the same
  // determinism of the planner and the writers (the smoother's is Smoother.Threads*, run under
  // the sanitizers too); this test took 150 s, then 110 s with the quarter budget, under
  // AddressSanitizer, most of it in Ipopt.
  const std::string args = "plan " + std::string(DQSD_MAPS) + "/strait-crossing.yaml --seed 7 " +
                           "--iterations " +
                           std::to_string(dqsd::testing::tier_iterations(20000, 5000)) +
                           (dqsd::testing::fast_tier() ? " --no-smooth" : "") +
                           " --departure 2026-12-15T21:30:00Z --out ";
  ASSERT_EQ(run_dqsd(args + a).code, 0);
  ASSERT_EQ(run_dqsd(args + b).code, 0);
  for (const char* f : {"route.geojson", "route.gpx", "trajectory.csv", "route.svg", "route.rtz",
                        "route.s421.gml", "route.html"}) {
    const std::string x = slurp(a + "/" + f), y = slurp(b + "/" + f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_TRUE(x == y) << f << " differs between two runs";
  }
}

}  // namespace

namespace {

TEST(CliTrack, SailsAPlannedRouteOnBothModels) {
  const std::string out = fresh_dir("track");
  ASSERT_EQ(run_dqsd("plan " + std::string(DQSD_MAPS) +
                     "/open-sea-head-on.yaml --iterations 20000 --first-solution --out " + out)
                .code,
            0);
  for (const char* model : {"nomoto", "reference"}) {
    const CliRun r = run_dqsd("track " + out + "/route.geojson --model " + model + " --scenario " +
                              std::string(DQSD_MAPS) + "/open-sea-head-on.yaml --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* k : {"max_cross_track_m", "rms_cross_track_m", "time_error_s",
                          "mean_abs_rudder_deg", "rudder_reversals", "stayed_clear", "completed"}) {
      EXPECT_TRUE(j.contains(k)) << k;
    }
    EXPECT_TRUE(j["stayed_clear"].get<bool>());
    EXPECT_LT(j["max_cross_track_m"].get<double>(), 2000.0) << model;
  }
  // The same route from its RTZ file (waypoints at the course changes, speed and times from the
  // schedule): sailed to the end, clear, and within the planned time by a few minutes.
  const CliRun rtz = run_dqsd("track " + out + "/route.rtz --scenario " + std::string(DQSD_MAPS) +
                              "/open-sea-head-on.yaml --json");
  ASSERT_EQ(rtz.code, 0) << rtz.out;
  const auto j = nlohmann::json::parse(rtz.out);
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_TRUE(j["stayed_clear"].get<bool>());
  EXPECT_LT(std::abs(j["time_error_s"].get<double>()), 900.0);
  // And from its S-421 file: the same waypoints and schedule, so the same sailing (the speeds are
  // written to 0.1 kn in the RTZ, 0.01 kn in the S-421).
  const CliRun s421 = run_dqsd("track " + out + "/route.s421.gml --scenario " +
                               std::string(DQSD_MAPS) + "/open-sea-head-on.yaml --json");
  ASSERT_EQ(s421.code, 0) << s421.out;
  const auto g = nlohmann::json::parse(s421.out);
  EXPECT_TRUE(g["completed"].get<bool>());
  EXPECT_TRUE(g["stayed_clear"].get<bool>());
  EXPECT_LT(std::abs(g["time_error_s"].get<double>()), 900.0);
  EXPECT_NEAR(g["max_cross_track_m"].get<double>(), j["max_cross_track_m"].get<double>(), 20.0);
  EXPECT_EQ(run_dqsd("track /nonexistent/route.geojson").code, 2);
  EXPECT_EQ(run_dqsd("track /nonexistent/route.s421.gml").code, 2);
  EXPECT_EQ(run_dqsd("track /nonexistent/route.rtz").code, 2);
}

}  // namespace

namespace {

// `dqsd colregs` on the route.geojson that `dqsd plan` wrote gives the evaluation that plan --json
// reported (the file's rounding aside), and plan --json carries one entry per target.
TEST(CliColregs, EvaluatesTheWrittenRouteAsPlanReportedIt) {
  const std::string out = fresh_dir("colregs_roundtrip");
  const std::string scenario = std::string(DQSD_MAPS) + "/open-sea-crossing-starboard.yaml";
  const CliRun p =
      run_dqsd("plan " + scenario + " --iterations 20000 --no-track --json --out " + out);
  ASSERT_EQ(p.code, 0) << p.out;
  const auto planned = nlohmann::json::parse(p.out);
  ASSERT_TRUE(planned.contains("colregs"));
  ASSERT_TRUE(planned.contains("colregs_compliance"));
  const auto& targets = planned["colregs"]["targets"];
  ASSERT_EQ(targets.size(), 1u);
  for (const char* k :
       {"target", "situation", "own_role", "rules", "dcpa_m", "tcpa_s", "verdict", "reasons"}) {
    EXPECT_TRUE(targets[0].contains(k)) << k;
  }
  EXPECT_EQ(targets[0]["situation"], "crossing_give_way");
  EXPECT_EQ(targets[0]["own_role"], "give_way");

  const CliRun c = run_dqsd("colregs " + out + "/route.geojson --scenario " + scenario + " --json");
  ASSERT_EQ(c.code, 0) << c.out;
  const auto j = nlohmann::json::parse(c.out);
  ASSERT_EQ(j["targets"].size(), 1u);
  EXPECT_EQ(j["targets"][0]["situation"], targets[0]["situation"]);
  EXPECT_EQ(j["targets"][0]["verdict"], targets[0]["verdict"]);
  EXPECT_NEAR(j["targets"][0]["dcpa_m"].get<double>(), targets[0]["dcpa_m"].get<double>(), 5.0);
  EXPECT_EQ(j["colregs_compliance"], planned["colregs_compliance"]);

  const CliRun text = run_dqsd("colregs " + out + "/route.geojson --scenario " + scenario);
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("from-starboard: crossing_give_way (give_way)"), std::string::npos)
      << text.out;
}

TEST(CliColregs, BadRouteFilesExitWith2AndNameTheField) {
  const std::string dir = fresh_dir("colregs_bad");
  std::filesystem::create_directories(dir);
  const std::string scenario = std::string(DQSD_MAPS) + "/open-sea-head-on.yaml";
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  const CliRun not_json =
      run_dqsd("colregs " + write("a.geojson", "{oops") + " --scenario " + scenario);
  EXPECT_EQ(not_json.code, 2) << not_json.out;
  EXPECT_NE(not_json.out.find("a.geojson"), std::string::npos) << not_json.out;
  const CliRun no_route =
      run_dqsd("colregs " + write("b.geojson", R"({"type": "FeatureCollection", "features": []})") +
               " --scenario " + scenario);
  EXPECT_EQ(no_route.code, 2);
  EXPECT_NE(no_route.out.find("kind"), std::string::npos) << no_route.out;
  const CliRun short_column = run_dqsd(
      "colregs " +
      write(
          "c.geojson",
          R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"kind": "route",
        "t_s": [0, 10], "heading_deg": [0], "speed_kn": [12, 12]}, "geometry": {"type": "LineString",
        "coordinates": [[103.8, 1.2], [103.8, 1.201]]}}]})") +
      " --scenario " + scenario);
  EXPECT_EQ(short_column.code, 2);
  EXPECT_NE(short_column.out.find("heading_deg"), std::string::npos) << short_column.out;
  const CliRun nan_time = run_dqsd(
      "colregs " +
      write(
          "d.geojson",
          R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"kind": "route",
        "t_s": [10, 5], "heading_deg": [0, 0], "speed_kn": [12, 12]}, "geometry": {"type": "LineString",
        "coordinates": [[103.8, 1.2], [103.8, 1.201]]}}]})") +
      " --scenario " + scenario);
  EXPECT_EQ(nan_time.code, 2);
  EXPECT_NE(nan_time.out.find("times must increase"), std::string::npos) << nan_time.out;
}

}  // namespace

namespace {

// `dqsd inspect --route`: a planned route read back from both of its files measures as planned;
// a route across land is reported with what it touches and exit 1.
TEST(CliInspect, ARouteReadBackFromGeoJsonAndRtzMeasuresAsPlanned) {
  const std::string out = fresh_dir("inspect_route");
  const std::string scenario = std::string(DQSD_MAPS) + "/strait-crossing.yaml";
  const CliRun planned =
      run_dqsd("plan " + scenario + " --iterations 3000 --no-smooth --json --out " + out, false);
  ASSERT_EQ(planned.code, 0) << planned.out;
  const auto p = nlohmann::json::parse(planned.out);
  for (const char* file : {"/route.geojson", "/route.rtz", "/route.s421.gml"}) {
    SCOPED_TRACE(file);
    const CliRun r = run_dqsd("inspect " + scenario + " --route " + out + file + " --json", false);
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["clear"].get<bool>());
    EXPECT_EQ(j["goal_distance_m"].get<double>(), 0.0);
    // The GeoJSON holds the planned states; the RTZ its legs, sailed straight through the turns.
    const double tol =
        std::string(file) == "/route.geojson" ? 1.0 : 0.02 * p["min_clearance_m"].get<double>();
    EXPECT_NEAR(j["min_clearance_m"].get<double>(), p["min_clearance_m"].get<double>(), tol);
    EXPECT_NEAR(j["length_m"].get<double>(), p["length_m"].get<double>(),
                0.01 * p["length_m"].get<double>());
  }
  // tests/data/rtz/hand-written-1.1.rtz runs north from the strait's start into the north coast.
  const CliRun aground =
      run_dqsd("inspect " + scenario + " --route " + std::string(DQSD_TEST_DATA) +
                   "/rtz/hand-written-1.1.rtz --json",
               false);
  EXPECT_EQ(aground.code, 1) << aground.out;
  const auto a = nlohmann::json::parse(aground.out);
  EXPECT_FALSE(a["clear"].get<bool>());
  EXPECT_EQ(a["contact"]["id"], "north-coast");
  EXPECT_TRUE(a["quality"]["length_ratio"].is_null());  // it does not reach the goal
  // tests/data/s421/hand-written-1.0.s421.gml is the same route as an S-421 route plan.
  const CliRun s421 = run_dqsd("inspect " + scenario + " --route " + std::string(DQSD_TEST_DATA) +
                                   "/s421/hand-written-1.0.s421.gml --json",
                               false);
  EXPECT_EQ(s421.code, 1) << s421.out;
  const auto b = nlohmann::json::parse(s421.out);
  EXPECT_EQ(b["contact"]["id"], "north-coast");
  EXPECT_NEAR(b["length_m"].get<double>(), a["length_m"].get<double>(), 1e-6);
  // A hand-written S-421 file sails with `dqsd track` (no scenario: open water).
  const CliRun sailed = run_dqsd(
      "track " + std::string(DQSD_TEST_DATA) + "/s421/hand-written-1.0.s421.gml --json", false);
  ASSERT_EQ(sailed.code, 0) << sailed.out;
  EXPECT_TRUE(nlohmann::json::parse(sailed.out)["completed"].get<bool>());
  for (const auto& [name, from, to, says] : std::vector<std::array<std::string, 4>>{
           {"nopos.s421.gml", "<gml:pos>1.250000 103.810000</gml:pos>", "",
            "routeWaypoint[R1.WPT.11].geometry"},
           {"nan.s421.gml", "1.250000 103.810000", "nan 103.81", "nan"},
           {"ns.s421.gml", "http://www.iho.int/S421/gml/1.0", "http://example.com/S421",
            "http://example.com/S421"},
           {"xtd.s421.gml", ">550.0<", ">5x0<", "routeWaypointLegStarboardXTDL"}}) {
    std::string text = slurp(std::string(DQSD_TEST_DATA) + "/s421/hand-written-1.0.s421.gml");
    text.replace(text.find(from), from.size(), to);
    const std::string bad = out + "/" + name;
    std::ofstream(bad) << text;
    for (const std::string& cmd :
         {"inspect " + scenario + " --route " + bad, std::string("track ") + bad}) {
      const CliRun r = run_dqsd(cmd);
      EXPECT_EQ(r.code, 2) << cmd << "\n" << r.out;
      EXPECT_NE(r.out.find(bad), std::string::npos) << r.out;
      EXPECT_NE(r.out.find(says), std::string::npos) << r.out;
    }
  }
  const CliRun missing = run_dqsd("inspect " + scenario + " --route " + out + "/no-such.rtz");
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.out.find("no-such.rtz"), std::string::npos) << missing.out;
}

}  // namespace
