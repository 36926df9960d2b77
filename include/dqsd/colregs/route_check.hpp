#pragma once
// The route check an ECDIS makes before a passage (IMO MSC.232(82), Performance Standards for
// ECDIS, 11.3: "route planning ... checking the route against the safety contour and specified
// areas"), with the traffic rules of COLREGs rules 9 and 10 read from the chart's routeing
// objects (world/routeing.hpp). Leg by leg, along the straight lines between the waypoints.
//
// It lives in colregs/ because it is a rule check over world geometry that needs neither OMPL nor
// the planner: plan/ sits below it and may call it later (issue #29 item 2), and the CLI reports it
// for planned routes and for route files alike (docs/design.md §3: dependencies point downward).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/units.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::colregs {

/// The thresholds (issue #29): a leg is along a lane within 25° of its direction, and crosses it
/// at 90° ± 25° (rule 10(c): "on a heading as nearly as practicable at right angles").
struct RouteCheckLimits {
  double along_tolerance_rad = units::deg(25.0);
  double crossing_tolerance_rad = units::deg(25.0);
  /// A leg that is inside an area for less than this does not count as in it (a waypoint on a
  /// lane's edge).
  double min_length_m = 1.0;
};

/// One failed check of a leg.
struct RouteFinding {
  /// wrong_way_in_lane, in_separation_zone, crossing_angle, port_side_of_fairway,
  /// safety_contour_crossed, specified_area_entered
  std::string check;
  std::string area_id;
  std::string area_kind;  ///< world::to_string of the routeing or map kind
  double length_m = 0.0;  ///< of the leg inside the area (on the port half, for fairways)
  /// The leg's angle to the area's direction (or its axis), degrees in [0, 180]; none for areas
  /// without one.
  std::optional<double> angle_deg;
};

struct LegCheck {
  std::size_t leg = 0;  ///< 0-based, from waypoint `leg` to `leg + 1`
  Eigen::Vector2d from_W = Eigen::Vector2d::Zero(), to_W = Eigen::Vector2d::Zero();
  double course_rad = 0.0;  ///< true bearing of the leg, [0, 2π)
  double length_m = 0.0;
  std::vector<RouteFinding> findings;
};

struct RouteCheck {
  std::vector<LegCheck> legs;
  std::size_t failed_legs = 0;  ///< legs with at least one finding
  /// Per check name, the number of findings (every name present, in the order of check_names()).
  std::vector<std::pair<std::string, std::size_t>> counts;
  /// The floors (#29): length of legs inside lanes with a direction, and of it the part
  /// along (within the along tolerance) or crossing (90° ± the crossing tolerance); inside
  /// separation zones other than crossing; inside two-way fairways, and of it on the starboard
  /// half.
  double lane_length_m = 0.0, lane_lawful_length_m = 0.0;
  double separation_zone_length_m = 0.0;
  double fairway_length_m = 0.0, fairway_starboard_length_m = 0.0;
};

/// The six check names, in the order they are reported.
const std::vector<std::string>& check_names();

/// Checks the legs between consecutive waypoints (world frame) against the map: its land and
/// shoals (the safety contour: S-57 depth areas shallower than the safety depth are shoal,
/// io/chart), its restricted areas and its routeing objects. Fewer than two waypoints: no legs.
RouteCheck check_route(const world::Map& map, const std::vector<Eigen::Vector2d>& waypoints_W,
                       const RouteCheckLimits& limits = {});

/// The parameter intervals [t0, t1] ⊂ [0, 1] where the segment a + t (b − a) lies inside the area
/// (outer ring minus holes), merged; exact up to points on the boundary.
std::vector<std::pair<double, double>> inside_intervals(const domain::Polygon& outer,
                                                        const std::vector<domain::Polygon>& holes,
                                                        const Eigen::Vector2d& a,
                                                        const Eigen::Vector2d& b);

}  // namespace dqsd::colregs
