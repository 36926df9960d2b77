// NMEA 0183 sentences (io/nmea.hpp): the checksum against hand-computed and published values,
// the own-ship sentences decoded from recorded and textbook examples, the sentences written
// for an autopilot read back field by field, and bad input counted, never thrown.
#include "dqsd/io/nmea.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dqsd/io/ais.hpp"
#include "dqsd/io/iso8601.hpp"

namespace {

using dqsd::io::decode_own_ship;
using dqsd::io::NmeaStatus;
using dqsd::io::OwnShipDecode;
using dqsd::io::OwnShipReport;
using dqsd::io::parse_nmea;

OwnShipReport decoded(const std::string& line) {
  const auto p = parse_nmea(line);
  EXPECT_EQ(p.status, NmeaStatus::ok) << line;
  OwnShipReport r;
  EXPECT_EQ(decode_own_ship(p.sentence, &r), OwnShipDecode::decoded) << line;
  return r;
}

TEST(Nmea, ChecksumByHand) {
  // "$HEHDT,0.0,T": the XOR of H E H D T , 0 . 0 , T (between '$' and '*'). The pairs cancel
  // (H^H, 0^0, ,^,, T^T), which leaves E ^ D ^ '.' = 0x45 ^ 0x44 ^ 0x2E = 0x01 ^ 0x2E = 0x2F.
  EXPECT_EQ(dqsd::io::nmea_checksum("HEHDT,0.0,T"), 0x2Fu);
  EXPECT_EQ(dqsd::io::nmea_sentence("HEHDT", {"0.0", "T"}), "$HEHDT,0.0,T*2F");
}

TEST(Nmea, ChecksumsOfPublishedSentences) {
  // The textbook examples of GGA and RMC (D. DePriest's NMEA data pages; also in gpsd's
  // documentation), and sentences recorded on NOAA's R/V Ronald H. Brown (ATOMIC 2020 cruise,
  // downloads.psl.noaa.gov, gps02001420_raw.txt), each with the checksum it was published with.
  for (const char* line : {
           "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47",
           "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A",
           "$GPHDT,74.20,T*34",
           "$GPVTG,147.44,T,164.31,M,0.26,N,0.49,K,D*2C",
           "$GPRMC,195959.00,A,1541.31258893,N,05130.51204125,W,0.26,147.44,140120,16.9,W,D*0B",
           "$GPZDA,195959.00,14,01,2020,00,00*6A",
       }) {
    EXPECT_EQ(parse_nmea(line).status, NmeaStatus::ok) << line;
    std::string wrong = line;
    wrong[wrong.size() - 1] = wrong.back() == '0' ? '1' : '0';
    EXPECT_EQ(parse_nmea(wrong).status, NmeaStatus::bad_checksum) << wrong;
  }
}

TEST(Nmea, SplitsTheAddressAndFields) {
  const auto p =
      parse_nmea("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
  ASSERT_EQ(p.status, NmeaStatus::ok);
  EXPECT_EQ(p.sentence.start, '$');
  EXPECT_EQ(p.sentence.talker, "GP");
  EXPECT_EQ(p.sentence.formatter, "GGA");
  ASSERT_EQ(p.sentence.fields.size(), 14u);
  EXPECT_EQ(p.sentence.fields[0], "123519");
  EXPECT_EQ(p.sentence.fields[12], "");
  EXPECT_EQ(p.sentence.fields[13], "");
  // A tag block in front is skipped; a proprietary sentence has talker P.
  const auto t = parse_nmea("\\c:1579031999*3C\\$GPHDT,74.20,T*34");
  EXPECT_EQ(t.status, NmeaStatus::ok);
  const auto q = parse_nmea(dqsd::io::nmea_sentence("PGRME", {"1.0", "M"}));
  ASSERT_EQ(q.status, NmeaStatus::ok);
  EXPECT_EQ(q.sentence.talker, "P");
  EXPECT_EQ(q.sentence.formatter, "GRME");
}

TEST(Nmea, MalformedLinesAreReportedNotThrown) {
  for (const char* line : {"", "garbage on the line", "GPHDT,74.20,T*34", "$GPHDT,74.20,T",
                           "$GPHDT,74.20,T*3", "$GPHDT,74.20,T*XY", "$G*47", "$GP-HD,1*00",
                           "$GPHDT,7$4.20,T*34", "\\c:1579031999*3C$GPHDT,74.20,T*34"}) {
    EXPECT_EQ(parse_nmea(line).status, NmeaStatus::malformed) << line;
  }
}

TEST(Nmea, DecodesTheTextbookRmcAndGga) {
  // 12:35:19 UTC on 23 March 1994, 48°07.038' N 11°31.000' E, 22.4 kn over the ground on 84.4°.
  const OwnShipReport r =
      decoded("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
  EXPECT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(*r.time_of_day_s, 12 * 3600 + 35 * 60 + 19);
  EXPECT_DOUBLE_EQ(*r.date_unix_s, *dqsd::io::parse_iso8601_utc("1994-03-23T00:00:00Z"));
  EXPECT_NEAR(*r.lat_deg, 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_NEAR(*r.lon_deg, 11.0 + 31.0 / 60.0, 1e-12);
  EXPECT_DOUBLE_EQ(*r.sog_kn, 22.4);
  EXPECT_DOUBLE_EQ(*r.cog_deg, 84.4);
  const OwnShipReport g =
      decoded("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47");
  EXPECT_TRUE(g.valid);
  EXPECT_NEAR(*g.lat_deg, 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_FALSE(g.date_unix_s.has_value());
}

TEST(Nmea, DecodesRecordedSentencesOfTheWesternHemisphere) {
  const OwnShipReport r =
      decoded("$GPRMC,195959.00,A,1541.31258893,N,05130.51204125,W,0.26,147.44,140120,16.9,W,D*0B");
  EXPECT_NEAR(*r.lat_deg, 15.0 + 41.31258893 / 60.0, 1e-12);
  EXPECT_NEAR(*r.lon_deg, -(51.0 + 30.51204125 / 60.0), 1e-12);
  EXPECT_DOUBLE_EQ(*r.date_unix_s + *r.time_of_day_s,
                   *dqsd::io::parse_iso8601_utc("2020-01-14T19:59:59Z"));
  EXPECT_DOUBLE_EQ(*decoded("$GPHDT,74.20,T*34").heading_deg, 74.20);
  const OwnShipReport v = decoded("$GPVTG,147.44,T,164.31,M,0.26,N,0.49,K,D*2C");
  EXPECT_DOUBLE_EQ(*v.cog_deg, 147.44);  // the true course, not the magnetic one
  EXPECT_DOUBLE_EQ(*v.sog_kn, 0.26);
}

TEST(Nmea, StatusFieldsSayWhetherToUseTheValue) {
  EXPECT_FALSE(decoded(dqsd::io::nmea_sentence("GPRMC", {"080000.00", "V", "", "", "", "", "", "",
                                                         "171226", "", "", "N"}))
                   .valid);
  EXPECT_FALSE(decoded(dqsd::io::nmea_sentence(
                           "GPGGA", {"080000", "0112.0000", "N", "10348.0000", "E", "0", "00"}))
                   .valid);
  EXPECT_FALSE(decoded(dqsd::io::nmea_sentence("HETHS", {"12.5", "V"})).valid);
  EXPECT_TRUE(decoded(dqsd::io::nmea_sentence("HETHS", {"12.5", "A"})).valid);
  EXPECT_FALSE(decoded(dqsd::io::nmea_sentence("TIROT", {"-3.0", "V"})).valid);
  const OwnShipReport rot = decoded(dqsd::io::nmea_sentence("TIROT", {"-3.0", "A"}));
  EXPECT_DOUBLE_EQ(*rot.rot_deg_per_min, -3.0);
  const OwnShipReport rsa = decoded(dqsd::io::nmea_sentence("AGRSA", {"-12.5", "A", "", ""}));
  EXPECT_DOUBLE_EQ(*rsa.rudder_deg, -12.5);
}

TEST(Nmea, KnownSentencesWithBadFieldsAndUnknownOnesAreTold) {
  OwnShipReport r;
  const auto bad = [&](const std::string& address, const std::vector<std::string>& fields) {
    return decode_own_ship(parse_nmea(dqsd::io::nmea_sentence(address, fields)).sentence, &r);
  };
  EXPECT_EQ(bad("GPRMC", {"250000", "A", "4807.038", "N", "01131.000", "E", "1", "1", "230394"}),
            OwnShipDecode::malformed);  // hour 25
  EXPECT_EQ(bad("GPRMC", {"123519", "A", "9107.038", "N", "01131.000", "E", "1", "1", "230394"}),
            OwnShipDecode::malformed);  // 91° N
  EXPECT_EQ(bad("GPRMC", {"123519", "A", "4807.038", "X", "01131.000", "E", "1", "1", "230394"}),
            OwnShipDecode::malformed);  // hemisphere X
  EXPECT_EQ(bad("GPRMC", {"123519", "A", "4867.038", "N", "01131.000", "E", "1", "1", "230394"}),
            OwnShipDecode::malformed);  // 67 minutes
  EXPECT_EQ(bad("GPRMC", {"123519", "A", "4807.038", "N", "01131.000", "E", "1", "1", "320394"}),
            OwnShipDecode::malformed);                                 // 32 March
  EXPECT_EQ(bad("GPRMC", {"123519", "A"}), OwnShipDecode::malformed);  // too few fields
  EXPECT_EQ(bad("HEHDT", {"abc", "T"}), OwnShipDecode::malformed);
  EXPECT_EQ(bad("HEHDT", {"361.0", "T"}), OwnShipDecode::malformed);
  EXPECT_EQ(bad("GPGSV", {"1", "1", "01"}), OwnShipDecode::unknown);
  EXPECT_EQ(bad("GPZDA", {"195959.00", "14", "01", "2020", "00", "00"}), OwnShipDecode::unknown);
}

TEST(Nmea, CoordinatesAndTimesRoundTrip) {
  for (double lat : {0.0, 1.2, -33.8567844, 48.1173, 89.99999999, -0.000001}) {
    const auto f = dqsd::io::nmea_latitude_fields(lat);
    bool bad = false;
    EXPECT_NEAR(*dqsd::io::nmea_latitude(f[0], f[1], &bad), lat, 1e-4 / 60.0 / 2.0 + 1e-12) << f[0];
    EXPECT_FALSE(bad);
  }
  for (double lon : {0.0, 103.8, -179.9999, 151.2152967, -51.508534}) {
    const auto f = dqsd::io::nmea_longitude_fields(lon);
    bool bad = false;
    EXPECT_NEAR(*dqsd::io::nmea_longitude(f[0], f[1], &bad), lon, 1e-4 / 60.0 / 2.0 + 1e-12)
        << f[0];
  }
  EXPECT_EQ(dqsd::io::nmea_latitude_fields(48.1173)[0], "4807.0380");
  EXPECT_EQ(dqsd::io::nmea_longitude_fields(-11.5166667)[1], "W");
  EXPECT_EQ(dqsd::io::nmea_latitude_fields(1.99999999)[0], "0200.0000");  // no "0160.0000"
  EXPECT_EQ(dqsd::io::nmea_time_field(12 * 3600 + 35 * 60 + 19.5), "123519.50");
  EXPECT_DOUBLE_EQ(*dqsd::io::nmea_time_of_day("123519.50"), 12 * 3600 + 35 * 60 + 19.5);
}

TEST(Nmea, OwnShipSentencesWrittenAreReadBack) {
  const double t = *dqsd::io::parse_iso8601_utc("2026-12-17T08:00:07Z") + 0.25;
  const OwnShipReport r =
      decoded(dqsd::io::format_rmc("GP", t, true, 1.2345678, -103.8, 12.3, 359.96));
  EXPECT_DOUBLE_EQ(*r.date_unix_s + *r.time_of_day_s, t);
  EXPECT_NEAR(*r.lat_deg, 1.2345678, 1e-6);
  EXPECT_NEAR(*r.lon_deg, -103.8, 1e-6);
  EXPECT_DOUBLE_EQ(*r.sog_kn, 12.3);
  EXPECT_DOUBLE_EQ(*r.cog_deg, 0.0);  // 359.96 written with one decimal is 000.0, never 360.0
  EXPECT_FALSE(decoded(dqsd::io::format_rmc("GP", t, false, 1.2, 103.8, 0, 0)).valid);
  EXPECT_DOUBLE_EQ(*decoded(dqsd::io::format_hdt("HE", 271.26)).heading_deg, 271.3);
  EXPECT_DOUBLE_EQ(*decoded(dqsd::io::format_rot("TI", -12.0)).rot_deg_per_min, -12.0);
  EXPECT_DOUBLE_EQ(*decoded(dqsd::io::format_rsa("AG", 7.5)).rudder_deg, 7.5);
}

dqsd::io::LegSteering example_leg() {
  dqsd::io::LegSteering s;
  s.cross_track_nm = -0.25;  // to port of the leg: steer right
  s.bearing_origin_to_destination_deg = 30.0;
  s.bearing_to_destination_deg = 31.54;
  s.heading_to_steer_deg = 37.46;
  s.range_nm = 2.5;
  s.closing_speed_kn = 11.96;
  s.origin_id = "R02W01";
  s.destination_id = "R02W02";
  s.destination = {1.2345, 103.8765};
  s.time_of_day_s = 8 * 3600 + 10 * 60;
  return s;
}

TEST(Nmea, AutopilotSentencesCarryTheLeg) {
  const dqsd::io::LegSteering s = example_leg();
  const auto apb = parse_nmea(dqsd::io::format_apb("EC", s));
  ASSERT_EQ(apb.status, NmeaStatus::ok);
  EXPECT_EQ(apb.sentence.formatter, "APB");
  const std::vector<std::string> want_apb{"A", "A",      "0.250", "R", "N",    "V", "V", "30.0",
                                          "T", "R02W02", "31.5",  "T", "37.5", "T", "A"};
  EXPECT_EQ(apb.sentence.fields, want_apb);
  const auto rmb = parse_nmea(dqsd::io::format_rmb("EC", s));
  ASSERT_EQ(rmb.status, NmeaStatus::ok);
  const std::vector<std::string> want_rmb{"A",         "0.25", "R",          "R02W01", "R02W02",
                                          "0114.0700", "N",    "10352.5900", "E",      "2.500",
                                          "31.5",      "12.0", "V",          "A"};
  EXPECT_EQ(rmb.sentence.fields, want_rmb);
  EXPECT_EQ(parse_nmea(dqsd::io::format_xte("EC", s)).sentence.fields,
            (std::vector<std::string>{"A", "A", "0.250", "R", "N", "A"}));
  EXPECT_EQ(parse_nmea(dqsd::io::format_bod("EC", s)).sentence.fields,
            (std::vector<std::string>{"30.0", "T", "", "M", "R02W02", "R02W01"}));
  EXPECT_EQ(parse_nmea(dqsd::io::format_bwc("EC", s)).sentence.fields,
            (std::vector<std::string>{"081000.00", "0114.0700", "N", "10352.5900", "E", "31.5", "T",
                                      "", "M", "2.500", "N", "R02W02", "A"}));
  // Stale: status V and mode N, the autopilot must not steer on it.
  dqsd::io::LegSteering stale = s;
  stale.valid = false;
  stale.cross_track_nm = 0.1;
  const auto a = parse_nmea(dqsd::io::format_apb("EC", stale)).sentence.fields;
  EXPECT_EQ(a[0], "V");
  EXPECT_EQ(a[3], "L");
  EXPECT_EQ(a[14], "N");
}

TEST(Nmea, AlarmsAndTexts) {
  const auto alr = parse_nmea(dqsd::io::format_alr("EC", 3600.0, 3, true, false, "stale fix"));
  ASSERT_EQ(alr.status, NmeaStatus::ok);
  EXPECT_EQ(alr.sentence.fields,
            (std::vector<std::string>{"010000.00", "003", "A", "V", "stale fix"}));
  // Reserved characters never reach the wire; a long text is split after blanks, 61 at most.
  const std::string text =
      "route 2: 3 waypoints, 9.8 nm; replanned *now* for a new risk $ at 7.6 nm; the previous "
      "route is dropped";
  const auto parts = dqsd::io::format_txt("EC", 2, text);
  ASSERT_EQ(parts.size(), 2u);
  std::string joined;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto p = parse_nmea(parts[i]);
    ASSERT_EQ(p.status, NmeaStatus::ok) << parts[i];
    ASSERT_EQ(p.sentence.fields.size(), 4u);
    EXPECT_EQ(p.sentence.fields[0], "02");
    EXPECT_EQ(p.sentence.fields[1], "0" + std::to_string(i + 1));
    EXPECT_EQ(p.sentence.fields[2], "02");
    EXPECT_LE(p.sentence.fields[3].size(), 61u);
    joined += p.sentence.fields[3];
  }
  EXPECT_EQ(joined,
            "route 2: 3 waypoints; 9.8 nm; replanned  now  for a new risk   at 7.6 nm; the "
            "previous route is dropped");
}

}  // namespace
