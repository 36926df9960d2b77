#pragma once
// Rule 19 (conduct of vessels in restricted visibility): where it applies. The own ship is in
// restricted visibility where the scenario's circumstances put its visibility ω₁ below
// ColregsOptions::restricted_visibility_below; a ship it meets there is taken as detected by radar
// alone (not in sight), so rules 11-18 give way to rule 19: no stand-on or give-way ship.
#include "dqsd/colregs/options.hpp"
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/world/encounter.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::colregs {

/// Whether the own ship at state `own` is in restricted visibility (rule 3(l)) by the scenario's
/// condition field (its base values, schedule and zones).
bool in_restricted_visibility(const world::Scenario& sc, const ColregsOptions& o,
                              const motion::ShipState& own);

/// An encounter classified in sight (classify) made a rule 19 one when the own ship was in
/// restricted visibility where and when it was classified (its reference state): the situation
/// becomes restricted_visibility, own_overtaking remembers an overtaking geometry (rule 19(d)(i)'s
/// exception). Encounters without risk (none) are left as they are.
void apply_restricted_visibility(const world::Scenario& sc, const ColregsOptions& o,
                                 world::Encounter* e);

}  // namespace dqsd::colregs
