#pragma once
// NMEA 0183 sentences (IEC 61162-1) other than AIS: splitting and checking a sentence, the
// own-ship sentences a helm reads (RMC, GGA, VTG, HDT, THS, ROT, RSA) and the ones it writes for
// an autopilot (APB, RMB, XTE, BOD, BWC) and for the bridge (ALR, TXT). AIS (!AIVDM/!AIVDO) is in
// io/ais.hpp, which also has the checksum (io::nmea_checksum). The fields used here and their
// meaning are in docs/nmea.md.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqsd/world/geo.hpp"

namespace dqsd::io {

/// One sentence, split: "$GPRMC,..." has start '$', talker "GP", formatter "RMC" and the fields
/// after the address. A proprietary sentence ("$PXXX...") has talker "P" and the rest of its
/// address as the formatter.
struct NmeaSentence {
  char start = '$';
  std::string talker;
  std::string formatter;
  std::vector<std::string> fields;
};

enum class NmeaStatus {
  ok,
  bad_checksum,  ///< well-formed, but the checksum does not match
  malformed,     ///< no start character, no or an unreadable checksum, a bad address
};

struct NmeaParsed {
  NmeaStatus status = NmeaStatus::malformed;
  NmeaSentence sentence;
};

/// Splits and checks one line: optional NMEA 4 tag block (\...\) in front, then '$' or '!', the
/// address (talker + formatter, letters and digits), comma-separated fields, '*', two hex digits
/// of the checksum (mandatory, as IEC 61162-1 makes it for every sentence) and optional CR/LF.
NmeaParsed parse_nmea(std::string_view line);

/// A sentence from its address ("ECAPB") and fields: start, fields joined by commas, '*' and the
/// checksum in two upper-case hex digits. No CR/LF (the writer adds them).
std::string nmea_sentence(std::string_view address, const std::vector<std::string>& fields,
                          char start = '$');

/// What an own-ship sentence says. Empty values were empty (or not given) in the sentence.
struct OwnShipReport {
  std::string formatter;                ///< RMC, GGA, VTG, HDT, THS, ROT or RSA
  bool valid = true;                    ///< RMC A, GGA quality > 0, THS mode not V, ROT/RSA A
  std::optional<double> time_of_day_s;  ///< RMC, GGA: UTC seconds since midnight
  std::optional<double> date_unix_s;    ///< RMC: 00:00 UTC of its date, Unix s
  std::optional<double> lat_deg, lon_deg;
  std::optional<double> sog_kn, cog_deg;  ///< RMC, VTG (true course)
  std::optional<double> heading_deg;      ///< HDT, THS (true)
  std::optional<double> rot_deg_per_min;  ///< ROT: + the bow turns to starboard
  std::optional<double> rudder_deg;       ///< RSA starboard (or single) sensor: + to starboard
};

enum class OwnShipDecode {
  decoded,
  unknown,    ///< not one of the own-ship sentences
  malformed,  ///< one of them, but a field does not parse or is out of range
};

/// Decodes an own-ship sentence (any talker).
OwnShipDecode decode_own_ship(const NmeaSentence& s, OwnShipReport* out);

/// ddmm.mmmm / dddmm.mmmm with the hemisphere letter to signed degrees; empty if either is empty,
/// and std::nullopt with *bad = true if they do not parse or are out of range.
std::optional<double> nmea_latitude(std::string_view value, std::string_view hemisphere, bool* bad);
std::optional<double> nmea_longitude(std::string_view value, std::string_view hemisphere,
                                     bool* bad);
/// Signed degrees to the two fields ("4807.0380", "N"), four decimals of a minute (0.2 m).
std::vector<std::string> nmea_latitude_fields(double lat_deg);
std::vector<std::string> nmea_longitude_fields(double lon_deg);
/// hhmmss.ss to seconds since midnight, and back (two decimals).
std::optional<double> nmea_time_of_day(std::string_view value);
std::string nmea_time_field(double time_of_day_s);

/// The own-ship sentences, written (for tests and the simulator's side of the loop).
std::string format_rmc(std::string_view talker, double unix_s, bool valid, double lat_deg,
                       double lon_deg, double sog_kn, double cog_deg);
std::string format_hdt(std::string_view talker, double heading_deg);
std::string format_rot(std::string_view talker, double rot_deg_per_min);
std::string format_rsa(std::string_view talker, double rudder_deg);

/// What an autopilot is told about the active leg (origin to destination waypoint).
struct LegSteering {
  bool valid = true;                  ///< status A; false: V (a stale fix: do not steer on it)
  double cross_track_nm = 0.0;        ///< + the own ship is to starboard of the leg (steer left)
  bool arrived = false;               ///< inside the arrival circle
  bool perpendicular_passed = false;  ///< past the perpendicular through the destination
  double bearing_origin_to_destination_deg = 0.0;  ///< true
  double bearing_to_destination_deg = 0.0;         ///< true, from the present position
  double heading_to_steer_deg = 0.0;               ///< true
  double range_nm = 0.0;                           ///< to the destination
  double closing_speed_kn = 0.0;                   ///< velocity made good towards it
  std::string origin_id, destination_id;
  world::GeoPoint destination;
  double time_of_day_s = 0.0;  ///< UTC of the fix, for BWC
  char mode = 'A';             ///< NMEA 2.3 mode indicator of the fix: A autonomous, S simulator
};

std::string format_apb(std::string_view talker, const LegSteering& s);
std::string format_rmb(std::string_view talker, const LegSteering& s);
std::string format_xte(std::string_view talker, const LegSteering& s);
std::string format_bod(std::string_view talker, const LegSteering& s);
std::string format_bwc(std::string_view talker, const LegSteering& s);

/// $--ALR: an alarm's state: its number (0-999), active (A) or not (V), acknowledged or not, and
/// its text (characters NMEA reserves are replaced by blanks).
std::string format_alr(std::string_view talker, double time_of_day_s, int alarm_id, bool active,
                       bool acknowledged, std::string_view text);
/// $--TXT: a text in as many sentences as it needs (at most 61 characters each, at most 99),
/// with the text identifier (1-99).
std::vector<std::string> format_txt(std::string_view talker, int text_id, std::string_view text);

}  // namespace dqsd::io
