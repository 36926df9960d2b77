#pragma once
// The COLREGs terms of the planner's objective (issue #14): a cost rate at a state, per second,
// from the scenario's encounters (classified along the planner's guide) and the targets' motion
// at that time. Each term is a weight times a number in [0, 1]; an encounter counts while the
// target is within the observation range (the evaluation looks back that far when an early
// action removed the risk before the activation range) and the straight-line CPA is still ahead.
//
// Give-way (head-on, crossing give-way, overtaking):
//   collision risk   w_collision_risk · (max(0, 1 - DCPA/risk_dcpa) + 3 max(0, 1 -
//   DCPA/safe_passing)):
//                    the straight-line DCPA on the present course and speed; it rewards early,
//                    substantial action (rules 8, 16)
//   not apparent     w_not_apparent · (1 - min(1, max(|Δψ|/apparent course change, |speed change| /
//                    apparent speed change))) while the encounter is open, overtaking included
//                    (rule 8(b); the evaluation asks for an apparent action before the CPA)
//   port turn        w_port_turn · ramp: heading more than port_turn_tolerance to port of the
//                    course at activation, saturating 10° beyond it (rules 14, 15);
//                    while, head-on, the target is forward of the beam, crossing, still on the own
//                    starboard side (stricter than the evaluation, which asks for a risk as well)
//   crossing ahead   w_crossing_ahead · max(0, 1 - BCR/bow_crossing_range): the relative motion
//                    crosses the target's bow line ahead of it at the bow crossing range BCR (rule
//                    15)
//   passing side     w_passing_side: head-on, the predicted CPA has the target on the own
//                    starboard side (rule 14: port to port)
// Stand-on (crossing stand-on, overtaken), unless a give-way encounter with another target is open
// at the same state (then the own ship is keeping out of that one's way):
//   stand on         w_stand_on · (ramp of the course change from half its tolerance to the
//                    tolerance + ramp of the speed change from 0 to its tolerance) until the own
//                    ship is free to act (rule 17(a)(i); free_to_act, decision_points.hpp); from
//                    then on the give-way collision-risk term (rule 17(a)(ii), (b)) and, while a
//                    crossing target is on the own port side, the port-turn term (rule 17(c)).
#include <cstdint>

#include "dqsd/colregs/options.hpp"
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::colregs {

/// The terms at one state; `rate` is their weighted sum.
struct RuleCost {
  double rate = 0.0;
  double collision_risk = 0.0;
  double not_apparent = 0.0;
  double port_turn = 0.0;
  double crossing_ahead = 0.0;
  double passing_side = 0.0;
  double stand_on = 0.0;
  /// Targets (bit i: Scenario::targets[i], i < 64) the own ship stands on for and may not yet act
  /// for (before the rule 17(a)(ii) point, no give-way encounter open): the objective does not
  /// count their domain intrusions, so that it does not buy a departure from rule 17(a)(i) with
  /// domain clearance; past the point they count again.
  std::uint64_t standing_on = 0;
  /// A give-way or rule 19 encounter is open at the state (its target within the observation
  /// range and not yet past and clear, colregs/decision_points.hpp): the own ship is bound to act
  /// by rules 8 and 13-19 and to hold the action until then (8(d)). Rule 10(a) says
  /// that a traffic separation scheme "does not relieve any vessel of her obligation under any
  /// other rule", so the objective does not price leaving the lane's general direction
  /// (rule 10(b)(i), RouteingRate::wrong_way) while one is (plan/objective.hpp).
  bool giving_way = false;
};

/// Whether the own ship shall not impede `target` at `pose` (rules 9(b), 9(d), 8(f)): a ship that
/// can navigate only inside a channel (TargetShip::only_in_channel), in one (narrow_channel.hpp),
/// and the own ship not so bound. Where rule 15 makes the own ship stand on for her, the costs
/// and the standard alterations treat the own ship as keeping out of her way.
bool must_not_impede(const world::Scenario& sc, const ColregsOptions& o,
                     const world::TargetShip& target, const world::TargetPose& pose);

/// The rule costs of the scenario's encounters, with the weights of `o`; zero when the scenario
/// has no encounters or o.costs is off.
RuleCost rule_cost_rate(const world::Scenario& sc, const ColregsOptions& o,
                        const motion::ShipState& s);

}  // namespace dqsd::colregs
