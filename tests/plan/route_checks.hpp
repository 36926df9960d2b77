#pragma once
// Checks of a route shared by the planner and smoother tests: exact polygon tests, rudder limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/exact_geometry.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan::testing {

// Every knot against every area and target hull with the exact polygon tests (no FCL).
inline void expect_clear_by_brute_force(const world::World& w, const Trajectory& t) {
  const auto& sc = w.scenario();
  for (const auto& k : t) {
    const domain::Polygon hull = w.own_hull_W({k.state.x_W_m, k.state.y_W_m}, k.state.psi_rad);
    for (const auto& area : sc.map.polygons) {
      ASSERT_FALSE(world::overlaps(hull, area))
          << "touches " << area.id << " at t = " << k.state.t_s;
    }
    for (std::size_t i = 0; i < sc.targets.size(); ++i) {
      ASSERT_FALSE(world::rings_overlap(hull, w.target_hull_W(i, sc.targets[i].at(k.state.t_s))))
          << "touches " << sc.targets[i].id << " at t = " << k.state.t_s;
    }
  }
}

/// The least distance from the own hull to any area or target hull over the trajectory's knots,
/// by the polygon distances alone (no index, no bounding boxes).
inline double least_clearance_by_brute_force(const world::World& w, const Trajectory& t) {
  const auto& sc = w.scenario();
  double least = std::numeric_limits<double>::infinity();
  for (const auto& k : t) {
    const domain::Polygon hull = w.own_hull_W({k.state.x_W_m, k.state.y_W_m}, k.state.psi_rad);
    for (const auto& area : sc.map.polygons) least = std::min(least, world::distance(hull, area));
    for (std::size_t i = 0; i < sc.targets.size(); ++i)
      least =
          std::min(least, world::distance(hull, w.target_hull_W(i, sc.targets[i].at(k.state.t_s))));
  }
  return least;
}

inline void expect_within_rudder_limits(const world::Scenario& sc, const Trajectory& t) {
  const auto& r = sc.own.ship.particulars.rudder;
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_LE(std::abs(t[i].state.delta_rad), r.max_rad + 1e-12);
    EXPECT_LE(std::abs(t[i].rudder_order_rad), r.max_rad + 1e-12);
    if (i > 0) {
      const double dt = t[i].state.t_s - t[i - 1].state.t_s;
      EXPECT_LE(std::abs(t[i].state.delta_rad - t[i - 1].state.delta_rad),
                r.rate_rad_s * dt + 1e-9);
    }
  }
}

}  // namespace dqsd::plan::testing
