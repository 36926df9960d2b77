#include "ompl_search.hpp"

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "dqsd/motion/propagate.hpp"
#include "dqsd/units.hpp"

namespace dqsd::plan::detail {
namespace {

/// The state space's bounds. Time is absolute (a replan starts at the state's own t), so its bound
/// counts from the start: three times the straight run to the goal plus an hour.
detail::SpaceBounds bounds_of(const world::Scenario& sc, const motion::ShipState& start) {
  detail::SpaceBounds b;
  const world::Extent e = world::planning_extent(sc);
  b.lo_W = e.lo_W;
  b.hi_W = e.hi_W;
  const double straight = (sc.goal.p_W - Eigen::Vector2d(start.x_W_m, start.y_W_m)).norm();
  b.max_time_s = start.t_s + 3.0 * straight / sc.own.speed_mps + 3600.0;
  b.max_rudder_rad = sc.own.ship.particulars.rudder.max_rad;
  b.max_speed_mps = sc.own.speed_mps;
  return b;
}

/// One OMPL control planner of the registry, seeded from the solve's stream.
ob::PlannerPtr make_ompl_planner(PlannerId id, const oc::SpaceInformationPtr& si, SeedStream& seeds,
                                 double length_m, const std::string& name) {
  switch (id) {
    case PlannerId::sst: {
      auto sst = std::make_shared<WitnessFreeingSst>(si, seeds.next());
      sst->setSelectionRadius(2.0 * length_m);
      sst->setPruningRadius(0.5 * length_m);
      sst->setGoalBias(0.1);
      return sst;
    }
    case PlannerId::rrt: {
      auto rrt = std::make_shared<Seeded<oc::RRT>>(si, seeds.next());
      rrt->setGoalBias(0.1);
      return rrt;
    }
    case PlannerId::kpiece:
      return std::make_shared<Seeded<oc::KPIECE1>>(si, seeds.next());
    case PlannerId::est:
      return std::make_shared<Seeded<oc::EST>>(si, seeds.next());
    case PlannerId::pdst:
      return std::make_shared<Seeded<oc::PDST>>(si, seeds.next());
    case PlannerId::rrtstar_dubins:
    case PlannerId::grid_astar:
      break;  // baselines: refused by the Planner's constructor
  }
  throw std::logic_error("plan::Planner: '" + name + "' is not a DQSD planner");
}

/// The control bounds: the rudder order, or the course order and the speed order.
ob::RealVectorBounds control_bounds(const world::Scenario& sc, const PlannerOptions& o,
                                    bool course) {
  const auto& part = sc.own.ship.particulars;
  ob::RealVectorBounds cb(course ? 2 : 1);
  cb.setLow(0, course ? -units::kPi : -part.rudder.max_rad);
  cb.setHigh(0, course ? units::kPi : part.rudder.max_rad);
  if (course) {
    cb.setLow(1, o.speed_orders
                     ? kSpeedOrderFractions[std::size(kSpeedOrderFractions) - 1] * sc.own.speed_mps
                     : sc.own.speed_mps);
    cb.setHigh(1, sc.own.speed_mps);
  }
  return cb;
}

}  // namespace

std::optional<OmplSearch> make_search(const world::World& world, const Problem& options,
                                      const motion::ShipState& start, const Corridor& corridor,
                                      const std::shared_ptr<SeedStream>& seeds,
                                      const ClosedLoop& loop, const motion::SwayYawModel& model) {
  const world::Scenario& sc = world.scenario();
  const bool course = options.planner.control == ControlMode::course;
  const double length = sc.own.ship.particulars.length_m, speed = sc.own.speed_mps;
  auto space = make_state_space(bounds_of(sc, start), length);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, course ? 2 : 1);
  cspace->setBounds(control_bounds(sc, options.planner, course));
  // Every OMPL generator of this call is seeded from its own stream (thread-independent results).
  space->setStateSamplerAllocator(
      [seeds, length, corridor](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<ShipStateSampler>(s, seeds->next(), length, corridor);
      });
  cspace->setControlSamplerAllocator(
      [seeds, course](const oc::ControlSpace* c) -> oc::ControlSamplerPtr {
        if (course) return std::make_shared<CourseSampler>(c, seeds->next());
        return std::make_shared<RudderSampler>(c, seeds->next());
      });
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  // Validity is checked at every propagation step: a quarter of a ship length of travel, two
  // autopilot periods (closed_loop.hpp).
  si->setPropagationStepSize(2.0 * loop.period_s);
  if (course) {
    // Legs from a ship length to 20 (6 km for a VLCC).
    si->setMinMaxControlDuration(4, 80);
    si->setDirectedControlSamplerAllocator(
        [speed, seeds](const oc::SpaceInformation* s) -> oc::DirectedControlSamplerPtr {
          return std::make_shared<CourseDirectedSampler>(s, speed, seeds->next());
        });
    si->setStatePropagator(
        [&loop](const ob::State* from, const oc::Control* c, double duration, ob::State* to) {
          motion::ShipState s = to_ship_state(from);
          const double* v = control_values(c);
          const int n = std::max(1, static_cast<int>(std::lround(duration / loop.period_s)));
          for (int i = 0; i < n; ++i) s = loop.step(s, v[0], nullptr, v[1]);
          from_ship_state(s, to);
        });
  } else {
    si->setMinMaxControlDuration(1, 8);
    si->setStatePropagator(
        [&model](const ob::State* from, const oc::Control* c, double duration, ob::State* to) {
          motion::ShipState s = to_ship_state(from);
          const double order = control_values(c)[0];
          s = motion::propagate(model, s, order, duration, 1.0);
          from_ship_state(s, to);
        });
  }
  si->setStateValidityChecker(
      std::make_shared<ShipValidityChecker>(si, world, options.planner.domain_hard));
  si->setup();

