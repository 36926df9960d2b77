#pragma once
// Kinodynamic route planning: the library API for route planners and autopilots. No OMPL, FCL or
// Ipopt types here; OMPL lives in src/plan only.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/plan/guide.hpp"
#include "dqsd/plan/problem.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::plan {

enum class PlanStatus {
  exact,        ///< reaches the goal region, verified
  approximate,  ///< the closest the planner came, verified clear, but outside the goal region
  no_solution,  ///< nothing clear was found in the time
  unreachable,  ///< the goal cannot be reached from the start on the static chart (see diagnostics)
  failed_check,  ///< the planner's path failed the dense re-check (never reported as a route)
};
const char* to_string(PlanStatus s);
/// The status whose to_string is `text`, if any (for reading the benchmark's run files back).
std::optional<PlanStatus> plan_status_from_string(std::string_view text);

/// What was planned and how it measures up. Costs use the problem's weights (PlannerOptions).
struct PlanResult {
  PlanStatus status = PlanStatus::no_solution;
  std::string planner;
  unsigned seed = 0;
  double planning_time_s = 0.0;
  std::optional<double> first_solution_time_s;
  double planner_cost = 0.0;  ///< the planner's own estimate (states at segment ends)
  double cost = 0.0;          ///< the same objective integrated on the dense re-check
  double duration_s = 0.0;
  double length_m = 0.0;
  double min_clearance_m = 0.0;  ///< hull to land, shoal, restricted areas and target hulls
  double max_intrusion_degree = 0.0;
  double goal_distance_m = 0.0;  ///< from the last state to the goal region (0 inside)
  Trajectory trajectory;         ///< knots at every propagation step
  /// The waypoints the route was sailed along (course control): the start, the turning points and
  /// the end; empty for rudder control.
  std::vector<Eigen::Vector2d> waypoints_W;
  /// The speed order of each leg between waypoints_W (course control); empty: the service speed
  /// throughout.
  std::vector<double> leg_speeds_mps;
  /// The first leg of waypoints_W is the rest of a leg this long (a replan's remaining route, plan/
  /// closed_loop.hpp's remaining_legs): the wheel-over before its end is where the whole leg had
  /// it. 0: the first leg is a whole one.
  double first_leg_m = 0.0;
  GuideResult guide;     ///< the chart-wide guide (found = false if not used)
  RouteQuality quality;  ///< the route's shape, length_ratio against the guide
  int shortcuts = 0;     ///< waypoints removed by the shortcut search
  /// The encounters the rule costs used (classified along the guide sailed at service speed)
  /// and the route's own COLREGs evaluation (classified on the route, colregs/evaluation.hpp).
  std::vector<world::Encounter> planned_encounters;
  colregs::Evaluation colregs;
  std::vector<std::string> diagnostics;

  bool has_route() const { return status == PlanStatus::exact; }
};

/// A few lines on a result, as Ceres' Solver::Summary::BriefReport gives (the front ends' summary:
/// `dqsd plan`, the Python module's str(), the examples), each ending in a newline:
///   exact (sst, seed 1, 3.2 s)
///     17100 m in 3594 s, cost 512.3, min clearance 812 m, max intrusion degree 0
///     COLREGs: compliance 1 (2 judged, 0 violations), least DCPA 1903 m
/// The first line is the status, the planner, the seed and the planning time; the second, the
/// route's figures (only with a trajectory); the third, the route's own COLREGs evaluation
/// (PlanResult::colregs). Numbers as std::ostream writes them (6 significant digits).
std::string brief_report(const PlanResult& result);

/// The COLREGs line's words: "compliance C (J judged, V violations), least DCPA D m", or
/// "no encounter judged" without a compliance (the least DCPA is left out when there is none).
std::string colregs_brief(const colregs::Evaluation& evaluation);

/// One planning problem and its state between calls. Not thread-safe itself; separate instances
/// may plan concurrently from separate threads (each has its own world and OMPL objects).
/// The chart-wide guide the planner uses for a scenario's start: the shortest clear path at the
/// widest of its clearances (own domain's side radius, half of it, two beams, half a beam) that
/// connects. Not found: the goal cannot be reached on the chart.
GuideResult chart_guide(const Problem& problem);

class Planner {
 public:
  explicit Planner(Problem problem);
  /// A planner on the same chart and own ship as `same_chart` (its own traffic, conditions, goal,
  /// options), sharing that planner's chart geometry (convex decomposition, FCL tree) and own ship
  /// model instead of building them again. The two may then plan from separate threads.
  /// Construct it while `same_chart` is not planning. A different map or own ship:
  /// std::invalid_argument.
  Planner(Problem problem, const Planner& same_chart);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Plans from the scenario's start within deadline_s of wall-clock time (or the scenario's
  /// iteration budget when it sets one). Anytime: the best solution by the deadline is returned.
  /// With course control: the guide is sailed first (the seed), then OMPL passes look for other
  /// routes (around traffic), and every route found is shortened by removing waypoints.
  PlanResult plan(double deadline_s);

  /// Plans again from a new own state with updated traffic; the previous route's remaining part is
  /// re-checked first and kept if it is still clear and no worse (within the deadline). Times run
  /// on the first plan's clock: own.t_s is the time now, and each target's start_W is where its
  /// course and speed put it at t = 0 (its position now projected back: TargetShip::at(own.t_s)
  /// is where it is now).
  PlanResult replan(const motion::ShipState& own, std::vector<world::TargetShip> traffic,
                    double deadline_s);

  /// The problem as planned last: the situation with the encounters the last plan classified (and
  /// a replan's traffic, start and held encounters), and the options.
  const Problem& problem() const;
  /// The problem's situation (the planner's world's scenario).
  const world::Scenario& scenario() const;

  /// Whether this planner and `other` plan on one chart geometry (built once, shared by
  /// Planner(problem, same_chart) and by the planners constructed from either). Not while either
  /// plans.
  bool shares_chart_with(const Planner& other) const;

  /// The names accepted in PlannerOptions::name.
  static std::vector<std::string> planner_names();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqsd::plan
