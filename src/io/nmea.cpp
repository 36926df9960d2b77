// NMEA 0183 sentences other than AIS (IEC 61162-1). The sentence frame: a start character ('$',
// or '!' for encapsulation), the address (talker and formatter), comma-separated fields, '*' and
// the checksum, the XOR of every character between the start and the '*', in two hex digits.
// The field layouts used are listed, field by field, in docs/nmea.md.
#include "dqsd/io/nmea.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "dqsd/io/ais.hpp"
#include "dqsd/io/iso8601.hpp"

namespace dqsd::io {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool parse_double(std::string_view s, double* v) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const char* begin = s.data();
  if (*begin == '+') ++begin;  // from_chars does not take a leading '+'
  const auto r = std::from_chars(begin, end, *v);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(*v);
}

/// An optional number field: empty -> nullopt; unparsable -> nullopt and *bad.
std::optional<double> number(const std::vector<std::string>& f, std::size_t i, bool* bad) {
  if (i >= f.size() || f[i].empty()) return std::nullopt;
  double v = 0.0;
  if (!parse_double(f[i], &v)) {
    *bad = true;
    return std::nullopt;
  }
  return v;
}

std::string field_at(const std::vector<std::string>& f, std::size_t i) {
  return i < f.size() ? f[i] : std::string();
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.0"
  return s;
}

/// A direction in [0, 360) with one decimal, never "360.0".
std::string bearing_field(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0.0) d += 360.0;
  if (std::round(d * 10.0) >= 3600.0) d = 0.0;
  return fixed(d, 1);
}

std::optional<double> coordinate(std::string_view value, std::string_view hemisphere, bool* bad,
                                 int degree_digits, double limit, char positive, char negative) {
  if (value.empty() && hemisphere.empty()) return std::nullopt;
  double v = 0.0;
  const std::size_t dot = value.find('.');
  const std::size_t int_digits = dot == std::string_view::npos ? value.size() : dot;
  if (value.empty() || hemisphere.size() != 1 ||
      int_digits != static_cast<std::size_t>(degree_digits) + 2 || !parse_double(value, &v) ||
      v < 0.0) {
    *bad = true;
    return std::nullopt;
  }
  // ddmm.mmmm: the degrees are the digits before the last two of the integer part.
  const double degrees = std::floor(v / 100.0);
  const double minutes = v - 100.0 * degrees;
  if (minutes >= 60.0) {
    *bad = true;
    return std::nullopt;
  }
  double d = degrees + minutes / 60.0;
  if (hemisphere[0] == negative) {
    d = -d;
  } else if (hemisphere[0] != positive) {
    *bad = true;
    return std::nullopt;
  }
  if (std::abs(d) > limit) {
    *bad = true;
    return std::nullopt;
  }
  return d;
}

std::vector<std::string> coordinate_fields(double deg, int degree_digits, char positive,
                                           char negative) {
  const double a = std::abs(deg);
  double whole = std::floor(a);
  double minutes = (a - whole) * 60.0;
  if (std::round(minutes * 1e4) >= 60.0 * 1e4) {  // 59.99995' rounds to the next degree
    whole += 1.0;
    minutes = 0.0;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*d%07.4f", degree_digits, static_cast<int>(whole), minutes);
  return {buf, std::string(1, deg < 0.0 ? negative : positive)};
}

/// A text field: the characters IEC 61162-1 reserves ($ * ! \ ^ ~ and CR/LF) and non-printing
/// ones become blanks, and the field separator ',' a ';'.
std::string clean_text(std::string_view text) {
  std::string s(text);
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == ',') {
      c = ';';
    } else if (u < 0x20 || u > 0x7e || c == '$' || c == '*' || c == '!' || c == '\\' || c == '^' ||
               c == '~') {
      c = ' ';
    }
  }
  return s;
}

bool address_ok(std::string_view a) {
  if (a.size() < 2) return false;
  return std::all_of(a.begin(), a.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z');
  });
}

}  // namespace

