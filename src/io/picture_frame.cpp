#include "dqsd/io/picture_frame.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dqsd/world/map.hpp"

namespace dqsd::io {
namespace {

/// The own ship's positions at increasing times: the route's knots, or the straight line from
/// the start to the goal at the own ship's speed.
struct OwnTrack {
  std::vector<double> t_s;
  std::vector<Eigen::Vector2d> p_W;

  /// Linear between the knots; held before the first and after the last.
  Eigen::Vector2d at(double t) const {
    if (t <= t_s.front()) return p_W.front();
    if (t >= t_s.back()) return p_W.back();
    const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - t_s.begin());
    const double span = t_s[i] - t_s[i - 1];
    const double w = span > 0.0 ? (t - t_s[i - 1]) / span : 1.0;
    return p_W[i - 1] + w * (p_W[i] - p_W[i - 1]);
  }
};

OwnTrack own_track(const world::Scenario& sc, const plan::Trajectory& route) {
  OwnTrack o;
  if (route.empty()) {
    const double d = (sc.goal.p_W - sc.own.start_W).norm();
    o.t_s = {0.0, sc.own.speed_mps > 0.0 ? d / sc.own.speed_mps : 0.0};
    o.p_W = {sc.own.start_W, sc.goal.p_W};
    return o;
  }
  for (const auto& k : route) {
    if (!o.t_s.empty() && k.state.t_s < o.t_s.back()) continue;  // times must not go back
    o.t_s.push_back(k.state.t_s);
    o.p_W.emplace_back(k.state.x_W_m, k.state.y_W_m);
  }
  return o;
}

/// The chart's land areas with their bounding boxes, for point tests.
class Land {
 public:
  explicit Land(const world::Map& map) {
    for (const auto& a : map.polygons) {
      if (a.kind != world::AreaKind::land || a.outer.empty()) continue;
      Eigen::Vector2d lo = a.outer.front(), hi = lo;
      for (const auto& p : a.outer) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      areas_.push_back({&a, lo, hi});
    }
  }
  bool contains(const Eigen::Vector2d& p) const {
    return std::any_of(areas_.begin(), areas_.end(), [&](const Area& a) {
      return (p.array() >= a.lo.array()).all() && (p.array() <= a.hi.array()).all() &&
             world::contains(*a.polygon, p);
    });
  }

 private:
  struct Area {
    const world::MapPolygon* polygon;
    Eigen::Vector2d lo, hi;
  };
  std::vector<Area> areas_;
};

/// Widens [lo, hi] about its middle to `length`, if it is shorter.
void widen(double& lo, double& hi, double length) {
  if (hi - lo >= length) return;
  const double mid = 0.5 * (lo + hi), half = 0.5 * length * (1.0 + 1e-12);  // not short by rounding
  lo = mid - half;
  hi = mid + half;
}

}  // namespace

double PictureFrame::aspect() const {
  const double a = std::max(north_m(), east_m()), b = std::min(north_m(), east_m());
  return b > 0.0 ? a / b : HUGE_VAL;
}

bool PictureFrame::contains(const Eigen::Vector2d& p_W) const {
  return p_W.x() >= lo_W.x() && p_W.x() <= hi_W.x() && p_W.y() >= lo_W.y() && p_W.y() <= hi_W.y();
}

PictureFrame picture_frame(const world::Scenario& sc, const plan::Trajectory& route,
                           double observation_range_m, const plan::Trajectory& also) {
  if (!std::isfinite(observation_range_m) || observation_range_m < 0.0)
    throw std::invalid_argument(
        "picture_frame: observation_range_m = " + std::to_string(observation_range_m) +
        ": must be a finite distance >= 0 m");
  const Eigen::Vector2d goal_r = Eigen::Vector2d::Constant(sc.goal.radius_m);
  Eigen::Vector2d lo = sc.own.start_W.cwiseMin(sc.goal.p_W - goal_r),
                  hi = sc.own.start_W.cwiseMax(sc.goal.p_W + goal_r);
  const auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& k : route) grow({k.state.x_W_m, k.state.y_W_m});
  for (const auto& k : also) grow({k.state.x_W_m, k.state.y_W_m});

  // The targets while they are within the observation range of the own ship, up to where a
  // target's prediction (constant course and speed) first runs onto land.
  const OwnTrack own = own_track(sc, route);
  const Land land(sc.map);
  const double t0 = own.t_s.front(), t1 = own.t_s.back();
  const double dt = std::max(1e-3, std::min(10.0, (t1 - t0) / 400.0));
  const auto steps = static_cast<long>(std::ceil((t1 - t0) / dt));
  for (const world::TargetShip& target : sc.targets) {
    for (long i = 0; i <= steps; ++i) {
      const double t = std::min(t1, t0 + static_cast<double>(i) * dt);
      const Eigen::Vector2d p = target.at(t).p_W;
      if (land.contains(p)) break;  // a prediction that runs aground ends there
      if ((p - own.at(t)).norm() <= observation_range_m) grow(p);
    }
  }

  const Eigen::Vector2d pad = 0.05 * (hi - lo) + Eigen::Vector2d::Constant(2000.0);
  PictureFrame f;
  f.lo_W = lo - pad;
  f.hi_W = hi + pad;
  // The short side widened to at most kMaxPictureAspect (the chart fills what it adds).
  const double north = f.north_m(), east = f.east_m();
  widen(f.lo_W.x(), f.hi_W.x(), east / kMaxPictureAspect);
  widen(f.lo_W.y(), f.hi_W.y(), north / kMaxPictureAspect);
  return f;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> routeing_arrows(
    const world::RouteingIndex& index, double max_half_m) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  for (const world::IndexedRouteingArea& a : index.areas()) {
    if (!a.oriented) continue;
    const double extent = a.along_hi_m - a.along_lo_m;
    const double half = std::min(0.08 * extent, max_half_m);
    const double mid = 0.5 * (a.along_lo_m + a.along_hi_m) - a.centroid_W.dot(a.dir_W);
    for (double f : {-0.3, 0.0, 0.3}) {
      const Eigen::Vector2d c = a.centroid_W + (mid + f * extent) * a.dir_W;
      if (!world::contains(a.area, c)) continue;
      if (a.area.two_way) {
        out.emplace_back(c, c + half * a.dir_W);
        out.emplace_back(c, c - half * a.dir_W);
      } else {
        out.emplace_back(c - half * a.dir_W, c + half * a.dir_W);
      }
    }
  }
  return out;
}

}  // namespace dqsd::io
