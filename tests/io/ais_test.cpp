// The AIS decoder against published worked examples, its bit tables, the sentence rules (checksum,
// multi-sentence assembly, fill bits, bad input counted and skipped), and vessels made targets.
//
// The worked examples are sentences and decoded values from the gpsd project's test/sample.aivdm
// (BSD; contributed by K. Schwehr, M. Greene and Nirgal, checked there against the noaadata tools
// and the Maritec decoder). Only the sentences and the published values are used.
#include "dqsd/io/ais.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "ais_encoder.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace dqsd::io {
namespace {

constexpr double kPosTol = 1e-6;  // degrees: the published values carry 6-10 decimals

AisMessage one(const std::string& sentence) {
  AisDecoder d;
  const std::optional<AisMessage> m = d.feed(sentence);
  EXPECT_TRUE(m.has_value()) << sentence;
  return m.value_or(AisMessage{});
}

TEST(AisTables, ArmourCharactersMapOneToOneOntoSixBits) {
  std::set<int> values;
  for (int c = 0; c < 256; ++c) {
    const int v = ais_armour_value(static_cast<char>(c));
    const bool valid = (c >= '0' && c <= 'W') || (c >= '`' && c <= 'w');
    EXPECT_EQ(v >= 0, valid) << "character " << c;
    if (v >= 0) values.insert(v);
  }
  EXPECT_EQ(values.size(), 64u);
  EXPECT_EQ(*values.begin(), 0);
  EXPECT_EQ(*values.rbegin(), 63);
  EXPECT_EQ(ais_armour_value('0'), 0);
  EXPECT_EQ(ais_armour_value('W'), 39);
  EXPECT_EQ(ais_armour_value('`'), 40);
  EXPECT_EQ(ais_armour_value('w'), 63);
}

TEST(AisTables, SixBitTextIsTheItuTable) {
  // ITU-R M.1371-5 Table 47: 0 '@', 1-26 'A'-'Z', 27-31 '[\]^_', 32 ' ', 33-63 '!'..'?'.
  EXPECT_EQ(ais_text_char(0), '@');
  EXPECT_EQ(ais_text_char(1), 'A');
  EXPECT_EQ(ais_text_char(26), 'Z');
  EXPECT_EQ(ais_text_char(31), '_');
  EXPECT_EQ(ais_text_char(32), ' ');
  EXPECT_EQ(ais_text_char(46), '.');
  EXPECT_EQ(ais_text_char(48), '0');
  EXPECT_EQ(ais_text_char(57), '9');
  EXPECT_EQ(ais_text_char(63), '?');
}

TEST(AisTables, ChecksumIsTheXorBetweenStartAndStar) {
  // From the sentence "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A".
  EXPECT_EQ(nmea_checksum("AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0"), 0x4Au);
}

TEST(AisWorkedExamples, ClassAPositionReports) {
  {
    const AisMessage m = one("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A");
    EXPECT_EQ(m.type, 1);
    EXPECT_EQ(m.mmsi, 371798000u);
    ASSERT_TRUE(m.position);
    EXPECT_EQ(m.position->nav_status, 0);
    EXPECT_FALSE(m.position->rot_deg_per_min);  // -127: turning left faster than 5°/30 s, no rate
    EXPECT_DOUBLE_EQ(*m.position->sog_kn, 12.3);
    EXPECT_NEAR(*m.position->lon_deg, -123.395383333, kPosTol);
    EXPECT_NEAR(*m.position->lat_deg, 48.38163333333, kPosTol);
    EXPECT_DOUBLE_EQ(*m.position->cog_deg, 224.0);
    EXPECT_EQ(*m.position->heading_deg, 215);
    EXPECT_EQ(m.position->utc_second, 33);
  }
  {
    const AisMessage m = one("!AIVDM,1,1,,A,16SteH0P00Jt63hHaa6SagvJ087r,0*42");
    EXPECT_EQ(m.mmsi, 440348000u);
    EXPECT_DOUBLE_EQ(*m.position->sog_kn, 0.0);
    EXPECT_NEAR(*m.position->lon_deg, -70.7582, kPosTol);
    EXPECT_NEAR(*m.position->lat_deg, 43.08015, kPosTol);
    EXPECT_DOUBLE_EQ(*m.position->cog_deg, 93.4);
    EXPECT_FALSE(m.position->heading_deg);  // 511: not available
    EXPECT_EQ(m.position->utc_second, 13);
  }
  {
    const AisMessage m = one("!AIVDM,1,1,,B,25Cjtd0Oj;Jp7ilG7=UkKBoB0<06,0*60");
    EXPECT_EQ(m.type, 2);
    EXPECT_EQ(m.mmsi, 356302000u);
    EXPECT_EQ(m.channel, 'B');
    EXPECT_DOUBLE_EQ(*m.position->sog_kn, 13.9);
    EXPECT_NEAR(*m.position->lon_deg, -71.62614333333333, kPosTol);
    EXPECT_NEAR(*m.position->lat_deg, 40.39235833333333, kPosTol);
    EXPECT_DOUBLE_EQ(*m.position->cog_deg, 87.7);
    EXPECT_EQ(*m.position->heading_deg, 91);
    EXPECT_EQ(m.position->utc_second, 41);
  }
  {
    const AisMessage m = one("!AIVDM,1,1,,A,38Id705000rRVJhE7cl9n;160000,0*40");
    EXPECT_EQ(m.type, 3);
    EXPECT_EQ(m.mmsi, 563808000u);
    EXPECT_EQ(m.position->nav_status, 5);  // moored
    EXPECT_DOUBLE_EQ(*m.position->rot_deg_per_min, 0.0);
    EXPECT_DOUBLE_EQ(*m.position->sog_kn, 0.0);
    EXPECT_NEAR(*m.position->lon_deg, -76.32753333333333, kPosTol);
    EXPECT_NEAR(*m.position->lat_deg, 36.91, kPosTol);
    EXPECT_DOUBLE_EQ(*m.position->cog_deg, 252.0);
    EXPECT_EQ(*m.position->heading_deg, 352);
    EXPECT_EQ(m.position->utc_second, 35);
  }
}

TEST(AisWorkedExamples, TwoSentenceStaticAndVoyageData) {
  AisDecoder d;
  EXPECT_FALSE(
      d.feed("!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C"));
  const std::optional<AisMessage> m = d.feed("!AIVDM,2,2,1,A,88888888880,2*25");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->type, 5);
  EXPECT_EQ(m->mmsi, 351759000u);
  ASSERT_TRUE(m->statics);
  EXPECT_EQ(m->statics->imo, 9134270);
  EXPECT_EQ(m->statics->callsign, "3FOF8");
  EXPECT_EQ(m->statics->name, "EVER DIADEM");
  EXPECT_EQ(m->statics->ship_type, 70);
  EXPECT_EQ(m->statics->to_bow_m, 225);
  EXPECT_EQ(m->statics->to_stern_m, 70);
  EXPECT_EQ(m->statics->to_port_m, 1);
  EXPECT_EQ(m->statics->to_starboard_m, 31);
  EXPECT_DOUBLE_EQ(*m->statics->draught_m, 12.2);
  EXPECT_EQ(m->statics->destination, "NEW YORK");
  EXPECT_EQ(d.counts().sentences, 2);
  EXPECT_EQ(d.counts().messages, 1);
}

