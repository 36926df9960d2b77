#pragma once
// COLREGs compliance of a sailed route (issues #14, #28): each target's encounter classified on
// the route itself, then the checks of its rules, judged from the first state within the
// observation range at which the target was a risk, if that came before the activation (the
// course of that state is then the reference). Past and clear and free to act are the ones of
// decision_points.hpp. What each check means:
//
// give-way, head-on or crossing (rules 8, 14-16):
//   turned_to_port          until the target was past and clear, the heading went more than
//                           port_turn_tolerance to port of the reference course (crossing: except
//                           toward the stern of a target that has crossed ahead, may_resume)
//   resumed_before_clear    until the target was past and clear, after a starboard alteration the
//                           heading came back to within resume_tolerance of the reference course
//                           or beyond it to port (rule 8(d); crossing: the same exception)
//   action_not_apparent     no course change of apparent_course_change (either side) nor a speed
//                           change of apparent_speed_change before the CPA (rule 8(b))
//   small_alterations       courses held between the port-turn tolerance and the apparent change
//                           before the first apparent one, or two such without one (rule 8(b): "a
//                           succession of small alterations ... should be avoided")
//   late_action             the first apparent action came with less than late_action_tcpa_s left
//                           to the CPA predicted at activation (rules 8(a), 16)
//   not_well_clear          the least distance was below safe_passing_m (rules 8(d), 16)
//   crossed_ahead           crossing: the route crossed the target's bow line ahead of it, closer
//                           than bow_crossing_range_m, within the observation range (rule 15)
//   starboard_to_starboard  head-on only: at the CPA the target was on the own starboard side
// give-way, overtaking (rule 13): not_well_clear, and crossed_ahead (across the overtaken ship's
// bow, rule 13 with 8(d)).
// stand-on (rule 17):
//   early_action            the course changed by more than its tolerance or the speed by more than
//                           its tolerance before the own ship was free to act (17(a)(i)), while no
//                           give-way encounter with another target was open (keeping out of that
//                           ship's way excuses it, from the first state within the observation
//                           range at which it was a risk to its CPA; the note says so); after such
//                           a manoeuvre the course and speed of its end count as kept as well
//   action_not_apparent     free to act, the own ship departed from her course or speed but not by
//                           an apparent change (rules 8(b), 17(a)(ii))
//   turned_to_port          crossing only, rule 17(c): free to act, a turn to port while the target
//                           is on the own port side (once it has crossed ahead to starboard, coming
//                           back to port passes astern of it)
//   not_well_clear          the least distance was below safe_passing_m and the last departure from
//                           the course and speed kept (excused or not; or the manoeuvre just before
//                           the encounter that made the risk) began where keeping them would have
//                           given safe_passing_m or more (rules 2(b), 8(a), 8(c): a departure
//                           answers for the pass it makes)
//   close_quarters          the least distance was below close_quarters_m and the own ship took no
//                           apparent action (17(b)), neither once free nor before (an apparent
//                           early departure is an action: its faults are early_action and the
//                           pass); after an apparent action it is a note
// Distances are between the ships' reference points (midships).
#include <optional>
#include <string>
#include <vector>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/colregs/traffic_separation.hpp"

namespace dqsd::colregs {

enum class Verdict { compliant, violation, not_applicable };
const char* to_string(Verdict v);

struct Check {
  std::string check;   ///< the check's name (above)
  std::string detail;  ///< what was seen, with numbers
};

struct TargetEvaluation {
  std::string target;  ///< the target's id
  world::Encounter encounter;
  std::vector<int> rules;  ///< the COLREGs rules that apply
  double dcpa_m = 0.0;     ///< the least distance on the route (after the activation)
  double tcpa_s = 0.0;     ///< the time of it, from the route's start time
  /// The passing distance the own ship owed (give-way, overtaking, rule 19): safe_passing_m, or
  /// less for an encounter that began too close for it (decision_points.hpp, safe_distance_m);
  /// 0 where she owes none (stand-on, no encounter).
  double safe_distance_m = 0.0;
  Verdict verdict = Verdict::not_applicable;
  std::vector<Check> reasons;  ///< every violated check
  std::vector<std::string>
      notes;  ///< what else a reader should know (excused actions, a route that ends early)
};

struct Evaluation {
  std::vector<TargetEvaluation> targets;
  std::optional<double> compliance;    ///< compliant / (compliant + violation); none without either
  std::optional<double> least_dcpa_m;  ///< the least distance to any target on the whole route
  int violations = 0;                  ///< targets whose verdict is a violation
  /// Rule 10 on the route itself (colregs/traffic_separation.hpp), on the map's schemes: not a
  /// target's verdict, so neither in `violations` nor in `compliance`.
  std::vector<TrafficSeparationFault> traffic_separation;
  /// The intervals in which rule 10(a) applied (the ships kept out of the way of).
  std::vector<ExcusedInterval> rule_10a;
};

/// Evaluates a route (states at increasing times) against the scenario's targets, with the
/// thresholds of `o`.
Evaluation evaluate(const world::Scenario& sc, const ColregsOptions& o, const Track& route);

}  // namespace dqsd::colregs
