#include "dqsd/plan/guide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "dqsd/colregs/route_check.hpp"
#include "dqsd/units.hpp"

namespace dqsd::plan {
namespace {

using Vec = Eigen::Vector2d;

double cross(const Vec& a, const Vec& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double point_segment_distance(const Vec& p, const Vec& a, const Vec& b) {
  const Vec d = b - a;
  const double n = d.squaredNorm();
  const double t = n > 0.0 ? std::clamp((p - a).dot(d) / n, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

bool segments_cross(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
         ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

double segment_segment_distance(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  if (segments_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

struct Edge {
  Vec a, b;
};

/// The area edges in a uniform grid; each edge is listed in every cell its bounding box, grown by
/// the clearance, touches, so that a segment's cells hold every edge within the clearance of it.
class EdgeGrid {
 public:
  EdgeGrid(std::vector<Edge> edges, double reach_m)
      : edges_(std::move(edges)), stamp_(edges_.size(), 0) {
    lo_ = Vec(INFINITY, INFINITY);
    Vec hi(-INFINITY, -INFINITY);
    for (const Edge& e : edges_) {
      lo_ = lo_.cwiseMin(e.a).cwiseMin(e.b);
      hi = hi.cwiseMax(e.a).cwiseMax(e.b);
    }
    if (edges_.empty()) return;
    lo_.array() -= reach_m + 1.0;
    hi.array() += reach_m + 1.0;
    // About four edges per cell on average, at most 512 cells a side, never below the reach.
    const Vec span = hi - lo_;
    const double by_count =
        std::sqrt(span.x() * span.y() * 4.0 / static_cast<double>(edges_.size()));
    cell_ = std::max({by_count, reach_m, span.maxCoeff() / 512.0, 1.0});
    nx_ = static_cast<int>(std::ceil(span.x() / cell_)) + 1;
    ny_ = static_cast<int>(std::ceil(span.y() / cell_)) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const Vec elo = edges_[i].a.cwiseMin(edges_[i].b).array() - reach_m;
      const Vec ehi = edges_[i].a.cwiseMax(edges_[i].b).array() + reach_m;
      const int x0 = cell_x(elo.x()), x1 = cell_x(ehi.x()), y0 = cell_y(elo.y()),
                y1 = cell_y(ehi.y());
      for (int ix = x0; ix <= x1; ++ix) {
        for (int iy = y0; iy <= y1; ++iy) cells_[index(ix, iy)].push_back(i);
      }
    }
  }

  /// True when every edge is at least required_m from the segment p-q.
  bool segment_clear(const Vec& p, const Vec& q, double required_m) const {
    if (edges_.empty()) return true;
    ++epoch_;
    bool clear = true;
    visit_cells(p, q, [&](std::size_t cell) {
      for (std::size_t e : cells_[cell]) {
        if (stamp_[e] == epoch_) continue;
        stamp_[e] = epoch_;
        if (segment_segment_distance(p, q, edges_[e].a, edges_[e].b) < required_m) {
          clear = false;
          return false;
        }
      }
      return true;
    });
    return clear;
  }

  /// True when every edge is at least required_m from p (required_m at most the grid's reach).
  bool point_clear(const Vec& p, double required_m) const {
    if (edges_.empty()) return true;
    const int ix = cell_x(p.x()), iy = cell_y(p.y());
    if (p.x() < lo_.x() || p.y() < lo_.y() || ix >= nx_ - 1 || iy >= ny_ - 1) return true;
    for (std::size_t e : cells_[index(ix, iy)]) {
      if (point_segment_distance(p, edges_[e].a, edges_[e].b) < required_m) return false;
    }
    return true;
  }

 private:
  int cell_x(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - lo_.x()) / cell_)), 0, nx_ - 1);
  }
  int cell_y(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - lo_.y()) / cell_)), 0, ny_ - 1);
  }
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(ix) * static_cast<std::size_t>(ny_) +
           static_cast<std::size_t>(iy);
  }

  /// The cells the segment passes through, in order (Amanatides & Woo 1987); fn returns false to
  /// stop.
  template <class F>
  void visit_cells(const Vec& p, const Vec& q, F&& fn) const {
    const Vec g0 = (p - lo_) / cell_, g1 = (q - lo_) / cell_, d = g1 - g0;
    int ix = static_cast<int>(std::floor(g0.x())), iy = static_cast<int>(std::floor(g0.y()));
    const int ex = static_cast<int>(std::floor(g1.x())), ey = static_cast<int>(std::floor(g1.y()));
    const int sx = d.x() > 0.0 ? 1 : -1, sy = d.y() > 0.0 ? 1 : -1;
    const double dx = std::abs(d.x()), dy = std::abs(d.y());
    double tx = dx > 0.0 ? (sx > 0 ? ix + 1 - g0.x() : g0.x() - ix) / dx : INFINITY;
    double ty = dy > 0.0 ? (sy > 0 ? iy + 1 - g0.y() : g0.y() - iy) / dy : INFINITY;
    const double step_x = dx > 0.0 ? 1.0 / dx : INFINITY, step_y = dy > 0.0 ? 1.0 / dy : INFINITY;
    for (int n = std::abs(ex - ix) + std::abs(ey - iy) + 1; n > 0; --n) {
      if (ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_ && !fn(index(ix, iy))) return;
      if (tx < ty) {
        tx += step_x;
        ix += sx;
      } else {
        ty += step_y;
        iy += sy;
      }
    }
  }

  std::vector<Edge> edges_;
  std::vector<std::vector<std::size_t>> cells_;
  mutable std::vector<unsigned> stamp_;
  mutable unsigned epoch_ = 0;
  Vec lo_;
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
};

