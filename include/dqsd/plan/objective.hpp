#pragma once
// The planner's objective, written once (docs/design.md §9): the cost rate at a state, which the
// OMPL objective, the dense re-check (verify, measure), the smoother and the benchmark all call.
//
//   cost = ∫ (w_time + w_domain · Σ intrusion degrees + w_rudder · (δ/δ_max)² + COLREGs terms
//             + w_time · routeing terms) dt
//
// The COLREGs terms (colregs/rule_costs.hpp) refer to the scenario's encounters, which the
// planner classifies along its guide; a scenario without encounters has none. The domain term
// leaves out a target the own ship stands on for before the rule 17(a)(ii) point (rule 17(a)(i):
// keep course and speed; the other ship is to keep clear of the domain).
//
// The routeing terms (colregs/routeing_rules.hpp: rules 9 and 10 in lanes, separation zones,
// fairways) are seconds of passage per second, hence scaled by w_time; a map without routeing
// objects has none. Unlike the COLREGs terms they stay in the planner's ranking of routes (they
// are part of the passage's price, not rates that a snaking route could undercut). Rule 10(a):
// while a give-way encounter is open (colregs::RuleCost::giving_way), a heading out of a lane's
// general direction (but not against its traffic) pays no rule 10(b)(i) rate: the scheme does not
// relieve the ship of the substantial alteration rules 8 and 13-19 ask.
//
// δ is the actual rudder angle (the state's). The own DQSD is evaluated with δ₀ = the navigator's
// evasive rudder (PlannerOptions::evasive_rudder_rad, docs/design.md §5.5), never the rudder of the
// moment: a domain that shrank as 1/δ whenever the ship turned would make snakes cheap.
#include "dqsd/motion/ship_state.hpp"
#include "dqsd/plan/problem.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan {

/// The pose at which the objective evaluates the domains: δ₀ is the evasive rudder.
world::OwnPose objective_pose(const PlannerOptions& planner, const motion::ShipState& s);

struct CostRate {
  double rate = 0.0;  ///< cost per second
  double sum_of_degrees = 0.0;
  double max_degree = 0.0;
  double rules = 0.0;     ///< the COLREGs terms' share of the rate
  double routeing = 0.0;  ///< the rule 9 and 10 terms' share of the rate
};

/// The cost rate at a state (per second of the route), with the weights of `options` (its
/// planner's and COLREGs options) in the world's situation.
CostRate cost_rate(const world::World& world, const Problem& options, const motion::ShipState& s);

}  // namespace dqsd::plan
