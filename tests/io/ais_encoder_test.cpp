// The library's AIS encoder (io/ais_encoder.hpp, for the simulator's side of the NMEA loop)
// against the project's decoder and against the tests' own encoder (tests/io/ais_encoder.hpp):
// three implementations written apart must agree.
#include "dqsd/io/ais_encoder.hpp"

#include <gtest/gtest.h>

#include "ais_encoder.hpp"
#include "dqsd/io/ais.hpp"
#include "dqsd/io/nmea.hpp"

namespace {

std::optional<dqsd::io::AisMessage> decode(const std::vector<std::string>& lines) {
  dqsd::io::AisDecoder d;
  std::optional<dqsd::io::AisMessage> m;
  for (const std::string& l : lines) {
    EXPECT_EQ(dqsd::io::parse_nmea(l).status, dqsd::io::NmeaStatus::ok) << l;
    m = d.feed(l);
  }
  return m;
}

TEST(AisEncoder, Type1AgreesWithTheTestsEncoderAndDecodes) {
  dqsd::io::AisPositionReport r;
  r.mmsi = 563200001;
  r.lat_deg = 1.2634567;
  r.lon_deg = -103.8123456;
  r.sog_kn = 12.3;
  r.cog_deg = 181.7;
  r.heading_deg = 182;
  r.utc_second = 42;
  const auto lines = dqsd::io::ais_type1_sentences(r);
  ASSERT_EQ(lines.size(), 1u);
  dqsd::testing::Type1 t;
  t.mmsi = r.mmsi;
  t.lat_deg = r.lat_deg;
  t.lon_deg = r.lon_deg;
  t.sog_tenths = 123;
  t.cog_tenths = 1817;
  t.heading = 182;
  t.second = 42;
  EXPECT_EQ(lines[0], dqsd::testing::ais_sentence(dqsd::testing::type1_bits(t)));
  const auto m = decode(lines);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->type, 1);
  EXPECT_EQ(m->mmsi, r.mmsi);
  EXPECT_NEAR(*m->position->lat_deg, r.lat_deg, 1.0 / 600000.0);
  EXPECT_NEAR(*m->position->lon_deg, r.lon_deg, 1.0 / 600000.0);
  EXPECT_DOUBLE_EQ(*m->position->sog_kn, 12.3);
  EXPECT_DOUBLE_EQ(*m->position->cog_deg, 181.7);
  EXPECT_EQ(*m->position->heading_deg, 182);
}

TEST(AisEncoder, Type18AndType5Decode) {
  dqsd::io::AisPositionReport r;
  r.mmsi = 503000400;
  r.lat_deg = -33.85;
  r.lon_deg = 151.21;
  r.sog_kn = 5.5;
  r.cog_deg = 359.9;
  const auto b = decode(dqsd::io::ais_type18_sentences(r, 1797494400.0));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->type, 18);
  EXPECT_NEAR(*b->position->lat_deg, -33.85, 1.0 / 600000.0);
  EXPECT_DOUBLE_EQ(*b->position->cog_deg, 359.9);
  EXPECT_FALSE(b->position->heading_deg.has_value());  // not given: 511, not available
  EXPECT_DOUBLE_EQ(*b->time_unix_s, 1797494400.0);     // from the tag block

  dqsd::io::AisStaticReport s;
  s.mmsi = 563200002;
  s.name = "Southbound tanker";  // lower case is written as upper case
  s.callsign = "9V1234";
  s.destination = "SINGAPORE";
  s.ship_type = 80;
  s.to_bow_m = 160;
  s.to_stern_m = 40;
  s.to_port_m = 16;
  s.to_starboard_m = 16;
  s.draught_m = 10.5;
  const auto lines = dqsd::io::ais_type5_sentences(s, 3);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].substr(0, 15), "!AIVDM,2,1,3,A,");
  const auto m = decode(lines);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->type, 5);
  EXPECT_EQ(m->statics->name, "SOUTHBOUND TANKER");
  EXPECT_EQ(m->statics->callsign, "9V1234");
  EXPECT_EQ(m->statics->destination, "SINGAPORE");
  EXPECT_EQ(m->statics->to_bow_m + m->statics->to_stern_m, 200);
  EXPECT_EQ(m->statics->to_port_m + m->statics->to_starboard_m, 32);
  EXPECT_DOUBLE_EQ(*m->statics->draught_m, 10.5);
}

}  // namespace