/// A vertex of the graph. Corner vertices carry the directions of their two neighbours along the
/// offset boundary (locally convex there), for the tangency rule.
struct Node {
  Vec p_W;
  bool corner = false;
  Vec prev_dir, next_dir;
  double clearance_m = 0.0;  ///< what legs from this node must keep
};

/// Legs through a corner vertex that cross into its offset boundary cannot be on a shortest path:
/// the line must have both boundary neighbours on one side.
bool tangent_at(const Node& n, const Vec& direction) {
  if (!n.corner) return true;
  const double a = cross(direction, n.prev_dir), b = cross(direction, n.next_dir);
  return a * b >= -1e-12 * direction.squaredNorm();
}

std::vector<Edge> edges_of(const world::Map& map) {
  std::vector<Edge> edges;
  const auto add_ring = [&](const domain::Polygon& ring) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i)
      edges.push_back({ring[i], ring[(i + 1) % n]});
  };
  for (const auto& area : map.polygons) {
    add_ring(area.outer);
    for (const auto& h : area.holes) add_ring(h);
  }
  return edges;
}

/// Point-in-area tests behind a bounding-box test per area.
class AreaIndex {
 public:
  explicit AreaIndex(const world::Map& map) : map_(map) {
    for (const auto& a : map.polygons) {
      Vec lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
      for (const Vec& q : a.outer) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      boxes_.push_back({lo, hi});
    }
  }
  bool inside_any(const Vec& p) const {
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const auto& [lo, hi] = boxes_[i];
      if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y()) continue;
      if (world::contains(map_.polygons[i], p)) return true;
    }
    return false;
  }

 private:
  const world::Map& map_;
  std::vector<std::pair<Vec, Vec>> boxes_;
};

bool inside_any(const world::Map& map, const Vec& p) {
  return AreaIndex(map).inside_any(p);
}

/// Offset vertices around the water-side convex corners of a ring. Outer rings run
/// counter-clockwise and holes clockwise (map.hpp), so the water is on the right of every edge and
/// a left turn is a corner the path may wrap around. The arc of radius r about the corner, from
/// the incoming edge's normal to the outgoing one's, is circumscribed by k vertices (k = ⌈φ/45°⌉),
/// each at r / cos(φ / 2k) from the corner.
void add_corner_nodes(const domain::Polygon& ring, double r, std::vector<Node>& nodes) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec& prev = ring[(i + n - 1) % n];
    const Vec& v = ring[i];
    const Vec& next = ring[(i + 1) % n];
    const Vec d_in = v - prev, d_out = next - v;
    if (d_in.squaredNorm() == 0.0 || d_out.squaredNorm() == 0.0) continue;
    const double turn = std::atan2(cross(d_in, d_out), d_in.dot(d_out));  // > 0: a left turn
    if (turn <= 0.0) continue;
    const Vec n1 = Vec(d_in.y(), -d_in.x()).normalized();  // the water-side normal
    const double a0 = std::atan2(n1.y(), n1.x());
    const int k = std::max(1, static_cast<int>(std::ceil(turn / (units::kPi / 4.0) - 1e-9)));
    const double half = turn / (2.0 * k);
    const double rho = r / std::cos(half);
    for (int j = 0; j < k; ++j) {
      const double theta = a0 + turn * (j + 0.5) / k;
      Node node;
      node.p_W = v + rho * Vec(std::cos(theta), std::sin(theta));
      node.corner = true;
      // The circumscribing edges are tangent to the arc at theta ∓ half; walking the arc
      // counter-clockwise, the next edge runs along (-sin, cos) of its tangent angle.
      const double back = theta - half, ahead = theta + half;
      node.prev_dir = Vec(std::sin(back), -std::cos(back));
      node.next_dir = Vec(-std::sin(ahead), std::cos(ahead));
      node.clearance_m = r;
      nodes.push_back(node);
    }
  }
}

