#pragma once
// AIS traffic over NMEA 0183 (IEC 61162-1 sentences !AIVDM / !AIVDO carrying ITU-R M.1371-5
// messages). Two layers:
//   AisDecoder  sentences -> messages: checksum, multi-sentence assembly, the 6-bit armouring with
//               its fill bits, and the fields of message types 1, 2, 3 (class A position), 5
//               (static and voyage), 18, 19 (class B position) and 24 (class B static). Other types
//               are counted and skipped; a bad sentence is counted, never thrown.
//   AisTraffic  messages -> the latest state of every vessel, and from it the scenario's targets,
//               dead-reckoned to the planning time. This is the library entry for an autopilot
//               that feeds sentences as they arrive.
// Units inside are SI (m, m/s, rad, s); the messages keep AIS's own units (kn, degrees, minutes
// are converted to degrees) with the not-available values as std::nullopt.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqsd/io/iso8601.hpp"
#include "dqsd/world/geo.hpp"
#include "dqsd/world/scenario.hpp"
#include "dqsd/world/traffic.hpp"

namespace dqsd::io {

/// A position report (types 1, 2, 3, 18, 19). Not-available values are empty: lat 91, lon 181,
/// SOG 102.3 kn, COG 360, heading 511.
struct AisPosition {
  std::optional<double> lat_deg, lon_deg;
  std::optional<double> sog_kn;
  std::optional<double> cog_deg;
  std::optional<int> heading_deg;
  int nav_status = 15;  ///< types 1-3 (0 under way, 1 at anchor, 5 moored, ..., 15 undefined)
  int utc_second = 60;  ///< 0-59, or 60+ not available
  std::optional<double> rot_deg_per_min;  ///< types 1-3, decoded as ROT_AIS = 4.733 sqrt(ROT)
};

/// Static data (types 5, 19, 24). Text is trimmed of AIS padding ('@') and trailing blanks.
struct AisStatic {
  std::string name, callsign, destination;
  int ship_type = 0;
  int imo = 0;
  /// Reference point to bow, stern, port side and starboard side (A, B, C, D), m; 0 = unknown.
  int to_bow_m = 0, to_stern_m = 0, to_port_m = 0, to_starboard_m = 0;
  std::optional<double> draught_m;
};

/// One decoded message.
struct AisMessage {
  int type = 0;
  std::uint32_t mmsi = 0;
  int repeat = 0;
  bool own = false;  ///< from !AIVDO (the own ship's transponder)
  char channel = ' ';
  std::optional<AisPosition> position;  ///< types 1, 2, 3, 18, 19
  std::optional<AisStatic> statics;     ///< types 5, 19, 24 (type 24 fills part A or part B)
  int part = -1;                        ///< type 24: 0 (A, name) or 1 (B, type, call sign, size)
  std::optional<double> time_unix_s;    ///< from an NMEA 4 tag block (c:), if the line had one
};

/// What the decoder saw. Every line lands in exactly one of the sentence counts.
struct AisCounts {
  long lines = 0;      ///< non-empty lines fed
  long sentences = 0;  ///< well-formed AIVDM/AIVDO sentences with a good checksum
  long bad_checksum = 0;
  long malformed = 0;           ///< not an AIVDM/AIVDO sentence, or fields that do not parse
  long other_sentences = 0;     ///< well-formed NMEA of another kind ($GPGGA, ...), ignored
  long fragments_dropped = 0;   ///< parts of multi-sentence messages that never completed
  long messages = 0;            ///< complete messages
  long decoded = 0;             ///< of them, of a supported type and long enough
  long too_short = 0;           ///< supported type, payload shorter than the fields need
  long other_types = 0;         ///< complete messages of an unsupported type (counted, skipped)
  std::map<int, long> by_type;  ///< complete messages per type
};

/// NMEA sentences to AIS messages. Not thread-safe; one decoder per stream.
class AisDecoder {
 public:
  /// Feeds one line (trailing CR/LF allowed; an NMEA 4 tag block \...\ in front is read for its
  /// c: time). Returns the message this line completes, if any.
  std::optional<AisMessage> feed(std::string_view line);
  const AisCounts& counts() const { return counts_; }

