#pragma once
// AIS messages written as !AIVDM sentences (ITU-R M.1371-5 layouts of types 1, 5 and 18; the
// IEC 61162-1 armouring, fill bits and checksum), for the simulator's side of the NMEA loop
// (`dqsd simulate --nmea-out`). Written apart from the decoder (io/ais.cpp) and sharing nothing
// with it, so that the loop tests one against the other.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dqsd::io {

/// A position report. Empty values are written as not available.
struct AisPositionReport {
  std::uint32_t mmsi = 0;
  double lat_deg = 0.0, lon_deg = 0.0;
  std::optional<double> sog_kn, cog_deg;
  std::optional<int> heading_deg;
  int nav_status = 0;   ///< type 1 only: 0 under way using engine
  int utc_second = 60;  ///< 60: not available
};

/// Static and voyage data (type 5).
struct AisStaticReport {
  std::uint32_t mmsi = 0;
  std::string name, callsign, destination;
  int ship_type = 0;
  int to_bow_m = 0, to_stern_m = 0, to_port_m = 0, to_starboard_m = 0;
  double draught_m = 0.0;
};

/// Sentences of one message; `tag_time_unix_s` (if given) puts an NMEA 4 tag block with c: in
/// front of the first. A type 5 takes two sentences, with the sequential id `sequence` (0-9).
std::vector<std::string> ais_type1_sentences(const AisPositionReport& r,
                                             std::optional<double> tag_time_unix_s = std::nullopt);
std::vector<std::string> ais_type18_sentences(const AisPositionReport& r,
                                              std::optional<double> tag_time_unix_s = std::nullopt);
std::vector<std::string> ais_type5_sentences(const AisStaticReport& r, int sequence,
                                             std::optional<double> tag_time_unix_s = std::nullopt);

}  // namespace dqsd::io
