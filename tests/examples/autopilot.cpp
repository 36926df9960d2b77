// The examples' entry point (docs/library.md): autopilot software calling dqsd as a library.
//
// What it shows, in order:
//   1. a scenario built in memory, no files: the own ship (a preset), its start, the navigator,
//      the goal region and one target ship, in the world frame (x north, y east, metres, SI);
//   2. plan, smooth and pick the route to sail within one deadline (smooth::plan_final_route),
//      and its summary (smooth::brief_report, what `dqsd plan` prints);
//   3. the planner itself (plan::Planner), kept between calls, for replanning: ten minutes into
//      the route the ferry alters course, and Planner::replan plans again from the ship's state
//      with the new traffic (plan::brief_report of the new result).
// The budgets are iteration counts, so the routes are the same on any machine. CTest builds and
// runs it (test `autopilot_example`); it exits non-zero if any step finds no route.
#include <cmath>
#include <cstdio>

#include "dqsd/plan/planner.hpp"
#include "dqsd/smooth/final_route.hpp"
#include "dqsd/units.hpp"

int main() {
  using namespace dqsd;
  constexpr double kKnot = dqsd::units::kKnot_mps;

  smooth::Problem s;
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
  std::printf("plan and smooth: %s", smooth::brief_report(route).c_str());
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
  std::printf("replan at t = %.0f s: %s", now.t_s, plan::brief_report(again).c_str());
  return again.has_route() ? 0 : 1;
}