/// Rules 9 and 10 for the guide's legs (issue #29 items 2 and 3; docs/planning.md). Without them
/// the shortest clear path runs wherever the chart is open, through separation zones and against
/// the traffic in a lane, and the OMPL search, which grows about the guide, seldom finds the lawful
/// way round in time. A leg (a graph edge a → b) is allowed when, for every routeing area it
/// enters by a metre or more:
/// - a directed lane (or one-way fairway, deep-water route): the leg is within the tolerance of
///   its direction (rule 10(b)(i); joining or leaving from the side at a small angle, 10(b)(iii))
///   or crosses its axis at 90° ± the tolerance (10(c));
/// - a separation zone, a lane without an orientation, an inshore traffic zone that holds neither
///   end of the route (10(b)(ii), 10(e), 10(d)): the leg crosses it at 90° ± the tolerance; any
///   other leg keeps `zone_margin_m` from it (the autopilot cuts corners; the route check reports
///   every metre inside), except a leg from the start or to the goal where that point lies in it;
/// - a two-way fairway (rule 9(a)): the leg crosses it (90° ± the tolerance), or runs along its
///   axis within the tolerance and keeps to the starboard half for its direction (the half to
///   starboard of the centreline through the centroid), a quarter of the half width (at most
///   `zone_margin_m`) off the centreline.
/// The tolerance is 20°, inside the route check's 25° so that the sailed track, which overshoots
/// its legs by a few degrees, still passes the check.
/// Vertices: on each directed lane and on each half of a two-way fairway, three lines along its
/// direction (at a quarter, half and three quarters of its width) give a vertex near either end
/// (a quarter of the width in from it), so that the path may enter at a lane's termination and
/// run along it.
class RouteingLegRules {
 public:
  RouteingLegRules(const world::Map& map, const Vec& from, const Vec& to, double clearance_m)
      : from_(from), to_(to), zone_margin_m_(std::min(0.5 * clearance_m, 250.0)) {
    for (const world::RouteingArea& r : map.routeing) {
      if (!r.is_area()) continue;
      Region g;
      g.outer = r.outer;
      g.holes = r.holes;
      const world::AreaAxis ax = world::area_axis(r);
      g.centroid = ax.centroid_W;
      g.u = r.orientation_rad ? Vec(std::cos(*r.orientation_rad), std::sin(*r.orientation_rad))
                              : ax.axis_W;
      g.lo = g.hi = r.outer.front();
      for (const Vec& p : r.outer) {
        g.lo = g.lo.cwiseMin(p);
        g.hi = g.hi.cwiseMax(p);
      }
      const bool directed_kind = r.kind == world::RouteingKind::tss_lane ||
                                 r.kind == world::RouteingKind::deep_water_route ||
                                 r.kind == world::RouteingKind::fairway ||
                                 r.kind == world::RouteingKind::recommended_track ||
                                 r.kind == world::RouteingKind::two_way_route;
      if (r.kind == world::RouteingKind::separation_zone ||
          (r.kind == world::RouteingKind::tss_lane && !r.orientation_rad)) {
        g.rule = Rule::cross_only;
      } else if (r.kind == world::RouteingKind::inshore_zone) {
        if (world::contains(r, from) || world::contains(r, to)) continue;  // rule 10(d)(ii)
        g.rule = Rule::cross_only;
      } else if (directed_kind && r.orientation_rad && !r.two_way) {
        g.rule = Rule::directed;
      } else if (r.kind == world::RouteingKind::fairway) {
        g.rule = Rule::two_way;
      } else {
        continue;  // precautionary areas, crossings, roundabouts: priced, not constrained
      }
      if (g.rule == Rule::two_way) {
        // Legs along it keep off the centreline by a quarter of the half width (at most the
        // zone margin), so that the sailed track stays on the starboard half.
        const Vec n(-g.u.y(), g.u.x());
        double lo = INFINITY, hi = -INFINITY;
        for (const Vec& p : r.outer) {
          lo = std::min(lo, n.dot(p));
          hi = std::max(hi, n.dot(p));
        }
        g.centre_margin_m = std::min(zone_margin_m_, 0.125 * (hi - lo));
      }
      g.exempt_from = g.rule == Rule::cross_only && world::contains(r, from);
      g.exempt_to = g.rule == Rule::cross_only && world::contains(r, to);
      regions_.push_back(std::move(g));
    }
  }

