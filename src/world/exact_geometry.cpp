#include "dqsd/world/exact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dqsd::world {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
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

/// An axis-aligned bounding box. Only used to skip pairs of edges that cannot meet or that cannot
/// be nearer than a distance already found: the results are those of the full O(n·m) loops.
struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()),
    y1 = std::max(y1, p.y());
  }
};

Box box_of(const domain::Polygon& p) {
  Box b;
  for (const Eigen::Vector2d& v : p) b.add(v);
  return b;
}

/// The squared distance between the box and the segment's box: a lower bound of the squared
/// distance from anything inside the box to the segment (0 when the boxes touch).
double box_gap2(const Box& b, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const double dx = std::max({0.0, std::min(p.x(), q.x()) - b.x1, b.x0 - std::max(p.x(), q.x())});
  const double dy = std::max({0.0, std::min(p.y(), q.y()) - b.y1, b.y0 - std::max(p.y(), q.y())});
  return dx * dx + dy * dy;
}

bool edges_cross(const domain::Polygon& a, const domain::Polygon& b) {
  const domain::Polygon& small = a.size() <= b.size() ? a : b;
  const domain::Polygon& large = a.size() <= b.size() ? b : a;
  const Box sb = box_of(small);
  bool hit = false;
  for_each_edge(large, [&](const auto& b0, const auto& b1) {
    if (hit || box_gap2(sb, b0, b1) > 0.0) return;  // crossing edges have touching boxes
    for_each_edge(small, [&](const auto& a0, const auto& a1) {
      if (!hit && segments_intersect(a0, a1, b0, b1)) hit = true;
    });
  });
  return hit;
}

double edge_distance(const domain::Polygon& a, const domain::Polygon& b) {
  const domain::Polygon& small = a.size() <= b.size() ? a : b;
  const domain::Polygon& large = a.size() <= b.size() ? b : a;
  const Box sb = box_of(small);
  double best = std::numeric_limits<double>::infinity();
  for_each_edge(large, [&](const auto& b0, const auto& b1) {
    // No edge of `small` is nearer to this one than the boxes are (with a margin for rounding).
    if (box_gap2(sb, b0, b1) * (1.0 - 1e-12) > best * best) return;
    for_each_edge(small, [&](const auto& a0, const auto& a1) {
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

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

ClosestPoints closest_points(const domain::Polygon& a, const domain::Polygon& b) {
  ClosestPoints best{a.front(), b.front(), std::numeric_limits<double>::infinity()};
  const auto scan = [&best](const domain::Polygon& p, const domain::Polygon& q, bool p_is_a) {
    for (const auto& v : p) {
      for (std::size_t i = 0, n = q.size(); i < n; ++i) {
        const Eigen::Vector2d& e0 = q[i];
        const Eigen::Vector2d e = q[(i + 1) % n] - e0;
        const double t = std::clamp((v - e0).dot(e) / std::max(1e-12, e.squaredNorm()), 0.0, 1.0);
        const Eigen::Vector2d w = e0 + t * e;
        const double d = (v - w).norm();
        if (d < best.distance_m) best = p_is_a ? ClosestPoints{v, w, d} : ClosestPoints{w, v, d};
      }
    }
  };
  scan(a, b, true);
  scan(b, a, false);
  if (rings_overlap(a, b)) best.distance_m = 0.0;
  return best;
}

Eigen::Vector2d vertex_centroid(const domain::Polygon& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& q : p) c += q;
  return c / static_cast<double>(p.size());
}

}  // namespace dqsd::world
