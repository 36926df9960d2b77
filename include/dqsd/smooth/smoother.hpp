#pragma once
// Trajectory smoothing: the planner's route (bang-bang rudder sequences) becomes a smooth one the
// ship can sail, by a nonlinear program solved with Ipopt (src/smooth only), then re-simulated
// through the propagator and put through the same dense re-check as planning. Never returns a
// worse or unsafe route: if anything fails, the planner's route comes back with a status saying so.
#include <string>
#include <vector>

#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::smooth {

enum class SmoothStatus {
  smoothed,       ///< the smoothed route passed every check and costs less
  not_better,     ///< it passed the checks but did not cost less: the planner's route is kept
  solver_failed,  ///< Ipopt found no usable point: the planner's route is kept
  check_failed,   ///< the re-simulation deviated or touched something: the planner's route is kept
  skipped,        ///< disabled, or no route to smooth
};
const char* to_string(SmoothStatus s);

struct SmoothResult {
  SmoothStatus status = SmoothStatus::skipped;
  double time_s = 0.0;
  double cost_before = 0.0;  ///< the planner's objective on the dense re-check (plan/verify.hpp)
  double cost_after = 0.0;   ///< the same for the returned trajectory
  double max_resim_deviation_m = 0.0;  ///< re-simulated track vs the NLP's knots (accepted round)
  int rudder_reversals_before = 0;
  int rudder_reversals_after = 0;
  int knots = 0;                      ///< shooting intervals of the last round
  int rounds = 0;                     ///< linearise-solve-check rounds run
  int solver_iterations = 0;          ///< Ipopt iterations, all rounds
  std::string solver_status;          ///< Ipopt's status in the last round
  double min_clearance_m = 0.0;       ///< of the returned trajectory
  double max_intrusion_degree = 0.0;  ///< of the returned trajectory
  plan::Trajectory trajectory;        ///< smoothed if status == smoothed, else the input route
  std::vector<std::string> diagnostics;
};

/// Smooths `route` (knots with the order held to the next knot, from plan::Planner) for the
/// world's scenario with its smoothing options. The world's hull margin is not used: the checks
/// are exact. Thread-safe for separate worlds; the Ipopt solves of all threads are serialised.
SmoothResult smooth(const world::World& world, const plan::Trajectory& route);

}  // namespace dqsd::smooth
