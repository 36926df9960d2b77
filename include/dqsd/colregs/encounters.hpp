#pragma once
// Encounter classification (COLREGs rules 13-17, issue #14): the geometry of two ships on
// straight lines (CPA, bearings) and the situation of each target against an own-ship track.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "dqsd/colregs/options.hpp"
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::colregs {

/// An own-ship track: states at increasing times (a planned route's knots, or a nominal track).
using Track = std::vector<motion::ShipState>;

/// Closest point of approach of two ships on straight lines at constant velocities (W frame):
/// with r = p_t - p_o and w = v_t - v_o, TCPA = -r·w / |w|² and DCPA = |r + w TCPA|. TCPA < 0:
/// the ships are already opening. Equal velocities: TCPA = 0, DCPA = the range.
struct Cpa {
  double dcpa_m = 0.0;
  double tcpa_s = 0.0;
};
Cpa closest_approach(const Eigen::Vector2d& p_own, const Eigen::Vector2d& v_own,
                     const Eigen::Vector2d& p_target, const Eigen::Vector2d& v_target);

/// The velocity over ground of a state, W frame: R(ψ) (u, v).
Eigen::Vector2d velocity_W(const motion::ShipState& s);
/// The velocity of a target pose.
Eigen::Vector2d velocity_W(const world::TargetPose& p);

/// Wraps an angle to (-π, π].
double wrap(double angle_rad);

/// The bearing of `to` seen from `from`, relative to the heading: (-π, π], + to starboard.
double relative_bearing(const Eigen::Vector2d& from, double heading_rad, const Eigen::Vector2d& to);

/// The situation from the geometry at one instant (no activation range): rule 13 first (the own
/// ship more than 22.5° abaft the target's beam and faster: overtaking; the reverse: overtaken),
/// then rule 14 (the target within the head-on sector of the bow on a nearly reciprocal course),
/// then rule 15 by the side the target is on. None when the straight-line CPA is not a risk:
/// opening (TCPA < 0), TCPA beyond risk_tcpa_s, or DCPA beyond risk_dcpa_m.
world::Situation situation_at(const ColregsOptions& o, const motion::ShipState& own,
                              const world::TargetPose& target, Cpa* cpa = nullptr);

/// A risk seen before the activation range that the rules would have had the own ship act on:
/// within the observation range, a situation other than none (a straight-line CPA within the risk
/// limits).
bool early_risk(const ColregsOptions& o, const world::TargetShip& target,
                const motion::ShipState& s);

/// How long an early risk must last to count: a turn sweeping the bow past a distant ship shows a
/// risk for a moment (at 11 nm a heading window of about 5°: 10 s at 0.5°/s, 25 s at 0.2°/s; the
/// project's choice leaves a margin).
constexpr double kRiskLasting_s = 60.0;

/// The first state before `end` (an index) from which early_risk holds for kRiskLasting_s, or holds
/// from the track's first state on (the ship's present course), if any.
std::optional<std::size_t> first_early_risk(const ColregsOptions& o,
                                            const world::TargetShip& target, const Track& track,
                                            std::size_t end);

/// One target's encounter along a track: classified at the first state within the activation
/// range (the first state if already inside); if that is none, at the first earlier state with a
/// lasting early risk (first_early_risk), if any; not in range at all: situation none.
world::Encounter classify(const ColregsOptions& o, const world::TargetShip& target,
                          std::size_t index, const Track& track);

/// The encounter Scenario::held_encounters holds for target i (by id), if any.
const world::Encounter* held_encounter(const world::Scenario& sc, std::size_t i);

/// Target i of the scenario against the track: its held encounter if it has one (with `target`
/// set to i), else classify() with rule 19 applied where the own ship is in restricted visibility
/// (restricted_visibility.hpp).
world::Encounter classify_target(const world::Scenario& sc, const ColregsOptions& o, std::size_t i,
                                 const Track& track);

/// Every target of the scenario against the track (classify_target).
std::vector<world::Encounter> classify_all(const world::Scenario& sc, const ColregsOptions& o,
                                           const Track& track);

/// A nominal track: the waypoints sailed at constant speed with the heading of each leg, a
/// state every step_s (the route a ship would sail without traffic; the planner's guide).
Track nominal_track(const std::vector<Eigen::Vector2d>& waypoints_W, double speed_mps, double t0_s,
                    double step_s);

}  // namespace dqsd::colregs