  bool active() const { return !regions_.empty(); }

  /// The vertices on lanes and fairway halves that are clear of the chart's areas.
  void add_nodes(const EdgeGrid& grid, const AreaIndex& areas, double r, double slack,
                 std::vector<Node>& nodes) const {
    for (const Region& g : regions_) {
      if (g.rule == Rule::directed) {
        lines(g, g.u, -INFINITY, INFINITY, grid, areas, r, slack, nodes);
      } else if (g.rule == Rule::two_way) {
        // The half to starboard of the centreline for each direction: t = n·p > n·c for +u.
        const Vec n(-g.u.y(), g.u.x());
        const double tc = n.dot(g.centroid);
        lines(g, g.u, tc, INFINITY, grid, areas, r, slack, nodes);
        lines(g, -g.u, -tc, INFINITY, grid, areas, r, slack, nodes);
      }
    }
  }

  /// Whether the leg a → b keeps the rules; from_start / to_goal: a is the start, b the goal.
  bool allowed(const Vec& a, const Vec& b, bool from_start, bool to_goal) const {
    const Vec d = b - a;
    const double len = d.norm();
    if (len <= 0.0) return true;
    const Vec e = d / len;
    const Vec lo = a.cwiseMin(b).array() - zone_margin_m_,
              hi = a.cwiseMax(b).array() + zone_margin_m_;
    for (const Region& g : regions_) {
      if (hi.x() < g.lo.x() || hi.y() < g.lo.y() || lo.x() > g.hi.x() || lo.y() > g.hi.y())
        continue;
      const double along = e.dot(g.u);
      const bool crossing = std::abs(along) <= kCrossSin;
      if (crossing) continue;
      const auto in = colregs::inside_intervals(g.outer, g.holes, a, b);
      double inside = 0.0;
      for (const auto& [t0, t1] : in) inside += (t1 - t0) * len;
      switch (g.rule) {
        case Rule::directed:
          if (inside >= 1.0 && along < kAlongCos) return false;
          break;
        case Rule::cross_only:
          if ((from_start && g.exempt_from) || (to_goal && g.exempt_to)) break;
          if (inside >= 1.0 || near(g, a, b)) return false;
          break;
        case Rule::two_way: {
          if (inside < 1.0) break;
          if (std::abs(along) < kAlongCos) return false;  // oblique
          const Vec u = along > 0.0 ? g.u : Vec(-g.u);
          const Vec starboard(-u.y(), u.x());
          double port = 0.0;
          for (const auto& [t0, t1] : in) {
            const double s0 = starboard.dot(a + t0 * d - g.centroid) - g.centre_margin_m;
            const double s1 = starboard.dot(a + t1 * d - g.centroid) - g.centre_margin_m;
            if (s0 < 0.0 && s1 < 0.0) {
              port += t1 - t0;
            } else if (s0 < 0.0 || s1 < 0.0) {
              const double tz = t0 + (t1 - t0) * s0 / (s0 - s1);
              port += s0 < 0.0 ? tz - t0 : t1 - tz;
            }
          }
          if (port * len >= 1.0) return false;
          break;
        }
      }
    }
    return true;
  }

 private:
  enum class Rule { directed, cross_only, two_way };
  struct Region {
    Rule rule = Rule::directed;
    domain::Polygon outer;
    std::vector<domain::Polygon> holes;
    Vec u = Vec::UnitX(), centroid = Vec::Zero(), lo = Vec::Zero(), hi = Vec::Zero();
    bool exempt_from = false, exempt_to = false;
    double centre_margin_m = 0.0;  ///< two-way: how far off the centreline legs along it keep
  };
  static constexpr double kAlongCos = 0.93969262078590838;  // cos 20°
  static constexpr double kCrossSin = 0.34202014332566873;  // sin 20°: |cos| to the axis

