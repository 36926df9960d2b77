#pragma once
// Planar polygons in a body or world frame: the shared geometry of every domain's boundary.
#include <Eigen/Core>
#include <vector>

namespace dqsd::domain {

/// A polygon as its vertices in order (counter-clockwise in the x-y plane of the frame they live
/// in), without repeating the first vertex at the end.
using Polygon = std::vector<Eigen::Vector2d>;

/// Signed area by the shoelace formula; positive for counter-clockwise vertices (x, y axes as
/// given).
double signed_area(const Polygon& polygon);

/// True when every turn has the same sign (collinear vertices allowed) and the polygon is simple
/// in the sense that its total turning is one revolution.
bool is_convex(const Polygon& polygon);

/// Point-in-polygon by the crossing-number rule; points on an edge may count either way.
bool contains(const Polygon& polygon, const Eigen::Vector2d& p);

/// A body-frame polygon (x forward, y starboard) placed at p_W with heading psi_rad in the world
/// frame (x north, y east, heading clockwise from north).
Polygon to_world(const Polygon& polygon_B, const Eigen::Vector2d& p_W, double psi_rad);

/// A world-frame point in the body frame of a ship at p_W with heading psi_rad.
Eigen::Vector2d point_to_body(const Eigen::Vector2d& q_W, const Eigen::Vector2d& p_W,
                              double psi_rad);

/// A body-frame point in the world frame (the inverse of point_to_body).
Eigen::Vector2d point_to_world(const Eigen::Vector2d& q_B, const Eigen::Vector2d& p_W,
                               double psi_rad);

/// The rectangle of a hull of length_m x beam_m centred on the origin, x forward, y to starboard.
Polygon hull_rectangle(double length_m, double beam_m);

}  // namespace dqsd::domain
