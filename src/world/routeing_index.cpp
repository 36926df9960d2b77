#include "dqsd/world/routeing_index.hpp"

#include <cmath>

namespace dqsd::world {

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
    areas_.push_back(std::move(a));
  }
}

}  // namespace dqsd::world