  bool near(const Region& g, const Vec& a, const Vec& b) const {
    const auto ring_near = [&](const domain::Polygon& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (segment_segment_distance(a, b, ring[i], ring[(i + 1) % ring.size()]) < zone_margin_m_)
          return true;
      }
      return false;
    };
    if (ring_near(g.outer)) return true;
    return std::any_of(g.holes.begin(), g.holes.end(), ring_near);
  }

  bool in_region(const Region& g, const Vec& p) const {
    if (!domain::contains(g.outer, p)) return false;
    return std::none_of(g.holes.begin(), g.holes.end(),
                        [&](const domain::Polygon& h) { return domain::contains(h, p); });
  }

  /// Vertices on the part of g with t = n·p in [t_min, t_max] (n to starboard of u), on the lines
  /// at a quarter, half and three quarters of that part's width, a quarter width in from the ends.
  void lines(const Region& g, const Vec& u, double t_min, double t_max, const EdgeGrid& grid,
             const AreaIndex& areas, double r, double slack, std::vector<Node>& nodes) const {
    const Vec n(-u.y(), u.x());
    double lo = INFINITY, hi = -INFINITY;
    for (const Vec& p : g.outer) {
      lo = std::min(lo, n.dot(p));
      hi = std::max(hi, n.dot(p));
    }
    lo = std::max(lo, t_min);
    hi = std::min(hi, t_max);
    const double width = hi - lo;
    if (!(width > 0.0)) return;
    for (const double t : {lo + 0.25 * width, lo + 0.5 * width, hi - 0.25 * width}) {
      double s0 = INFINITY, s1 = -INFINITY;  // the line's extent inside the outer ring
      for (std::size_t i = 0; i < g.outer.size(); ++i) {
        const Vec& p = g.outer[i];
        const Vec& q = g.outer[(i + 1) % g.outer.size()];
        const double tp = n.dot(p) - t, tq = n.dot(q) - t;
        if ((tp < 0.0) == (tq < 0.0) || tp == tq) continue;
        const double s = u.dot(p + (q - p) * (tp / (tp - tq)));
        s0 = std::min(s0, s);
        s1 = std::max(s1, s);
      }
      if (!(s1 > s0)) continue;
      const double inset = std::min(0.25 * width, 0.25 * (s1 - s0));
      for (const double s : {s0 + inset, s1 - inset}) {
        Node node;
        node.p_W = s * u + t * n;
        node.clearance_m = r;
        if (in_region(g, node.p_W) && grid.point_clear(node.p_W, r * slack) &&
            !areas.inside_any(node.p_W))
          nodes.push_back(node);
      }
    }
  }

  Vec from_, to_;
  double zone_margin_m_;
  std::vector<Region> regions_;
};
}  // namespace

struct ChartClearance::Impl {
  EdgeGrid grid;
};

ChartClearance::ChartClearance(const world::Map& map, double reach_m)
    : impl_(std::make_unique<Impl>(Impl{EdgeGrid(edges_of(map), reach_m)})) {}
ChartClearance::~ChartClearance() = default;

bool ChartClearance::segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   double required_m) const {
  return impl_->grid.segment_clear(a, b, required_m);
}

std::optional<double> reference_length_m(const GuideResult& guide, const world::Goal& goal) {
  if (!guide.found) return std::nullopt;
  return std::max(guide.length_m - goal.radius_m, 1e-9);
}

double distance_to_areas_m(const world::Map& map, const Eigen::Vector2d& p_W) {
  if (inside_any(map, p_W)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Edge& e : edges_of(map)) best = std::min(best, point_segment_distance(p_W, e.a, e.b));
  return best;
}