TEST(AisWorkedExamples, ClassBPositionAndStaticReports) {
  {
    const AisMessage m = one("!AIVDM,1,1,,A,B52K>;h00Fc>jpUlNV@ikwpUoP06,0*4C");
    EXPECT_EQ(m.type, 18);
    EXPECT_EQ(m.mmsi, 338087471u);
    EXPECT_DOUBLE_EQ(*m.position->sog_kn, 0.1);
    EXPECT_NEAR(*m.position->lon_deg, -74.07213166666667, kPosTol);
    EXPECT_NEAR(*m.position->lat_deg, 40.68454, kPosTol);
    EXPECT_DOUBLE_EQ(*m.position->cog_deg, 79.6);
    EXPECT_FALSE(m.position->heading_deg);
    EXPECT_EQ(m.position->utc_second, 49);
  }
  {
    const AisMessage m =
        one("!AIVDM,1,1,,B,C5N3SRgPEnJGEBT>NhWAwwo862PaLELTBJ:V00000000S0D:R220,0*0B");
    EXPECT_EQ(m.type, 19);
    EXPECT_EQ(m.mmsi, 367059850u);
    EXPECT_DOUBLE_EQ(*m.position->sog_kn, 8.7);
    EXPECT_NEAR(*m.position->lon_deg, -88.8103916667, kPosTol);
    EXPECT_NEAR(*m.position->lat_deg, 29.543695, kPosTol);
    EXPECT_DOUBLE_EQ(*m.position->cog_deg, 335.9);
    EXPECT_EQ(m.position->utc_second, 46);
    EXPECT_EQ(m.statics->name, "CAPT.J.RIMES");
    EXPECT_EQ(m.statics->ship_type, 70);
    EXPECT_EQ(m.statics->to_bow_m, 5);
    EXPECT_EQ(m.statics->to_stern_m, 21);
    EXPECT_EQ(m.statics->to_port_m, 4);
    EXPECT_EQ(m.statics->to_starboard_m, 4);
  }
  {
    const AisMessage a = one("!AIVDM,1,1,,A,H42O55i18tMET00000000000000,2*6D");
    EXPECT_EQ(a.type, 24);
    EXPECT_EQ(a.mmsi, 271041815u);
    EXPECT_EQ(a.part, 0);
    EXPECT_EQ(a.statics->name, "PROGUY");
    const AisMessage b = one("!AIVDM,1,1,,A,H42O55lti4hhhilD3nink000?050,0*40");
    EXPECT_EQ(b.part, 1);
    EXPECT_EQ(b.statics->ship_type, 60);
    EXPECT_EQ(b.statics->callsign, "TC6163");
    EXPECT_EQ(b.statics->to_bow_m, 0);
    EXPECT_EQ(b.statics->to_stern_m, 15);
    EXPECT_EQ(b.statics->to_port_m, 0);
    EXPECT_EQ(b.statics->to_starboard_m, 5);
  }
}

