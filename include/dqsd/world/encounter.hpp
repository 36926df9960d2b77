#pragma once
// COLREGs data (issue #14): an encounter as classified. Plain data, so that the scenario can carry
// it; the classification, the rule costs, the evaluation and their options (colregs/options.hpp)
// are in colregs/ (a layer above world/).
#include <cstddef>
#include <string>
#include <vector>

namespace dqsd::world {

/// The situation of one target against the own ship (COLREGs rules 13-17 in sight, 19 not).
enum class Situation {
  none,               ///< no risk of collision (DCPA or TCPA beyond the limits), or never in range
  head_on,            ///< rule 14: both alter to starboard, pass port to port
  crossing_give_way,  ///< rule 15/16: the target on the own starboard side
  crossing_stand_on,  ///< rule 17: the target on the own port side
  overtaking,         ///< rule 13: the own ship overtakes (give way)
  overtaken,          ///< rule 13/17: the own ship is overtaken (stand on)
  /// Rule 19: not in sight of one another, the own ship in restricted visibility: no stand-on or
  /// give-way ship, each takes avoiding action in ample time (19(d)).
  restricted_visibility,
};
/// avoid: rule 19(d), the own ship acts, as every ship that detects a risk by radar alone does.
enum class OwnRole { none, give_way, stand_on, avoid };

const char* to_string(Situation s);
const char* to_string(OwnRole r);
OwnRole role_of(Situation s);

/// One target's encounter as classified from the own ship's track: at the first time the target
/// is within the activation range (or t = 0 if it already is).
struct Encounter {
  std::size_t target = 0;  ///< index into Scenario::targets
  Situation situation = Situation::none;
  bool in_range = false;  ///< the target came within the activation range at all
  bool before_activation =
      false;  ///< classified before the activation range (see observation_range_m)
  double t_activation_s = 0.0;
  double reference_course_rad = 0.0;  ///< the own course at activation (what the rules refer to)
  double reference_speed_mps = 0.0;
  /// Where and when the own ship had the reference course and speed (the kept track starts there).
  double reference_x_W_m = 0.0, reference_y_W_m = 0.0, reference_time_s = 0.0;
  double predicted_dcpa_m = 0.0;      ///< straight lines from the activation
  double predicted_tcpa_s = 0.0;      ///< from the activation
  double relative_bearing_rad = 0.0;  ///< of the target from the own bow, + starboard
  double aspect_rad = 0.0;            ///< of the own ship from the target's bow, + starboard
  /// restricted_visibility: the own ship was coming up on the target as an overtaking ship would
  /// (rule 19(d)(i)'s exception: a port alteration for a ship being overtaken).
  bool own_overtaking = false;
};

/// An encounter an earlier plan classified that the own ship has not yet passed and cleared
/// (colregs::past_and_clear). Planner::replan carries it into the next plan, and classification
/// (colregs::classify_all, the evaluation) keeps it for that target instead of classifying the
/// target afresh from the new start: the rules refer to the own course at the encounter's
/// activation, and an alteration is held until the other ship is past and clear (rule 8(d)). A
/// fresh classification from an altered course would find no risk and let the route turn back.
struct HeldEncounter {
  std::string target_id;  ///< TargetShip::id
  Encounter encounter;    ///< as first classified (its `target` index is reassigned on use)
};

}  // namespace dqsd::world
