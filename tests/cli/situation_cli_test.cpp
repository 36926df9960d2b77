// `dqsd plan` on a DNV maritime-schema traffic situation (io/traffic_situation.hpp): a plan end to
// end, the own route written back with --situation-out, never over a user's file, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "dqsd/io/traffic_situation.hpp"
#include "dqsd/units.hpp"
#include "run_command.hpp"
#include "test_tier.hpp"

namespace {

namespace fs = std::filesystem;
using dqsd::testing::run_dqsd;

std::string fresh_dir(const std::string& name) {
  const std::string d = "/tmp/dqsd_situation_cli_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Metres between two positions (local flat earth: enough over a few hundred metres).
double distance_m(const dqsd::world::GeoPoint& a, const dqsd::world::GeoPoint& b) {
  const double north = (a.lat_deg - b.lat_deg) * 111320.0;
  const double east = (a.lon_deg - b.lon_deg) * 111320.0 *
                      std::cos(dqsd::units::deg(0.5 * (a.lat_deg + b.lat_deg)));
  return std::hypot(north, east);
}

const std::string kImazu = std::string(DQSD_MAPS) + "/imazu/imazu-02.json";

TEST(CliSituation, PlansASituationAndWritesTheOwnRouteInTheOutputLayout) {
  const std::string dir = fresh_dir("plan");
  const std::string out = dir + "/own-route.json";
  const auto r =
      run_dqsd("plan " + kImazu + " --iterations " +
                   std::to_string(dqsd::testing::tier_iterations(3000, 1000)) +
                   " --no-smooth --no-track --json --out " + dir + "/o --situation-out " + out,
               false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["situation_out"], out);
  ASSERT_TRUE(j.contains("situation_notes"));
  EXPECT_NE(j["situation_notes"].dump().find("preset 'esso-osaka'"), std::string::npos)
      << j["situation_notes"];
  // The file in maritime-schema 0.2.0's SituationOutput layout, with what the schema requires.
  const auto o = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(o["version"], "0.2.0");
  for (const char* k : {"name", "vendor", "version"})
    EXPECT_TRUE(o["systemUnderTest"]["configuration"][k].is_string()) << k;
  const auto& event = o["systemUnderTest"]["eventData"][0];
  EXPECT_TRUE(event["time"].is_string());
  EXPECT_TRUE(event["ownShip"]["sog"].is_number());
  // Read back: from the own start to within the goal radius of the last own waypoint.
  const auto situation = nlohmann::json::parse(slurp(kImazu));
  const auto& wps = situation["ownShip"]["waypoints"];
  const dqsd::world::GeoPoint start{wps[0]["position"]["lat"], wps[0]["position"]["lon"]};
  const dqsd::world::GeoPoint goal{wps[1]["position"]["lat"], wps[1]["position"]["lon"]};
  const std::vector<dqsd::io::SituationWaypoint> route = dqsd::io::read_situation_output(out);
  ASSERT_GE(route.size(), 2u);
  EXPECT_LT(distance_m(route.front().position, start), 1.0);
  EXPECT_LT(distance_m(route.back().position, goal), 600.0);
  EXPECT_FALSE(route.front().sog_kn);  // the first waypoint has no leg
  for (std::size_t i = 1; i < route.size(); ++i) {
    ASSERT_TRUE(route[i].sog_kn) << i;
    EXPECT_GT(*route[i].sog_kn, 0.0) << i;
    EXPECT_LT(*route[i].sog_kn, 20.0)
        << i;  // the own ship sails at 12 kn, esso-osaka's ~16 at most
  }
}

TEST(CliSituation, NeverOverwritesAnExistingFileWithoutForce) {
  const std::string dir = fresh_dir("exists");
  const std::string out = dir + "/mine.json";
  std::ofstream(out) << "mine\n";
  auto r =
      run_dqsd("plan " + kImazu + " --iterations 300 --out " + dir + "/o --situation-out " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(out), "mine\n");
  EXPECT_FALSE(fs::exists(dir + "/o"));  // refused before anything was written
  r = run_dqsd("plan " + kImazu + " --iterations " +
               std::to_string(dqsd::testing::tier_iterations(3000, 1000)) +
               " --no-smooth --no-track --out " + dir + "/o --situation-out " + out + " --force");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(out))["version"], "0.2.0");
}

TEST(CliSituation, SchemaViolationsExitWith2NamingThePointerAndValue) {
  const std::string dir = fresh_dir("bad");
  auto j = nlohmann::json::parse(slurp(kImazu));
  j["targetShips"][0]["initial"]["cog"] = 400;
  j["ownShip"]["static"].erase("id");
  const std::string bad = dir + "/bad.json";
  std::ofstream(bad) << j.dump(2);
  auto r = run_dqsd("plan " + bad + " --iterations 300 --out " + dir + "/o");
  EXPECT_EQ(r.code, 2) << r.out;
  for (const char* part : {"bad.json", "/targetShips/0/initial/cog", "400", "/ownShip/static/id"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << ": " << r.out;
  EXPECT_FALSE(fs::exists(dir + "/o"));
  std::ofstream(bad) << "{\"version\": \"0.2.0\", \"ownShip\": ";  // truncated
  r = run_dqsd("plan " + bad + " --iterations 300 --out " + dir + "/o");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("not valid JSON"), std::string::npos) << r.out;
}

}  // namespace