TEST(AisSentences, InterleavedMultiSentenceMessagesOnTwoChannelsBothComplete) {
  // gpsd's channel multiplexing case: two type 5 messages, their parts interleaved.
  AisDecoder d;
  EXPECT_FALSE(
      d.feed("!AIVDM,2,1,6,B,542M92h00001@<7;?G0PD4i@R0<tqA8tj37>220o0h:2240Ht50000000000,0*3B"));
  EXPECT_FALSE(d.feed(
      "!AIVDM,2,1,2,A,542M92h00001@<7;?G0PD4i@R0<tqA8tj37>220o0h:2240Ht500000000000000,0*3C"));
  const auto a = d.feed("!AIVDM,2,2,2,A,0000002,2*24");
  const auto b = d.feed("!AIVDM,2,2,6,B,00000000000,2*21");
  ASSERT_TRUE(a);
  ASSERT_TRUE(b);
  EXPECT_EQ(a->type, 5);
  EXPECT_EQ(b->type, 5);
  EXPECT_EQ(a->mmsi, b->mmsi);
  EXPECT_EQ(d.counts().fragments_dropped, 0);
}

TEST(AisSentences, BadInputIsCountedAndSkipped) {
  AisDecoder d;
  EXPECT_FALSE(d.feed("AIVDM,2,2,1,B,00000000000,2*26"));                   // no start character
  EXPECT_FALSE(d.feed("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B"));  // checksum off by one
  EXPECT_FALSE(d.feed("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0"));     // no checksum
  EXPECT_FALSE(d.feed("!AIVDM,2,2,7,A,88888888880,2*23"));  // a part 2 without part 1
  EXPECT_FALSE(
      d.feed("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47"));  // other NMEA
  EXPECT_FALSE(d.feed("!AIVDM,1,1,,A,15RTgt0P,0*57"));                      // a type 1 of 48 bits
  EXPECT_FALSE(d.feed("!AIVDM,1,1,,A,403OviQuMGCqWrRO9>E6fE700@GO,0*4D"));  // type 4: not supported
  const AisCounts& c = d.counts();
  EXPECT_EQ(c.lines, 7);
  EXPECT_EQ(c.malformed, 2);
  EXPECT_EQ(c.bad_checksum, 1);
  EXPECT_EQ(c.fragments_dropped, 1);
  EXPECT_EQ(c.other_sentences, 1);
  EXPECT_EQ(c.too_short, 1);
  EXPECT_EQ(c.other_types, 1);
  EXPECT_EQ(c.by_type.at(4), 1);
  EXPECT_EQ(c.decoded, 0);
  // A good sentence after all that still decodes.
  EXPECT_TRUE(d.feed("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A"));
}

