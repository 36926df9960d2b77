#pragma once
// Quaternion Ship Domain (Wang 2010; the paper's eq. 1-3).
#include <Eigen/Core>
#include <string>

#include "dqsd/domain/domain.hpp"

namespace dqsd::domain {

/// The scale quaternion Q of eq. (1): radii of the domain fore, aft, to starboard and to port,
/// metres.
struct Radii {
  double fore_m = 0.0;
  double aft_m = 0.0;
  double starb_m = 0.0;
  double port_m = 0.0;

  Radii scaled(double c) const { return {c * fore_m, c * aft_m, c * starb_m, c * port_m}; }
};

/// QSD_k = {(x, y) | f_k(x, y; Q) <= 1}, k >= 1, eq. (1). Body frame: x forward, y to starboard.
/// Invariants (checked in the constructor): every radius finite and > 0, k finite and >= 1.
class Qsd final : public Domain {
 public:
  Qsd(const Radii& radii, double k);

  const Radii& radii() const { return radii_; }
  double k() const { return k_; }

  /// f_k(x, y; Q), eq. (2) with sgn of eq. (3): (|x|/R_x)^k + (|y|/R_y)^k, where R_x is R_fore for
  /// x >= 0 and R_aft otherwise, and R_y is R_starb for y >= 0 and R_port otherwise.
  double f(const Eigen::Vector2d& p_B) const;

  /// The gauge f_k^(1/k): 1 on the boundary, and f_k is homogeneous of degree k, so the gauge of
  /// s*p is s times the gauge of p.
  double gauge(const Eigen::Vector2d& p_B) const;

  std::string name() const override { return "qsd"; }
  bool contains(const Eigen::Vector2d& p_B) const override;
  /// 1 - gauge, clamped at 0: the fraction of the ray from the ship to the boundary still ahead.
  double intrusion_degree(const Eigen::Vector2d& p_B) const override;
  Polygon boundary_polygon(int vertex_count) const override;
  /// Each quadrant is a superellipse sector of area R_x R_y Γ(1+1/k)² / Γ(1+2/k), so the whole
  /// domain has (R_fore + R_aft)(R_starb + R_port) Γ(1+1/k)² / Γ(1+2/k).
  double area_m2() const override;
  bool is_convex() const override { return true; }  // k >= 1: each quadrant convex, C1 at the axes

 private:
  Radii radii_;
  double k_;
  // Reciprocal radii: the containment test is on the hot path of planning.
  double inv_fore_, inv_aft_, inv_starb_, inv_port_;
};

}  // namespace dqsd::domain
