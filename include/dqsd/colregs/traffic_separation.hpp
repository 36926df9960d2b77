#pragma once
// Rule 10 judged on a sailed route (issue #28: "read the rules as written"; the brief: rules 9, 10
// and 19). The planner prices rule 10 per state (colregs/routeing_rules.hpp) and the ECDIS route
// check judges the legs as drawn (colregs/route_check.hpp); this judges what the ship did, state by
// state, over the chart's traffic separation schemes: its lanes (S-57 TSSLPT with an orientation),
// separation zones (TSEZNE) and inshore traffic zones (ISTZNE).
//
// The readings (docs/colregs.md, "Rule 10 on the sailed route"; the labelled corpus
// tests/data/colregs_corpus/traffic_separation.yaml was written from the rule text and these
// readings by an author who did not see this code):
// - θ, the angle of the heading to a lane's direction of traffic, in [0°, 180°]: along up to 25°,
//   crossing from 65° to 115°, against the flow beyond 115°.
// - A transit of an area is a stretch of the route inside it. It crosses the area if it enters
//   through one side and leaves through the other (an edge within 45° of the area's direction is a
//   side, the others are its ends, its terminations); every other transit uses the area.
// - wrong_way_in_lane, 10(b)(i): in a transit that uses a lane, θ over 25° for 3 min or more in a
//   row ("proceed ... in the general direction of traffic flow").
// - side_join_angle, 10(b)(iii): a transit that uses a lane enters or leaves it through a side
//   with θ over 45° at that moment ("at as small an angle ... as practicable").
// - crossing_angle, 10(c): in a transit that crosses a lane, the heading outside 65°-115° for
//   3 min or more in total ("as nearly as practicable at right angles").
// - in_separation_zone, 10(b)(ii) and 10(e): a transit of a separation zone that does not cross it,
//   1 min or more.
// - inshore_zone, 10(d): a transit of an inshore traffic zone that does not cross it, 1 min or
//   more, unless the route ends in that zone (10(d)(ii): to a place within it).
// - near_scheme, 10(h): outside every lane and separation zone, within 1 nm of one, abreast of it
//   (not beyond its ends) and heading within 25° of its axis either way, 5 min or more in total
//   for one lane or zone ("avoid it by as wide a margin as is practicable"). A ship closing a
//   lane to join it from its side, or opening from it after leaving it so, is using the scheme:
//   those states do not count.
// - Rule 10(a): the rule "does not relieve any vessel of her obligation under any other rule".
//   While the own ship keeps out of another ship's way (a give-way crossing, head-on or overtaking
//   encounter, or rule 19's avoiding action), from the encounter's first judged state until 5 min
//   after that ship is past and clear (decision_points.hpp), the direction and margin duties
//   (wrong_way_in_lane short of heading against the flow, side_join_angle, crossing_angle,
//   near_scheme) do not count: rules 8 and 13-16 may ask for an alteration off the lane's
//   direction. Nothing in them asks her to head against the flow or into a separation zone or an
//   inshore zone, so those still count.
#include <string>
#include <vector>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::colregs {

/// The readings' thresholds (the project's choices, above; the first two are the route check's
/// and the planner's tolerances).
struct TrafficSeparationLimits {
  double along_tolerance_rad = units::deg(25.0);
  double crossing_tolerance_rad = units::deg(25.0);
  double side_join_rad = units::deg(45.0);
  double wrong_way_run_s = 180.0;
  double crossing_off_s = 180.0;
  double zone_stay_s = 60.0;
  double scheme_margin_m = units::kNauticalMile_m;
  double near_scheme_s = 300.0;
  /// Rule 10(a)'s window lasts this long past the moment the other ship is past and clear: the
  /// turn back to the lane's direction.
  double after_clear_s = 300.0;
};

/// One failed rule 10 check of the route.
struct TrafficSeparationFault {
  std::string check;    ///< the names above
  std::string rule;     ///< "10(b)(i)", ...
  std::string area_id;  ///< the lane or zone
  double t_s = 0.0;     ///< where it starts (the transit's entry, the run's first state)
  double duration_s = 0.0;
  std::string detail;  ///< what was seen, with numbers
};

/// A time interval, in the route's clock, during which rule 10(a) applies.
struct ExcusedInterval {
  double from_s = 0.0, to_s = 0.0;
  std::string target;  ///< the ship kept out of the way of
};

/// The rule 10 faults of a route (states at increasing times) on the map's schemes, with the
/// intervals of rule 10(a). A map without lanes, separation zones or inshore zones has none.
std::vector<TrafficSeparationFault> judge_traffic_separation(
    const world::Map& map, const Track& route, const std::vector<ExcusedInterval>& excused,
    const TrafficSeparationLimits& limits = {});

}  // namespace dqsd::colregs