TEST(AisSentences, AStartedMessageReplacedByANewFirstPartDropsItsParts) {
  AisDecoder d;
  EXPECT_FALSE(
      d.feed("!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C"));
  EXPECT_FALSE(
      d.feed("!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C"));
  EXPECT_TRUE(d.feed("!AIVDM,2,2,1,A,88888888880,2*25"));
  EXPECT_EQ(d.counts().fragments_dropped, 1);
}

TEST(AisSentences, TagBlockTimeAndEncodedRoundTrip) {
  testing::Type1 r;
  r.mmsi = 257012345;
  r.status = 0;
  r.lat_deg = 59.5;
  r.lon_deg = 10.25;
  r.sog_tenths = 123;
  r.cog_tenths = 2705;
  r.heading = 271;
  r.second = 12;
  const std::string line = testing::ais_sentence(testing::type1_bits(r), false, 1797370200);
  const AisMessage m = one(line);
  EXPECT_EQ(m.mmsi, r.mmsi);
  EXPECT_DOUBLE_EQ(*m.time_unix_s, 1797370200.0);
  EXPECT_NEAR(*m.position->lat_deg, 59.5, 1e-9);
  EXPECT_NEAR(*m.position->lon_deg, 10.25, 1e-9);
  EXPECT_DOUBLE_EQ(*m.position->sog_kn, 12.3);
  EXPECT_DOUBLE_EQ(*m.position->cog_deg, 270.5);
  EXPECT_EQ(*m.position->heading_deg, 271);
  // Negative coordinates (two's complement fields) and the own ship's sentence.
  r.lat_deg = -33.8;
  r.lon_deg = -70.6;
  const AisMessage own = one(testing::ais_sentence(testing::type1_bits(r), true));
  EXPECT_TRUE(own.own);
  EXPECT_NEAR(*own.position->lat_deg, -33.8, 1e-6);
  EXPECT_NEAR(*own.position->lon_deg, -70.6, 1e-6);
}

TEST(AisSentences, NotAvailableValuesAreEmpty) {
  testing::Type1 r;  // defaults: lat 91, lon 181, SOG 102.3, COG 360, heading 511, second 60
  r.mmsi = 1;
  const AisMessage m = one(testing::ais_sentence(testing::type1_bits(r)));
  ASSERT_TRUE(m.position);
  EXPECT_FALSE(m.position->lat_deg);
  EXPECT_FALSE(m.position->lon_deg);
  EXPECT_FALSE(m.position->sog_kn);
  EXPECT_FALSE(m.position->cog_deg);
  EXPECT_FALSE(m.position->heading_deg);
  EXPECT_EQ(m.position->utc_second, 60);
}

// --- vessels and targets ---------------------------------------------------------------------

constexpr long long kT0 = 1797370200;  // 2026-12-15T21:30:00Z

std::string at(const testing::Type1& r, long long t, bool own = false) {
  return testing::ais_sentence(testing::type1_bits(r), own, t);
}

