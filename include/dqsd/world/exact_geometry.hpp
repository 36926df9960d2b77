#pragma once
// Exact, brute-force planar geometry: the reference the FCL collision world is tested against, and
// the re-check of planned routes. O(n·m) pairs of edges, less those whose bounding boxes show
// they cannot meet or be nearest (the same results); no other acceleration structures.
#include "dqsd/domain/polygon.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::world {

/// Distance between segments [a0, a1] and [b0, b1] (0 if they cross or touch).
double segment_distance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                        const Eigen::Vector2d& b0, const Eigen::Vector2d& b1);

/// True if the closed polygons (rings) share a point: an edge crossing or one inside the other.
bool rings_overlap(const domain::Polygon& a, const domain::Polygon& b);

/// True if the polygon overlaps the area (its outer ring minus its holes).
bool overlaps(const domain::Polygon& hull_W, const MapPolygon& area);

/// Distance from the polygon to the area: 0 if they overlap, else the least edge-to-edge distance.
double distance(const domain::Polygon& hull_W, const MapPolygon& area);

/// Distance between two closed polygons (0 if they overlap).
double distance(const domain::Polygon& a, const domain::Polygon& b);

/// Distance from point p to the segment [a, b].
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b);

/// A closest pair of points of two polygons and their distance.
struct ClosestPoints {
  Eigen::Vector2d on_a, on_b;
  double distance_m = 0.0;
};

/// Closest points of two polygons by their vertex-edge pairs both ways (exact for disjoint
/// convex polygons); distance 0 if they overlap (the points are then the nearest boundary pair).
ClosestPoints closest_points(const domain::Polygon& a, const domain::Polygon& b);

/// The mean of the vertices.
Eigen::Vector2d vertex_centroid(const domain::Polygon& p);

}  // namespace dqsd::world
