#pragma once
// The planner's options (the `planner:` section of a scenario file), read by plan/ (plan::Problem
// carries them). Their ranges: planner_number_options() and validate() (src/plan/options.cpp).
#include <string>
#include <vector>

#include "dqsd/units.hpp"
#include "dqsd/world/validation.hpp"

namespace dqsd::plan {

/// What one planner control is (docs/design.md §9): a course order that the heading autopilot holds
/// for a leg (closed loop, Kuwata et al. 2009), or a rudder order held for a time (open loop).
enum class ControlMode { course, rudder };
const char* to_string(ControlMode m);

/// The planner's options (the `planner:` section of a scenario file). Weights of the planner's
/// objective (per second of the route): cost = ∫ (w_time + w_domain · Σ intrusion degrees +
/// w_rudder · (δ/δ_max)²) dt. Defaults: a second of full intrusion (degree 1, the other ship at the
/// own ship's position) costs as much as 10 minutes of sailing; a second at full rudder as much as
/// 0.1 s of sailing.
struct PlannerOptions {
  std::string name = "rrt";
  ControlMode control = ControlMode::course;
  double time_s = 5.0;
  unsigned seed = 1;  ///< 0 is taken as 1
  double w_time = 1.0;
  double w_domain = 600.0;
  double w_rudder = 0.1;
  bool domain_hard = false;  ///< any domain intrusion makes a state invalid
  int iterations = 0;        ///< > 0: an iteration budget instead of the wall-clock limit
  bool stop_at_first_solution = false;  ///< stop when the goal is first reached (not anytime)
  /// δ₀ of the own DQSD when planning (docs/design.md §5.5): the rudder the navigator would put on
  /// to avoid, independent of the rudder of the moment, so that the objective never rewards
  /// turning.
  double evasive_rudder_rad = units::deg(20.0);
  /// The autopilot's rudder limit for course changes (course control); a navigator turns a
  /// laden ship with 10-20° of rudder and keeps hard over for emergencies.
  double autopilot_rudder_rad = units::deg(20.0);
  bool guide = true;  ///< seed, bias and reference length from the chart-wide guide (plan/guide)
  bool speed_orders = true;  ///< course control may order 3/4 and 1/2 speed (plan/closed_loop)
};

/// The `planner:` section's numeric options, keyed as a file writes them (world/validation.hpp).
const std::vector<world::NumberOption<PlannerOptions>>& planner_number_options();

/// Every problem of the options, keyed "planner.w_domain": an empty name and the numbers' ranges.
/// Whether the name is one of the planners is checked with them (plan/planner_registry.hpp).
std::vector<world::OptionProblem> validate(const PlannerOptions& o);

}  // namespace dqsd::plan
