// Rule 10 on a sailed route (colregs/traffic_separation.hpp).
#include "dqsd/colregs/traffic_separation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "dqsd/world/routeing_index.hpp"

namespace dqsd::colregs {
namespace {

using world::IndexedRouteingArea;
using world::RouteingKind;

/// The areas rule 10 is judged on: lanes with a direction of traffic, separation zones, inshore
/// traffic zones (a lane without one may only be crossed: the planner and the route check say so).
bool judged(const world::RouteingArea& a) {
  if (!a.is_area()) return false;
  if (a.kind == RouteingKind::tss_lane) return a.orientation_rad.has_value();
  return a.kind == RouteingKind::separation_zone || a.kind == RouteingKind::inshore_zone;
}

/// The parts of a scheme that rule 10(h) keeps a margin from.
bool scheme_part(RouteingKind k) {
  return k == RouteingKind::tss_lane || k == RouteingKind::separation_zone;
}

Eigen::Vector2d position(const motion::ShipState& s) {
  return {s.x_W_m, s.y_W_m};
}

/// θ: the angle of the heading to the area's direction, [0, π].
double to_direction(const IndexedRouteingArea& a, double psi_rad) {
  const Eigen::Vector2d h(std::cos(psi_rad), std::sin(psi_rad));
  return std::acos(std::clamp(h.dot(a.dir_W), -1.0, 1.0));
}

std::string deg(double rad) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(0);
  s << units::to_deg(rad) << "°";
  return s.str();
}

std::string minutes(double s_) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << s_ / 60.0 << " min";
  return s.str();
}

/// Where a transit enters or leaves an area.
enum class Edge { start_or_end_of_route, side_port, side_starboard, end };

const char* to_string(Edge e) {
  switch (e) {
    case Edge::start_or_end_of_route:
      return "the route's start or end (inside it)";
    case Edge::side_port:
    case Edge::side_starboard:
      return "its side";
    case Edge::end:
      return "its end";
  }
  return "?";
}

bool is_side(Edge e) {
  return e == Edge::side_port || e == Edge::side_starboard;
}

/// The edge of the area's outer ring that the step from `outside` to `inside` goes through (the
/// one cut nearest `outside`; the nearest edge to the step's middle if rounding finds none), as a
/// side (within 45° of the area's direction: which one, by the side of the centroid it lies on)
/// or an end.
Edge edge_through(const IndexedRouteingArea& a, const Eigen::Vector2d& outside,
                  const Eigen::Vector2d& inside) {
  const domain::Polygon& ring = a.area.outer;
  const Eigen::Vector2d d = inside - outside;
  std::optional<std::size_t> best;
  double best_t = 2.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d q0 = ring[i], e = ring[(i + 1) % ring.size()] - q0;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12) continue;
    const Eigen::Vector2d w = q0 - outside;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den;  // along the step
    const double u = (w.x() * d.y() - w.y() * d.x()) / den;  // along the edge
    if (t >= -1e-9 && t <= 1.0 + 1e-9 && u >= -1e-9 && u <= 1.0 + 1e-9 && t < best_t) {
      best_t = t;
      best = i;
    }
  }
  if (!best) {
    const Eigen::Vector2d m = 0.5 * (outside + inside);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector2d q0 = ring[i], e = ring[(i + 1) % ring.size()] - q0;
      const double u = std::clamp((m - q0).dot(e) / std::max(e.squaredNorm(), 1e-12), 0.0, 1.0);
      const double dist = (q0 + u * e - m).norm();
      if (dist < nearest) {
        nearest = dist;
        best = i;
      }
    }
  }
  const Eigen::Vector2d q0 = ring[*best], q1 = ring[(*best + 1) % ring.size()];
  const Eigen::Vector2d e = (q1 - q0).normalized();
  if (std::abs(e.dot(a.dir_W)) < std::cos(units::deg(45.0))) return Edge::end;
  const Eigen::Vector2d starboard(-a.dir_W.y(), a.dir_W.x());  // x north, y east
  return (0.5 * (q0 + q1) - a.centroid_W).dot(starboard) >= 0.0 ? Edge::side_starboard
                                                                : Edge::side_port;
}

/// A stretch of the route inside one area: states k0..k1, and how it came in and went out.
struct Transit {
  std::size_t k0 = 0, k1 = 0;
  Edge entry = Edge::start_or_end_of_route, exit = Edge::start_or_end_of_route;
  bool crossing() const { return is_side(entry) && is_side(exit) && entry != exit; }
};

