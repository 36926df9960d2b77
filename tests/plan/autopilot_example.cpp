// Example: autopilot software calling dqsd as a library, with everything built in memory (no
// files). Plans and smooths in one call (smooth/final_route.hpp), sails part of the route, then
// replans with updated traffic. CI runs it; it exits non-zero if any step fails.
#include <cmath>
#include <cstdio>

#include "dqsd/plan/planner.hpp"
#include "dqsd/smooth/final_route.hpp"
#include "dqsd/units.hpp"

int main() {
  using namespace dqsd;
  constexpr double kKnot = dqsd::units::kKnot_mps;

  world::Scenario s;
  s.name = "autopilot-example";
  s.own.ship = ship::preset("esso-osaka");
  s.own.start_W = {0.0, 0.0};  // local metres: x north, y east
  s.own.heading_rad = 0.0;
  s.own.speed_mps = 12.0 * kKnot;
  s.own.navigator.entries.push_back({0.0, NavigatorState{-0.2, -0.1, -0.2}});
  s.goal = {{12000.0, 2000.0}, 600.0};
  world::TargetShip ferry;
  ferry.id = "ferry";
  ferry.start_W = {6000.0, 4000.0};
  ferry.course_rad = dqsd::units::kPi * 1.5;  // westbound
  ferry.speed_mps = 14.0 * kKnot;
  ferry.length_m = 120.0;
  ferry.beam_m = 20.0;
  s.targets.push_back(ferry);
  s.planner.iterations = 30000;  // a repeatable budget; an autopilot would use the deadline
  s.planner.stop_at_first_solution = true;

  // Plan, smooth and pick the route to sail within one deadline.
  const smooth::FinalRoute route = smooth::plan_final_route(s, /*deadline_s=*/10.0);
  std::printf("plan: %s, %.0f m, %.0f s, min clearance %.0f m; smoothing: %s\n",
              plan::to_string(route.plan.status), route.plan.length_m, route.plan.duration_s,
              route.min_clearance_m(), smooth::to_string(route.smoothing.status));
  if (!route.has_route()) return 1;

  // The planner itself, for replanning as the traffic changes.
  plan::Planner planner(s);
  const plan::PlanResult first = planner.plan(/*deadline_s=*/5.0);
  if (!first.has_route()) return 1;

  // Ten minutes later the ferry has altered course to the north-west.
  const motion::ShipState now = [&] {
    for (const auto& k : first.trajectory) {
      if (k.state.t_s >= 600.0) return k.state;
    }
    return first.trajectory.back().state;
  }();
  ferry.start_W = ferry.start_W + 600.0 * ferry.speed_mps * Eigen::Vector2d(0.0, -1.0);
  ferry.course_rad = dqsd::units::kPi * 1.75;
  ferry.start_W -= 600.0 * ferry.speed_mps *
                   Eigen::Vector2d(std::cos(ferry.course_rad), std::sin(ferry.course_rad));
  const plan::PlanResult again = planner.replan(now, {ferry}, /*deadline_s=*/5.0);
  std::printf("replan at t = %.0f s: %s, %.0f m to go\n", now.t_s, plan::to_string(again.status),
              again.length_m);
  return again.has_route() ? 0 : 1;
}
