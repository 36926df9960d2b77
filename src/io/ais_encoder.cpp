// The AIS encoder (io/ais_encoder.hpp). Field widths and scales: ITU-R M.1371-5 Annex 8, Table 45
// (types 1-3), Table 52 (type 5) and Table 83 (type 18); longitudes and latitudes in 1/10 000
// minute, two's complement; text in the 6-bit ASCII of IEC 61162-1 Table 7 ('@' pads).
#include "dqsd/io/ais_encoder.hpp"

#include <cmath>
#include <cstdio>

namespace dqsd::io {
namespace {

/// Bits, most significant first.
class BitWriter {
 public:
  void put(std::int64_t value, int width) {
    const auto v = static_cast<std::uint64_t>(value);  // two's complement for negative fields
    for (int i = width - 1; i >= 0; --i) bits_.push_back(static_cast<char>((v >> i) & 1u));
  }
  void text(const std::string& s, int chars) {
    for (int i = 0; i < chars; ++i) {
      int c = i < static_cast<int>(s.size())
                  ? static_cast<unsigned char>(s[static_cast<std::size_t>(i)])
                  : '@';
      if (c >= 'a' && c <= 'z') c -= 32;  // the 6-bit set has no lower case
      if (c < 32 || c > 95) c = '?';      // nor anything else
      put(c >= 64 ? c - 64 : c, 6);
    }
  }
  /// The armoured characters and the fill bits that pad the last one.
  std::string armour(int* fill) const {
    std::vector<char> b = bits_;
    *fill = static_cast<int>((6 - b.size() % 6) % 6);
    b.insert(b.end(), static_cast<std::size_t>(*fill), 0);
    std::string out;
    for (std::size_t i = 0; i < b.size(); i += 6) {
      int v = 0;
      for (std::size_t j = 0; j < 6; ++j) v = (v << 1) | b[i + j];
      out.push_back(static_cast<char>(v < 40 ? v + 48 : v + 56));
    }
    return out;
  }

 private:
  std::vector<char> bits_;
};

std::string checked(char start, const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char sum[4];
  std::snprintf(sum, sizeof sum, "%02X", x & 0xffu);
  return std::string(1, start) + body + "*" + sum;
}

std::vector<std::string> wrap(const BitWriter& w, int sequence, std::optional<double> tag) {
  int fill = 0;
  const std::string payload = w.armour(&fill);
  constexpr std::size_t kPerSentence = 60;  // characters of payload per sentence
  const std::size_t parts = (payload.size() + kPerSentence - 1) / kPerSentence;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < parts; ++i) {
    const bool last = i + 1 == parts;
    const std::string body = "AIVDM," + std::to_string(parts) + "," + std::to_string(i + 1) + "," +
                             (parts > 1 ? std::to_string(sequence % 10) : std::string()) + ",A," +
                             payload.substr(i * kPerSentence, kPerSentence) + "," +
                             std::to_string(last ? fill : 0);
    std::string line = checked('!', body);
    if (i == 0 && tag) {
      const std::string t = checked('\\', "c:" + std::to_string(std::llround(*tag)));  // \c:...*hh
      line = t + "\\" + line;
    }
    out.push_back(std::move(line));
  }
  return out;
}

std::int64_t scaled(double v, double scale) {
  return std::llround(v * scale);
}

void position_fields(BitWriter& w, const AisPositionReport& r) {
  w.put(r.sog_kn ? std::min<std::int64_t>(scaled(*r.sog_kn, 10.0), 1022) : 1023, 10);
  w.put(0, 1);                             // position accuracy: > 10 m
  w.put(scaled(r.lon_deg, 600000.0), 28);  // 1/10 000 min
  w.put(scaled(r.lat_deg, 600000.0), 27);
  w.put(r.cog_deg ? scaled(*r.cog_deg, 10.0) % 3600 : 3600, 12);
  w.put(r.heading_deg ? *r.heading_deg % 360 : 511, 9);
  w.put(r.utc_second, 6);
}

}  // namespace

std::vector<std::string> ais_type1_sentences(const AisPositionReport& r,
                                             std::optional<double> tag_time_unix_s) {
  BitWriter w;
  w.put(1, 6);
  w.put(0, 2);  // repeat
  w.put(r.mmsi, 30);
  w.put(r.nav_status, 4);
  w.put(-128, 8);  // rate of turn not available
  position_fields(w, r);
  w.put(0, 2);   // manoeuvre indicator
  w.put(0, 3);   // spare
  w.put(0, 1);   // RAIM
  w.put(0, 19);  // radio status
  return wrap(w, 0, tag_time_unix_s);
}

std::vector<std::string> ais_type18_sentences(const AisPositionReport& r,
                                              std::optional<double> tag_time_unix_s) {
  BitWriter w;
  w.put(18, 6);
  w.put(0, 2);
  w.put(r.mmsi, 30);
  w.put(0, 8);  // reserved
  position_fields(w, r);
  w.put(0, 2);   // reserved
  w.put(1, 1);   // CS unit
  w.put(0, 1);   // display
  w.put(0, 1);   // DSC
  w.put(1, 1);   // band
  w.put(0, 1);   // message 22
  w.put(0, 1);   // assigned
  w.put(0, 1);   // RAIM
  w.put(0, 20);  // radio status
  return wrap(w, 0, tag_time_unix_s);
}

std::vector<std::string> ais_type5_sentences(const AisStaticReport& r, int sequence,
                                             std::optional<double> tag_time_unix_s) {
  BitWriter w;
  w.put(5, 6);
  w.put(0, 2);
  w.put(r.mmsi, 30);
  w.put(0, 2);   // AIS version
  w.put(0, 30);  // IMO number not available
  w.text(r.callsign, 7);
  w.text(r.name, 20);
  w.put(r.ship_type, 8);
  w.put(r.to_bow_m, 9);
  w.put(r.to_stern_m, 9);
  w.put(r.to_port_m, 6);
  w.put(r.to_starboard_m, 6);
  w.put(1, 4);  // EPFD: GPS
  w.put(0, 4);  // ETA month, day, hour, minute: not available
  w.put(0, 5);
  w.put(24, 5);
  w.put(60, 6);
  w.put(scaled(r.draught_m, 10.0), 8);
  w.text(r.destination, 20);
  w.put(0, 1);  // DTE
  w.put(0, 1);  // spare
  return wrap(w, sequence, tag_time_unix_s);
}

}  // namespace dqsd::io
