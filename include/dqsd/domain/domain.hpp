#pragma once
// The questions every ship domain answers, so that a planner can swap one model for another.
#include <Eigen/Core>
#include <string>

#include "dqsd/domain/polygon.hpp"

namespace dqsd::domain {

/// A ship domain in the body frame B of its ship: x forward, y to starboard, origin at the ship's
/// reference point (midships on the centre line), metres.
class Domain {
 public:
  virtual ~Domain() = default;

  /// Short identifier, e.g. "qsd", "fujii-tanaka-1971".
  virtual std::string name() const = 0;

  /// True if p_B lies inside or on the boundary.
  virtual bool contains(const Eigen::Vector2d& p_B) const = 0;

  /// How deep p_B lies inside: 0 on or outside the boundary, 1 at the ship's reference point,
  /// non-increasing along every ray from the reference point outwards.
  virtual double intrusion_degree(const Eigen::Vector2d& p_B) const = 0;

  /// The boundary sampled at `vertex_count` points, counter-clockwise in (x, y). Every vertex lies
  /// on the boundary; for a convex domain the polygon is convex and inscribed (so inside the
  /// domain).
  virtual Polygon boundary_polygon(int vertex_count) const = 0;

  /// Exact area in m².
  virtual double area_m2() const = 0;

  /// True when the domain region is convex (then boundary_polygon is convex too).
  virtual bool is_convex() const = 0;
};

}  // namespace dqsd::domain
