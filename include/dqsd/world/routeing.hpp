#pragma once
// Ships' routeing objects of a chart (issue #29): traffic separation schemes, fairways, deep-water
// routes and recommended tracks, in local metres. They are not obstacles: the collision world and
// the planner do not see them; the route check (colregs/route_check.hpp) does.
//
// Sources: COLREGs rules 9 and 10; IMO "General Provisions on Ships' Routeing" (res. A.572(14)) for
// the meaning of each object; the IHO S-57 object catalogue (Appendix A) for the classes and the
// attributes ORIENT (orientation, degrees true, [0, 360)) and TRAFIC (1 inbound, 2 outbound,
// 3 one-way, 4 two-way).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/domain/polygon.hpp"

namespace dqsd::world {

enum class RouteingKind {
  tss_lane,         ///< S-57 TSSLPT: a lane part of a scheme, one-way along ORIENT
  tss_boundary,     ///< S-57 TSSBND: the scheme's outer limit (a line)
  separation_zone,  ///< S-57 TSEZNE: between the lanes, keep out except to cross (rule 10(b)(ii))
  tss_crossing,     ///< S-57 TSSCRS: where lanes cross
  tss_roundabout,   ///< S-57 TSSRON
  precautionary_area,  ///< S-57 PRCARE: navigate with particular caution
  inshore_zone,        ///< S-57 ISTZNE: between the scheme and the coast (rule 10(d))
  fairway,             ///< S-57 FAIRWY: rule 9; two-way unless TRAFIC is 1, 2 or 3
  deep_water_route,    ///< S-57 DWRTPT
  recommended_track,   ///< S-57 RECTRC (a line, or an area)
  two_way_route,       ///< S-57 TWRTPT
};
const char* to_string(RouteingKind kind);
/// The GeoJSON / layers spelling (to_string's inverse); none for an unknown name.
std::optional<RouteingKind> routeing_kind_from(const std::string& name);

/// One routeing object: an area (outer ring counter-clockwise, holes clockwise, as MapPolygon) or,
/// for boundaries and tracks, a line. A chart feature with several parts gives several objects
/// ("id#k").
struct RouteingArea {
  std::string id;
  RouteingKind kind = RouteingKind::tss_lane;
  domain::Polygon outer;  ///< empty for a line
  std::vector<domain::Polygon> holes;
  std::vector<Eigen::Vector2d> line;  ///< a line object's vertices; empty for an area
  /// The general direction of traffic, a true bearing in [0, 2π) (S-57 ORIENT); none when the chart
  /// gives none (a lane without ORIENT may only be crossed).
  std::optional<double> orientation_rad;
  /// Traffic both ways along the axis (S-57 TRAFIC = 4, or a fairway without an orientation).
  bool two_way = false;

  bool is_area() const { return outer.size() >= 3; }
};

/// Exact point-in-area test (inside the outer ring, outside every hole); false for a line.
bool contains(const RouteingArea& area, const Eigen::Vector2d& p_W);

/// The area's long axis as a unit vector (x north, y east), from the second moments of its outer
/// ring about its centroid, and the centroid: the centreline of a fairway that the chart gives no
/// orientation for. The sign of the axis is arbitrary.
struct AreaAxis {
  Eigen::Vector2d centroid_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis_W = Eigen::Vector2d::UnitX();
};
AreaAxis area_axis(const RouteingArea& area);

}  // namespace dqsd::world
