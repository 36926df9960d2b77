#pragma once
// ISO 8601 date-times in UTC, as AIS planning times and RTZ schedules write them.
#include <optional>
#include <string>
#include <string_view>

namespace dqsd::io {

/// "2026-12-15T21:30:00Z", "...+01:00" or no zone (UTC), fractional seconds allowed, to Unix
/// seconds; empty if it does not parse.
std::optional<double> parse_iso8601_utc(std::string_view text);

/// Unix seconds to "YYYY-MM-DDTHH:MM:SSZ" (rounded to the second).
std::string iso8601_utc(double unix_s);

}  // namespace dqsd::io