std::vector<Transit> transits(const IndexedRouteingArea& a, const Track& route) {
  std::vector<Transit> out;
  std::optional<Transit> open;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const bool in = world::contains(a.area, position(route[k]));
    if (in && !open) {
      open = Transit{};
      open->k0 = k;
      open->entry = k == 0 ? Edge::start_or_end_of_route
                           : edge_through(a, position(route[k - 1]), position(route[k]));
    }
    if (!in && open) {
      open->k1 = k - 1;
      open->exit = edge_through(a, position(route[k]), position(route[k - 1]));
      out.push_back(*open);
      open.reset();
    }
  }
  if (open) {
    open->k1 = route.size() - 1;
    out.push_back(*open);
  }
  return out;
}

/// The time step a state stands for (to the next state; none for the last).
double step_s(const Track& route, std::size_t k) {
  return k + 1 < route.size() ? route[k + 1].t_s - route[k].t_s : 0.0;
}

double transit_s(const Track& route, const Transit& tr) {
  double s = 0.0;
  for (std::size_t k = tr.k0; k <= tr.k1; ++k) s += step_s(route, k);
  return s;
}

class Judge {
 public:
  Judge(const Track& route, const std::vector<ExcusedInterval>& excused,
        const TrafficSeparationLimits& l)
      : route_(route), excused_(excused), l_(l) {}

  void lane(const IndexedRouteingArea& a, const Transit& tr) {
    if (tr.crossing()) {
      // 10(c): on a heading as nearly as practicable at right angles.
      double off_s = 0.0, worst = 0.0;
      for (std::size_t k = tr.k0; k <= tr.k1; ++k) {
        const double off = std::abs(to_direction(a, route_[k].psi_rad) - 0.5 * units::kPi);
        if (off <= l_.crossing_tolerance_rad || excused(route_[k].t_s)) continue;
        off_s += step_s(route_, k);
        worst = std::max(worst, off);
      }
      if (off_s >= l_.crossing_off_s) {
        add("crossing_angle", "10(c)", a, tr.k0, off_s,
            "crossed on a heading up to " + deg(worst) + " off the right angle for " +
                minutes(off_s) + " (more than " + deg(l_.crossing_tolerance_rad) + " off for " +
                minutes(l_.crossing_off_s) + " or more)");
      }
      return;
    }
    // 10(b)(i): in the general direction of traffic flow (heading against it is never excused).
    double run = 0.0, longest = 0.0, worst = 0.0;
    std::size_t run_from = tr.k0, longest_from = tr.k0;
    for (std::size_t k = tr.k0; k <= tr.k1; ++k) {
      const double th = to_direction(a, route_[k].psi_rad);
      const bool against = th > 0.5 * units::kPi + l_.along_tolerance_rad;
      if (th > l_.along_tolerance_rad && (against || !excused(route_[k].t_s))) {
        if (run == 0.0) run_from = k;
        run += step_s(route_, k);
        worst = std::max(worst, th);
        if (run > longest) {
          longest = run;
          longest_from = run_from;
        }
      } else {
        run = 0.0;
      }
    }
    if (longest >= l_.wrong_way_run_s) {
      add("wrong_way_in_lane", "10(b)(i)", a, longest_from, longest,
          "in the lane " + minutes(longest) + " in a row on a heading up to " + deg(worst) +
              " off its direction of traffic (more than " + deg(l_.along_tolerance_rad) + " for " +
              minutes(l_.wrong_way_run_s) + " or more)");
    }
    // 10(b)(iii): joining or leaving from the side at as small an angle as practicable.
    for (const auto& [edge, k, what] :
         {std::tuple{tr.entry, tr.k0, "joined"}, std::tuple{tr.exit, tr.k1, "left"}}) {
      if (!is_side(edge) || excused(route_[k].t_s)) continue;
      const double th = to_direction(a, route_[k].psi_rad);
      if (th > l_.side_join_rad) {
        add("side_join_angle", "10(b)(iii)", a, k, 0.0,
            std::string(what) + " the lane from " + to_string(edge) + " at " + deg(th) +
                " to its direction of traffic (more than " + deg(l_.side_join_rad) + ")");
      }
    }
  }

  /// Separation zones (10(b)(ii), 10(e)) and inshore zones (10(d)): crossing only.
  void zone(const IndexedRouteingArea& a, const Transit& tr, bool route_ends_inside) {
    if (tr.crossing()) return;
    const double s = transit_s(route_, tr);
    if (s < l_.zone_stay_s) return;
    if (a.area.kind == RouteingKind::separation_zone) {
      add("in_separation_zone", "10(b)(ii), 10(e)", a, tr.k0, s,
          minutes(s) + " in the separation zone, entered through " + to_string(tr.entry) +
              ", not crossing it");
    } else if (!route_ends_inside) {
      add("inshore_zone", "10(d)", a, tr.k0, s,
          minutes(s) + " in the inshore traffic zone, entered through " + to_string(tr.entry) +
              ", not crossing it, and not bound for a place within it");
    }
  }

