#include "dqsd/domain/polygon.hpp"

#include <cmath>

#include "dqsd/units.hpp"

namespace dqsd::domain {

double signed_area(const Polygon& polygon) {
  double twice_area = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice_area;
}

bool is_convex(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  int sign = 0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e0 = polygon[(i + 1) % n] - polygon[i];
    const Eigen::Vector2d e1 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    const double cross = e0.x() * e1.y() - e0.y() * e1.x();
    const double scale = e0.norm() * e1.norm();
    if (scale == 0.0) return false;  // repeated vertex
    if (std::abs(cross) > 1e-12 * scale) {
      const int s = cross > 0.0 ? 1 : -1;
      if (sign != 0 && s != sign) return false;
      sign = s;
    }
    turning += std::atan2(cross, e0.dot(e1));
  }
  return sign != 0 && std::abs(std::abs(turning) - 2.0 * units::kPi) < 1e-6;
}

bool contains(const Polygon& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

Eigen::Vector2d point_to_body(const Eigen::Vector2d& q_W, const Eigen::Vector2d& p_W,
                              double psi_rad) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  const Eigen::Vector2d d = q_W - p_W;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d point_to_world(const Eigen::Vector2d& q_B, const Eigen::Vector2d& p_W,
                               double psi_rad) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  return p_W + Eigen::Vector2d(c * q_B.x() - s * q_B.y(), s * q_B.x() + c * q_B.y());
}

Polygon to_world(const Polygon& polygon_B, const Eigen::Vector2d& p_W, double psi_rad) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  Polygon out;
  out.reserve(polygon_B.size());
  for (const auto& q : polygon_B)
    out.emplace_back(p_W.x() + c * q.x() - s * q.y(), p_W.y() + s * q.x() + c * q.y());
  return out;
}

Polygon hull_rectangle(double length_m, double beam_m) {
  const double a = 0.5 * length_m;
  const double b = 0.5 * beam_m;
  return {{a, b}, {-a, b}, {-a, -b}, {a, -b}};
}

}  // namespace dqsd::domain