 private:
  struct Pending {
    int total = 0, next = 0;
    std::string payload;
    int fill = 0;
    bool own = false;
    char channel = ' ';
    std::optional<double> time;
  };
  std::optional<AisMessage> complete(std::string_view payload, int fill, bool own, char channel,
                                     std::optional<double> time);
  std::map<std::string, Pending> pending_;  ///< by sequential id and channel
  AisCounts counts_;
};

/// The decoder's bit tables, exposed for their tests: the 6-bit value of an armoured payload
/// character (-1 if it is not one), and the character of a 6-bit text code.
int ais_armour_value(char c);
char ais_text_char(int code);
/// The NMEA checksum: XOR of the characters between the start ('!' or '$') and '*'.
unsigned nmea_checksum(std::string_view body);

/// The latest state of one vessel.
struct AisVessel {
  std::uint32_t mmsi = 0;
  bool own = false;      ///< seen in !AIVDO
  bool class_b = false;  ///< last position from type 18 or 19
  AisPosition position;
  bool has_position = false;
  std::optional<double> position_time_unix_s;  ///< when the last position was received
  long position_line = 0;  ///< the line of the last position report (for messages)
  AisStatic statics;
  bool has_statics = false;
};

/// What becomes of the vessels when they are turned into targets.
struct AisTargetOptions {
  /// The planning time (the scenario's t = 0), Unix s. Empty: the latest report time seen; when
  /// no line carried a time, reports are taken as current (no dead reckoning).
  std::optional<double> planning_time_unix_s;
  std::optional<std::uint32_t> own_mmsi;  ///< besides !AIVDO, the own ship's MMSI
  /// Targets farther than this from the own route's straight line (start to goal), at the
  /// planning time, are left out.
  double range_m = 10.0 * units::kNauticalMile_m;
  /// Reports older than this at the planning time are left out (class A under way reports every
  /// 2-10 s and at anchor every 3 min, class B every 30 s to 3 min: ITU-R M.1371-5 Table 1).
  double max_age_s = 600.0;
  /// Hull size when no static message gave one (A+B, C+D zero or unseen): a class A ship and a
  /// class B craft, deliberately on the large side of their classes.
  double default_length_m = 100.0, default_beam_m = 16.0;
  double default_length_b_m = 20.0, default_beam_b_m = 6.0;
};

/// Why vessels were left out, counted.
struct AisTargetCounts {
  int vessels = 0, targets = 0;
  int own = 0, no_position = 0, stale = 0, out_of_range = 0, default_size = 0,
      stopped_by_status = 0;
  int no_course = 0;  ///< moving but without COG or heading: taken as stopped, counted
  /// Dirty AIS (issue #31): vessels whose last report gives a SOG above
  /// world::kMaxTargetSpeed_mps (left out), and position reports dropped because they jumped
  /// from the vessel's previous one faster than that (AisTraffic::position_jumps).
  int too_fast = 0, position_jumps = 0;
};

/// Vessels from a stream of sentences, by MMSI, and the targets they make.
class AisTraffic {
 public:
  /// Feeds one line received at receive_time_unix_s (a tag block's c: time takes precedence).
  void feed(std::string_view line, std::optional<double> receive_time_unix_s = std::nullopt);
  const AisCounts& counts() const { return decoder_.counts(); }
  const std::map<std::uint32_t, AisVessel>& vessels() const { return vessels_; }
  /// The latest report time seen, Unix s.
  std::optional<double> latest_time_unix_s() const { return latest_; }
  /// Position reports dropped because the vessel would have sailed from its previous report
  /// faster than world::kMaxTargetSpeed_mps (a GNSS glitch or a second transmitter on one MMSI);
  /// the previous report is kept and ages out as any other.
  long position_jumps() const { return position_jumps_; }

  /// The vessels as targets in the world frame of `projection`, dead-reckoned at constant COG
  /// and SOG from their report time to the planning time; at anchor or moored (status 1, 5)
  /// means speed 0. start_W and goal_W give the line the range filter measures from.
  std::vector<world::TargetShip> targets(const world::LocalProjection& projection,
                                         const Eigen::Vector2d& start_W,
                                         const Eigen::Vector2d& goal_W,
                                         const AisTargetOptions& options,
                                         AisTargetCounts* counts = nullptr,
                                         std::vector<std::uint32_t>* mmsis = nullptr) const;

 private:
  AisDecoder decoder_;
  std::map<std::uint32_t, AisVessel> vessels_;
  std::optional<double> latest_;
  long line_ = 0;
  long position_jumps_ = 0;
};

/// Puts the AIS targets into a scenario, after its own (or instead of them, with replace): the
/// own ship is known by !AIVDO or by sc->own.mmsi, and the range is measured from the own start
/// to the goal. A target whose hull touches the own hull at the start, or that lies stopped on
/// the goal, is refused with an InputError naming `source`, the line of its last report and its
/// MMSI (it is most likely the own ship's echo: give own_ship.mmsi).
AisTargetCounts add_ais_targets(world::Scenario* sc, const AisTraffic& traffic,
                                AisTargetOptions options, bool replace, const std::string& source);

/// Reads a file of sentences (one per line; blank lines and lines starting with '#' skipped).
/// Throws InputError if the file cannot be read or holds no decodable position report.
AisTraffic read_ais_file(const std::string& path);

}  // namespace dqsd::io
