#include "dqsd/colregs/restricted_visibility.hpp"

namespace dqsd::colregs {

bool in_restricted_visibility(const world::Scenario& sc, const ColregsOptions& o,
                              const motion::ShipState& own) {
  const Eigen::Vector2d p(own.x_W_m, own.y_W_m);
  return sc.conditions.at(p, own.t_s).visibility < o.restricted_visibility_below;
}

void apply_restricted_visibility(const world::Scenario& sc, const ColregsOptions& o,
                                 world::Encounter* e) {
  if (e->situation == world::Situation::none ||
      e->situation == world::Situation::restricted_visibility)
    return;
  motion::ShipState at;
  at.x_W_m = e->reference_x_W_m;
  at.y_W_m = e->reference_y_W_m;
  at.t_s = e->reference_time_s;
  if (!in_restricted_visibility(sc, o, at)) return;
  e->own_overtaking = e->situation == world::Situation::overtaking;
  e->situation = world::Situation::restricted_visibility;
}

}  // namespace dqsd::colregs
