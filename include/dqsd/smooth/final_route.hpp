#pragma once
// One call for integrators: plan, smooth, and pick the route to sail, within one deadline. What
// `dqsd plan` and `dqsd bench` do (they call it); an autopilot calls it too.
#include <memory>
#include <string>

#include "dqsd/plan/planner.hpp"
#include "dqsd/smooth/problem.hpp"
#include "dqsd/smooth/smoother.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::smooth {

struct FinalRoute {
  plan::PlanResult plan;   ///< the planner's result: its route, guide, diagnostics
  SmoothResult smoothing;  ///< status skipped when smoothing is off or there is no route
  /// The problem as planned (the scenario with the planner's encounters) and smoothed (its
  /// smoothing time what the deadline left), and the world built from it, in which the route was
  /// planned and checked.
  std::shared_ptr<const Problem> problem;
  std::shared_ptr<const world::World> world;

  bool has_route() const { return plan.has_route(); }
  bool smoothed() const { return smoothing.status == SmoothStatus::smoothed; }
  /// The route to sail: the smoothed one if smoothing won, else the planner's.
  const plan::Trajectory& route() const {
    return smoothed() ? smoothing.trajectory : plan.trajectory;
  }
  double cost() const { return smoothed() ? smoothing.cost_after : plan.cost; }
  double min_clearance_m() const {
    return smoothed() ? smoothing.min_clearance_m : plan.min_clearance_m;
  }
  double max_intrusion_degree() const {
    return smoothed() ? smoothing.max_intrusion_degree : plan.max_intrusion_degree;
  }
};

/// The smoothing's status as reported: smooth::to_string of it, or "skipped" when the scenario
/// turns smoothing off or there is no route.
const char* smoothing_status(const FinalRoute& route);

/// plan::brief_report for the route to sail (the smoothed one if smoothing won), what `dqsd plan`
/// prints: the status line; the route's length, duration, cost, least clearance and largest
/// intrusion degree; the smoothing (status, cost and rudder reversals before -> after, time);
/// and the COLREGs evaluation of the route to sail (plan::colregs_brief). E.g.
///   exact (sst, seed 1, 3.2 s)
///     17100 m in 3594 s, cost 498.1, min clearance 812 m, max intrusion degree 0
///     smoothing: smoothed (cost 512.3 -> 498.1, rudder reversals 4 -> 2, 1.9 s)
///     COLREGs: compliance 1 (2 judged, 0 violations), least DCPA 1903 m
std::string brief_report(const FinalRoute& route);

/// Plans (plan::Planner), smooths (smooth()) when the scenario enables it, and picks the route,
/// all within deadline_s of wall-clock time: planning gets the deadline less the smoothing
/// reserve, min(smoothing.time_s, deadline_s / 2); smoothing what is left of the deadline, at most
/// smoothing.time_s. With a planner iteration budget both stages stop on their own counts (the
/// same route on any machine) and the deadline only bounds the planner. The scenario is
/// validated first (smooth::require_valid: std::invalid_argument naming every bad key).
FinalRoute plan_final_route(Problem problem, double deadline_s);

/// The deadline that gives planning `planning_s` and smoothing its own time_s (what `dqsd plan
/// --time T` means: T for planning, then smoothing's time_s).
double deadline_for(const Problem& problem, double planning_s);

}  // namespace dqsd::smooth
