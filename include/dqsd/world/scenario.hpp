#pragma once
// A planning problem in local metres, as read from a scenario file (io/) or built in memory.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/ship/ship.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/conditions.hpp"
#include "dqsd/world/encounter.hpp"
#include "dqsd/world/geo.hpp"
#include "dqsd/world/map.hpp"
#include "dqsd/world/traffic.hpp"

namespace dqsd::world {

struct OwnShip {
  ship::Ship ship;
  Eigen::Vector2d start_W = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  NavigatorSchedule navigator;
  std::optional<std::uint32_t> mmsi;  ///< its AIS identity (scenario key own_ship.mmsi)
  std::optional<double>
      safety_depth_m;  ///< scenario key own_ship.safety_depth_m; none: safety_depth_m()
};

/// The under-keel clearance added to the draught for the default safety depth: 10 % of the
/// draught, at least 1 m (a project choice; docs/design.md §5 leaves it open).
double default_under_keel_clearance_m(double draft_m);
/// The depth below which a charted area is a shoal for the own ship: own_ship.safety_depth_m, else
/// the draught plus default_under_keel_clearance_m.
double safety_depth_m(const OwnShip& own);

struct Goal {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

/// Weights of the planner's objective (per second of the route): cost = ∫ (w_time + w_domain ·
/// Σ intrusion degrees + w_rudder · (δ/δ_max)²) dt. Defaults: a second of full intrusion (degree 1,
/// the other ship at the own ship's position) costs as much as 10 minutes of sailing; a second at
/// full rudder as much as 0.1 s of sailing.
/// What one planner control is (docs/design.md §9): a course order that the heading autopilot holds
/// for a leg (closed loop, Kuwata et al. 2009), or a rudder order held for a time (open loop).
enum class ControlMode { course, rudder };
const char* to_string(ControlMode m);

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

/// The trajectory smoother (src/smooth, docs/design.md §3): an Ipopt NLP over knots of the
/// planner's route, then a re-simulation and the dense re-check. Zeros mean "derived from the
/// ship".
struct SmoothingOptions {
  bool enabled = true;
  double time_s = 5.0;          ///< wall-clock limit (not used with a planner iteration budget), s
  int max_knots = 2000;         ///< shooting intervals at most
  double knot_spacing_s = 0.0;  ///< wanted interval; 0: the time to sail half a ship length
  double substep_s = 1.0;       ///< RK4 step inside an interval, at most (the propagator's: the NLP
                                ///< integrates what the re-check re-simulates)
  double w_rate = 0.1;          ///< cost of a second at the full rudder rate (as w_rudder)
  double trust_radius_m = 0.0;  ///< knots stay this close to the route they start from; 0: L
  double clearance_margin_m = 0.0;  ///< extra clearance asked of the NLP; 0: max(2 m, L/100)
  int rounds = 4;                   ///< linearise, solve, re-check: at most this many times
  int max_iterations = 300;         ///< Ipopt iterations per round
  double tolerance = 1e-6;          ///< Ipopt's tol
  double max_deviation_m = 0.0;     ///< largest accepted re-simulation deviation; 0: L/10
};

struct Scenario {
  std::string name;
  std::string source;  ///< the scenario file, for messages
  LocalProjection projection{GeoPoint{}};
  Map map;
  OwnShip own;
  Goal goal;
  ConditionField conditions;
  std::vector<TargetShip> targets;
  PlannerOptions planner;
  SmoothingOptions smoothing;
  ColregsOptions colregs;
  /// The UTC time of t = 0, Unix s, when the scenario names one (`time:`): the planning time its
  /// AIS traffic is dead-reckoned to, and the default departure of route.rtz's schedule.
  std::optional<double> time_unix_s;
  /// The encounters the rule costs refer to (one per target), classified by the planner along
  /// its guide (plan/planner); empty: no rule costs.
  std::vector<Encounter> encounters;
  /// Encounters an earlier plan opened and the own ship has not passed and cleared yet (set by
  /// Planner::replan; empty for a first plan): classified targets keep them.
  std::vector<HeldEncounter> held_encounters;
};

/// Why target t cannot be part of the scenario as it starts: the own hull at the start touches
/// its hull at t = 0, or the goal lies inside it and it does not move (a ship under way has left
/// by the time the own ship arrives, as in the Imazu problems). Empty if neither.
struct TargetConflict {
  bool at_goal = false;  ///< false: at the start
  std::string problem;
};
std::optional<TargetConflict> target_conflict(const Scenario& sc, const TargetShip& t);

/// The planning extent, the one box every planner searches (OMPL's state space, the baselines'
/// RRT* space and A* grid): the start, the goal and every area's outer ring, widened on each side
/// by 3 km or a fifth of the larger span, whichever is more, for routes around the edge. (The
/// scenario reader's chart clip, io's chart_extent, is another box: it is cut before the map is
/// read, from the start, the goal and the traffic.)
struct Extent {
  Eigen::Vector2d lo_W, hi_W;
};
Extent planning_extent(const Scenario& sc);

}  // namespace dqsd::world
