#include "dqsd/smooth/final_route.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/smooth/leg_optimiser.hpp"
#include "dqsd/smooth/problem.hpp"

namespace dqsd::smooth {

const char* smoothing_status(const FinalRoute& f) {
  if (!f.problem->smoothing.enabled || !f.plan.has_route()) return "skipped";
  return to_string(f.smoothing.status);
}

std::string brief_report(const FinalRoute& f) {
  const plan::PlanResult& r = f.plan;
  const SmoothResult& sm = f.smoothing;
  std::ostringstream o;
  o << plan::to_string(r.status) << " (" << r.planner << ", seed " << r.seed << ", "
    << r.planning_time_s << " s)\n";
  const plan::Trajectory& route = f.route();
  if (!route.empty()) {
    o << "  " << plan::path_length_m(route) << " m in " << plan::duration_s(route) << " s, cost "
      << sm.cost_after << ", min clearance " << f.min_clearance_m() << " m, max intrusion degree "
      << f.max_intrusion_degree() << "\n";
    o << "  smoothing: " << smoothing_status(f) << " (cost " << sm.cost_before << " -> "
      << sm.cost_after << ", rudder reversals " << sm.rudder_reversals_before << " -> "
      << sm.rudder_reversals_after << ", " << sm.time_s << " s)\n";
    o << "  COLREGs: "
      << plan::colregs_brief(
             colregs::evaluate(f.world->scenario(), f.problem->colregs, plan::states_of(route)))
      << "\n";
  }
  return o.str();
}

double deadline_for(const Problem& sc, double planning_s) {
  return planning_s + (sc.smoothing.enabled ? sc.smoothing.time_s : 0.0);
}

FinalRoute plan_final_route(Problem problem, double deadline_s) {
  if (!(deadline_s > 0.0))
    throw std::invalid_argument("plan_final_route: the deadline must be > 0 s");
  require_valid(problem);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  SmoothingOptions smoothing = problem.smoothing;
  const bool smoothing_on = smoothing.enabled;
  const double reserve = smoothing_on ? std::min(smoothing.time_s, 0.5 * deadline_s) : 0.0;
  FinalRoute out;
  plan::Planner planner(std::move(problem));  // the planner's part of the problem
  out.plan = planner.plan(deadline_s - reserve);
  const double left = deadline_s - std::chrono::duration<double>(Clock::now() - t0).count();
  smoothing.time_s = std::max(1e-3, std::min(smoothing.time_s, left));
  // With the encounters the planner classified.
  out.problem = std::make_shared<const Problem>(Problem{planner.problem(), smoothing});
  out.world = std::make_shared<const world::World>(*out.problem);
  if (out.plan.has_route() && smoothing_on) {
    // Course control (the planner's legs): the leg optimiser; rudder control: the smoother.
    out.smoothing = out.plan.waypoints_W.empty()
                        ? smooth(*out.world, *out.problem, out.plan.trajectory)
                        : optimise_legs(*out.world, *out.problem, out.plan.trajectory.front().state,
                                        out.plan.waypoints_W, out.plan.leg_speeds_mps);
    if (out.smoothing.status == SmoothStatus::smoothed &&
        !(out.smoothing.cost_after < out.plan.cost)) {
      // Never a costlier route than the planner's, whatever the stage measured against.
      out.smoothing.diagnostics.push_back("not cheaper than the planner's route: kept it");
      out.smoothing.status = SmoothStatus::not_better;
    }
    if (out.smoothing.status != SmoothStatus::smoothed) {
      out.smoothing.trajectory = out.plan.trajectory;
      out.smoothing.cost_before = out.smoothing.cost_after = out.plan.cost;
    }
  } else {
    out.smoothing.trajectory = out.plan.trajectory;
    out.smoothing.cost_before = out.smoothing.cost_after = out.plan.cost;
    out.smoothing.rudder_reversals_before = out.smoothing.rudder_reversals_after =
        plan::rudder_reversals(out.plan.trajectory);
  }
  return out;
}

}  // namespace dqsd::smooth