TEST(AisTargets, DeadReckonedAtCogAndSogWithSizesFromTheStaticReport) {
  const world::LocalProjection proj(world::GeoPoint{1.2, 103.8});
  testing::Type1 r;
  r.mmsi = 563000001;
  r.lat_deg = 1.2;
  r.lon_deg = 103.8;
  r.sog_tenths = 100;  // 10 kn
  r.cog_tenths = 900;  // east
  r.heading = 90;
  AisTraffic traffic;
  traffic.feed(at(r, kT0));
  // The 71-character type 5 in two sentences, as a transponder sends it.
  const auto parts =
      testing::ais_sentences(testing::type5_bits(563000001, "PACIFIC STAR", 150, 50, 12, 20), 3);
  ASSERT_EQ(parts.size(), 2u);
  for (const std::string& line : parts) traffic.feed(line);
  AisTargetOptions o;
  o.planning_time_unix_s = kT0 + 60.0;
  AisTargetCounts c;
  const auto targets =
      traffic.targets(proj, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10000.0, 0.0), o, &c);
  ASSERT_EQ(targets.size(), 1u);
  const world::TargetShip& t = targets[0];
  EXPECT_EQ(t.id, "PACIFIC STAR (563000001)");
  EXPECT_NEAR(t.speed_mps, 10.0 * dqsd::units::kKnot_mps, 1e-12);
  EXPECT_NEAR(t.course_rad, 0.5 * 3.14159265358979323846, 1e-12);
  // 60 s at 10 kn east: 308.67 m (x north, y east).
  EXPECT_NEAR(t.start_W.x(), 0.0, 1e-6);
  EXPECT_NEAR(t.start_W.y(), 600.0 * dqsd::units::kKnot_mps, 1e-6);
  EXPECT_DOUBLE_EQ(t.length_m, 200.0);  // A + B
  EXPECT_DOUBLE_EQ(t.beam_m, 32.0);     // C + D
  EXPECT_EQ(c.default_size, 0);
}

TEST(AisTargets, OwnShipAnchoredStaleAndFarVesselsAreHandledAsDocumented) {
  const world::LocalProjection proj(world::GeoPoint{1.2, 103.8});
  AisTraffic traffic;
  testing::Type1 r;
  r.lat_deg = 1.21;
  r.lon_deg = 103.8;
  r.sog_tenths = 50;
  r.cog_tenths = 1800;
  r.mmsi = 1001;  // own ship by !AIVDO
  traffic.feed(at(r, kT0, true));
  r.mmsi = 1002;  // own ship by the scenario's MMSI
  traffic.feed(at(r, kT0));
  r.mmsi = 1003;  // at anchor but reporting 5 kn: speed 0
  r.status = 1;
  traffic.feed(at(r, kT0));
  r.status = 0;
  r.mmsi = 1004;  // 20 min old
  traffic.feed(at(r, kT0 - 1200));
  r.mmsi = 1005;  // 30 nm north of the route
  r.lat_deg = 1.2 + 30.0 / 60.0;
  traffic.feed(at(r, kT0));
  r.mmsi = 1006;  // no position
  r.lat_deg = 91.0;
  r.lon_deg = 181.0;
  traffic.feed(at(r, kT0));
  r.mmsi = 1007;  // moving without a course: taken as stopped, counted
  r.lat_deg = 1.21;
  r.lon_deg = 103.8;
  r.cog_tenths = 3600;
  r.heading = 511;
  traffic.feed(at(r, kT0));
  AisTargetOptions o;
  o.own_mmsi = 1002;
  AisTargetCounts c;
  const auto targets =
      traffic.targets(proj, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(5000.0, 0.0), o, &c);
  EXPECT_EQ(c.vessels, 7);
  EXPECT_EQ(c.own, 2);
  EXPECT_EQ(c.stale, 1);
  EXPECT_EQ(c.out_of_range, 1);
  EXPECT_EQ(c.no_position, 1);
  EXPECT_EQ(c.stopped_by_status, 1);
  EXPECT_EQ(c.no_course, 1);
  EXPECT_EQ(c.default_size, 2);
  ASSERT_EQ(targets.size(), 2u);
  for (const auto& t : targets) {
    EXPECT_EQ(t.speed_mps, 0.0) << t.id;
    EXPECT_EQ(t.length_m, 100.0) << t.id;  // the documented class A default
    EXPECT_EQ(t.beam_m, 16.0) << t.id;
  }
  EXPECT_EQ(targets[0].id, "mmsi-1003");
  EXPECT_EQ(targets[1].id, "mmsi-1007");
}

