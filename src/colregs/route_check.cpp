// The ECDIS route check (colregs/route_check.hpp). Every check takes the part of a leg inside an
// area exactly (the segment clipped by the area's rings) and the leg's angle to the area's
// direction of traffic.
#include "dqsd/colregs/route_check.hpp"

#include <algorithm>
#include <cmath>

namespace dqsd::colregs {
namespace {

using Vec = Eigen::Vector2d;
using world::RouteingKind;

double cross(const Vec& a, const Vec& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// |a − b| as an angle in [0, π].
double angle_between(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 2.0 * units::kPi);
  return d > units::kPi ? 2.0 * units::kPi - d : d;
}

double bearing(const Vec& d) {  // x north, y east: a true bearing in [0, 2π)
  const double b = std::atan2(d.y(), d.x());
  return b < 0.0 ? b + 2.0 * units::kPi : b;
}

double total(const std::vector<std::pair<double, double>>& intervals) {
  double s = 0.0;
  for (const auto& [t0, t1] : intervals) s += t1 - t0;
  return s;
}

/// Kinds whose traffic flows one way along `orientation_rad` when it is given and the object is
/// not two-way (rule 10(b)(i) for lanes; the same reading for one-way routes and fairways).
bool directed_kind(RouteingKind k) {
  return k == RouteingKind::tss_lane || k == RouteingKind::deep_water_route ||
         k == RouteingKind::fairway || k == RouteingKind::recommended_track ||
         k == RouteingKind::two_way_route;
}

struct Leg {
  Vec a, b;
  double course_rad, length_m;
};

class Checker {
 public:
  Checker(const RouteCheckLimits& limits, RouteCheck& out) : lim_(limits), out_(out) {}

  void obstacles(const world::Map& map, const Leg& leg, LegCheck& lc) const {
    for (const world::MapPolygon& p : map.polygons) {
      const double len = total(inside_intervals(p.outer, p.holes, leg.a, leg.b)) * leg.length_m;
      if (len <= 0.0) continue;
      // MSC.232(82) 11.3.4 ("crossing the safety contour") for land and shoals (areas shallower
      // than the safety depth), 11.3.5 for a specified (restricted) area.
      const bool hazard = p.kind != world::AreaKind::restricted;
      if (!hazard && len < lim_.min_length_m) continue;
      lc.findings.push_back({hazard ? "safety_contour_crossed" : "specified_area_entered", p.id,
                             world::to_string(p.kind), len, std::nullopt});
    }
  }

  void routeing(const world::RouteingArea& r, const Leg& leg, LegCheck& lc) {
    if (!r.is_area()) return;  // lines (boundaries, tracks) hold no water to be in
    const auto in = inside_intervals(r.outer, r.holes, leg.a, leg.b);
    const double len = total(in) * leg.length_m;
    if (len < lim_.min_length_m) return;
    const char* kind = world::to_string(r.kind);
    const double along = lim_.along_tolerance_rad, across = lim_.crossing_tolerance_rad;
    // The leg's angle to the area's axis, folded to [0, 90°] (direction ignored).
    const world::AreaAxis ax = world::area_axis(r);
    const double axis_rad = r.orientation_rad.value_or(bearing(ax.axis_W));
    const double to_dir = angle_between(leg.course_rad, axis_rad);  // [0, π]
    const double to_axis = std::min(to_dir, units::kPi - to_dir);   // [0, π/2]
    const bool crossing = std::abs(to_axis - 0.5 * units::kPi) <= across;
    const auto add = [&](const char* check, double length_m, std::optional<double> angle_rad) {
      lc.findings.push_back({check, r.id, kind, length_m,
                             angle_rad ? std::optional(units::to_deg(*angle_rad)) : std::nullopt});
    };
    switch (r.kind) {
      case RouteingKind::separation_zone:
        // Rule 10(b)(ii) and 10(e): keep clear of a separation zone except when crossing
        // (crossing: 90° ± the tolerance to the zone's long axis, the direction of its lanes).
        if (!crossing) {
          add("in_separation_zone", len, to_axis);
          out_.separation_zone_length_m += len;
        }
        return;
      case RouteingKind::precautionary_area:
      case RouteingKind::inshore_zone:
        // MSC.232(82) 11.3.5 and its Appendix 4 list inshore traffic zones among the areas for
        // which special conditions exist (rule 10(d): not normally used by through traffic).
        // Precautionary areas are reported the same way, a project choice: IMO's General
        // Provisions on Ships' Routeing ask ships to navigate in them with particular caution.
        add("specified_area_entered", len, std::nullopt);
        return;
      default:
        break;
    }
    if (!directed_kind(r.kind)) return;  // crossings and roundabouts: no single direction
    if (r.kind == RouteingKind::tss_lane && !r.orientation_rad) {
      // A lane without ORIENT (a warning when read) may only be crossed: rule 10(c).
      if (!crossing) add("crossing_angle", len, to_axis);
      return;
    }
    if (r.orientation_rad && !r.two_way) {
      // Rule 10(b)(i): in a lane, proceed in the general direction of its traffic flow; a leg
      // that crosses it does so at 90° ± the tolerance (rule 10(c)).
      out_.lane_length_m += len;
      if (to_dir <= along || crossing) {
        out_.lane_lawful_length_m += len;
      } else {
        add("wrong_way_in_lane", len, to_dir);
      }
      return;
    }
    // Two-way: along the axis either way, or across it.
    if (to_axis > along && !crossing) {
      add("crossing_angle", len, to_axis);
      return;
    }
    if (r.kind != RouteingKind::fairway || crossing) return;
    // Rule 9(a): keep as near to the outer limit of the fairway on the starboard side as is safe.
    // The port half: the side of the centreline (through the centroid along the axis) to port of
    // the direction sailed; starboard of a direction u (x north, y east) is (−u_y, u_x).
    Vec u(std::cos(axis_rad), std::sin(axis_rad));
    if (to_dir > 0.5 * units::kPi) u = -u;
    const Vec starboard(-u.y(), u.x());
    const Vec d = leg.b - leg.a;
    double port = 0.0;
    for (const auto& [t0, t1] : in) {
      // s(t) = starboard · (a + t d − c), linear in t: the part where s < 0 is on the port half.
      const double s0 = starboard.dot(leg.a + t0 * d - ax.centroid_W);
      const double s1 = starboard.dot(leg.a + t1 * d - ax.centroid_W);
      if (s0 < 0.0 && s1 < 0.0) {
        port += t1 - t0;
      } else if (s0 < 0.0 || s1 < 0.0) {
        const double tz = t0 + (t1 - t0) * s0 / (s0 - s1);
        port += s0 < 0.0 ? tz - t0 : t1 - tz;
      }
    }
    port *= leg.length_m;
    out_.fairway_length_m += len;
    out_.fairway_starboard_length_m += len - port;
    if (port >= lim_.min_length_m) add("port_side_of_fairway", port, to_axis);
  }

