#include "dqsd/plan/route_quality.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/units.hpp"

namespace dqsd::plan {
namespace {

using Vec = Eigen::Vector2d;

double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Proper crossing of segments ab and cd (touching ends do not count).
bool cross_properly(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

int count_self_intersections(const std::vector<Vec>& p) {
  // Segments sorted by their lowest x; a sweep over x keeps the pairs to those that overlap in x.
  const std::size_t n = p.size() < 2 ? 0 : p.size() - 1;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto lo = [&](std::size_t i) { return std::min(p[i].x(), p[i + 1].x()); };
  const auto hi = [&](std::size_t i) { return std::max(p[i].x(), p[i + 1].x()); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo(a) < lo(b); });
  int count = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < n && lo(order[b]) <= hi(i); ++b) {
      const std::size_t j = order[b];
      if (std::max(i, j) - std::min(i, j) < 2) continue;  // neighbours share an end
      if (cross_properly(p[i], p[i + 1], p[j], p[j + 1])) ++count;
    }
  }
  return count;
}

}  // namespace

RouteQuality route_quality(const std::vector<Vec>& path_W, double L, std::optional<double> shortest_m) {
  RouteQuality q;
  // Segments shorter than a metre carry no course (a ship standing still, repeated knots).
  std::vector<Vec> p;
  for (const Vec& v : path_W) {
    if (p.empty() || (v - p.back()).norm() >= 1.0) p.push_back(v);
  }
  if (p.size() >= 2 && (path_W.back() - p.back()).norm() > 0.0) p.back() = path_W.back();
  std::vector<double> course, length;  // per segment; course unwrapped
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec d = p[i] - p[i - 1];
    double c = std::atan2(d.y(), d.x());
    if (!course.empty()) c = course.back() + std::remainder(c - course.back(), 2.0 * units::kPi);
    course.push_back(c);
    length.push_back(d.norm());
    q.length_m += d.norm();
  }
  if (shortest_m && *shortest_m > 0.0) q.length_ratio = q.length_m / *shortest_m;
  const double swing = units::deg(kReversalSwingDeg);
  // Turn direction with a dead band: the course must swing back by `swing` from its last extreme.
  int dir = 0;
  double anchor = course.empty() ? 0.0 : course.front(), extreme = anchor;
  for (std::size_t i = 0; i < course.size(); ++i) {
    const double c = course[i];
    if (i > 0) q.total_turn_deg += units::to_deg(std::abs(c - course[i - 1]));
    if (dir == 0) {
      if (std::abs(c - anchor) >= swing) {
        dir = c > anchor ? 1 : -1;
        extreme = c;
      }
    } else if ((c - extreme) * dir > 0.0) {
      extreme = c;
    } else if ((extreme - c) * dir >= swing) {
      ++q.course_reversals;
      dir = -dir;
      extreme = c;
    }
  }
  // Legs: maximal runs, left to right, whose courses span at most twice the band.
  const double band = 2.0 * units::deg(kLegCourseBandDeg);
  double straight = 0.0;
  for (std::size_t i = 0; i < course.size();) {
    double lo = course[i], hi = course[i], run = 0.0;
    std::size_t j = i;
    while (j < course.size() && std::max(hi, course[j]) - std::min(lo, course[j]) <= band) {
      lo = std::min(lo, course[j]);
      hi = std::max(hi, course[j]);
      run += length[j];
      ++j;
    }
    if (run >= kLegMinLengthOverL * L) {
      ++q.legs;
      straight += run;
    }
    i = j;
  }
  q.straight_fraction = q.length_m > 0.0 ? straight / q.length_m : 0.0;
  q.self_intersections = count_self_intersections(p);
  return q;
}

RouteQuality route_quality(const Trajectory& route, double L, std::optional<double> shortest_m) {
  std::vector<Vec> p;
  p.reserve(route.size());
  for (const auto& k : route) p.emplace_back(k.state.x_W_m, k.state.y_W_m);
  return route_quality(p, L, shortest_m);
}

}  // namespace dqsd::plan
