#include "dqsd/domain/qsd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dqsd/units.hpp"

namespace dqsd::domain {
namespace {

void require_radius(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("QSD radius ") + field +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace

Qsd::Qsd(const Radii& radii, double k) : radii_(radii), k_(k) {
  require_radius(radii.fore_m, "fore_m");
  require_radius(radii.aft_m, "aft_m");
  require_radius(radii.starb_m, "starb_m");
  require_radius(radii.port_m, "port_m");
  if (!std::isfinite(k) || k < 1.0) {
    throw std::invalid_argument("QSD shape index k must be finite and >= 1 (eq. 1), got " +
                                std::to_string(k));
  }
  inv_fore_ = 1.0 / radii.fore_m;
  inv_aft_ = 1.0 / radii.aft_m;
  inv_starb_ = 1.0 / radii.starb_m;
  inv_port_ = 1.0 / radii.port_m;
}

double Qsd::f(const Eigen::Vector2d& p_B) const {
  // eq. (2)-(3): for x >= 0 the denominator is 2 R_fore, for x < 0 it is -2 R_aft; both give |x|/R.
  const double a = p_B.x() >= 0.0 ? p_B.x() * inv_fore_ : -p_B.x() * inv_aft_;
  const double b = p_B.y() >= 0.0 ? p_B.y() * inv_starb_ : -p_B.y() * inv_port_;
  return std::pow(a, k_) + std::pow(b, k_);
}

double Qsd::gauge(const Eigen::Vector2d& p_B) const {
  return std::pow(f(p_B), 1.0 / k_);
}

bool Qsd::contains(const Eigen::Vector2d& p_B) const {
  const double a = p_B.x() >= 0.0 ? p_B.x() * inv_fore_ : -p_B.x() * inv_aft_;
  const double b = p_B.y() >= 0.0 ? p_B.y() * inv_starb_ : -p_B.y() * inv_port_;
  // Cheap exits before any pow: outside the bounding box (a or b > 1), or inside the k = 1 diamond
  // a + b <= 1, which lies inside every QSD_k with k >= 1 because a^k + b^k <= (a + b)^k there.
  if (a > 1.0 || b > 1.0) return false;
  if (a + b <= 1.0) return true;
  return std::pow(a, k_) + std::pow(b, k_) <= 1.0;
}

double Qsd::intrusion_degree(const Eigen::Vector2d& p_B) const {
  return std::max(0.0, 1.0 - gauge(p_B));
}

Polygon Qsd::boundary_polygon(int vertex_count) const {
  if (vertex_count < 4) {
    throw std::invalid_argument("QSD boundary polygon needs at least 4 vertices, got " +
                                std::to_string(vertex_count));
  }
  // Superellipse parametrisation per quadrant: x = R_x c^(2/k), y = R_y s^(2/k) with
  // (c, s) = (|cos θ|, |sin θ|) satisfies f_k = c² + s² = 1, so every vertex is on the boundary.
  // θ is sampled uniformly; the four axis points θ = 0, π/2, π, 3π/2 are vertices when the count
  // is a multiple of 4.
  Polygon polygon;
  polygon.reserve(static_cast<std::size_t>(vertex_count));
  const double e = 2.0 / k_;
  for (int i = 0; i < vertex_count; ++i) {
    const double theta = 2.0 * units::kPi * i / vertex_count;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const double x = c >= 0.0 ? radii_.fore_m * std::pow(c, e) : -radii_.aft_m * std::pow(-c, e);
    const double y = s >= 0.0 ? radii_.starb_m * std::pow(s, e) : -radii_.port_m * std::pow(-s, e);
    polygon.emplace_back(x, y);
  }
  return polygon;
}

double Qsd::area_m2() const {
  const double g = std::tgamma(1.0 + 1.0 / k_);
  return (radii_.fore_m + radii_.aft_m) * (radii_.starb_m + radii_.port_m) * g * g /
         std::tgamma(1.0 + 2.0 / k_);
}

}  // namespace dqsd::domain