 private:
  const RouteCheckLimits& lim_;
  RouteCheck& out_;
};

}  // namespace

const std::vector<std::string>& check_names() {
  static const std::vector<std::string> names{"wrong_way_in_lane",      "in_separation_zone",
                                              "crossing_angle",         "port_side_of_fairway",
                                              "safety_contour_crossed", "specified_area_entered"};
  return names;
}

std::vector<std::pair<double, double>> inside_intervals(const domain::Polygon& outer,
                                                        const std::vector<domain::Polygon>& holes,
                                                        const Vec& a, const Vec& b) {
  const Vec d = b - a;
  std::vector<double> ts{0.0, 1.0};
  const auto cut = [&](const domain::Polygon& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec& p = ring[i];
      const Vec e = ring[(i + 1) % ring.size()] - p;
      const double den = cross(d, e);
      if (std::abs(den) <= 1e-12 * d.norm() * e.norm()) continue;  // parallel: no single point
      const double t = cross(p - a, e) / den, s = cross(p - a, d) / den;
      if (t > 0.0 && t < 1.0 && s >= 0.0 && s <= 1.0) ts.push_back(t);
    }
  };
  cut(outer);
  for (const auto& h : holes) cut(h);
  std::sort(ts.begin(), ts.end());
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double t0 = ts[i], t1 = ts[i + 1];
    if (t1 <= t0) continue;
    const Vec mid = a + 0.5 * (t0 + t1) * d;
    bool inside = domain::contains(outer, mid);
    for (const auto& h : holes) inside = inside && !domain::contains(h, mid);
    if (!inside) continue;
    if (!out.empty() && out.back().second == t0) {
      out.back().second = t1;
    } else {
      out.emplace_back(t0, t1);
    }
  }
  return out;
}

RouteCheck check_route(const world::Map& map, const std::vector<Vec>& waypoints_W,
                       const RouteCheckLimits& limits) {
  RouteCheck out;
  Checker checker(limits, out);
  for (std::size_t i = 0; i + 1 < waypoints_W.size(); ++i) {
    const Vec& a = waypoints_W[i];
    const Vec& b = waypoints_W[i + 1];
    LegCheck lc;
    lc.leg = i;
    lc.from_W = a;
    lc.to_W = b;
    lc.length_m = (b - a).norm();
    lc.course_rad = bearing(b - a);
    if (lc.length_m > 0.0) {
      const Leg leg{a, b, lc.course_rad, lc.length_m};
      checker.obstacles(map, leg, lc);
      for (const world::RouteingArea& r : map.routeing) checker.routeing(r, leg, lc);
    }
    if (!lc.findings.empty()) ++out.failed_legs;
    out.legs.push_back(std::move(lc));
  }
  for (const std::string& name : check_names()) {
    std::size_t n = 0;
    for (const LegCheck& l : out.legs) {
      n += static_cast<std::size_t>(
          std::count_if(l.findings.begin(), l.findings.end(),
                        [&](const RouteFinding& f) { return f.check == name; }));
    }
    out.counts.emplace_back(name, n);
  }
  return out;
}

}  // namespace dqsd::colregs
