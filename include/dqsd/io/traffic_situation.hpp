#pragma once
// DNV's maritime-schema traffic situations (github.com/dnv-opensource/maritime-schema, version
// 0.2.0: schemas/traffic_situation.json and schemas/situation_output.json), the test scenarios
// that DNV's ship-traffic-generator writes. Read into the same scenario a YAML file gives
// (io/scenario_file.hpp); the own route written back in the output layout. docs/scenarios.md.
#include <optional>
#include <string>
#include <vector>

#include "dqsd/plan/trajectory.hpp"
#include "dqsd/smooth/problem.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::io {

/// The maritime-schema version this reader and writer follow.
inline constexpr const char* kMaritimeSchemaVersion = "0.2.0";

/// A traffic situation read, and what the reader assumed where the situation says nothing (the
/// own ship's model and particulars from a preset, the goal radius, the conditions, keys it does
/// not use), a sentence each, for the CLI to print.
struct TrafficSituation {
  smooth::Problem problem;
  std::vector<std::string> notes;
};

/// Reads a maritime-schema TrafficSituation (JSON). The own ship starts at `initial` (else at its
/// first waypoint, on the course to the next) and its last waypoint is the goal; each target
/// sails its waypoints as a `route` behaviour (one waypoint: its initial course and speed). Speeds
/// are knots, angles degrees, distances nautical miles, as the schema gives them. Open sea: no
/// map. Schema violations (a missing required field, a wrong type, a value out of the schema's
/// range, not JSON) and dqsd's own checks (world::validate, a target at the start) throw
/// InputError naming the file, the JSON pointer and the value.
TrafficSituation read_traffic_situation(const std::string& path);

/// The same from JSON text; `source` names it in messages.
TrafficSituation read_traffic_situation_text(const std::string& text, const std::string& source);

/// Whether `path` is read as a traffic situation: its name ends in ".json" (any case).
bool is_traffic_situation_file(const std::string& path);

struct SituationOutputOptions {
  std::string system_name = "dqsd";
  std::string system_version;               ///< the dqsd version
  std::optional<double> start_time_unix_s;  ///< the event's time; none: the Unix epoch
};

/// The planned own route in the schema's SituationOutput layout: one systemUnderTest event at the
/// start time with the route's waypoints (plan::leg_waypoints: the start, each course change with
/// its turn radius, the end; each after the first with the leg's planned speed, knots) and the own
/// ship's state at the start.
std::string situation_output_json(const world::World& w, const plan::Trajectory& route,
                                  const SituationOutputOptions& options);

/// One waypoint of a SituationOutput event read back (for checks and tests).
struct SituationWaypoint {
  world::GeoPoint position;
  std::optional<double> turn_radius_nm;
  std::optional<double> sog_kn;  ///< leg.data.sog.value, else leg.sog
};
/// The waypoints of the last systemUnderTest event of a SituationOutput file. Bad input is an
/// InputError naming the file, JSON pointer and value.
std::vector<SituationWaypoint> read_situation_output(const std::string& path);

}  // namespace dqsd::io