// Dirty AIS (issue #31): a report at 60 kn (a SAR aircraft, a high-speed craft, a bad SOG) is left
// out and counted, never refusing the traffic; a position 0.1° of latitude (6.0 nm) away 60 s
// after the last one implies 360 kn: dropped as a jump, the earlier report kept; a move of 500 m
// in 60 s (16.2 kn) is not a jump.
TEST(AisTargets, ReportsBeyondPhysicalLimitsAreDroppedAndCounted) {
  const world::LocalProjection proj(world::GeoPoint{1.2, 103.8});
  AisTraffic traffic;
  testing::Type1 r;
  r.lat_deg = 1.2;
  r.lon_deg = 103.8;
  r.cog_tenths = 900;
  r.mmsi = 2001;
  r.sog_tenths = 600;  // 60 kn
  traffic.feed(at(r, kT0));
  r.mmsi = 2002;
  r.sog_tenths = 120;  // 12 kn
  traffic.feed(at(r, kT0));
  r.lat_deg = 1.3;  // 6 nm north 60 s later
  traffic.feed(at(r, kT0 + 60));
  r.mmsi = 2003;
  r.lat_deg = 1.2;
  traffic.feed(at(r, kT0));
  r.lat_deg = 1.2 + 500.0 / dqsd::units::kNauticalMile_m / 60.0;  // 500 m north 60 s later
  traffic.feed(at(r, kT0 + 60));
  EXPECT_EQ(traffic.position_jumps(), 1);
  AisTargetOptions o;
  o.planning_time_unix_s = kT0 + 60.0;
  AisTargetCounts c;
  const auto targets =
      traffic.targets(proj, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(5000.0, 0.0), o, &c);
  EXPECT_EQ(c.vessels, 3);
  EXPECT_EQ(c.too_fast, 1);
  EXPECT_EQ(c.position_jumps, 1);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].id, "mmsi-2002");
  // The kept report of 2002 is the first (at the origin, 60 s old: 370 m east at 12 kn).
  EXPECT_NEAR(targets[0].start_W.x(), 0.0, 1.0);
  EXPECT_NEAR(targets[0].start_W.y(), 60.0 * 12.0 * dqsd::units::kKnot_mps, 1.0);
  EXPECT_EQ(targets[1].id, "mmsi-2003");
  // 500/1852 minutes of latitude: a minute of latitude near the equator is 1842.9 m (WGS84
  // meridian radius of curvature 6 335 439 m), so 497.5 m north.
  EXPECT_NEAR(targets[1].start_W.x(), 500.0 * 1842.9 / dqsd::units::kNauticalMile_m, 0.2);
  // Into a scenario: nothing refused.
  world::Scenario sc;
  sc.projection = proj;
  sc.goal.p_W = {5000.0, 0.0};
  sc.own.start_W = {-3000.0, -3000.0};
  const AisTargetCounts added = add_ais_targets(&sc, traffic, o, true, "dirty.nmea");
  EXPECT_EQ(added.too_fast, 1);
  EXPECT_EQ(sc.targets.size(), 2u);
}

TEST(AisFiles, AFileWithNothingUsableIsRefusedNamingItAndTheCounts) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "dqsd_ais_test_bad.nmea";
  {
    std::ofstream f(p);
    f << "# nothing but junk\nhello\n!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B\n";
  }
  try {
    read_ais_file(p.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find("no usable AIS position report"), std::string::npos) << what;
    EXPECT_NE(what.find("1 bad checksums"), std::string::npos) << what;
  }
  EXPECT_ERROR(
      read_ais_file((std::filesystem::temp_directory_path() / "no-such-file.nmea").string()),
      InputError, "no-such-file.nmea", "cannot open");
}

TEST(AisTime, Iso8601ToUnixSeconds) {
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc("1970-01-01T00:00:00Z"), 0.0);
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc("2026-12-15T21:30:00Z"), 1797370200.0);  // Python's datetime
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc("2026-12-15T21:30:00"), 1797370200.0);   // no zone: UTC
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc("2026-12-15T21:30:00+01:00"), 1797366600.0);
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc("2000-02-29T12:00:00Z"), 951825600.0);
  EXPECT_NEAR(*parse_iso8601_utc("2026-12-15T21:30:00.25Z"), 1797370200.25, 1e-6);
  EXPECT_FALSE(parse_iso8601_utc("2026-13-15T21:30:00Z"));
  EXPECT_FALSE(parse_iso8601_utc("2026-12-15 21:30"));
  EXPECT_FALSE(parse_iso8601_utc("yesterday"));
  EXPECT_FALSE(parse_iso8601_utc("2026-12-15T21:30:00Q"));
}

}  // namespace
}  // namespace dqsd::io
