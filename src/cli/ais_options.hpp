#pragma once
// The options that turn AIS vessels into targets, shared by `dqsd ais` and `dqsd plan --ais`.
#include <cmath>
#include <string>

#include "commands.hpp"
#include "dqsd/io/ais.hpp"
#include "dqsd/units.hpp"

namespace dqsd::cli {

struct AisCliOptions {
  std::string time;  ///< ISO 8601; empty: the scenario's time:, else the latest report
  double range_nm = 10.0;
  double max_age_s = 600.0;
};

/// Registers --<prefix>time, --<prefix>range-nm and --<prefix>max-age-s.
inline void add_ais_target_options(CLI::App* cmd, AisCliOptions* o, const std::string& prefix) {
  cmd->add_option("--" + prefix + "time", o->time,
                  "Planning time (ISO 8601, e.g. 2026-12-15T21:30:00Z; default: the scenario's "
                  "time:, else the latest report in the file)");
  cmd->add_option("--" + prefix + "range-nm", o->range_nm,
                  "Keep AIS targets within this distance of the start-goal line, nm")
      ->capture_default_str();
  cmd->add_option("--" + prefix + "max-age-s", o->max_age_s,
                  "Leave out AIS reports older than this at the planning time, s")
      ->capture_default_str();
}

/// The library's options from the command line's, checked.
inline io::AisTargetOptions ais_target_options(const AisCliOptions& o, const std::string& prefix) {
  io::AisTargetOptions t;
  if (!o.time.empty()) {
    t.planning_time_unix_s = io::parse_iso8601_utc(o.time);
    if (!t.planning_time_unix_s) {
      throw UsageError("--" + prefix + "time = '" + o.time +
                       "': expected ISO 8601 like 2026-12-15T21:30:00Z");
    }
  }
  if (!(o.range_nm > 0.0) || !std::isfinite(o.range_nm)) {
    throw UsageError("--" + prefix + "range-nm = " + std::to_string(o.range_nm) + ": must be > 0");
  }
  if (!(o.max_age_s > 0.0) || !std::isfinite(o.max_age_s)) {
    throw UsageError("--" + prefix + "max-age-s = " + std::to_string(o.max_age_s) +
                     ": must be > 0");
  }
  t.range_m = o.range_nm * units::kNauticalMile_m;
  t.max_age_s = o.max_age_s;
  return t;
}

}  // namespace dqsd::cli
