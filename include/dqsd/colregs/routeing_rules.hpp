#pragma once
// Rules 9 and 10 as per-second terms of the planner's one objective (issue #29 items 2 and 3;
// plan/objective.hpp adds them). The "shall" parts of the rules are priced high, the "as far as
// practicable" parts low, against w_time = 1 per second of passage:
//
// - rule 10(b)(i), in a lane proceed in its general direction of traffic: a heading inside a
//   directed lane (or one-way fairway, deep-water route, track) more than the along tolerance off
//   its orientation, and not crossing, costs `wrong_way`. Joining or leaving from the side at a
//   small angle (10(b)(iii)) is along; at a larger one the water inside the lane is wrong way.
// - rule 10(b)(ii) and 10(e), keep out of a separation zone except to cross: `separation_zone`
//   while in it not crossing. A lane without ORIENT may only be crossed (issue #29 bad input):
//   `wrong_way` while in it not crossing.
// - rule 10(c), cross on a heading as nearly as practicable at right angles: while crossing (the
//   heading 90° ± the crossing tolerance to the area's axis), `crossing_angle` · (deviation from
//   90° / tolerance)²; rule 9 is read the same way for fairways (issue #29: "cross a fairway at a
//   right angle").
// - rule 10(d), inshore traffic zones: `inshore_zone` while in one, unless the goal lies in it
//   (10(d)(ii): to or from a place within the zone).
// - "take care" in precautionary areas (IMO res. A.572(14), General Provisions on Ships'
//   Routeing, 2.1.12: "navigate with particular caution"): `precautionary` while in one, so a
//   route spends no more time there than it needs.
// - rule 9(a), keep as near the starboard outer limit of a fairway as is safe: in a two-way
//   fairway, along its axis (either way), `port_half` while on the half to port of the centreline
//   for the direction sailed; a heading neither along nor crossing costs `oblique`.
// - rule 10(h), a vessel not using a traffic separation scheme shall avoid it by as wide a margin
//   as is practicable: outside every lane and separation zone, within `scheme_margin_m` of one
//   and beside it (not beyond its ends), on a heading along its axis either way, `near_scheme`.
//   A ship that leaves a lane to give way (rule 10(a)) and sails on beside it pays it, one that
//   comes back into the lane or keeps the margin does not; crossing toward a scheme, or leaving
//   or joining it at its ends, does not.
//
// The geometry (the along and crossing tolerances of 25°, the axis of an area without an
// orientation, the centreline through the centroid) is that of the route check
// (colregs/route_check.hpp), so the planner pays for what the check reports.
#include <Eigen/Core>

#include "dqsd/units.hpp"
#include "dqsd/world/routeing_index.hpp"

namespace dqsd::colregs {

/// Rates per second (w_time = 1 is the price of one second of passage). The project's choices:
/// the "shall" terms (wrong way, separation zone) cost 100 s of passage per second, so that nine
/// seconds of them outweigh a failed COLREGs check (15 min, colregs.failed_check_min) in the
/// ranking: in practice constraints, yet a route that cannot keep them (no lawful way) is still
/// found and reported by the route check. At 10 and 30 the Gibraltar scenario left its lane at 31°
/// to avoid a smaller alteration for an overtaking (a failed rule 8(b) check). The "practicable"
/// terms cost a few seconds per second.
struct RouteingWeights {
  double wrong_way = 100.0;
  double separation_zone = 100.0;
  double crossing_angle = 1.0;
  double inshore_zone = 5.0;
  double precautionary = 0.25;
  double port_half = 3.0;
  double oblique = 3.0;
  double near_scheme = 3.0;
  /// Rule 10(h)'s "as wide a margin as is practicable", the project's choice: one nautical mile,
  /// the open sea's safe passing distance (colregs/options.hpp), from the lanes' traffic.
  double scheme_margin_m = units::kNauticalMile_m;
  double along_tolerance_rad = units::deg(25.0);
  double crossing_tolerance_rad = units::deg(25.0);
};

/// The terms at a position and heading (true, from north), broken down.
struct RouteingRate {
  double rate = 0.0;  ///< the sum, per second
  double wrong_way = 0.0, separation_zone = 0.0, crossing_angle = 0.0, inshore_zone = 0.0,
         precautionary = 0.0, port_half = 0.0, oblique = 0.0, near_scheme = 0.0;
};

RouteingRate routeing_rate(const world::RouteingIndex& index, const Eigen::Vector2d& p_W,
                           double psi_rad, const Eigen::Vector2d& goal_W,
                           const RouteingWeights& w = {});

/// The one part of rule 10(b)(i) the planner's search treats as a hard constraint: inside a lane
/// with a direction (or a one-way fairway, deep-water route, track), a heading more than 90° plus
/// the along tolerance (115°) off it, i.e. against the flow rather than across or along it. The
/// OMPL validity checker rejects such states (src/plan/ompl_problem.cpp); the band between (25° to
/// 65°, and beyond the crossing band) is priced, not refused, since every turn inside a lane to
/// cross it or to leave it sweeps through it.
bool against_traffic(const world::RouteingIndex& index, const Eigen::Vector2d& p_W, double psi_rad,
                     const RouteingWeights& w = {});

}  // namespace dqsd::colregs