NmeaParsed parse_nmea(std::string_view line) {
  NmeaParsed out;
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' '))
    line.remove_suffix(1);
  if (!line.empty() && line.front() == '\\') {  // an NMEA 4 tag block
    const std::size_t close = line.find('\\', 1);
    if (close == std::string_view::npos) return out;
    line.remove_prefix(close + 1);
  }
  if (line.size() < 4 || (line.front() != '$' && line.front() != '!')) return out;
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos || star + 3 != line.size()) return out;
  const int h1 = hex_value(line[star + 1]);
  const int h2 = hex_value(line[star + 2]);
  if (h1 < 0 || h2 < 0) return out;
  const std::string_view body = line.substr(1, star - 1);
  if (body.find_first_of("$!*\\") != std::string_view::npos) return out;
  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  if (!address_ok(address)) return out;
  NmeaSentence s;
  s.start = line.front();
  if (address.front() == 'P') {
    s.talker = "P";
    s.formatter = std::string(address.substr(1));
  } else {
    s.talker = std::string(address.substr(0, 2));
    s.formatter = std::string(address.substr(2));
  }
  if (s.formatter.empty()) return out;
  if (comma != std::string_view::npos) {
    std::string_view rest = body.substr(comma + 1);
    for (;;) {
      const std::size_t c = rest.find(',');
      s.fields.emplace_back(rest.substr(0, c));
      if (c == std::string_view::npos) break;
      rest.remove_prefix(c + 1);
    }
  }
  out.sentence = std::move(s);
  out.status = nmea_checksum(body) == static_cast<unsigned>(h1 * 16 + h2)
                   ? NmeaStatus::ok
                   : NmeaStatus::bad_checksum;
  return out;
}

std::string nmea_sentence(std::string_view address, const std::vector<std::string>& fields,
                          char start) {
  std::string body(address);
  for (const std::string& f : fields) {
    body += ',';
    body += f;
  }
  char sum[4];
  std::snprintf(sum, sizeof sum, "%02X", nmea_checksum(body) & 0xffu);
  return std::string(1, start) + body + "*" + sum;
}

std::optional<double> nmea_latitude(std::string_view value, std::string_view hemisphere,
                                    bool* bad) {
  return coordinate(value, hemisphere, bad, 2, 90.0, 'N', 'S');
}

std::optional<double> nmea_longitude(std::string_view value, std::string_view hemisphere,
                                     bool* bad) {
  return coordinate(value, hemisphere, bad, 3, 180.0, 'E', 'W');
}

std::vector<std::string> nmea_latitude_fields(double lat_deg) {
  return coordinate_fields(lat_deg, 2, 'N', 'S');
}

std::vector<std::string> nmea_longitude_fields(double lon_deg) {
  return coordinate_fields(lon_deg, 3, 'E', 'W');
}

std::optional<double> nmea_time_of_day(std::string_view v) {
  if (v.size() < 6) return std::nullopt;
  for (std::size_t i = 0; i < 6; ++i) {
    if (v[i] < '0' || v[i] > '9') return std::nullopt;
  }
  const int h = (v[0] - '0') * 10 + (v[1] - '0');
  const int m = (v[2] - '0') * 10 + (v[3] - '0');
  double sec = 0.0;
  if (!parse_double(v.substr(4), &sec)) return std::nullopt;
  if (h > 23 || m > 59 || sec < 0.0 || sec >= 61.0) return std::nullopt;
  return h * 3600.0 + m * 60.0 + sec;
}

std::string nmea_time_field(double t) {
  t = std::fmod(t, 86400.0);
  if (t < 0.0) t += 86400.0;
  long long cs = std::llround(t * 100.0) % (86400LL * 100);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02lld%02lld%02lld.%02lld", cs / 360000, (cs / 6000) % 60,
                (cs / 100) % 60, cs % 100);
  return buf;
}

