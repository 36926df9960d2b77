#pragma once
// Polygon validity and convex decomposition (GEOS in src/world only).
#include <string>
#include <vector>

#include "dqsd/world/map.hpp"

namespace dqsd::world {

/// Empty if the area is a valid simple polygon with holes (OGC rules: no self-intersection, holes
/// inside the shell, positive area); otherwise GEOS's reason, e.g. "Self-intersection[x y]".
std::string invalid_reason(const MapPolygon& area);

/// Convex pieces whose union is the area (holes respected): GEOS's constrained Delaunay
/// triangulation, then adjacent pieces merged while the union stays convex (Hertel & Mehlhorn
/// 1983, at most 4x the optimal count). Each piece is counter-clockwise.
std::vector<domain::Polygon> convex_decomposition(const MapPolygon& area);

}  // namespace dqsd::world
