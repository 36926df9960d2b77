#pragma once
// The ECDIS route check (colregs/route_check.hpp) as JSON and text, for dqsd plan --json, dqsd
// colregs and dqsd inspect --route; and the map reader's warnings (stderr).
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dqsd/colregs/route_check.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/geo.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::cli {

inline nlohmann::ordered_json route_check_json(const colregs::RouteCheck& rc,
                                               const world::LocalProjection& projection) {
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [name, n] : rc.counts) counts[name] = n;
  const auto position = [&](const Eigen::Vector2d& p_W) {
    const world::GeoPoint g = projection.to_geo(p_W);
    return nlohmann::ordered_json{{"lat", g.lat_deg}, {"lon", g.lon_deg}};
  };
  nlohmann::ordered_json legs = nlohmann::ordered_json::array();
  for (const colregs::LegCheck& l : rc.legs) {
    nlohmann::ordered_json findings = nlohmann::ordered_json::array();
    for (const colregs::RouteFinding& f : l.findings) {
      findings.push_back(
          {{"check", f.check},
           {"area_id", f.area_id},
           {"area_kind", f.area_kind},
           {"length_m", f.length_m},
           {"angle_deg", f.angle_deg ? nlohmann::json(*f.angle_deg) : nlohmann::json()}});
    }
    legs.push_back({{"leg", l.leg},
                    {"from", position(l.from_W)},
                    {"to", position(l.to_W)},
                    {"course_deg", units::to_deg(l.course_rad)},
                    {"length_m", l.length_m},
                    {"findings", findings}});
  }
  nlohmann::ordered_json j;
  j["legs_checked"] = rc.legs.size();
  j["failed_legs"] = rc.failed_legs;
  j["counts"] = counts;
  j["lane_length_m"] = rc.lane_length_m;
  j["lane_lawful_length_m"] = rc.lane_lawful_length_m;
  j["separation_zone_length_m"] = rc.separation_zone_length_m;
  j["fairway_length_m"] = rc.fairway_length_m;
  j["fairway_starboard_length_m"] = rc.fairway_starboard_length_m;
  j["legs"] = legs;
  return j;
}

/// The route's legs as a navigator would enter them (plan::leg_waypoints: a waypoint per course
/// change of 1° or more), checked against the map.
inline colregs::RouteCheck check_sailed_route(const world::Map& map, const plan::Trajectory& route,
                                              double ship_length_m) {
  std::vector<Eigen::Vector2d> pts;
  for (const plan::LegWaypoint& w : plan::leg_waypoints(route, ship_length_m)) pts.push_back(w.p_W);
  return colregs::check_route(map, pts);
}

/// A line per finding, indented, after a one-line summary.
inline void print_route_check(const colregs::RouteCheck& rc, std::ostream& out) {
  out << "route check (IMO MSC.232(82) 11.3, rules 9 and 10): " << rc.legs.size() << " legs, "
      << rc.failed_legs << " with findings\n";
  for (const colregs::LegCheck& l : rc.legs) {
    for (const colregs::RouteFinding& f : l.findings) {
      out << "  leg " << l.leg << " (course " << units::to_deg(l.course_rad) << "°): " << f.check
          << " in " << f.area_kind << " '" << f.area_id << "', " << f.length_m << " m";
      if (f.angle_deg) out << ", at " << *f.angle_deg << "° to its direction (or axis)";
      out << "\n";
    }
  }
}

/// The map reader's warnings, one line each on stderr (the CLI is the place that prints).
inline void print_map_warnings(const world::Map& map) {
  for (const std::string& w : map.warnings) std::cerr << "warning: " << w << "\n";
}

}  // namespace dqsd::cli