OwnShipDecode decode_own_ship(const NmeaSentence& s, OwnShipReport* out) {
  const auto& f = s.fields;
  OwnShipReport r;
  r.formatter = s.formatter;
  bool bad = false;
  auto in_range = [&](const std::optional<double>& v, double lo, double hi) {
    if (v && (*v < lo || *v > hi)) bad = true;
  };
  if (s.formatter == "RMC") {
    // time, status, lat, N/S, lon, E/W, SOG kn, COG true, date ddmmyy, variation, E/W, mode
    if (f.size() < 9) return OwnShipDecode::malformed;
    if (!f[0].empty()) {
      r.time_of_day_s = nmea_time_of_day(f[0]);
      if (!r.time_of_day_s) bad = true;
    }
    if (f[1] != "A" && f[1] != "V") bad = true;
    r.valid = f[1] == "A" && field_at(f, 11) != "N";
    r.lat_deg = nmea_latitude(f[2], f[3], &bad);
    r.lon_deg = nmea_longitude(f[4], f[5], &bad);
    r.sog_kn = number(f, 6, &bad);
    r.cog_deg = number(f, 7, &bad);
    in_range(r.sog_kn, 0.0, 102.2);
    in_range(r.cog_deg, 0.0, 360.0);
    if (!f[8].empty()) {
      const std::string& d = f[8];
      const bool digits = d.size() == 6 && std::all_of(d.begin(), d.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
      if (!digits) {
        bad = true;
      } else {
        // Two-digit years: 80-99 are 1980-1999, 00-79 are 2000-2079 (the GPS era).
        const int yy = std::stoi(d.substr(4, 2));
        const std::string iso = std::to_string(yy >= 80 ? 1900 + yy : 2000 + yy) + "-" +
                                d.substr(2, 2) + "-" + d.substr(0, 2) + "T00:00:00Z";
        r.date_unix_s = parse_iso8601_utc(iso);
        if (!r.date_unix_s) bad = true;
      }
    }
    if (r.valid && (!r.lat_deg || !r.lon_deg)) r.valid = false;
  } else if (s.formatter == "GGA") {
    // time, lat, N/S, lon, E/W, quality (0 no fix), satellites, HDOP, altitude, ...
    if (f.size() < 6) return OwnShipDecode::malformed;
    if (!f[0].empty()) {
      r.time_of_day_s = nmea_time_of_day(f[0]);
      if (!r.time_of_day_s) bad = true;
    }
    r.lat_deg = nmea_latitude(f[1], f[2], &bad);
    r.lon_deg = nmea_longitude(f[3], f[4], &bad);
    const std::optional<double> q = number(f, 5, &bad);
    r.valid = q && *q > 0.0 && r.lat_deg && r.lon_deg;
  } else if (s.formatter == "VTG") {
    // COG true, T, COG magnetic, M, SOG kn, N, SOG km/h, K, mode
    if (f.size() < 6) return OwnShipDecode::malformed;
    r.cog_deg = number(f, 0, &bad);
    r.sog_kn = number(f, 4, &bad);
    in_range(r.sog_kn, 0.0, 102.2);
    in_range(r.cog_deg, 0.0, 360.0);
    r.valid = field_at(f, 8) != "N";
  } else if (s.formatter == "HDT" || s.formatter == "THS") {
    // HDT: heading, T.  THS: heading, mode (A autonomous, E estimated, M manual, S simulator,
    // V not valid).
    if (f.size() < 2) return OwnShipDecode::malformed;
    r.heading_deg = number(f, 0, &bad);
    in_range(r.heading_deg, 0.0, 360.0);
    r.valid = r.heading_deg.has_value() && (s.formatter == "HDT" ? f[1] == "T" : f[1] != "V");
    if (s.formatter == "HDT" && !f[1].empty() && f[1] != "T") bad = true;
  } else if (s.formatter == "ROT") {
    // rate of turn deg/min (- the bow turns to port), status A valid
    if (f.size() < 2) return OwnShipDecode::malformed;
    r.rot_deg_per_min = number(f, 0, &bad);
    r.valid = r.rot_deg_per_min.has_value() && f[1] == "A";
  } else if (s.formatter == "RSA") {
    // starboard (or single) rudder sensor (- to port), status, port sensor, status
    if (f.size() < 2) return OwnShipDecode::malformed;
    r.rudder_deg = number(f, 0, &bad);
    in_range(r.rudder_deg, -90.0, 90.0);
    r.valid = r.rudder_deg.has_value() && f[1] == "A";
  } else {
    return OwnShipDecode::unknown;
  }
  if (bad) return OwnShipDecode::malformed;
  *out = std::move(r);
  return OwnShipDecode::decoded;
}

std::string format_rmc(std::string_view talker, double unix_s, bool valid, double lat_deg,
                       double lon_deg, double sog_kn, double cog_deg) {
  const std::string iso = iso8601_utc(std::floor(unix_s));  // YYYY-MM-DDTHH:MM:SSZ
  const std::string date = iso.substr(8, 2) + iso.substr(5, 2) + iso.substr(2, 2);
  const double tod = unix_s - 86400.0 * std::floor(unix_s / 86400.0);
  std::vector<std::string> f{nmea_time_field(tod), valid ? "A" : "V"};
  for (const auto& x : nmea_latitude_fields(lat_deg)) f.push_back(x);
  for (const auto& x : nmea_longitude_fields(lon_deg)) f.push_back(x);
  f.push_back(fixed(sog_kn, 1));
  f.push_back(bearing_field(cog_deg));
  f.push_back(date);
  f.emplace_back();
  f.emplace_back();
  f.emplace_back(valid ? "A" : "N");
  return nmea_sentence(std::string(talker) + "RMC", f);
}

std::string format_hdt(std::string_view talker, double heading_deg) {
  return nmea_sentence(std::string(talker) + "HDT", {bearing_field(heading_deg), "T"});
}

std::string format_rot(std::string_view talker, double rot_deg_per_min) {
  return nmea_sentence(std::string(talker) + "ROT", {fixed(rot_deg_per_min, 1), "A"});
}

std::string format_rsa(std::string_view talker, double rudder_deg) {
  return nmea_sentence(std::string(talker) + "RSA", {fixed(rudder_deg, 1), "A", "", ""});
}

namespace {
std::string status(bool b) {
  return b ? "A" : "V";
}
std::string mode(const LegSteering& s) {
  return std::string(1, s.valid ? s.mode : 'N');
}
std::string steer_side(const LegSteering& s) {
  return s.cross_track_nm > 0.0 ? "L" : "R";
}
}  // namespace

std::string format_apb(std::string_view talker, const LegSteering& s) {
  return nmea_sentence(std::string(talker) + "APB",
                       {status(s.valid), "A", fixed(std::abs(s.cross_track_nm), 3), steer_side(s),
                        "N", status(s.arrived), status(s.perpendicular_passed),
                        bearing_field(s.bearing_origin_to_destination_deg), "T", s.destination_id,
                        bearing_field(s.bearing_to_destination_deg), "T",
                        bearing_field(s.heading_to_steer_deg), "T", mode(s)});
}

std::string format_rmb(std::string_view talker, const LegSteering& s) {
  std::vector<std::string> f{status(s.valid),
                             fixed(std::min(std::abs(s.cross_track_nm), 9.99), 2),  // 9.99 max
                             steer_side(s), s.origin_id, s.destination_id};
  for (const auto& x : nmea_latitude_fields(s.destination.lat_deg)) f.push_back(x);
  for (const auto& x : nmea_longitude_fields(s.destination.lon_deg)) f.push_back(x);
  f.push_back(fixed(std::min(s.range_nm, 999.9), 3));
  f.push_back(bearing_field(s.bearing_to_destination_deg));
  f.push_back(fixed(s.closing_speed_kn, 1));
  f.push_back(status(s.arrived));
  f.push_back(mode(s));
  return nmea_sentence(std::string(talker) + "RMB", f);
}

std::string format_xte(std::string_view talker, const LegSteering& s) {
  return nmea_sentence(
      std::string(talker) + "XTE",
      {status(s.valid), "A", fixed(std::abs(s.cross_track_nm), 3), steer_side(s), "N", mode(s)});
}

std::string format_bod(std::string_view talker, const LegSteering& s) {
  return nmea_sentence(std::string(talker) + "BOD",
                       {bearing_field(s.bearing_origin_to_destination_deg), "T", "", "M",
                        s.destination_id, s.origin_id});
}

std::string format_bwc(std::string_view talker, const LegSteering& s) {
  std::vector<std::string> f{nmea_time_field(s.time_of_day_s)};
  for (const auto& x : nmea_latitude_fields(s.destination.lat_deg)) f.push_back(x);
  for (const auto& x : nmea_longitude_fields(s.destination.lon_deg)) f.push_back(x);
  f.push_back(bearing_field(s.bearing_to_destination_deg));
  f.emplace_back("T");
  f.emplace_back();
  f.emplace_back("M");
  f.push_back(fixed(s.range_nm, 3));
  f.emplace_back("N");
  f.push_back(s.destination_id);
  f.push_back(mode(s));
  return nmea_sentence(std::string(talker) + "BWC", f);
}

std::string format_alr(std::string_view talker, double time_of_day_s, int alarm_id, bool active,
                       bool acknowledged, std::string_view text) {
  char id[8];
  std::snprintf(id, sizeof id, "%03d", std::clamp(alarm_id, 0, 999));
  return nmea_sentence(
      std::string(talker) + "ALR",
      {nmea_time_field(time_of_day_s), id, status(active), status(acknowledged), clean_text(text)});
}

std::vector<std::string> format_txt(std::string_view talker, int text_id, std::string_view text) {
  constexpr std::size_t kMaxText = 61;  // IEC 61162-1: at most 61 characters per TXT
  const std::string t = clean_text(text);
  // Pieces of at most kMaxText characters, broken after a blank where there is one.
  std::vector<std::string> parts;
  std::size_t at = 0;
  do {
    std::size_t n = std::min(kMaxText, t.size() - at);
    if (at + n < t.size()) {
      const std::size_t blank = t.rfind(' ', at + n - 1);
      if (blank != std::string::npos && blank > at) n = blank + 1 - at;
    }
    parts.push_back(t.substr(at, n));
    at += n;
  } while (at < t.size() && parts.size() < 99);
  char id[4];
  std::snprintf(id, sizeof id, "%02d", std::clamp(text_id, 1, 99));
  std::vector<std::string> out;
  char total[4];
  std::snprintf(total, sizeof total, "%02d", static_cast<int>(parts.size()));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    char n[4];
    std::snprintf(n, sizeof n, "%02d", static_cast<int>(i + 1));
    out.push_back(nmea_sentence(std::string(talker) + "TXT", {total, n, id, parts[i]}));
  }
  return out;
}

}  // namespace dqsd::io
