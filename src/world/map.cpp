#include "dqsd/world/map.hpp"

namespace dqsd::world {

const char* to_string(AreaKind kind) {
  switch (kind) {
    case AreaKind::land:
      return "land";
    case AreaKind::shoal:
      return "shoal";
    case AreaKind::restricted:
      return "restricted";
  }
  return "unknown";
}

bool contains(const MapPolygon& area, const Eigen::Vector2d& p_W) {
  if (!domain::contains(area.outer, p_W)) return false;
  for (const auto& hole : area.holes) {
    if (domain::contains(hole, p_W)) return false;
  }
  return true;
}

}  // namespace dqsd::world
