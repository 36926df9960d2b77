// ISO 8601 UTC date-times <-> Unix seconds (proleptic Gregorian calendar, no leap seconds, as
// Unix time counts).
#include "dqsd/io/iso8601.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dqsd::io {

std::optional<double> parse_iso8601_utc(std::string_view s) {
  // YYYY-MM-DDTHH:MM:SS[.fff][Z|±hh:mm]
  auto num = [&](std::size_t at, std::size_t len, int* v) {
    if (at + len > s.size()) return false;
    *v = 0;
    for (std::size_t i = at; i < at + len; ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      *v = *v * 10 + (s[i] - '0');
    }
    return true;
  };
  int Y, M, D, h, m, sec;
  if (!num(0, 4, &Y) || s.size() < 19 || s[4] != '-' || !num(5, 2, &M) || s[7] != '-' ||
      !num(8, 2, &D) || (s[10] != 'T' && s[10] != ' ') || !num(11, 2, &h) || s[13] != ':' ||
      !num(14, 2, &m) || s[16] != ':' || !num(17, 2, &sec)) {
    return std::nullopt;
  }
  if (M < 1 || M > 12 || D < 1 || D > 31 || h > 23 || m > 59 || sec > 60) return std::nullopt;
  std::size_t i = 19;
  double frac = 0.0;
  if (i < s.size() && s[i] == '.') {
    double scale = 0.1;
    for (++i; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, scale *= 0.1)
      frac += (s[i] - '0') * scale;
  }
  int offset_s = 0;
  if (i < s.size()) {
    if (s[i] == 'Z' && i + 1 == s.size()) {
      // UTC
    } else if ((s[i] == '+' || s[i] == '-') && i + 6 == s.size() && s[i + 3] == ':') {
      int oh, om;
      if (!num(i + 1, 2, &oh) || !num(i + 4, 2, &om) || oh > 14 || om > 59) return std::nullopt;
      offset_s = (s[i] == '+' ? 1 : -1) * (oh * 3600 + om * 60);
    } else {
      return std::nullopt;
    }
  }
  // Days from the civil date (proleptic Gregorian calendar; the era arithmetic of H. Hinnant,
  // "chrono-compatible low-level date algorithms").
  const int y = M <= 2 ? Y - 1 : Y;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (M + (M > 2 ? -3 : 9)) + 2) / 5 + D - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const long long days = static_cast<long long>(era) * 146097 + doe - 719468;
  return static_cast<double>(days * 86400 + static_cast<long long>(h) * 3600 +
                             static_cast<long long>(m) * 60 + sec - offset_s) +
         frac;
}

std::string iso8601_utc(double unix_s) {
  const long long t = std::llround(unix_s);
  long long days = t >= 0 ? t / 86400 : -((-t + 86399) / 86400);
  const long long sod = t - days * 86400;
  // The civil date of a day count (the inverse of the era arithmetic above).
  days += 719468;
  const long long era = (days >= 0 ? days : days - 146096) / 146097;
  const long long doe = days - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  const long long d = doy - (153 * mp + 2) / 5 + 1;
  const long long m = mp < 10 ? mp + 3 : mp - 9;
  const long long y = yoe + era * 400 + (m <= 2 ? 1 : 0);
  std::ostringstream o;
  o << std::setfill('0') << std::setw(4) << y << '-' << std::setw(2) << m << '-' << std::setw(2)
    << d << 'T' << std::setw(2) << sod / 3600 << ':' << std::setw(2) << (sod / 60) % 60 << ':'
    << std::setw(2) << sod % 60 << 'Z';
  return o.str();
}

}  // namespace dqsd::io
