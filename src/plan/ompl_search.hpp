#pragma once
// The OMPL search of one solve (internal to src/plan, part of the OMPL adapter with
// ompl_problem.hpp): the spaces, samplers, propagator, validity checker and problem set up for a
// scenario, one planner pass of the anytime search, and its solution path converted back into
// legs or controls (through the adapter's conversions, to_ship_state and control_values).
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/plan/verify.hpp"
#include "ompl_problem.hpp"

namespace dqsd::plan::detail {

/// The OMPL side of one solve: state and control spaces with the ship's samplers, the propagator
/// (the closed loop for course control, the yaw model for rudder control), the validity checker,
/// and the problem (start, goal disk, DQSD objective). The propagators hold `loop` and `model`
/// by reference: they must outlive the search.
struct OmplSearch {
  std::shared_ptr<oc::SpaceInformation> si;
  std::shared_ptr<ob::ProblemDefinition> pdef;
  std::shared_ptr<GoalDisk> goal;
};

/// The search, or nothing if the start state is not valid.
/// `options` (the planner's and COLREGs options) is held by reference by the objective: it must
/// outlive the search.
std::optional<OmplSearch> make_search(const world::World& world, const Problem& options,
                                      const motion::ShipState& start, const Corridor& corridor,
                                      const std::shared_ptr<SeedStream>& seeds,
                                      const ClosedLoop& loop, const motion::SwayYawModel& model);

/// One pass of the anytime search: a fresh planner of the registry, seeded from `seeds`, grows its
/// tree until `limit` or the goal disk's first reach; an exact or approximate solution path is
/// handed to `take` (with whether it is exact) while the planner still holds its tree.
void search_pass(OmplSearch& search, PlannerId id, SeedStream& seeds, double length_m,
                 const std::string& name, const ob::PlannerTerminationCondition& limit,
                 const std::function<void(const oc::PathControl& path, bool exact)>& take);

/// The legs of an OMPL course-control path: the start, every control's end and the goal's
/// centre, with each control's speed order for the leg it begins.
struct PathLegs {
  std::vector<Eigen::Vector2d> waypoints;
  std::vector<double> speeds;
};
PathLegs legs_of(const oc::PathControl& path, const world::Goal& goal);

/// Douglas-Peucker simplification (Douglas & Peucker 1973) of a planner's legs: its tree edges
/// are a ship length or more each, and kinks below the tolerance are not worth a turn. A leg
/// kept takes the speed of the first leg it replaces.
PathLegs simplified(const PathLegs& legs, double tolerance_m);

/// A path's controls as they are: rudder orders, or course and speed orders.
std::vector<ControlSegment> controls_of(const oc::PathControl& path, bool course);

}  // namespace dqsd::plan::detail
