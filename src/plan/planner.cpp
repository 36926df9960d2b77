#include "dqsd/plan/planner.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "dqsd/motion/propagate.hpp"
#include "dqsd/plan/verify.hpp"
#include "ompl_problem.hpp"

namespace dqsd::plan {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::exact: return "exact";
    case PlanStatus::approximate: return "approximate";
    case PlanStatus::no_solution: return "no_solution";
    case PlanStatus::failed_check: return "failed_check";
  }
  return "unknown";
}

std::vector<std::string> Planner::planner_names() { return {"sst", "rrt", "kpiece", "est", "pdst"}; }

namespace {

using namespace detail;

// The planner's validity checks are at most this many ship lengths of travel apart.
constexpr double kCheckSpacingOverL = 0.25;

detail::SpaceBounds bounds_of(const world::Scenario& sc) {
  detail::SpaceBounds b;
  b.lo_W = sc.own.start_W.cwiseMin(sc.goal.p_W);
  b.hi_W = sc.own.start_W.cwiseMax(sc.goal.p_W);
  for (const auto& a : sc.map.polygons) {
    for (const auto& p : a.outer) {
      b.lo_W = b.lo_W.cwiseMin(p);
      b.hi_W = b.hi_W.cwiseMax(p);
    }
  }
  // A margin of 3 km (or a fifth of the span) around everything, for routes around the edge.
  const double margin = std::max(3000.0, 0.2 * (b.hi_W - b.lo_W).maxCoeff());
  b.lo_W.array() -= margin;
  b.hi_W.array() += margin;
  const double straight = (sc.goal.p_W - sc.own.start_W).norm();
  b.max_time_s = 3.0 * straight / sc.own.speed_mps + 3600.0;
  b.max_rudder_rad = sc.own.ship.particulars.rudder.max_rad;
  return b;
}

}  // namespace

struct Planner::Impl {
  world::Scenario scenario;
  std::unique_ptr<world::World> world;
  unsigned seed = 1;
  std::vector<ControlSegment> last_controls;  // of the last reported route
  double last_start_t = 0.0;

  explicit Impl(world::Scenario s) : scenario(std::move(s)) {
    const auto& names = planner_names();
    if (std::find(names.begin(), names.end(), scenario.planner.name) == names.end()) {
      throw std::invalid_argument(scenario.source + ": planner.name = '" + scenario.planner.name +
                                  "' is not one of sst, rrt, kpiece, est, pdst");
    }
    configure_ompl_once();
    seed = scenario.planner.seed == 0 ? 1 : scenario.planner.seed;
    world = make_world(scenario);
  }

  /// The planner checks states a quarter ship length apart; it plans with the hull inflated by
  /// half that on every side, so that the motion between its checks is clear as well. The dense
  /// re-check then uses the true hull, twice as densely.
  static std::unique_ptr<world::World> make_world(const world::Scenario& s) {
    return std::make_unique<world::World>(s, kCheckSpacingOverL * s.own.ship.particulars.length_m / 2.0);
  }

  PlanResult solve(const motion::ShipState& start, double deadline_s);
};

