#pragma once
// Target ships that act (issue #28, item 6): each target's behaviour (world::TargetBehaviour,
// docs/simulate.md) moved kinematically, a course changed at a fixed turn rate and a speed at a
// fixed rate, the actual states recorded.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/colregs/options.hpp"
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/encounter.hpp"
#include "dqsd/world/traffic.hpp"

namespace dqsd::sim {

/// The rate at which a target alters course: 0.5 °/s (issue #28; a large merchant ship's rate of
/// turn with moderate rudder, e.g. about 30 °/min for a 200 m ship at 12-15 kn).
inline constexpr double kTargetTurnRate_radps = units::deg(0.5);
/// The rate at which a target changes speed: 0.01 m/s². Source: IMO MSC.137(76) (2002), Standards
/// for ship manoeuvrability, §5.3.1: the track reach of a full-astern stop shall not exceed 15 ship
/// lengths; a 200 m ship from 15 kn (7.7 m/s) over 3000 m decelerates on average v²/(2s)
/// = 0.0099 m/s². The same rate is used to speed up.
inline constexpr double kTargetSpeedRate_mps2 = 0.01;

/// What a give_way target is doing.
enum class GiveWayPhase {
  watching,   ///< not yet the give-way vessel within the activation range
  altering,   ///< altered (or altering) to starboard, holding until past and clear
  returning,  ///< past and clear: turning back to the original course
  done,       ///< back on its original course (it acts once per simulation)
};
const char* to_string(GiveWayPhase p);

/// A target's kinematic state.
struct TargetState {
  double t_s = 0.0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double course_rad = 0.0;
  double speed_mps = 0.0;
};

/// One target moved by its behaviour. The own ship's state at the start of each step is what a
/// give_way target looks at.
class TargetMover {
 public:
  TargetMover(world::TargetShip target, colregs::ColregsOptions colregs);

  /// Advances by dt_s; `own` is the own ship's state at the present time.
  void step(const motion::ShipState& own, double dt_s);

  const TargetState& state() const { return state_; }
  world::TargetPose pose() const;
  /// The target as the planner sees it now (course and speed, no intentions): start_W projected
  /// back so that at(now) is where it is (Planner::replan's convention), no waypoints or track.
  world::TargetShip as_observed() const;
  const world::TargetShip& target() const { return target_; }
  /// The states so far, the first at the start (what TargetShip::track takes).
  const std::vector<world::TimedPose>& track() const { return track_; }
  GiveWayPhase phase() const { return phase_; }
  /// give_way: the situation seen from the target when it acted, and when it acted and returned.
  world::Situation give_way_situation() const { return give_way_situation_; }
  std::optional<double> altered_at_s() const { return altered_at_s_; }
  std::optional<double> returned_at_s() const { return returned_at_s_; }
  /// The course it held before acting (give_way).
  double original_course_rad() const { return original_course_rad_; }

 private:
  void order(const motion::ShipState& own);
  void follow(const std::vector<Eigen::Vector2d>& points);

  world::TargetShip target_;
  colregs::ColregsOptions colregs_;
  TargetState state_;
  double ordered_course_rad_ = 0.0;
  double ordered_speed_mps_ = 0.0;
  std::size_t next_point_ = 1;  ///< waypoint or route point steered for
  GiveWayPhase phase_ = GiveWayPhase::watching;
  world::Situation give_way_situation_ = world::Situation::none;
  std::optional<double> altered_at_s_, returned_at_s_;
  double original_course_rad_ = 0.0;
  std::vector<world::TimedPose> track_;
};

/// The target's state as the "own" ship of colregs' functions (heading = course, no sway or yaw).
motion::ShipState as_ship_state(const TargetState& s);

}  // namespace dqsd::sim
