#include "dqsd/world/routeing.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <utility>

namespace dqsd::world {
namespace {

constexpr std::array<std::pair<RouteingKind, const char*>, 11> kNames{{
    {RouteingKind::tss_lane, "tss_lane"},
    {RouteingKind::tss_boundary, "tss_boundary"},
    {RouteingKind::separation_zone, "separation_zone"},
    {RouteingKind::tss_crossing, "tss_crossing"},
    {RouteingKind::tss_roundabout, "tss_roundabout"},
    {RouteingKind::precautionary_area, "precautionary_area"},
    {RouteingKind::inshore_zone, "inshore_zone"},
    {RouteingKind::fairway, "fairway"},
    {RouteingKind::deep_water_route, "deep_water_route"},
    {RouteingKind::recommended_track, "recommended_track"},
    {RouteingKind::two_way_route, "two_way_route"},
}};

}  // namespace

const char* to_string(RouteingKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<RouteingKind> routeing_kind_from(const std::string& name) {
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
  }
  return std::nullopt;
}

bool contains(const RouteingArea& area, const Eigen::Vector2d& p_W) {
  if (!area.is_area() || !domain::contains(area.outer, p_W)) return false;
  for (const auto& hole : area.holes) {
    if (domain::contains(hole, p_W)) return false;
  }
  return true;
}

AreaAxis area_axis(const RouteingArea& area) {
  AreaAxis a;
  const std::vector<Eigen::Vector2d>& pts = area.is_area() ? area.outer : area.line;
  if (pts.empty()) return a;
  if (!area.is_area()) {
    // A line: its chord.
    a.centroid_W = 0.5 * (pts.front() + pts.back());
    const Eigen::Vector2d d = pts.back() - pts.front();
    if (d.norm() > 0.0) a.axis_W = d.normalized();
    return a;
  }
  // Area centroid and second moments of the polygon (shoelace decomposition into triangles with
  // the first vertex; Bourke 1988, "Calculating the area and centroid of a polygon").
  const Eigen::Vector2d o = pts.front();
  double area2 = 0.0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();  // ∫ p pᵀ dA relative to o, times 2
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d p = pts[i] - o, q = pts[(i + 1) % pts.size()] - o;
    const double cr = p.x() * q.y() - p.y() * q.x();
    area2 += cr;
    c += cr * (p + q);
    // ∫ p pᵀ dA over the triangle (0, p, q), whose signed area is cr/2
    m += cr / 12.0 *
         (p * p.transpose() + q * q.transpose() + 0.5 * (p * q.transpose() + q * p.transpose()));
  }
  if (std::abs(area2) <= 0.0) return a;
  c /= 3.0 * area2;
  a.centroid_W = o + c;
  // Central second moments: M/A − c cᵀ (A = area2/2, M as summed above is ∫ p pᵀ dA).
  const Eigen::Matrix2d cov = m / (0.5 * area2) - c * c.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  a.axis_W = eig.eigenvectors().col(1).normalized();  // the larger eigenvalue: the long axis
  return a;
}

}  // namespace dqsd::world
