#pragma once
// Track-keeping: line-of-sight guidance (Fossen 2011, §10.3.2) with a PD heading autopilot,
// sailing any ship model along a polyline of waypoints.
#include <Eigen/Core>
#include <vector>

#include "dqsd/motion/zigzag.hpp"
#include "dqsd/units.hpp"

namespace dqsd::motion {

struct TrackKeepingOptions {
  double lookahead_m = 0.0;    ///< LOS lookahead Δ; 0: two ship lengths
  double ship_length_m = 0.0;  ///< for the default lookahead and the switching radius
  double kp = 2.0;             ///< heading gain, rad of rudder per rad of heading error
  double kd_s = 0.0;           ///< yaw-rate gain, s; 0: 1.6 L/V (about the yaw time constant)
  double max_rudder_rad = units::deg(35.0);
  double step_s = 0.5;
  double max_time_s = 6.0 * 3600.0;
};

struct TrackKeepingResult {
  double max_cross_track_m = 0.0;
  double rms_cross_track_m = 0.0;
  double duration_s = 0.0;  ///< time to reach the last waypoint's normal
  double mean_abs_rudder_rad = 0.0;
  int rudder_reversals = 0;
  bool completed = false;
  std::vector<ShipState> track;
  std::vector<double> orders;  ///< the autopilot's rudder order at each state of the track
};

/// Sails from `start` along waypoints_W (x north, y east): the desired course is the leg's course
/// plus atan(-e/Δ) for cross-track error e; a leg switches within two ship lengths of its end
/// (the circle of acceptance), the last leg at its end's normal.
TrackKeepingResult keep_track(const StepFunction& step, const ShipState& start,
                              const std::vector<Eigen::Vector2d>& waypoints_W,
                              const TrackKeepingOptions& options);

}  // namespace dqsd::motion