PlanResult Planner::Impl::solve(const motion::ShipState& start, double deadline_s) {
  const auto t0 = std::chrono::steady_clock::now();
  const world::Scenario& sc = world->scenario();
  const auto& part = sc.own.ship.particulars;
  PlanResult out;
  out.planner = sc.planner.name;
  out.seed = seed;

  const SpaceBounds b = bounds_of(sc);
  auto space = make_state_space(b, part.length_m);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 1);
  ob::RealVectorBounds cb(1);
  cb.setLow(-part.rudder.max_rad);
  cb.setHigh(part.rudder.max_rad);
  cspace->setBounds(cb);
  // Every OMPL generator of this call is seeded from its own stream (thread-independent results).
  auto seeds = std::make_shared<SeedStream>(seed);
  const double length = part.length_m;
  space->setStateSamplerAllocator([seeds, length](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<ShipStateSampler>(s, seeds->next(), length);
  });
  cspace->setControlSamplerAllocator([seeds](const oc::ControlSpace* c) -> oc::ControlSamplerPtr {
    return std::make_shared<RudderSampler>(c, seeds->next());
  });
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  const double speed = sc.own.speed_mps;
  const motion::SwayYawModel model = own_model(sc, speed);
  // Validity is checked at every propagation step: a quarter of a ship length of travel.
  const double step_s = 0.9 * kCheckSpacingOverL * part.length_m / speed;  // 0.9: drift up to 25°
  si->setPropagationStepSize(step_s);
  si->setMinMaxControlDuration(1, 8);
  si->setStatePropagator([&model, speed](const ob::State* from, const oc::Control* c, double duration,
                                         ob::State* to) {
    motion::ShipState s = to_ship_state(from, speed);
    const double order = c->as<oc::RealVectorControlSpace::ControlType>()->values[0];
    s = motion::propagate(model, s, order, duration, 1.0);
    from_ship_state(s, to);
  });
  si->setStateValidityChecker(std::make_shared<ShipValidityChecker>(si, *world, sc.planner.domain_hard));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(space);
  from_ship_state(start, start_state.get());
  if (!si->isValid(start_state.get())) {
    out.diagnostics.push_back("the start state is not valid (hull contact, or out of the map's bounds)");
    return out;
  }
  pdef->addStartState(start_state);
  auto goal = std::make_shared<GoalDisk>(si, sc.goal);
  goal->seed(seeds->next());
  pdef->setGoal(goal);
  pdef->setOptimizationObjective(std::make_shared<DomainObjective>(si, *world));

  const std::string& name = sc.planner.name;
  const auto make_planner = [&]() -> ob::PlannerPtr {
    if (name == "sst") {
      auto sst = std::make_shared<Seeded<oc::SST>>(si, seeds->next());
      sst->setSelectionRadius(2.0 * part.length_m);
      sst->setPruningRadius(0.5 * part.length_m);
      sst->setGoalBias(0.1);
      return sst;
    }
    if (name == "rrt") {
      auto rrt = std::make_shared<Seeded<oc::RRT>>(si, seeds->next());
      rrt->setGoalBias(0.1);
      return rrt;
    }
    if (name == "kpiece") return std::make_shared<Seeded<oc::KPIECE1>>(si, seeds->next());
    if (name == "est") return std::make_shared<Seeded<oc::EST>>(si, seeds->next());
    return std::make_shared<Seeded<oc::PDST>>(si, seeds->next());
  };

  // Anytime by restarts: each pass grows a fresh tree until its first exact solution (or the
  // limit), the dense re-check measures it with the true objective, and the cheapest clear route
  // is kept. The passes explore different homotopy classes (sides of islands and ships), which one
  // tree of the control planners refines only slowly. With stop_at_first_solution, one pass.
  const int budget = sc.planner.iterations;
  int count = 0;
  const ob::PlannerTerminationCondition limit(
      budget > 0 ? ob::PlannerTerminationCondition([&count, budget] { return ++count > budget; })
                 : ob::timedPlannerTerminationCondition(deadline_s));
  const bool first_only = sc.planner.stop_at_first_solution;
  VerifyOptions vo;
  vo.check_spacing_m = kDenseCheckSpacingOverL * part.length_m;
  int passes = 0, failed_checks = 0;
  goal->start_clock();
  const auto since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (!limit()) {
    const double pass_start = since_start();
    goal->start_clock();
    const ob::PlannerTerminationCondition ptc([&limit, &goal] { return limit() || goal->first_reached_s() >= 0.0; });
    pdef->clearSolutionPaths();
    ob::PlannerPtr planner = make_planner();
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(ptc);
    ++passes;
    if (goal->first_reached_s() >= 0.0 && out.first_solution_time_s < 0.0) {
      out.first_solution_time_s = pass_start + goal->first_reached_s();
    }
    if (status != ob::PlannerStatus::EXACT_SOLUTION && status != ob::PlannerStatus::APPROXIMATE_SOLUTION) continue;
    auto path = pdef->getSolutionPath()->as<oc::PathControl>();
    std::vector<ControlSegment> controls;
    for (unsigned i = 0; i < static_cast<unsigned>(path->getControlCount()); ++i) {
      controls.push_back({path->getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values[0],
                          path->getControlDuration(i)});
    }
    const VerifyResult check = verify(*world, start, controls, vo);
    if (!check.clear) {
      ++failed_checks;
      if (out.status == PlanStatus::no_solution) {
        out.status = PlanStatus::failed_check;
        out.diagnostics.push_back("a planner's path touches '" + check.contact_id + "' at t = " +
                                  std::to_string(check.contact_time_s) + " s in the dense re-check");
      }
      continue;
    }
    const PlanStatus st = check.goal_distance_m <= 0.0 ? PlanStatus::exact : PlanStatus::approximate;
    const bool better = out.trajectory.empty() ||
                        (st == PlanStatus::exact && out.status != PlanStatus::exact) ||
                        (st == out.status && (st == PlanStatus::exact ? check.cost < out.cost
                                                                      : check.goal_distance_m < out.goal_distance_m));
    if (better) {
      out.status = st;
      out.planner_cost = path->asGeometric().cost(pdef->getOptimizationObjective()).value();
      out.cost = check.cost;
      out.min_clearance_m = check.min_clearance_m;
      out.max_intrusion_degree = check.max_intrusion_degree;
      out.goal_distance_m = check.goal_distance_m;
      out.trajectory = check.trajectory;
      out.duration_s = duration_s(out.trajectory);
      out.length_m = path_length_m(out.trajectory);
      last_controls = controls;
      last_start_t = start.t_s;
    }
    if (first_only && out.status == PlanStatus::exact) break;
  }
  out.diagnostics.push_back(std::to_string(passes) + " planner passes (" + sc.planner.name + "), " +
                            std::to_string(failed_checks) + " failed the dense re-check");
  out.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Planner::Planner(world::Scenario scenario) : impl_(std::make_unique<Impl>(std::move(scenario))) {}
