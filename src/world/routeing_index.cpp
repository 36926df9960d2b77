#include "dqsd/world/routeing_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dqsd::world {

double distance_to_ring(const RouteingArea& area, const Eigen::Vector2d& p_W) {
  double best = std::numeric_limits<double>::infinity();
  const auto& ring = area.outer;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p_W - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p_W).norm());
  }
  return best;
}

RouteingIndex::RouteingIndex(const std::vector<RouteingArea>& areas) {
  for (const RouteingArea& r : areas) {
    if (!r.is_area()) continue;
    IndexedRouteingArea a;
    a.area = r;
    a.lo_W = a.hi_W = r.outer.front();
    for (const Eigen::Vector2d& p : r.outer) {
      a.lo_W = a.lo_W.cwiseMin(p);
      a.hi_W = a.hi_W.cwiseMax(p);
    }
    const AreaAxis ax = area_axis(r);
    a.centroid_W = ax.centroid_W;
    if (r.orientation_rad) {
      a.dir_W = {std::cos(*r.orientation_rad), std::sin(*r.orientation_rad)};
      a.oriented = true;
    } else {
      a.dir_W = ax.axis_W;
    }
    a.along_lo_m = a.along_hi_m = r.outer.front().dot(a.dir_W);
    for (const Eigen::Vector2d& p : r.outer) {
      a.along_lo_m = std::min(a.along_lo_m, p.dot(a.dir_W));
      a.along_hi_m = std::max(a.along_hi_m, p.dot(a.dir_W));
    }
    areas_.push_back(std::move(a));
  }
}

}  // namespace dqsd::world
