#include "dqsd/world/exact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dqsd::world {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool segments_intersect(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                        const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  const double d1 = cross(a1 - a0, b0 - a0), d2 = cross(a1 - a0, b1 - a0);
  const double d3 = cross(b1 - b0, a0 - b0), d4 = cross(b1 - b0, a1 - b0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  // Touching or collinear cases: an endpoint on the other segment.
  return point_segment_distance(b0, a0, a1) == 0.0 || point_segment_distance(b1, a0, a1) == 0.0 ||
         point_segment_distance(a0, b0, b1) == 0.0 || point_segment_distance(a1, b0, b1) == 0.0;
}

template <class F>
void for_each_edge(const domain::Polygon& p, F&& f) {
  for (std::size_t i = 0, n = p.size(); i < n; ++i) f(p[i], p[(i + 1) % n]);
}

bool edges_cross(const domain::Polygon& a, const domain::Polygon& b) {
  bool hit = false;
  for_each_edge(a, [&](const auto& a0, const auto& a1) {
    if (hit) return;
    for_each_edge(b, [&](const auto& b0, const auto& b1) {
      if (!hit && segments_intersect(a0, a1, b0, b1)) hit = true;
    });
  });
  return hit;
}

double edge_distance(const domain::Polygon& a, const domain::Polygon& b) {
  double best = std::numeric_limits<double>::infinity();
  for_each_edge(a, [&](const auto& a0, const auto& a1) {
    for_each_edge(b, [&](const auto& b0, const auto& b1) {
      best = std::min(best, segment_distance(a0, a1, b0, b1));
    });
  });
  return best;
}

}  // namespace

double segment_distance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                        const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  if (segments_intersect(a0, a1, b0, b1)) return 0.0;
  return std::min({point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1),
                   point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)});
}

bool rings_overlap(const domain::Polygon& a, const domain::Polygon& b) {
  if (a.empty() || b.empty()) return false;
  return edges_cross(a, b) || domain::contains(b, a.front()) || domain::contains(a, b.front());
}

bool overlaps(const domain::Polygon& hull_W, const MapPolygon& area) {
  if (!rings_overlap(hull_W, area.outer)) return false;
  for (const auto& hole : area.holes) {
    // Entirely inside a hole (no edge crossing the hole's ring): clear of this area.
    if (!edges_cross(hull_W, hole) && domain::contains(hole, hull_W.front())) return false;
  }
  return true;
}

double distance(const domain::Polygon& a, const domain::Polygon& b) {
  return rings_overlap(a, b) ? 0.0 : edge_distance(a, b);
}

double distance(const domain::Polygon& hull_W, const MapPolygon& area) {
  if (overlaps(hull_W, area)) return 0.0;
  double best = edge_distance(hull_W, area.outer);
  for (const auto& hole : area.holes) best = std::min(best, edge_distance(hull_W, hole));
  return best;
}

}  // namespace dqsd::world
