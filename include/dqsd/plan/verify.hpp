#pragma once
// The dense re-check of a control sequence: re-propagate from the start and test every stretch of
// at most check_spacing_m with the exact (brute-force) geometry, never the planner's own checks.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/plan/problem.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan {

/// The dense re-check tests states at most this many ship lengths of travel apart (planning and
/// smoothing alike).
inline constexpr double kDenseCheckSpacingOverL = 0.125;

/// The dense re-check's spacing for a scenario's own ship: kDenseCheckSpacingOverL · L (verify's
/// default, and the spacing measure() is given by the planner, the baselines and `dqsd inspect`).
double dense_check_spacing_m(const world::Scenario& s);

/// One control of a route: a rudder order held for a duration (open loop) or, when
/// course_order_rad is set, a course order held by the autopilot (plan/closed_loop) for a
/// duration that is a whole number of its periods, at speed_order_mps if set (one of the
/// closed loop's speed orders; else the service speed).
struct ControlSegment {
  double rudder_order_rad = 0.0;
  double duration_s = 0.0;
  std::optional<double> course_order_rad;
  std::optional<double> speed_order_mps;
};

struct VerifyOptions {
  /// At most this far between checks; 0: dense_check_spacing_m (kDenseCheckSpacingOverL · L).
  double check_spacing_m = 0.0;
  double knot_spacing_s = 0.0;  ///< knots written to the trajectory (default: every check)
  double max_rk4_step_s = 1.0;  ///< the propagator's integration step
  /// false: screening only, as the planner screens candidates (shortcuts): the world's FCL hull
  /// test (with its hull margin) instead of the exact polygons, no clearances, and a stop at the
  /// first contact. The cost is the same objective.
  bool exact = true;
};

struct VerifyResult {
  bool clear = true;       ///< no hull contact with an area or a target anywhere
  std::string contact_id;  ///< first contact, if any
  std::optional<double> contact_time_s;
  double min_clearance_m = 0.0;
  double max_intrusion_degree = 0.0;
  double cost = 0.0;       ///< the objective (plan/objective.hpp), trapezoid over the checks
  double rule_cost = 0.0;  ///< the COLREGs terms' share of cost (CostRate::rules), alike
  double goal_distance_m = 0.0;
  Trajectory trajectory;
};

/// A dense re-check's route and figures, copied into a result that names them alike
/// (plan::PlanResult, smooth::SmoothResult): the checked trajectory, its least clearance and its
/// largest intrusion degree. The cost goes to each result's own cost field.
template <class Result>
void take_check(const VerifyResult& check, Result* result) {
  result->min_clearance_m = check.min_clearance_m;
  result->max_intrusion_degree = check.max_intrusion_degree;
  result->trajectory = check.trajectory;
}

/// The own ship's state at t = 0: the scenario's start, heading and service speed, at rest in yaw.
motion::ShipState start_state(const world::Scenario& s);

/// The own ship's model with its propeller at the revolutions that hold speed_mps on a straight
/// course (the engine order; surge free, so the state's speed follows the surge equation).
motion::SwayYawModel own_model(const world::Scenario& s, double speed_mps);

/// Course segments are checked at every autopilot period (the closed loop's knots).
/// The objective is the one of `problem`'s options (cost_rate).
VerifyResult verify(const world::World& world, const Problem& problem,
                    const motion::ShipState& start, const std::vector<ControlSegment>& controls,
                    const VerifyOptions& options = {});

/// The same measures for given states (no propagation), e.g. a track sailed by an autopilot:
/// every knot closer than check_spacing_m of travel to the last measured one is skipped, but the
/// contact test runs at every knot. The cost integrates between measured knots (trapezoid).
VerifyResult measure(const world::World& world, const Problem& problem, const Trajectory& states,
                     double check_spacing_m);

/// Exact hull contact with the map areas and target hulls at a pose (brute force).
bool exact_contact(const world::World& world, const world::OwnPose& pose, std::string* id);

/// Exact clearance from the hull to areas and target hulls (brute force).
double exact_clearance_m(const world::World& world, const world::OwnPose& pose);

}  // namespace dqsd::plan