namespace {

GuideResult search_guide(const world::Map& map, const Eigen::Vector2d& from_W,
                         const Eigen::Vector2d& to_W, double clearance_m, bool routeing_rules) {
  GuideResult out;
  out.clearance_m = clearance_m;
  const double r = clearance_m;
  if (inside_any(map, from_W)) {
    out.reason = "the start is inside an area";
    return out;
  }
  if (inside_any(map, to_W)) {
    out.reason = "the goal's centre is inside an area";
    return out;
  }
  const EdgeGrid grid(edges_of(map), r);
  // Legs keep r, less a relative 1e-6 so that the circumscribing edges (exactly r) pass.
  constexpr double kSlack = 1.0 - 1e-6;

  const RouteingLegRules rules = routeing_rules ? RouteingLegRules(map, from_W, to_W, r)
                                                : RouteingLegRules(world::Map{}, from_W, to_W, r);
  std::vector<Node> nodes(2);
  nodes[0].p_W = from_W;
  nodes[1].p_W = to_W;
  nodes[0].clearance_m = std::min(r, distance_to_areas_m(map, from_W));
  nodes[1].clearance_m = std::min(r, distance_to_areas_m(map, to_W));
  {
    std::vector<Node> corners;
    for (const auto& area : map.polygons) {
      add_corner_nodes(area.outer, r, corners);
      for (const auto& h : area.holes) add_corner_nodes(h, r, corners);
    }
    const AreaIndex areas(map);
    for (const Node& c : corners) {
      if (grid.point_clear(c.p_W, r * kSlack) && !areas.inside_any(c.p_W)) nodes.push_back(c);
    }
    if (rules.active()) rules.add_nodes(grid, areas, r, kSlack, nodes);
  }
  out.corner_nodes = static_cast<int>(nodes.size()) - 2;

  // A* with lazy edges: an entry is a candidate leg parent -> v, tested when it comes off the
  // queue.
  struct Entry {
    double f, g;
    int v, parent;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && v > o.v); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const std::size_t n = nodes.size();
  std::vector<char> closed(n, 0);
  std::vector<int> parent(n, -1);
  const auto h = [&](int v) { return (nodes[static_cast<std::size_t>(v)].p_W - to_W).norm(); };
  open.push({h(0), 0.0, 0, -1});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    const std::size_t v = static_cast<std::size_t>(e.v);
    if (closed[v]) continue;
    if (e.parent >= 0) {
      const Node& a = nodes[static_cast<std::size_t>(e.parent)];
      const double need = std::min({r, a.clearance_m, nodes[v].clearance_m}) * kSlack;
      ++out.edges_tested;
      if (!grid.segment_clear(a.p_W, nodes[v].p_W, need)) continue;
      if (rules.active() && !rules.allowed(a.p_W, nodes[v].p_W, e.parent == 0, v == 1)) continue;
    }
    closed[v] = 1;
    parent[v] = e.parent;
    if (v == 1) break;
    const Node& u = nodes[v];
    for (std::size_t w = 1; w < n; ++w) {
      if (closed[w]) continue;
      const Vec dir = nodes[w].p_W - u.p_W;
      if (!tangent_at(u, dir) || !tangent_at(nodes[w], dir)) continue;
      const double gw = e.g + dir.norm();
      open.push({gw + h(static_cast<int>(w)), gw, static_cast<int>(w), static_cast<int>(v)});
    }
  }
  if (!closed[1]) {
    out.reason = "no path keeps " + std::to_string(static_cast<long>(std::lround(r))) +
                 " m from every area between the start and the goal";
    return out;
  }
  for (int v = 1; v >= 0; v = parent[static_cast<std::size_t>(v)]) {
    out.waypoints_W.push_back(nodes[static_cast<std::size_t>(v)].p_W);
  }
  std::reverse(out.waypoints_W.begin(), out.waypoints_W.end());
  for (std::size_t i = 1; i < out.waypoints_W.size(); ++i) {
    out.length_m += (out.waypoints_W[i] - out.waypoints_W[i - 1]).norm();
  }
  out.found = true;
  return out;
}

}  // namespace

GuideResult shortest_clear_path(const world::Map& map, const Eigen::Vector2d& from_W,
                                const Eigen::Vector2d& to_W, double clearance_m) {
  GuideResult g = search_guide(map, from_W, to_W, clearance_m, !map.routeing.empty());
  // Where the routeing rules leave no way (a start facing the wrong way in a lane hemmed in by
  // land, say), the guide keeps to the chart alone: the objective's rule terms still price it.
  if (!g.found && !map.routeing.empty() && g.reason.find("inside") == std::string::npos)
    g = search_guide(map, from_W, to_W, clearance_m, false);
  return g;
}

}  // namespace dqsd::plan
