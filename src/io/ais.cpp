// The AIS decoder: NMEA 0183 sentences (IEC 61162-1) to ITU-R M.1371-5 messages. Field layouts
// are those of M.1371-5 Annex 8 (types 1-3: Table 45, 5: Table 52, 18: Table 83, 19: Table 84,
// 24: Tables 85-86); the armouring and the sentence are those of IEC 61162-1 (the 6-bit ASCII of
// its Table 7). The gpsd project's AIVDM notes (E. S. Raymond, "AIVDM/AIVDO protocol decoding")
// describe the same layouts in prose; the worked examples of its sample file are the tests.
#include "dqsd/io/ais.hpp"

#include <array>
#include <charconv>
#include <cstdlib>

namespace dqsd::io {

int ais_armour_value(char c) {
  // Payload characters '0'..'W' (48..87) carry 0..39 and '`'..'w' (96..119) carry 40..63.
  const int v = static_cast<unsigned char>(c);
  if (v >= 48 && v <= 87) return v - 48;
  if (v >= 96 && v <= 119) return v - 56;
  return -1;
}

char ais_text_char(int code) {
  // 6-bit text: 0..31 are '@', 'A'..'Z', '[', '\', ']', '^', '_'; 32..63 are ' '..'?'.
  return static_cast<char>(code < 32 ? code + 64 : code);
}

unsigned nmea_checksum(std::string_view body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return x;
}

namespace {

constexpr std::size_t kMaxSymbols = 512;  // 3072 bits: more than any message (type 5: 424)

/// The payload's bits, 6 to a symbol, most significant first.
class Bits {
 public:
  bool load(std::string_view payload, int fill) {
    if (payload.size() > kMaxSymbols || fill < 0 || fill > 5) return false;
    for (std::size_t i = 0; i < payload.size(); ++i) {
      const int v = ais_armour_value(payload[i]);
      if (v < 0) return false;
      sym_[i] = static_cast<std::uint8_t>(v);
    }
    size_ = static_cast<int>(payload.size()) * 6 - fill;
    return size_ > 0;
  }
  int size() const { return size_; }
  std::uint32_t u(int start, int len) const {
    std::uint32_t acc = 0;
    for (int i = start; i < start + len; ++i)
      acc = (acc << 1) | ((sym_[static_cast<std::size_t>(i / 6)] >> (5 - i % 6)) & 1u);
    return acc;
  }
  std::int32_t s(int start, int len) const {
    const std::uint32_t v = u(start, len);
    const std::uint32_t sign = 1u << (len - 1);
    return static_cast<std::int32_t>(v ^ sign) -
           static_cast<std::int32_t>(sign);  // two's complement
  }
  /// Up to `chars` 6-bit characters from `start` (fewer if the payload ends), '@' and trailing
  /// blanks removed.
  std::string text(int start, int chars) const {
    std::string out;
    for (int c = 0; c < chars && start + 6 * (c + 1) <= size_; ++c) {
      const char ch = ais_text_char(static_cast<int>(u(start + 6 * c, 6)));
      if (ch == '@') break;  // padding: the rest is unused
      out.push_back(ch);
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
  }

 private:
  std::array<std::uint8_t, kMaxSymbols> sym_{};
  int size_ = 0;
};

/// The position fields shared by types 18 and 19 (class B), from bit 46.
void class_b_position(const Bits& b, AisPosition* p) {
  const std::uint32_t sog = b.u(46, 10);
  if (sog != 1023) p->sog_kn = sog / 10.0;
  const double lon = b.s(57, 28) / 600000.0, lat = b.s(85, 27) / 600000.0;
  if (std::abs(lon) <= 180.0 && std::abs(lat) <= 90.0) {  // 181 and 91 mean not available
    p->lon_deg = lon;
    p->lat_deg = lat;
  }
  const std::uint32_t cog = b.u(112, 12);
  if (cog < 3600) p->cog_deg = cog / 10.0;
  const std::uint32_t hdg = b.u(124, 9);
  if (hdg < 360) p->heading_deg = static_cast<int>(hdg);
  p->utc_second = static_cast<int>(b.u(133, 6));
}

/// The dimensions A, B, C, D (9, 9, 6, 6 bits) from `start`.
void dimensions(const Bits& b, int start, AisStatic* s) {
  s->to_bow_m = static_cast<int>(b.u(start, 9));
  s->to_stern_m = static_cast<int>(b.u(start + 9, 9));
  s->to_port_m = static_cast<int>(b.u(start + 18, 6));
  s->to_starboard_m = static_cast<int>(b.u(start + 24, 6));
}

/// Decodes a complete message into m; false if the payload is too short for the fields read.
bool decode(const Bits& b, AisMessage* m) {
  switch (m->type) {
    case 1:
    case 2:
    case 3: {
      if (b.size() < 143) return false;
      AisPosition p;
      p.nav_status = static_cast<int>(b.u(38, 4));
      const int rot = b.s(42, 8);
      if (rot >= -126 && rot <= 126) {  // ±127: turning faster than 5°/30 s, no rate; -128: none
        const double r = rot / 4.733;
        p.rot_deg_per_min = (rot < 0 ? -1.0 : 1.0) * r * r;
      }
      const std::uint32_t sog = b.u(50, 10);
      if (sog != 1023) p.sog_kn = sog / 10.0;
      const double lon = b.s(61, 28) / 600000.0, lat = b.s(89, 27) / 600000.0;
      if (std::abs(lon) <= 180.0 && std::abs(lat) <= 90.0) {
        p.lon_deg = lon;
        p.lat_deg = lat;
      }
      const std::uint32_t cog = b.u(116, 12);
      if (cog < 3600) p.cog_deg = cog / 10.0;
      const std::uint32_t hdg = b.u(128, 9);
      if (hdg < 360) p.heading_deg = static_cast<int>(hdg);
      p.utc_second = static_cast<int>(b.u(137, 6));
      m->position = p;
      return true;
    }
    case 5: {
      if (b.size() < 302) return false;
      AisStatic s;
      s.imo = static_cast<int>(b.u(40, 30));
      s.callsign = b.text(70, 7);
      s.name = b.text(112, 20);
      s.ship_type = static_cast<int>(b.u(232, 8));
      dimensions(b, 240, &s);
      const std::uint32_t draught = b.u(294, 8);
      if (draught > 0) s.draught_m = draught / 10.0;
      s.destination = b.text(302, 20);
      m->statics = s;
      return true;
    }
    case 18: {
      if (b.size() < 139) return false;
      AisPosition p;
      class_b_position(b, &p);
      m->position = p;
      return true;
    }
    case 19: {
      if (b.size() < 301) return false;
      AisPosition p;
      class_b_position(b, &p);
      m->position = p;
      AisStatic s;
      s.name = b.text(143, 20);
      s.ship_type = static_cast<int>(b.u(263, 8));
      dimensions(b, 271, &s);
      m->statics = s;
      return true;
    }
    case 24: {
      if (b.size() < 40) return false;
      m->part = static_cast<int>(b.u(38, 2));
      AisStatic s;
      if (m->part == 0) {
        s.name = b.text(40, 20);
      } else if (m->part == 1) {
        if (b.size() < 162) return false;
        s.ship_type = static_cast<int>(b.u(40, 8));
        s.callsign = b.text(90, 7);
        // An auxiliary craft (MMSI 98XXXYYYY) carries its mother ship's MMSI here instead.
        if (m->mmsi / 10000000u != 98u) dimensions(b, 132, &s);
      } else {
        return false;
      }
      m->statics = s;
      return true;
    }
    default:
      return false;
  }
}

/// The comma-separated fields of a sentence body (between the start and '*').
int split(std::string_view body, std::array<std::string_view, 8>* out) {
  int n = 0;
  std::size_t from = 0;
  while (n < 8) {
    const std::size_t comma = body.find(',', from);
    (*out)[static_cast<std::size_t>(n++)] =
        body.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  return n;
}

bool small_int(std::string_view s, int* v) {
  if (s.empty() || s.size() > 2) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

/// "*hh" at the start of `s` (the checksum), or -1.
int checksum_field(std::string_view s) {
  if (s.size() < 3 || s[0] != '*') return -1;
  const int hi = hex_digit(s[1]), lo = hex_digit(s[2]);
  return hi < 0 || lo < 0 ? -1 : hi * 16 + lo;
}

/// The c: (Unix time) parameter of a tag block's body "c:1234567890,s:..."; seconds, or
/// milliseconds when the number is that large.
std::optional<double> tag_time(std::string_view tags) {
  std::size_t from = 0;
  while (from < tags.size()) {
    const std::size_t comma = tags.find(',', from);
    const std::string_view t =
        tags.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
    if (t.size() > 2 && t[0] == 'c' && t[1] == ':') {
      long long v = 0;
      const auto r = std::from_chars(t.data() + 2, t.data() + t.size(), v);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || v < 0) return std::nullopt;
      const double x = static_cast<double>(v);
      return v > 100000000000LL ? x / 1000.0 : x;
    }
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  return std::nullopt;
}

}  // namespace

std::optional<AisMessage> AisDecoder::feed(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' '))
    line.remove_suffix(1);
  if (line.empty()) return std::nullopt;
  ++counts_.lines;
  std::optional<double> time;
  if (line.front() == '\\') {  // NMEA 4 tag block: \tag,tag*hh\ before the sentence
    const std::size_t end = line.find('\\', 1);
    if (end == std::string_view::npos) {
      ++counts_.malformed;
      return std::nullopt;
    }
    const std::string_view block = line.substr(1, end - 1);
    const std::size_t star = block.rfind('*');
    if (star != std::string_view::npos) {
      const int cs = checksum_field(block.substr(star));
      if (cs < 0 || static_cast<unsigned>(cs) != nmea_checksum(block.substr(0, star))) {
        ++counts_.bad_checksum;
        return std::nullopt;
      }
    }
    time = tag_time(block.substr(0, star));
    line.remove_prefix(end + 1);
  }
  if (line.empty() || (line.front() != '!' && line.front() != '$')) {
    ++counts_.malformed;
    return std::nullopt;
  }
  const std::size_t star = line.find('*');
  if (star == std::string_view::npos) {
    ++counts_.malformed;
    return std::nullopt;
  }
  const std::string_view body = line.substr(1, star - 1);
  const int cs = checksum_field(line.substr(star));
  if (cs < 0) {
    ++counts_.malformed;
    return std::nullopt;
  }
  if (static_cast<unsigned>(cs) != nmea_checksum(body)) {
    ++counts_.bad_checksum;
    return std::nullopt;
  }
  // Address field: talker (AI, AB, BS, ...) and VDM (others) or VDO (own ship).
  const bool vdm = body.size() > 5 && body.substr(2, 4) == "VDM,";
  const bool vdo = body.size() > 5 && body.substr(2, 4) == "VDO,";
  if (!vdm && !vdo) {
    ++counts_.other_sentences;
    return std::nullopt;
  }
  std::array<std::string_view, 8> f;
  int total = 0, num = 0, fill = 0;
  if (split(body, &f) != 7 || !small_int(f[1], &total) || !small_int(f[2], &num) ||
      !small_int(f[6], &fill) || total < 1 || total > 9 || num < 1 || num > total || f[5].empty() ||
      f[4].size() > 1) {
    ++counts_.malformed;
    return std::nullopt;
  }
  ++counts_.sentences;
  const char channel = f[4].empty() ? ' ' : f[4][0];
  if (total == 1) return complete(f[5], fill, vdo, channel, time);

