#pragma once
// A QSD (eq. 1-2) against a convex polygon: the gauge's least value over the polygon and the
// intrusion degree it gives. Used by the world's exact clearance report and by the smoother's
// domain terms (the nearest point of an intruding polygon).
#include <Eigen/Core>

#include "dqsd/domain/polygon.hpp"
#include "dqsd/domain/qsd.hpp"

namespace dqsd::domain {

/// Smallest value of f_k (eq. 2) of the QSD over a convex polygon given in the domain's body frame;
/// 0 if the polygon contains the ship's reference point, and some value > 1 (or +inf) if the
/// polygon misses the domain's bounding box. f_k is convex along each edge, so each edge (clipped
/// to the bounding box) is minimised by root finding on its derivative. argmin_B, if given, gets
/// the minimising point (left unchanged when the polygon misses the bounding box).
double min_f_over_polygon(const Qsd& qsd, const Polygon& polygon_B,
                          Eigen::Vector2d* argmin_B = nullptr);

/// Intrusion degree of a convex polygon (W frame) into a domain at (p_W, psi): 1 - min gauge.
double intrusion_degree(const Qsd& qsd, const Eigen::Vector2d& p_W, double psi_rad,
                        const Polygon& polygon_W);

}  // namespace dqsd::domain
