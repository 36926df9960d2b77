#pragma once
// The smoother's options (the `smoothing:` section of a scenario file), read by smooth/
// (smooth::Problem carries them). Their ranges: smoothing_number_options() and validate()
// (src/smooth/options.cpp).
#include <vector>

#include "dqsd/world/validation.hpp"

namespace dqsd::smooth {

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

/// The `smoothing:` section's numeric options, keyed as a file writes them (world/validation.hpp).
const std::vector<world::NumberOption<SmoothingOptions>>& smoothing_number_options();

/// Every problem of the options, keyed "smoothing.rounds".
std::vector<world::OptionProblem> validate(const SmoothingOptions& o);

}  // namespace dqsd::smooth
