#include "dqsd/world/traffic.hpp"

#include <cmath>

namespace dqsd::world {

TargetPose TargetShip::at(double t_s) const {
  TargetPose pose;
  pose.speed_mps = speed_mps;
  if (waypoints_W.size() < 2) {
    const Eigen::Vector2d dir(std::cos(course_rad), std::sin(course_rad));
    pose.p_W = start_W + speed_mps * t_s * dir;
    pose.psi_rad = course_rad;
    return pose;
  }
  double remaining = speed_mps * std::max(0.0, t_s);
  for (std::size_t i = 0; i + 1 < waypoints_W.size(); ++i) {
    const Eigen::Vector2d leg = waypoints_W[i + 1] - waypoints_W[i];
    const double len = leg.norm();
    const bool last = i + 2 == waypoints_W.size();
    if (remaining <= len || last) {
      const Eigen::Vector2d dir =
          len > 0.0 ? Eigen::Vector2d(leg / len) : Eigen::Vector2d(1.0, 0.0);
      pose.p_W = waypoints_W[i] + remaining * dir;
      pose.psi_rad = std::atan2(dir.y(), dir.x());
      return pose;
    }
    remaining -= len;
  }
  return pose;
}

}  // namespace dqsd::world
