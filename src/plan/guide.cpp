#include "dqsd/plan/guide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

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

GuideResult shortest_clear_path(const world::Map& map, const Eigen::Vector2d& from_W,
                                const Eigen::Vector2d& to_W, double clearance_m) {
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

}  // namespace dqsd::plan
