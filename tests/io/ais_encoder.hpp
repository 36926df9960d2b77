#pragma once
// A test-only AIS encoder: fields packed most significant bit first, armoured 6 bits to a
// character, wrapped in an !AIVDM sentence with its checksum. The decoder's inverse, so round
// trips test the decoder against an independently written packing (it never calls the decoder).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace dqsd::testing {

class AisBits {
 public:
  AisBits& put(std::int64_t value, int len) {
    for (int i = len - 1; i >= 0; --i)
      bits_.push_back(static_cast<int>((static_cast<std::uint64_t>(value) >> i) & 1u));
    return *this;
  }
  AisBits& text(const std::string& s, int chars) {
    for (int c = 0; c < chars; ++c) {
      const int ch = c < static_cast<int>(s.size()) ? s[static_cast<std::size_t>(c)] : '@';
      put(ch >= 64 ? ch - 64 : ch, 6);
    }
    return *this;
  }
  std::size_t size() const { return bits_.size(); }
  /// The armoured payload and its fill bits.
  std::string payload(int* fill) const {
    std::vector<int> b = bits_;
    *fill = static_cast<int>((6 - b.size() % 6) % 6);
    b.insert(b.end(), static_cast<std::size_t>(*fill), 0);
    std::string out;
    for (std::size_t i = 0; i < b.size(); i += 6) {
      int v = 0;
      for (std::size_t j = 0; j < 6; ++j) v = v * 2 + b[i + j];
      out.push_back(static_cast<char>(v < 40 ? v + 48 : v + 56));
    }
    return out;
  }

 private:
  std::vector<int> bits_;
};

/// body + "*hh": the NMEA checksum (XOR of the body's characters) in hex.
inline std::string with_checksum(const std::string& body) {
  unsigned cs = 0;
  for (char c : body) cs ^= static_cast<unsigned char>(c);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X", cs);
  return body + tail;
}

/// "!AIVDM,1,1,,A,<payload>,<fill>*hh" (or AIVDO), optionally with a tag block carrying c:time.
inline std::string ais_sentence(const AisBits& bits, bool own = false, long long tag_time = -1) {
  int fill = 0;
  const std::string line = "!" + with_checksum(std::string(own ? "AIVDO" : "AIVDM") + ",1,1,,A," +
                                               bits.payload(&fill) + "," + std::to_string(fill));
  return tag_time < 0 ? line : "\\" + with_checksum("c:" + std::to_string(tag_time)) + "\\" + line;
}

/// The message in parts of at most `chars` payload characters, sequential id `seq`, as a
/// transponder sends a long message (the fill bits on the last part).
inline std::vector<std::string> ais_sentences(const AisBits& bits, int seq,
                                              std::size_t chars = 60) {
  int fill = 0;
  const std::string payload = bits.payload(&fill);
  const std::size_t parts = (payload.size() + chars - 1) / chars;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < parts; ++i) {
    out.push_back("!" + with_checksum("AIVDM," + std::to_string(parts) + "," +
                                      std::to_string(i + 1) + "," + std::to_string(seq) + ",A," +
                                      payload.substr(i * chars, chars) + "," +
                                      std::to_string(i + 1 == parts ? fill : 0)));
  }
  return out;
}

/// A class A position report (type 1) in AIS units: SOG in 0.1 kn (1023 n/a), position in
/// 1/10000 min (181°/91° n/a), COG in 0.1° (3600 n/a), heading in degrees (511 n/a).
struct Type1 {
  std::uint32_t mmsi = 0;
  int status = 0;
  double lat_deg = 91.0, lon_deg = 181.0;
  int sog_tenths = 1023, cog_tenths = 3600, heading = 511, second = 60;
};

inline AisBits type1_bits(const Type1& r) {
  AisBits b;
  b.put(1, 6)
      .put(0, 2)
      .put(r.mmsi, 30)
      .put(r.status, 4)
      .put(-128, 8)
      .put(r.sog_tenths, 10)
      .put(0, 1);
  b.put(static_cast<std::int64_t>(std::llround(r.lon_deg * 600000.0)), 28);
  b.put(static_cast<std::int64_t>(std::llround(r.lat_deg * 600000.0)), 27);
  b.put(r.cog_tenths, 12)
      .put(r.heading, 9)
      .put(r.second, 6)
      .put(0, 2)
      .put(0, 3)
      .put(0, 1)
      .put(0, 19);
  return b;  // 168 bits
}

/// A type 5 message with the name and the dimensions A, B, C, D.
inline AisBits type5_bits(std::uint32_t mmsi, const std::string& name, int a, int b_, int c,
                          int d) {
  AisBits b;
  b.put(5, 6)
      .put(0, 2)
      .put(mmsi, 30)
      .put(0, 2)
      .put(1234567, 30)
      .text("TEST", 7)
      .text(name, 20)
      .put(70, 8);
  b.put(a, 9)
      .put(b_, 9)
      .put(c, 6)
      .put(d, 6)
      .put(1, 4)
      .put(0, 4)
      .put(0, 5)
      .put(24, 5)
      .put(60, 6)
      .put(85, 8);
  b.text("SINGAPORE", 20).put(0, 1).put(0, 1);
  return b;  // 424 bits
}

}  // namespace dqsd::testing
