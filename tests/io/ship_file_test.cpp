// Ship files: strict reading, and messages that name the file, field and value.
#include "dqsd/io/ship_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace dqsd::io {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  // Named after the test: CTest runs the tests of this file in parallel processes.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto path =
      std::filesystem::temp_directory_path() / ("dqsd_test_" + test + "_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

const char* kValid = R"(name: t
length_m: 175
beam_m: 25.4
draft_m: 9.5
displacement_m3: 24154
block_coefficient: 0.572
design_speed_kn: 20
rudder: {area_m2: 33.0, height_m: 7.7, max_deg: 35, rate_deg_s: 3, time_constant_s: 2.5}
derivatives: {method: kijima1990}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

// Expects read_ship_file to throw an InputError whose message contains every fragment.
void expect_error(const std::string& text, std::initializer_list<const char*> fragments) {
  const std::string path = write_temp("bad", text);
  try {
    read_ship_file(path);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    for (const char* f : fragments) EXPECT_NE(what.find(f), std::string::npos) << what;
  }
}

TEST(ShipFile, ReadsAValidFileWithARegression) {
  const ship::Ship s = read_ship_file(write_temp("valid", kValid));
  EXPECT_EQ(s.particulars.name, "t");
  EXPECT_DOUBLE_EQ(s.particulars.design_speed_mps, 20.0 * dqsd::units::kKnot_mps);
  EXPECT_NEAR(s.particulars.rudder.max_rad, dqsd::units::deg(35.0), 1e-15);
  EXPECT_EQ(s.method, ship::DerivativeMethod::kijima1990);
  EXPECT_LT(s.derivatives.Yv, 0.0);
}

TEST(ShipFile, ReadsExplicitDerivatives) {
  const ship::Ship s = read_ship_file(DQSD_TEST_DATA "/explicit_ship.yaml");
  EXPECT_EQ(s.method, ship::DerivativeMethod::explicit_values);
  EXPECT_DOUBLE_EQ(s.derivatives.Yv, -0.315);
  EXPECT_DOUBLE_EQ(s.derivatives.Ndelta, 0.03);
  EXPECT_NE(s.derivatives.nonlinear.N_bbr, 0.0);  // Kijima's terms filled in
}

TEST(ShipFile, MissingFieldIsNamed) {
  expect_error(replace(kValid, "draft_m: 9.5\n", ""), {"draft_m", "missing"});
}

TEST(ShipFile, NegativeFieldIsNamedWithItsValue) {
  expect_error(replace(kValid, "beam_m: 25.4", "beam_m: -25.4"), {"beam_m", "-25.4", ":3"});
}

TEST(ShipFile, UnknownKeysAreErrors) {
  expect_error(replace(kValid, "name: t", "name: t\nbeem_m: 3"), {"beem_m", "unknown key"});
  expect_error(replace(kValid, "time_constant_s: 2.5", "time_constant_s: 2.5, colour: red"),
               {"rudder.colour", "unknown key"});
}

TEST(ShipFile, WrongTypesAndNonFiniteValues) {
  expect_error(replace(kValid, "length_m: 175", "length_m: long"), {"length_m", "long", "number"});
  expect_error(replace(kValid, "length_m: 175", "length_m: .nan"), {"length_m", "finite"});
  expect_error(replace(kValid, "block_coefficient: 0.572", "block_coefficient: 1.4"),
               {"block_coefficient", "1.4"});
  expect_error(replace(kValid, "max_deg: 35", "max_deg: 0"), {"rudder.max_deg", "0"});
  expect_error(replace(kValid, "{method: kijima1990}", "{method: guess}"),
               {"derivatives.method", "guess"});
  expect_error("name: [unclosed", {"YAML"});
}

TEST(ShipFile, MissingFileAndUnknownPreset) {
  EXPECT_ERROR(read_ship_file("/nonexistent/ship.yaml"), InputError, "/nonexistent/ship.yaml",
               "not found");
  try {
    load_ship("esso-osak");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("esso-osak"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("esso-osaka"), std::string::npos);  // lists the presets
  }
}

}  // namespace
}  // namespace dqsd::io
