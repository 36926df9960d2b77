#include "dqsd/world/conditions.hpp"

namespace dqsd::world {

void CircumstanceOverride::apply(Circumstances& c) const {
  if (visibility) c.visibility = *visibility;
  if (wind) c.wind = *wind;
  if (wave) c.wave = *wave;
  if (congestion) c.congestion = *congestion;
}

Circumstances ConditionField::at(const Eigen::Vector2d& p_W, double t_s) const {
  Circumstances c = base;
  for (const ConditionChange& change : schedule) {
    if (change.t_s <= t_s) change.values.apply(c);
  }
  for (const ConditionZone& zone : zones) {
    if (domain::contains(zone.polygon_W, p_W)) zone.values.apply(c);
  }
  return c;
}

NavigatorState NavigatorSchedule::at(double t_s) const {
  if (entries.empty()) return {};
  NavigatorState s = entries.front().state;
  for (const Entry& e : entries) {
    if (e.t_s <= t_s) s = e.state;
  }
  return s;
}

}  // namespace dqsd::world
