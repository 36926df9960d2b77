#pragma once
// Ships that act, in the loop (issue #28, item 6; docs/design.md §10, docs/simulate.md): the own
// ship plans (plan::Planner::plan), sails the plan on the MMG reference model (KVLCC2) with the
// planner's own autopilot and wheel-over points (plan::course_orders_along), and replans
// (Planner::replan) every replan_interval_s from the sailed state with the targets' present courses
// and speeds; the targets act by their behaviours (sim/targets.hpp). The result is judged against
// what really happened: the COLREGs evaluation of the sailed track against the targets' actual
// tracks.
#include <optional>
#include <string>
#include <vector>

#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/sim/metrics.hpp"
#include "dqsd/sim/targets.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::sim {

/// The per-plan iteration budget when neither a deadline nor a budget is given (deterministic, and
/// short enough that the shipped simulations run in well under a minute on 2 cores).
inline constexpr int kDefaultIterations = 200;

/// Which own ship the plans of the loop are made for.
enum class PlannerShip {
  /// The ship that is sailed: the MMG reference's KVLCC2 as the planner's model (its derivatives
  /// linearised from the MMG forces, motion::MmgModel::linearised_ship), particulars and hull, as a
  /// navigator's planner is given the manoeuvring data of the ship it steers.
  sailed,
  /// The scenario's own ship, which is not the hull sailed: how plans made for one ship fare when
  /// another sails them (the model mismatch).
  scenario,
};
const char* to_string(PlannerShip s);

struct SimulationOptions {
  double replan_interval_s = 60.0;  ///< replan every this many seconds of simulated time
  /// Wall-clock limit of each plan and replan; used only when iterations is 0 and the scenario
  /// sets no iteration budget of its own.
  std::optional<double> deadline_s;
  /// Iteration budget of each plan and replan (> 0); 0: the scenario's budget, else the deadline,
  /// else kDefaultIterations.
  int iterations = 0;
  std::optional<unsigned> seed;        ///< none: the scenario's planner seed
  std::optional<double> time_limit_s;  ///< none: 3 × the straight passage time at full speed
  double step_s = 0.5;                 ///< the own ship's and the targets' integration step
  PlannerShip planner_ship = PlannerShip::sailed;
  /// Replan at once, not at the next interval, when a target's course has changed by more than
  /// manoeuvre_course_rad or her speed by more than manoeuvre_speed (a fraction, at least
  /// 0.5 m/s) since the last plan: the watch officer who sees the other ship alter. The
  /// thresholds are the planner's for a target that manoeuvred (plan/replan_memory.hpp).
  bool replan_on_manoeuvre = false;
  double manoeuvre_course_rad = units::deg(10.0);
  double manoeuvre_speed = 0.25;
};

enum class SimulationStatus {
  reached_goal,  ///< the own ship entered the goal region
  time_limit,    ///< the time limit came first
  contact,       ///< the own hull touched a target's hull or the chart (the run stops there)
};
const char* to_string(SimulationStatus s);

/// One plan of the loop (the first is Planner::plan at t = 0, the others Planner::replan).
struct PlanRecord {
  double t_s = 0.0;
  plan::PlanStatus status = plan::PlanStatus::no_solution;
  double planning_time_s = 0.0;
  bool adopted = false;  ///< its waypoints were sailed (exact or approximate route)
  std::vector<Eigen::Vector2d> waypoints_W;
  plan::Trajectory trajectory;  ///< the planned route
  /// Per target (scenario order): the side on which this plan passes it (metrics.hpp).
  std::vector<PassingSide> sides;
};

/// What happened to one target.
struct TargetReport {
  std::string id;
  world::BehaviourKind behaviour = world::BehaviourKind::keep;
  double least_distance_m = 0.0;  ///< midship to midship, sailed
  double least_distance_time_s = 0.0;
  int passing_side_changes = 0;  ///< between consecutive plans (metrics.hpp)
  /// give_way: the situation it saw, when it altered and when it found the own ship past and
  /// clear and turned back (none: it never did).
  world::Situation give_way_situation = world::Situation::none;
  std::optional<double> altered_at_s, returned_at_s;
};

struct Contact {
  double t_s = 0.0;
  std::string with;  ///< a target's id or a chart area's id
};

struct SimulationResult {
  SimulationStatus status = SimulationStatus::time_limit;
  unsigned seed = 0;
  int iterations = 0;                ///< per plan (0: a deadline)
  std::optional<double> deadline_s;  ///< per plan, when no budget
  double replan_interval_s = 0.0;
  int manoeuvre_replans = 0;  ///< replans made at once for a target's manoeuvre (of `replans`)
  double time_limit_s = 0.0;
  PlannerShip planner_ship = PlannerShip::sailed;
  colregs::Track own_track;  ///< sailed, on the MMG reference model
  /// The scenario with every target's actual track (TargetShip::track): what the evaluation and
  /// the pictures read. Its own ship is the one the plans were made for (planner_ship).
  plan::Problem actual;
  colregs::Evaluation evaluation;  ///< colregs::evaluate(actual, actual.colregs, own_track)
  std::vector<PlanRecord> plans;   ///< the first plan, then every replan
  int replans = 0;                 ///< plans.size() - 1
  std::vector<TargetReport> targets;
  std::optional<double> least_distance_m;  ///< to any target, midship to midship
  std::optional<Contact> contact;
  double passage_time_s = 0.0;   ///< to the goal region (or to the end of the run)
  double straight_time_s = 0.0;  ///< (|goal - start| - goal radius) / the scenario's speed
  double passage_ratio = 0.0;    ///< passage_time_s / straight_time_s
  int course_reversals = 0;      ///< of the sailed heading (metrics.hpp)
  /// plan::route_quality's course_reversals of the sailed track (changes of turn direction after
  /// swings of 5° or more, positions a ship length apart): how much it weaved.
  int turn_direction_changes = 0;
  int passing_side_changes = 0;  ///< summed over the targets
  double wall_time_s = 0.0;      ///< measured, not part of any decision
  std::vector<std::string> diagnostics;
};

/// Runs the loop. Bad options (a non-positive interval, step or limit): std::invalid_argument.
SimulationResult simulate(const plan::Problem& scenario, const SimulationOptions& options = {});

}  // namespace dqsd::sim