  /// A ship closing a lane to join it from its side, or opening from it after leaving it so,
  /// uses the scheme (10(b)(iii)), not 10(h)'s "vessel not using" it: the states just before a
  /// side entry while the distance to that lane falls, and just after a side exit while it grows.
  void joining(const IndexedRouteingArea& lane, const Transit& tr) {
    const auto mark = [&](std::size_t k, auto step) {
      double d_next = 0.0;  // the entry or exit is on the ring
      for (;; k = step(k)) {
        const double d = world::distance_to_ring(lane.area, position(route_[k]));
        if (d <= d_next || world::contains(lane.area, position(route_[k]))) break;
        using_.insert(k);
        d_next = d;
        if (k == 0 || k + 1 == route_.size()) break;
      }
    };
    if (is_side(tr.entry) && tr.k0 > 0) mark(tr.k0 - 1, [](std::size_t k) { return k - 1; });
    if (is_side(tr.exit) && tr.k1 + 1 < route_.size())
      mark(tr.k1 + 1, [](std::size_t k) { return k + 1; });
  }

  /// 10(h): beside a lane or separation zone, within the margin, heading along it.
  void near_scheme(const world::RouteingIndex& index) {
    std::map<const IndexedRouteingArea*, std::pair<double, std::size_t>> beside;  // s, first
    for (std::size_t k = 0; k < route_.size(); ++k) {
      const Eigen::Vector2d p = position(route_[k]);
      bool in_scheme = false;
      index.containing(p, [&](const IndexedRouteingArea& a) {
        in_scheme = in_scheme || scheme_part(a.area.kind);
      });
      if (in_scheme || using_.count(k) || excused(route_[k].t_s)) continue;
      index.near(p, l_.scheme_margin_m, [&](const IndexedRouteingArea& a) {
        if (!scheme_part(a.area.kind)) return;
        const double along = p.dot(a.dir_W);
        if (along < a.along_lo_m || along > a.along_hi_m) return;
        const double th = to_direction(a, route_[k].psi_rad);
        if (std::min(th, units::kPi - th) > l_.along_tolerance_rad) return;
        auto [it, fresh] = beside.try_emplace(&a, 0.0, k);
        it->second.first += step_s(route_, k);
      });
    }
    for (const auto& [a, v] : beside) {
      if (v.first < l_.near_scheme_s) continue;
      add("near_scheme", "10(h)", *a, v.second, v.first,
          minutes(v.first) + " within " + nautical_miles(l_.scheme_margin_m) + " of the " +
              world::to_string(a->area.kind) + " and abreast of it, heading along it (" +
              minutes(l_.near_scheme_s) + " or more)");
    }
  }

  std::vector<TrafficSeparationFault> take() {
    std::stable_sort(faults_.begin(), faults_.end(),
                     [](const auto& x, const auto& y) { return x.t_s < y.t_s; });
    return std::move(faults_);
  }

 private:
  static std::string nautical_miles(double m) {
    std::ostringstream s;
    s << m / units::kNauticalMile_m << " nm";
    return s.str();
  }

  bool excused(double t_s) const {
    return std::any_of(excused_.begin(), excused_.end(), [t_s](const ExcusedInterval& e) {
      return t_s >= e.from_s && t_s <= e.to_s;
    });
  }

  void add(const char* check, const char* rule, const IndexedRouteingArea& a, std::size_t k,
           double duration_s, std::string detail) {
    TrafficSeparationFault f;
    f.check = check;
    f.rule = rule;
    f.area_id = a.area.id;
    f.t_s = route_[k].t_s;
    f.duration_s = duration_s;
    f.detail = std::move(detail);
    faults_.push_back(std::move(f));
  }

  const Track& route_;
  const std::vector<ExcusedInterval>& excused_;
  const TrafficSeparationLimits& l_;
  std::vector<TrafficSeparationFault> faults_;
  std::set<std::size_t> using_;  ///< states joining or leaving a lane from its side (joining())
};

}  // namespace

std::vector<TrafficSeparationFault> judge_traffic_separation(
    const world::Map& map, const Track& route, const std::vector<ExcusedInterval>& excused,
    const TrafficSeparationLimits& limits) {
  std::vector<world::RouteingArea> areas;
  for (const world::RouteingArea& a : map.routeing)
    if (judged(a)) areas.push_back(a);
  if (areas.empty() || route.empty()) return {};
  const world::RouteingIndex index(areas);
  Judge judge(route, excused, limits);
  const Eigen::Vector2d last = position(route.back());
  for (const IndexedRouteingArea& a : index.areas()) {
    for (const Transit& tr : transits(a, route)) {
      if (a.area.kind == RouteingKind::tss_lane) {
        judge.lane(a, tr);
        judge.joining(a, tr);
      } else {
        judge.zone(a, tr, world::contains(a.area, last));
      }
    }
  }
  judge.near_scheme(index);
  return judge.take();
}

}  // namespace dqsd::colregs
