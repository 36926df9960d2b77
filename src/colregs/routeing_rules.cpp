// Rules 9 and 10 as rates of the objective (colregs/routeing_rules.hpp).
#include "dqsd/colregs/routeing_rules.hpp"

#include <algorithm>
#include <cmath>

namespace dqsd::colregs {
namespace {

using world::RouteingKind;

/// Kinds whose traffic flows along an orientation (the route check's directed kinds).
bool directed_kind(RouteingKind k) {
  return k == RouteingKind::tss_lane || k == RouteingKind::deep_water_route ||
         k == RouteingKind::fairway || k == RouteingKind::recommended_track ||
         k == RouteingKind::two_way_route;
}

/// The parts of a traffic separation scheme (rule 10(h)): its lanes and separation zones.
bool is_scheme(RouteingKind k) {
  return k == RouteingKind::tss_lane || k == RouteingKind::separation_zone;
}

}  // namespace

RouteingRate routeing_rate(const world::RouteingIndex& index, const Eigen::Vector2d& p_W,
                           double psi_rad, const Eigen::Vector2d& goal_W,
                           const RouteingWeights& w) {
  RouteingRate out;
  if (index.empty()) return out;
  const Eigen::Vector2d h(std::cos(psi_rad), std::sin(psi_rad));
  bool in_scheme = false;  // rule 10(h) below
  index.containing(p_W, [&](const world::IndexedRouteingArea& a) {
    const world::RouteingArea& r = a.area;
    in_scheme = in_scheme || is_scheme(r.kind);
    const double to_dir = std::acos(std::clamp(h.dot(a.dir_W), -1.0, 1.0));  // [0, π]
    const double to_axis = std::min(to_dir, units::kPi - to_dir);            // [0, π/2]
    const double off_right = std::abs(to_axis - 0.5 * units::kPi);
    const bool crossing = off_right <= w.crossing_tolerance_rad;
    const double crossing_cost = [&] {
      const double x = off_right / w.crossing_tolerance_rad;
      return w.crossing_angle * x * x;
    }();
    switch (r.kind) {
      case RouteingKind::separation_zone:  // rule 10(b)(ii), 10(e)
        if (crossing) {
          out.crossing_angle += crossing_cost;
        } else {
          out.separation_zone += w.separation_zone;
        }
        return;
      case RouteingKind::inshore_zone:  // rule 10(d)
        if (!world::contains(r, goal_W)) out.inshore_zone += w.inshore_zone;
        return;
      case RouteingKind::precautionary_area:  // A.572(14) 2.1.12
        out.precautionary += w.precautionary;
        return;
      default:
        break;
    }
    if (!directed_kind(r.kind)) return;  // crossings, roundabouts: no single direction here
    if (r.kind == RouteingKind::tss_lane && !a.oriented) {  // a lane without ORIENT: cross only
      if (crossing) {
        out.crossing_angle += crossing_cost;
      } else {
        out.wrong_way += w.wrong_way;
      }
      return;
    }
    if (a.oriented && !r.two_way) {  // rule 10(b)(i), 10(c)
      if (to_dir <= w.along_tolerance_rad) return;
      if (crossing) {
        out.crossing_angle += crossing_cost;
      } else {
        out.wrong_way += w.wrong_way;
      }
      return;
    }
    // Two-way: along the axis either way, or across it.
    if (crossing) {
      out.crossing_angle += crossing_cost;
      return;
    }
    if (to_axis > w.along_tolerance_rad) {
      out.oblique += w.oblique;
      return;
    }
    if (r.kind != RouteingKind::fairway) return;
    // Rule 9(a): the port half of the fairway for the direction sailed, the side of the
    // centreline (through the centroid along the axis) to port; starboard of u is (−u_y, u_x).
    const Eigen::Vector2d u = to_dir <= 0.5 * units::kPi ? a.dir_W : Eigen::Vector2d(-a.dir_W);
    const Eigen::Vector2d starboard(-u.y(), u.x());
    if (starboard.dot(p_W - a.centroid_W) < 0.0) out.port_half += w.port_half;
  });
  // Rule 10(h): beside a scheme, not in it, sailing along it.
  if (!in_scheme && w.near_scheme > 0.0) {
    index.near(p_W, w.scheme_margin_m, [&](const world::IndexedRouteingArea& a) {
      if (!is_scheme(a.area.kind) || out.near_scheme > 0.0) return;
      const double along = p_W.dot(a.dir_W);
      if (along < a.along_lo_m || along > a.along_hi_m) return;  // beyond its ends
      const double to_dir = std::acos(std::clamp(h.dot(a.dir_W), -1.0, 1.0));
      if (std::min(to_dir, units::kPi - to_dir) <= w.along_tolerance_rad)
        out.near_scheme = w.near_scheme;
    });
  }
  out.rate = out.wrong_way + out.separation_zone + out.crossing_angle + out.inshore_zone +
             out.precautionary + out.port_half + out.oblique + out.near_scheme;
  return out;
}

bool against_traffic(const world::RouteingIndex& index, const Eigen::Vector2d& p_W, double psi_rad,
                     const RouteingWeights& w) {
  if (index.empty()) return false;
  const Eigen::Vector2d h(std::cos(psi_rad), std::sin(psi_rad));
  const double limit = std::cos(0.5 * units::kPi + w.along_tolerance_rad);  // cos 115° < 0
  bool against = false;
  index.containing(p_W, [&](const world::IndexedRouteingArea& a) {
    if (directed_kind(a.area.kind) && a.oriented && !a.area.two_way && h.dot(a.dir_W) < limit)
      against = true;
  });
  return against;
}

}  // namespace dqsd::colregs
