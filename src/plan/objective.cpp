#include "dqsd/plan/objective.hpp"

#include <algorithm>

#include "dqsd/colregs/routeing_rules.hpp"
#include "dqsd/colregs/rule_costs.hpp"

namespace dqsd::plan {

world::OwnPose objective_pose(const PlannerOptions& planner, const motion::ShipState& s) {
  return {{s.x_W_m, s.y_W_m}, s.psi_rad, s.u_mps, planner.evasive_rudder_rad, s.t_s};
}

CostRate cost_rate(const world::World& world, const Problem& options, const motion::ShipState& s) {
  const world::Scenario& sc = world.scenario();
  const PlannerOptions& w = options.planner;
  CostRate c;
  c.rate = w.w_time;
  const colregs::RuleCost rules = colregs::rule_cost_rate(sc, options.colregs, s);
  if (w.w_domain > 0.0) {
    const world::IntrusionReport rep = world.intrusions(objective_pose(w, s));
    c.sum_of_degrees = rep.sum_of_degrees();
    c.max_degree = rep.max_degree();
    double counted = c.sum_of_degrees;
    if (rules.standing_on != 0) {  // targets the own ship stands on for (colregs/rule_costs.hpp)
      for (const world::Intrusion& i : rep.intrusions) {
        if (i.kind == world::IntrusionKind::area_in_own_domain) continue;
        for (std::size_t t = 0; t < sc.targets.size() && t < 64; ++t) {
          if ((rules.standing_on >> t & 1u) && sc.targets[t].id == i.id) counted -= i.degree;
        }
      }
    }
    c.rate += w.w_domain * std::max(0.0, counted);
  }
  const double d = s.delta_rad / sc.own.ship.particulars.rudder.max_rad;
  c.rate += w.w_rudder * d * d;
  c.rules = rules.rate;
  c.rate += c.rules;
  if (!world.routeing().empty()) {
    const colregs::RouteingRate r =
        colregs::routeing_rate(world.routeing(), {s.x_W_m, s.y_W_m}, s.psi_rad, sc.goal.p_W);
    // Rule 10(a): the lane's general direction gives way to the action rules 8 and 13-19 demand
    // while a give-way encounter is open (RuleCost::giving_way). Against the traffic
    // (routeing_rules.hpp, against_traffic: refused by the search) and in a separation zone the
    // rates stay.
    const bool excused = rules.giving_way && r.wrong_way > 0.0 &&
                         !colregs::against_traffic(world.routeing(), {s.x_W_m, s.y_W_m}, s.psi_rad);
    c.routeing = w.w_time * (excused ? r.rate - r.wrong_way : r.rate);
    c.rate += c.routeing;
  }
  return c;
}

}  // namespace dqsd::plan
