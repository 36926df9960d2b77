#include "dqsd/world/scenario.hpp"

#include <algorithm>

#include "dqsd/domain/polygon.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::world {

const char* to_string(Situation s) {
  switch (s) {
    case Situation::head_on:
      return "head_on";
    case Situation::crossing_give_way:
      return "crossing_give_way";
    case Situation::crossing_stand_on:
      return "crossing_stand_on";
    case Situation::overtaking:
      return "overtaking";
    case Situation::overtaken:
      return "overtaken";
    case Situation::restricted_visibility:
      return "restricted_visibility";
    case Situation::none:
      break;
  }
  return "none";
}

const char* to_string(OwnRole r) {
  switch (r) {
    case OwnRole::give_way:
      return "give_way";
    case OwnRole::stand_on:
      return "stand_on";
    case OwnRole::avoid:
      return "avoid";
    case OwnRole::none:
      break;
  }
  return "none";
}

OwnRole role_of(Situation s) {
  switch (s) {
    case Situation::head_on:
    case Situation::crossing_give_way:
    case Situation::overtaking:
      return OwnRole::give_way;
    case Situation::crossing_stand_on:
    case Situation::overtaken:
      return OwnRole::stand_on;
    case Situation::restricted_visibility:
      return OwnRole::avoid;
    case Situation::none:
      break;
  }
  return OwnRole::none;
}

double default_under_keel_clearance_m(double draft_m) {
  return std::max(1.0, 0.1 * draft_m);
}

double safety_depth_m(const OwnShip& own) {
  const double d = own.ship.particulars.draft_m;
  return own.safety_depth_m.value_or(d + default_under_keel_clearance_m(d));
}

std::optional<TargetConflict> target_conflict(const Scenario& sc, const TargetShip& t) {
  const auto& part = sc.own.ship.particulars;
  const domain::Polygon own = domain::to_world(domain::hull_rectangle(part.length_m, part.beam_m),
                                               sc.own.start_W, sc.own.heading_rad);
  const TargetPose tp = t.at(0.0);
  const domain::Polygon hull =
      domain::to_world(domain::hull_rectangle(t.length_m, t.beam_m), tp.p_W, tp.psi_rad);
  if (rings_overlap(own, hull))
    return TargetConflict{false,
                          "the own hull at the start touches target '" + t.id + "' (at t = 0)"};
  if (t.speed_mps <= 0.0 && domain::contains(hull, sc.goal.p_W)) {
    return TargetConflict{true, "the goal lies inside target '" + t.id + "' (at t = 0)"};
  }
  return std::nullopt;
}

Extent planning_extent(const Scenario& sc) {
  Extent e{sc.own.start_W.cwiseMin(sc.goal.p_W), sc.own.start_W.cwiseMax(sc.goal.p_W)};
  for (const auto& a : sc.map.polygons) {
    for (const auto& p : a.outer) {
      e.lo_W = e.lo_W.cwiseMin(p);
      e.hi_W = e.hi_W.cwiseMax(p);
    }
  }
  const double margin = std::max(3000.0, 0.2 * (e.hi_W - e.lo_W).maxCoeff());
  e.lo_W.array() -= margin;
  e.hi_W.array() += margin;
  return e;
}

}  // namespace dqsd::world
