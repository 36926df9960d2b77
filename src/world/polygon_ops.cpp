#include "dqsd/world/polygon_ops.hpp"

#include <geos_c.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

namespace dqsd::world {
namespace {

/// One GEOS context per call (GEOS's reentrant API), destroyed on every path.
class Geos {
 public:
  Geos() : ctx_(GEOS_init_r()) {}
  ~Geos() { GEOS_finish_r(ctx_); }
  Geos(const Geos&) = delete;
  Geos& operator=(const Geos&) = delete;
  GEOSContextHandle_t get() const { return ctx_; }

 private:
  GEOSContextHandle_t ctx_;
};

struct GeomDeleter {
  GEOSContextHandle_t ctx;
  void operator()(GEOSGeometry* g) const { GEOSGeom_destroy_r(ctx, g); }
};
using GeomPtr = std::unique_ptr<GEOSGeometry, GeomDeleter>;

GEOSGeometry* make_ring(GEOSContextHandle_t ctx, const domain::Polygon& ring) {
  const unsigned n = static_cast<unsigned>(ring.size());
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(ctx, n + 1, 2);
  for (unsigned i = 0; i <= n; ++i) {
    const Eigen::Vector2d& p = ring[i % n];
    GEOSCoordSeq_setXY_r(ctx, seq, i, p.x(), p.y());
  }
  return GEOSGeom_createLinearRing_r(ctx, seq);
}

GeomPtr make_polygon(GEOSContextHandle_t ctx, const MapPolygon& area) {
  if (area.outer.size() < 3)
    throw std::invalid_argument("polygon '" + area.id + "' has < 3 vertices");
  GEOSGeometry* shell = make_ring(ctx, area.outer);
  std::vector<GEOSGeometry*> holes;
  for (const auto& h : area.holes) holes.push_back(make_ring(ctx, h));
  GEOSGeometry* poly =
      GEOSGeom_createPolygon_r(ctx, shell, holes.data(), static_cast<unsigned>(holes.size()));
  return GeomPtr(poly, GeomDeleter{ctx});
}

domain::Polygon ring_of(GEOSContextHandle_t ctx, const GEOSGeometry* polygon) {
  const GEOSGeometry* ring = GEOSGetExteriorRing_r(ctx, polygon);
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(ctx, ring);
  unsigned n = 0;
  GEOSCoordSeq_getSize_r(ctx, seq, &n);
  domain::Polygon out;
  for (unsigned i = 0; i + 1 < n; ++i) {  // the last vertex repeats the first
    double x = 0.0, y = 0.0;
    GEOSCoordSeq_getXY_r(ctx, seq, i, &x, &y);
    out.emplace_back(x, y);
  }
  if (domain::signed_area(out) < 0.0) std::reverse(out.begin(), out.end());
  return out;
}

using Key = std::pair<double, double>;
Key key(const Eigen::Vector2d& p) {
  return {p.x(), p.y()};
}

/// Merges two CCW convex pieces a, b sharing the directed edge a[i]->a[i+1] (= b[j+1]->b[j]).
domain::Polygon merged(const domain::Polygon& a, std::size_t i, const domain::Polygon& b,
                       std::size_t j) {
  domain::Polygon out;
  const std::size_t na = a.size(), nb = b.size();
  // a from a[i+1] around to a[i], then b from b[j+2]... i.e. the vertices of b strictly between
  // b[j+1] (= a[i]) and b[j] (= a[i+1]).
  for (std::size_t k = 0; k < na; ++k) out.push_back(a[(i + 1 + k) % na]);
  for (std::size_t k = 2; k < nb; ++k) out.push_back(b[(j + k) % nb]);
  return out;
}

}  // namespace

std::string invalid_reason(const MapPolygon& area) {
  if (area.outer.size() < 3) return "fewer than 3 distinct vertices";
  for (const auto& h : area.holes) {
    if (h.size() < 3) return "a hole with fewer than 3 distinct vertices";
  }
  // Zero area, relative to the ring's size (projected collinear points are off by rounding).
  double perimeter = 0.0;
  for (std::size_t i = 0; i < area.outer.size(); ++i) {
    perimeter += (area.outer[(i + 1) % area.outer.size()] - area.outer[i]).norm();
  }
  if (std::abs(domain::signed_area(area.outer)) <= 1e-8 * perimeter * perimeter) return "zero area";
  Geos geos;
  const GeomPtr poly = make_polygon(geos.get(), area);
  if (GEOSisValid_r(geos.get(), poly.get()) == 1) return "";
  char* reason = GEOSisValidReason_r(geos.get(), poly.get());
  std::string out = reason ? reason : "invalid polygon";
  GEOSFree_r(geos.get(), reason);
  return out;
}

std::vector<domain::Polygon> convex_decomposition(const MapPolygon& area) {
  Geos geos;
  const GeomPtr poly = make_polygon(geos.get(), area);
  const GeomPtr triangles(GEOSConstrainedDelaunayTriangulation_r(geos.get(), poly.get()),
                          GeomDeleter{geos.get()});
  if (!triangles) throw std::runtime_error("GEOS could not triangulate polygon '" + area.id + "'");
  std::vector<domain::Polygon> pieces;
  const int n = GEOSGetNumGeometries_r(geos.get(), triangles.get());
  for (int i = 0; i < n; ++i) {
    domain::Polygon t = ring_of(geos.get(), GEOSGetGeometryN_r(geos.get(), triangles.get(), i));
    if (t.size() == 3 && std::abs(domain::signed_area(t)) > 0.0) pieces.push_back(std::move(t));
  }
  // Hertel-Mehlhorn: merge across shared edges while the union stays convex.
  bool changed = true;
  while (changed) {
    changed = false;
    std::map<std::pair<Key, Key>, std::pair<std::size_t, std::size_t>> edges;  // -> (piece, index)
    for (std::size_t p = 0; p < pieces.size() && !changed; ++p) {
      const auto& poly_p = pieces[p];
      for (std::size_t i = 0; i < poly_p.size() && !changed; ++i) {
        const Key a = key(poly_p[i]), b = key(poly_p[(i + 1) % poly_p.size()]);
        const auto twin = edges.find({b, a});
        if (twin != edges.end()) {
          const auto [q, j] = twin->second;
          domain::Polygon m = merged(poly_p, i, pieces[q], j);
          if (domain::is_convex(m)) {
            pieces[q] = std::move(m);
            pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(p));
            changed = true;
          }
        } else {
          edges[{a, b}] = {p, i};
        }
      }
    }
  }
  return pieces;
}

}  // namespace dqsd::world
