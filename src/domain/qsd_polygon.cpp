#include "dqsd/domain/qsd_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dqsd::domain {

double min_f_over_polygon(const Qsd& qsd, const Polygon& poly_B, Eigen::Vector2d* argmin_B) {
  if (contains(poly_B, Eigen::Vector2d::Zero())) {
    if (argmin_B) *argmin_B = Eigen::Vector2d::Zero();
    return 0.0;
  }
  // The root of the derivative is bracketed to 1e-9 of the clipped edge (a micrometre on a
  // kilometre edge); Illinois converges superlinearly, so the cap is rarely reached.
  constexpr double kRootTolerance = 1e-9;
  constexpr int kMaxRootIterations = 60;
  const Radii& R = qsd.radii();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = poly_B.size(); i < n; ++i) {
    const Eigen::Vector2d& a = poly_B[i];
    const Eigen::Vector2d d = poly_B[(i + 1) % n] - a;
    // Clip the edge to the domain's bounding box [-R_aft, R_fore] x [-R_port, R_starb]
    // (Liang-Barsky): outside it f > 1, so only the clipped part can intrude.
    double t0 = 0.0, t1 = 1.0;
    const auto clip = [&](double p, double q) {  // p t <= q
      if (p == 0.0) return q >= 0.0;
      const double r = q / p;
      if (p < 0.0) {
        if (r > t1) return false;
        t0 = std::max(t0, r);
      } else {
        if (r < t0) return false;
        t1 = std::min(t1, r);
      }
      return true;
    };
    if (!clip(-d.x(), a.x() + R.aft_m) || !clip(d.x(), R.fore_m - a.x()) ||
        !clip(-d.y(), a.y() + R.port_m) || !clip(d.y(), R.starb_m - a.y())) {
      continue;
    }
    // f_k is convex and C¹ along the edge (a convex gauge raised to k >= 1), so its minimum is
    // at an end or where its derivative changes sign: regula falsi (Illinois) on the derivative.
    const double k = qsd.k();
    const auto slope = [&](double t) {
      const Eigen::Vector2d p = a + t * d;
      const double rx = p.x() >= 0.0 ? R.fore_m : -R.aft_m;  // signed radius: |x|/R = x/rx
      const double ry = p.y() >= 0.0 ? R.starb_m : -R.port_m;
      const double u = p.x() / rx, v = p.y() / ry;
      return k * (std::pow(u, k - 1.0) * d.x() / rx + std::pow(v, k - 1.0) * d.y() / ry);
    };
    double lo = t0, hi = t1, s_lo = slope(t0), s_hi = slope(t1);
    double t_min = s_lo >= 0.0 ? t0 : s_hi <= 0.0 ? t1 : 0.5 * (t0 + t1);
    if (s_lo < 0.0 && s_hi > 0.0) {
      int side = 0;
      for (int it = 0; it < kMaxRootIterations && hi - lo > kRootTolerance * (t1 - t0); ++it) {
        const double t = (lo * s_hi - hi * s_lo) / (s_hi - s_lo);
        const double st = slope(t);
        t_min = t;
        if (st > 0.0) {
          hi = t;
          s_hi = st;
          if (side == -1) s_lo *= 0.5;
          side = -1;
        } else if (st < 0.0) {
          lo = t;
          s_lo = st;
          if (side == 1) s_hi *= 0.5;
          side = 1;
        } else {
          break;
        }
      }
    }
    const double f = qsd.f(a + t_min * d);
    if (f < best) {
      best = f;
      if (argmin_B) *argmin_B = a + t_min * d;
    }
  }
  return best;
}

double intrusion_degree(const Qsd& qsd, const Eigen::Vector2d& p_W, double psi_rad,
                        const Polygon& polygon_W) {
  Polygon poly_B;
  poly_B.reserve(polygon_W.size());
  for (const auto& q : polygon_W) poly_B.push_back(point_to_body(q, p_W, psi_rad));
  const double f = min_f_over_polygon(qsd, poly_B);
  return std::max(0.0, 1.0 - std::pow(f, 1.0 / qsd.k()));
}

}  // namespace dqsd::domain
