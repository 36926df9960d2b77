#pragma once
// The moments the rules turn on (issue #28), each defined once and called by the evaluation, the
// rule costs and the planner's standard alterations, so that the three cannot disagree:
// - past and clear: rule 8(d), the effectiveness of an action "shall be carefully checked until the
//   other vessel is finally past and clear"; rules 13(d) and 16 hold the give-way duty that long;
// - free to act: rule 17(a)(ii), the stand-on ship may act "as soon as it becomes apparent to her
//   that the vessel required to keep out of the way is not taking appropriate action".
#include "dqsd/colregs/options.hpp"
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/world/encounter.hpp"
#include "dqsd/world/traffic.hpp"

namespace dqsd::colregs {

/// Past and clear at one instant, from the two ships' present positions and velocities: the range
/// is opening (the straight-line TCPA is negative) and either the target is abaft the own beam
/// (|relative bearing| > 90°) or the range is at least safe_passing_m. The same for every
/// situation: once a ship is past her CPA and drawing away at a safe distance, or has gone abaft
/// the beam and is drawing away, no alteration back toward the passage plan can bring her into a
/// new risk of collision while both keep course and speed.
bool past_and_clear(const ColregsOptions& o, const motion::ShipState& own,
                    const world::TargetPose& target);

/// Past and clear for the way back to the passage plan (rule 8(d); the labelled corpus: "judged
/// when the order is given, on the current and on the new heading"): past_and_clear on the
/// heading she holds, and on `course_rad` (the course she would return to, at her present speed)
/// the straight-line CPA behind her or at least safe_m. During an alteration the alteration's own
/// heading opens the range while the other ship may still be ahead: an overtaking ship turned 35°
/// away has her "opening" on the bow once the lateral offset is a quarter of the range.
bool clear_of_course(const ColregsOptions& o, const motion::ShipState& own,
                     const world::TargetPose& target, double course_rad, double safe_m);

/// Whether the own ship may turn back toward her passage plan at this state (the heading of the
/// state is the one she is turning to, or has turned to). Past and clear always; before that,
/// in a crossing where the own ship gives way, once the target has crossed ahead to the port side
/// of the own reference course (the course the encounter began on) and the own ship's motion
/// relative to her does not cross her bow line ahead of her (the turn heads for her stern, never
/// for her bow). Never for other situations before past and clear.
bool may_resume(const ColregsOptions& o, const world::Encounter& e, const motion::ShipState& own,
                const world::TargetPose& target);

/// Rule 17(a)(ii) for a stand-on encounter at time t: the target within stand_on_action_range_m
/// of where the own ship would be had she kept the encounter's reference course and speed (from
/// its reference position and time), with the straight-line CPA from there ahead and below
/// safe_passing_m: the give-way ship is evidently not keeping clear. Measured on the kept track,
/// so that the own ship's departure neither makes her free to act nor takes it back.
bool free_to_act(const ColregsOptions& o, const world::Encounter& e,
                 const world::TargetPose& target, double t_s);

/// The best least distance a prompt alteration gives from `own` (held speed): the order given
/// prompt_action_s later, a turn at best_action_turn_rate_radps to 30°-180° either side (or none),
/// held for half an hour against the target's own motion. Stops at the first that reaches
/// safe_passing_m + attainable_margin_m and returns it.
double best_attainable_pass_m(const ColregsOptions& o, const world::TargetShip& target,
                              const motion::ShipState& own);

/// Rules 8(d), 16: the safe passing distance for an encounter that begins at `own`:
/// safe_passing_m, or the best attainable pass less attainable_margin_m when that is less (an
/// encounter that begins too close for a margin over it), and never below close_quarters_m ("so
/// far as possible").
double safe_distance_m(const ColregsOptions& o, const world::TargetShip& target,
                       const motion::ShipState& own);

/// A give-way own ship at `own` (on `course_rad` before the turn) turning to port for a crossing
/// ship: a turn away from her, not toward her track ahead (rule 15; the labelled corpus: rules 15
/// and 16 name no side, 17(c) binds the stand-on ship only), when she bears abeam (within
/// abeam_sector_rad forward of the starboard beam) or abaft it, or when on the port heading
/// `port_heading_rad` (at the own speed, at most 90° off `course_rad`: more is a turn round) the
/// own motion relative to her does not cross her bow line ahead of her. Otherwise the port turn
/// is the fault rules 14-15 are read for.
bool port_turn_away(const ColregsOptions& o, const motion::ShipState& own, double course_rad,
                    double port_heading_rad, const world::TargetPose& target);

/// Where the own ship's motion relative to the target crosses the target's fore-and-aft line,
/// measured ahead of her bow (negative: astern); none if it does not cross it in the future.
/// r_own_from_target = p_own - p_target, w_rel = v_own - v_target (W frame).
struct BowCrossing {
  bool crosses = false;
  double range_ahead_m = 0.0;
};
BowCrossing bow_crossing(const Eigen::Vector2d& r_own_from_target, const Eigen::Vector2d& w_rel,
                         double target_psi_rad);

}  // namespace dqsd::colregs