  OmplSearch search{si, std::make_shared<ob::ProblemDefinition>(si), nullptr};
  ob::ScopedState<> start_state(space);
  from_ship_state(start, start_state.get());
  if (!si->isValid(start_state.get())) return std::nullopt;
  search.pdef->addStartState(start_state);
  search.goal = std::make_shared<GoalDisk>(si, sc.goal);
  search.goal->seed(seeds->next());
  search.pdef->setGoal(search.goal);
  search.pdef->setOptimizationObjective(std::make_shared<DomainObjective>(si, world, options));
  return search;
}

void search_pass(OmplSearch& search, PlannerId id, SeedStream& seeds, double length_m,
                 const std::string& name, const ob::PlannerTerminationCondition& limit,
                 const std::function<void(const oc::PathControl& path, bool exact)>& take) {
  GoalDisk& goal = *search.goal;
  goal.start_clock();
  const ob::PlannerTerminationCondition ptc(
      [&limit, &goal] { return limit() || goal.first_reached_s() >= 0.0; });
  search.pdef->clearSolutionPaths();
  ob::PlannerPtr planner = make_ompl_planner(id, search.si, seeds, length_m, name);
  planner->setProblemDefinition(search.pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION &&
      status != ob::PlannerStatus::APPROXIMATE_SOLUTION)
    return;
  take(*search.pdef->getSolutionPath()->as<oc::PathControl>(),
       status == ob::PlannerStatus::EXACT_SOLUTION);
}

PathLegs legs_of(const oc::PathControl& path, const world::Goal& goal) {
  PathLegs out;
  for (unsigned i = 0; i < static_cast<unsigned>(path.getStateCount()); ++i) {
    const motion::ShipState s = to_ship_state(path.getState(i));
    const Eigen::Vector2d q(s.x_W_m, s.y_W_m);
    if (!out.waypoints.empty() && (q - out.waypoints.back()).norm() <= 1.0) continue;
    if (!out.waypoints.empty()) {
      out.speeds.push_back(control_values(path.getControl(i - 1))[1]);
    }
    out.waypoints.push_back(q);
  }
  if (out.waypoints.size() >= 2 && (out.waypoints.back() - goal.p_W).norm() <= goal.radius_m) {
    out.waypoints.back() = goal.p_W;
  } else {
    out.waypoints.push_back(goal.p_W);
    out.speeds.push_back(out.speeds.empty() ? 0.0 : out.speeds.back());
  }
  return out;
}

PathLegs simplified(const PathLegs& legs, double tolerance_m) {
  const auto& p = legs.waypoints;
  if (p.size() < 3) return legs;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, p.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Eigen::Vector2d d = p[b] - p[a];
    double worst = 0.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Eigen::Vector2d q = p[i] - p[a];
      const double n = d.norm();
      const double dist = n > 0.0 ? std::abs(d.x() * q.y() - d.y() * q.x()) / n : q.norm();
      if (dist > worst) {
        worst = dist;
        at = i;
      }
    }
    if (worst > tolerance_m) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  PathLegs out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!keep[i]) continue;
    out.waypoints.push_back(p[i]);
    if (i + 1 < p.size()) out.speeds.push_back(legs.speeds[i]);
  }
  return out;
}

std::vector<ControlSegment> controls_of(const oc::PathControl& path, bool course) {
  std::vector<ControlSegment> out;
  for (unsigned i = 0; i < static_cast<unsigned>(path.getControlCount()); ++i) {
    const double* v = control_values(path.getControl(i));
    if (course)
      out.push_back({0.0, path.getControlDuration(i), v[0], v[1]});
    else
      out.push_back({v[0], path.getControlDuration(i), std::nullopt, std::nullopt});
  }
  return out;
}

}  // namespace dqsd::plan::detail