Planner::~Planner() = default;

const world::Scenario& Planner::scenario() const { return impl_->world->scenario(); }

PlanResult Planner::plan(double deadline_s) {
  const world::Scenario& sc = impl_->world->scenario();
  motion::ShipState start;
  start.x_W_m = sc.own.start_W.x();
  start.y_W_m = sc.own.start_W.y();
  start.psi_rad = sc.own.heading_rad;
  start.u_mps = sc.own.speed_mps;
  return impl_->solve(start, deadline_s);
}

PlanResult Planner::replan(const motion::ShipState& own, std::vector<world::TargetShip> traffic,
                           double deadline_s) {
  const auto t0 = std::chrono::steady_clock::now();
  // The remaining part of the previous route, as orders from the new state's time on.
  std::vector<ControlSegment> remaining;
  double t = impl_->last_start_t;
  for (const ControlSegment& c : impl_->last_controls) {
    const double end = t + c.duration_s;
    if (end > own.t_s + 1e-9) remaining.push_back({c.rudder_order_rad, end - std::max(t, own.t_s)});
    t = end;
  }
  world::Scenario sc = impl_->world->scenario();
  sc.targets = std::move(traffic);
  sc.own.start_W = {own.x_W_m, own.y_W_m};
  sc.own.heading_rad = own.psi_rad;
  impl_->world = Impl::make_world(sc);
  PlanResult fresh = impl_->solve(own, deadline_s);
  if (!remaining.empty()) {
    VerifyOptions vo;
    vo.check_spacing_m = kDenseCheckSpacingOverL * sc.own.ship.particulars.length_m;
    const VerifyResult kept = verify(*impl_->world, own, remaining, vo);
    if (kept.clear && kept.goal_distance_m <= 0.0 && (!fresh.has_route() || kept.cost < fresh.cost)) {
      fresh.status = PlanStatus::exact;
      fresh.cost = kept.cost;
      fresh.trajectory = kept.trajectory;
      fresh.min_clearance_m = kept.min_clearance_m;
      fresh.max_intrusion_degree = kept.max_intrusion_degree;
      fresh.goal_distance_m = 0.0;
      fresh.duration_s = duration_s(kept.trajectory);
      fresh.length_m = path_length_m(kept.trajectory);
      fresh.diagnostics.push_back("kept the remaining part of the previous route (still clear, cheaper)");
      impl_->last_controls = remaining;
      impl_->last_start_t = own.t_s;
    }
  }
  fresh.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return fresh;
}

}  // namespace dqsd::plan
