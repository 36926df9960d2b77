#pragma once
// The chart's routeing areas (world/routeing.hpp) prepared once per world for queries at a point:
// a bounding box, the direction of traffic or the long axis, and the centreline of each area, so
// that the objective's per-state rule terms (colregs/routeing_rules.hpp; issue #29, rules 9 and 10)
// cost a box test per area away from the areas. Lines (boundaries, tracks) hold no water and are
// left out.
#include <Eigen/Core>
#include <vector>

#include "dqsd/world/routeing.hpp"

namespace dqsd::world {

struct IndexedRouteingArea {
  RouteingArea area;
  Eigen::Vector2d lo_W = Eigen::Vector2d::Zero(), hi_W = Eigen::Vector2d::Zero();  ///< bounding box
  /// A unit vector (x north, y east): the direction of traffic when the chart gives an orientation,
  /// else the long axis (area_axis; its sign arbitrary).
  Eigen::Vector2d dir_W = Eigen::Vector2d::UnitX();
  bool oriented = false;  ///< dir_W is an orientation from the chart
  Eigen::Vector2d centroid_W = Eigen::Vector2d::Zero();
  /// The extent of the outer ring along dir_W (min and max of vertex · dir_W): a point whose own
  /// projection falls between lies beside the area, not beyond its ends.
  double along_lo_m = 0.0, along_hi_m = 0.0;
};

/// The distance from p_W to the area's outer ring (0 on it; the same inside and outside).
double distance_to_ring(const RouteingArea& area, const Eigen::Vector2d& p_W);

class RouteingIndex {
 public:
  RouteingIndex() = default;
  explicit RouteingIndex(const std::vector<RouteingArea>& areas);

  bool empty() const { return areas_.empty(); }
  const std::vector<IndexedRouteingArea>& areas() const { return areas_; }

  /// Calls fn(area) for every area that contains p_W.
  template <class F>
  void containing(const Eigen::Vector2d& p_W, F&& fn) const {
    for (const IndexedRouteingArea& a : areas_) {
      if (p_W.x() < a.lo_W.x() || p_W.y() < a.lo_W.y() || p_W.x() > a.hi_W.x() ||
          p_W.y() > a.hi_W.y())
        continue;
      if (contains(a.area, p_W)) fn(a);
    }
  }

  /// Calls fn(area) for every area that does not contain p_W but lies within margin_m of it.
  template <class F>
  void near(const Eigen::Vector2d& p_W, double margin_m, F&& fn) const {
    for (const IndexedRouteingArea& a : areas_) {
      if (p_W.x() < a.lo_W.x() - margin_m || p_W.y() < a.lo_W.y() - margin_m ||
          p_W.x() > a.hi_W.x() + margin_m || p_W.y() > a.hi_W.y() + margin_m)
        continue;
      if (!contains(a.area, p_W) && distance_to_ring(a.area, p_W) <= margin_m) fn(a);
    }
  }

 private:
  std::vector<IndexedRouteingArea> areas_;
};

}  // namespace dqsd::world
