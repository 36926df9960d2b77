#pragma once
// COLREGs compliance of a sailed route (issue #14): each target's encounter classified on the
// route itself, then the checks of its rules, over [judged from, CPA]: judged from the first state
// within the observation range at which the target was a risk, if that came before the
// activation (the course of that state is then the reference). What each check means:
//
// give-way, head-on or crossing (rules 8, 14-16), over [activation, CPA]:
//   turned_to_port          the heading went more than port_turn_tolerance to port of the course at
//                           activation while the target was forward of the beam (head-on) or on
//                           the own starboard side (crossing)
//   action_not_apparent     no course change of apparent_course_change (either side) nor a speed
//                           change of apparent_speed_change before the CPA (rule 8(b))
//   late_action             the first apparent action came with less than late_action_tcpa_s left
//                           to the CPA predicted at activation (rules 8(a), 16)
//   not_well_clear          the least distance was below safe_passing_m (rule 16)
//   crossed_ahead           crossing only: the route crossed the target's bow line ahead of it,
//                           closer than bow_crossing_range_m, within the observation range (rule
//                           15)
//   starboard_to_starboard  head-on only: at the CPA the target was on the own starboard side
// give-way, overtaking (rule 13): not_well_clear.
// stand-on (rule 17), over [activation, CPA]:
//   early_action            farther than stand_on_action_range_m, the course changed by more than
//                           its tolerance or the speed by more than its tolerance, while no
//                           give-way encounter with another target was open (keeping out of that
//                           ship's way excuses it, from the first state within the observation
//                           range at which it was a risk to its CPA; the note says so); after such
//                           a manoeuvre the course and speed of its end count as kept as well
//   turned_to_port          crossing only, rule 17(c): past the rule 17(a)(ii) point, a turn to
//   port
//                           while the target is on the own port side (once it has crossed ahead to
//                           starboard, coming back to port passes astern of it)
//   close_quarters          the least distance was below safe_passing_m: past the rule 17(a)(ii)
//                           point the own ship must act when the other does not keep clear (17(b))
// Distances are between the ships' reference points (midships).
#include <optional>
#include <string>
#include <vector>

#include "dqsd/colregs/encounters.hpp"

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
  Verdict verdict = Verdict::not_applicable;
  std::vector<Check> reasons;  ///< every violated check
  std::vector<std::string>
      notes;  ///< what else a reader should know (excused actions, a route that ends early)
};

struct Evaluation {
  std::vector<TargetEvaluation> targets;
  std::optional<double> compliance;    ///< compliant / (compliant + violation); none without either
  std::optional<double> least_dcpa_m;  ///< the least distance to any target on the whole route
  int violations = 0;
};

/// Evaluates a route (states at increasing times) against the scenario's targets and thresholds.
Evaluation evaluate(const world::Scenario& sc, const Track& route);

}  // namespace dqsd::colregs