  // Multi-sentence messages: parts in order, by sequential id and channel.
  std::string key(f[3]);
  key.push_back(channel);
  auto it = pending_.find(key);
  if (num == 1) {
    if (it != pending_.end()) {
      counts_.fragments_dropped += it->second.next - 1;
      pending_.erase(it);
    }
    Pending p;
    p.total = total;
    p.next = 2;
    p.payload.assign(f[5]);
    p.fill = fill;
    p.own = vdo;
    p.channel = channel;
    p.time = time;
    pending_.emplace(std::move(key), std::move(p));
    return std::nullopt;
  }
  if (it == pending_.end() || it->second.next != num || it->second.total != total) {
    // A part without its predecessors: it and what was collected so far are dropped.
    counts_.fragments_dropped += 1 + (it == pending_.end() ? 0 : it->second.next - 1);
    if (it != pending_.end()) pending_.erase(it);
    return std::nullopt;
  }
  Pending& p = it->second;
  p.payload.append(f[5]);
  p.fill = fill;
  if (num < total) {
    ++p.next;
    return std::nullopt;
  }
  const Pending done = std::move(p);
  pending_.erase(it);
  return complete(done.payload, done.fill, done.own, done.channel, done.time ? done.time : time);
}

std::optional<AisMessage> AisDecoder::complete(std::string_view payload, int fill, bool own,
                                               char channel, std::optional<double> time) {
  Bits b;
  if (!b.load(payload, fill) || b.size() < 38) {
    ++counts_.malformed;
    return std::nullopt;
  }
  ++counts_.messages;
  AisMessage m;
  m.type = static_cast<int>(b.u(0, 6));
  m.repeat = static_cast<int>(b.u(6, 2));
  m.mmsi = b.u(8, 30);
  m.own = own;
  m.channel = channel;
  m.time_unix_s = time;
  ++counts_.by_type[m.type];
  const bool supported =
      (m.type >= 1 && m.type <= 3) || m.type == 5 || m.type == 18 || m.type == 19 || m.type == 24;
  if (!supported) {
    ++counts_.other_types;
    return std::nullopt;
  }
  if (!decode(b, &m)) {
    ++counts_.too_short;
    return std::nullopt;
  }
  ++counts_.decoded;
  return m;
}

}  // namespace dqsd::io
