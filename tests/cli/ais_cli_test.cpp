// `dqsd ais` and `dqsd plan --ais` on the shipped sample (maps/ais/open-sea-traffic.nmea, written
// by a Python encoder apart from dqsd), and their bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "../io/ais_encoder.hpp"
#include "dqsd/world/geo.hpp"
#include "run_command.hpp"

namespace {

using CliRun = dqsd::testing::CommandResult;
using dqsd::testing::run_dqsd;

const std::string kSample = std::string(DQSD_MAPS) + "/ais/open-sea-traffic.nmea";
const std::string kScenario = std::string(DQSD_MAPS) + "/open-sea-crossing-starboard.yaml";

// `dqsd plan ARGS --iterations 20000 --no-smooth --no-track --json` into a fresh folder `out`;
// exit 0 expected, the JSON summary returned.
nlohmann::json plan_json(const std::string& args, const std::string& out) {
  std::filesystem::remove_all(out);
  const CliRun r = run_dqsd(
      "plan " + args + " --iterations 20000 --no-smooth --no-track --json --out " + out, false);
  EXPECT_EQ(r.code, 0) << r.out;
  return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(CliAis, ListsTheSampleVesselsAndWhatWasSkipped) {
  const CliRun r = run_dqsd(
      "ais " + kSample + " --scenario " + kScenario + " --time 2026-12-15T21:30:00Z --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["counts"]["bad_checksum"], 1);
  EXPECT_EQ(j["counts"]["fragments_dropped"], 1);
  EXPECT_EQ(j["counts"]["other_types"], 1);
  EXPECT_EQ(j["counts"]["decoded"], 7);
  ASSERT_EQ(j["vessels"].size(), 4u);
  ASSERT_EQ(j["targets"].size(), 3u);  // the own ship (!AIVDO) is not a target
  EXPECT_EQ(j["left_out"]["own"], 1);
  bool pioneer = false;
  for (const auto& t : j["targets"]) {
    if (t["id"] != "STRAITS PIONEER (563000200)") continue;
    pioneer = true;
    // Reported 30 s before the planning time at 12 kn westward, from 30 s of its run east of the
    // scenario's own target (1.2669959 N, 103.8582413 E): dead-reckoned back onto that position,
    // to the encoder's rounding (1/600000°, 0.19 m) and its flat-earth offset (below 0.1 m).
    const Eigen::Vector2d expected =
        dqsd::world::LocalProjection({1.2, 103.8}).to_local({1.2669959, 103.8582413});
    EXPECT_NEAR(t["north_m"].get<double>(), expected.x(), 0.5);
    EXPECT_NEAR(t["east_m"].get<double>(), expected.y(), 0.5);
    EXPECT_DOUBLE_EQ(t["length_m"].get<double>(), 180.0);
    EXPECT_DOUBLE_EQ(t["beam_m"].get<double>(), 30.0);
    EXPECT_NEAR(t["course_deg"].get<double>(), 270.0, 1e-9);
  }
  EXPECT_TRUE(pioneer);
  // The readable listing names them too.
  const CliRun text = run_dqsd("ais " + kSample);
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("SEA BREEZE"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("1 bad checksums"), std::string::npos) << text.out;
}

TEST(CliAis, PlansAmongTheAisTargets) {
  const auto j =
      plan_json(kScenario + " --ais " + kSample + " --ais-time 2026-12-15T21:30:00Z --ais-replace",
                "/tmp/dqsd_cli_ais_plan");
  EXPECT_EQ(j["status"], "exact");
  EXPECT_EQ(j["ais"]["targets"], 3);
  EXPECT_EQ(j["ais"]["stopped_by_status"], 1);  // the tanker at anchor reporting 0.1 kn
  EXPECT_GT(j["min_clearance_m"].get<double>(), 0.0);
  // The COLREGs evaluation judges the AIS targets (the scenario's own were replaced).
  int ais_targets = 0;
  for (const auto& t : j["colregs"]["targets"])
    ais_targets += t["target"].get<std::string>().find("(5") != std::string::npos;
  EXPECT_EQ(ais_targets, 2);  // the two named ones; the anchored tanker has no static report
}

// The shipped real coast (Natural Earth through GDAL) with the traffic of the AIS file its
// scenario names: planned clear, and the two encounters the file sets up are judged.
TEST(CliAis, TheGibraltarScenarioPlansAmongTheTrafficItNames) {
  const std::string out = "/tmp/dqsd_cli_ais_gibraltar";
  const auto j = plan_json(std::string(DQSD_MAPS) + "/gibraltar-strait.yaml", out);
  EXPECT_EQ(j["status"], "exact");
  EXPECT_GT(j["min_clearance_m"].get<double>(), 0.0);
  std::map<std::string, std::string> situation;
  for (const auto& t : j["colregs"]["targets"])
    situation[t["target"].get<std::string>()] = t["situation"].get<std::string>();
  EXPECT_EQ(situation.size(), 5u);
  EXPECT_EQ(situation["ESTRECHO EXPRESS (242000400)"], "crossing_give_way");
  EXPECT_EQ(situation["MED CARRIER (224000300)"], "overtaking");
  // `dqsd ais` with this scenario takes its time: too: the ferry's report, the file's latest, is
  // 2 s old at 08:00:00 (it would be 0 s old at the latest report's time).
  const CliRun listed =
      run_dqsd("ais " + std::string(DQSD_MAPS) + "/ais/gibraltar-traffic.nmea --scenario " +
                   std::string(DQSD_MAPS) + "/gibraltar-strait.yaml --json",
               false);
  ASSERT_EQ(listed.code, 0) << listed.out;
  bool ferry = false;
  const auto vessels = nlohmann::json::parse(listed.out)["vessels"];
  for (const auto& v : vessels) {
    if (v["mmsi"] != 242000400) continue;
    ferry = true;
    EXPECT_DOUBLE_EQ(v["age_s"].get<double>(), 2.0);
  }
  EXPECT_TRUE(ferry);
  // route.rtz's schedule departs at the scenario's time:.
  std::ifstream rtz(out + "/route.rtz");
  const std::string text((std::istreambuf_iterator<char>(rtz)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("2026-12-17T08:00:00Z"), std::string::npos);
}

TEST(CliAis, BadAisInputExitsWith2AndSaysWhy) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dqsd_cli_ais_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string junk = (dir / "junk.nmea").string();
  std::ofstream(junk) << "hello\n!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B\n";
  CliRun r = run_dqsd("ais " + junk);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(junk), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no usable AIS position report"), std::string::npos) << r.out;

  r = run_dqsd("ais " + kSample + " --time yesterday");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--time = 'yesterday'"), std::string::npos) << r.out;
  r = run_dqsd("ais " + kSample + " --range-nm -1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--range-nm"), std::string::npos) << r.out;

  // A vessel reporting from the own ship's start without being known as the own ship (no
  // !AIVDO, no own_ship.mmsi): refused, naming the file, the line and the MMSI.
  dqsd::testing::Type1 echo;
  echo.mmsi = 563999999;
  echo.lat_deg = 1.2;
  echo.lon_deg = 103.8;
  echo.sog_tenths = 120;
  echo.cog_tenths = 0;
  echo.heading = 0;
  const std::string echo_file = (dir / "echo.nmea").string();
  std::ofstream(echo_file) << "# the own ship's own report, as a receiver hears it\n"
                           << dqsd::testing::ais_sentence(dqsd::testing::type1_bits(echo)) << "\n";
  const std::string out = (dir / "out").string();
  r = run_dqsd("plan " + kScenario + " --ais " + echo_file + " --iterations 100 --out " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(echo_file + ":2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("563999999"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("own_ship.mmsi"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written for bad input";
  r = run_dqsd("plan " + kScenario + " --ais-replace --iterations 100 --out " + out);
  EXPECT_EQ(r.code, 2) << r.out;
}

}  // namespace
