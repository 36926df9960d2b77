// The objective's terms (plan::cost_rate, colregs::rule_cost_rate) integrated along a scenario's
// routes: SST's final route and its planner route (seed 1), grid A*'s sailed track under its own
// problem (as `dqsd bench` measures it: the scenario without encounters, so no COLREGs terms) and
// under SST's problem (the planner's encounters), and any trajectory.csv given (`dqsd plan`'s).
// For one target: the stand-on window (rule 17(a)(i), before the free-to-act point) and the
// stand-on term's course and speed parts there, and whether the reference course and speed, kept
// from the reference point, stay clear of the map.
//
//   cost_breakdown SCENARIO [PLANNING_TIME_S=3] [TARGET_ID=t06] [trajectory.csv ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dqsd/colregs/rule_costs.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/baselines.hpp"
#include "dqsd/plan/guide.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/smooth/final_route.hpp"
using namespace dqsd;
namespace {
std::string target_id = "t06";
struct Terms {
  double time = 0, domain = 0, rudder = 0, rules = 0, routeing = 0, total = 0;
  double cr = 0, na = 0, pt = 0, ca = 0, ps = 0, so = 0;
  std::vector<double> per_target;
};
Terms integrate(const world::World& w, const plan::Problem& p, const plan::Trajectory& tr) {
  const world::Scenario& sc = w.scenario();
  Terms T;
  T.per_target.assign(sc.targets.size(), 0.0);
  std::vector<world::Scenario> without;
  for (std::size_t i = 0; i < sc.targets.size(); ++i) {
    world::Scenario s2 = sc;
    s2.encounters.clear();
    for (const auto& e : sc.encounters)
      if (e.target != i) s2.encounters.push_back(e);
    without.push_back(std::move(s2));
  }
  auto one = [&](const motion::ShipState& s, Terms* r) {
    const plan::CostRate c = plan::cost_rate(w, p, s);
    const colregs::RuleCost rc = colregs::rule_cost_rate(sc, p.colregs, s);
    const double d = s.delta_rad / sc.own.ship.particulars.rudder.max_rad;
    r->time = p.planner.w_time;
    r->rudder = p.planner.w_rudder * d * d;
    r->rules = c.rules;
    r->routeing = c.routeing;
    r->domain = c.rate - r->time - r->rudder - r->rules - r->routeing;
    r->total = c.rate;
    r->cr = rc.collision_risk;
    r->na = rc.not_apparent;
    r->pt = rc.port_turn;
    r->ca = rc.crossing_ahead;
    r->ps = rc.passing_side;
    r->so = rc.stand_on;
    r->per_target.assign(sc.targets.size(), 0.0);
    if (rc.rate > 0)
      for (std::size_t i = 0; i < sc.targets.size(); ++i)
        r->per_target[i] = rc.rate - colregs::rule_cost_rate(without[i], p.colregs, s).rate;
  };
  Terms a, b;
  one(tr.front().state, &a);
  for (std::size_t k = 1; k < tr.size(); ++k) {
    one(tr[k].state, &b);
    const double dt = tr[k].state.t_s - tr[k - 1].state.t_s, h = 0.5 * dt;
    // The trapezoid rule, term by term.
    for (double Terms::*f :
         {&Terms::time, &Terms::domain, &Terms::rudder, &Terms::rules, &Terms::routeing,
          &Terms::total, &Terms::cr, &Terms::na, &Terms::pt, &Terms::ca, &Terms::ps, &Terms::so})
      T.*f += h * (a.*f + b.*f);
    for (std::size_t i = 0; i < T.per_target.size(); ++i)
      T.per_target[i] += h * (a.per_target[i] + b.per_target[i]);
    a = b;
  }
  return T;
}
// The stand-on window of target `id` along a route: when the own ship stands on for it (bit set),
// and the stand-on term's course and speed parts integrated there.
void stand_on_window(const world::World& w, const plan::Problem& p, const plan::Trajectory& tr,
                     const std::string& id) {
  const world::Scenario& sc = w.scenario();
  std::size_t ti = 0;
  for (; ti < sc.targets.size(); ++ti)
    if (sc.targets[ti].id == id) break;
  const world::Encounter* e = nullptr;
  for (const auto& x : sc.encounters)
    if (x.target == ti) e = &x;
  if (!e) return;
  double t0 = -1, t1 = -1, course = 0, speed = 0, maxdev = 0, prev_t = tr.front().state.t_s;
  const double half = 0.5 * p.colregs.stand_on_course_tolerance_rad;
  auto ramp = [](double x, double a, double span) { return std::clamp((x - a) / span, 0.0, 1.0); };
  for (const auto& k : tr) {
    const colregs::RuleCost rc = colregs::rule_cost_rate(sc, p.colregs, k.state);
    const double dt = k.state.t_s - prev_t;
    prev_t = k.state.t_s;
    if (!(rc.standing_on >> ti & 1u)) continue;
    if (t0 < 0) t0 = k.state.t_s;
    t1 = k.state.t_s;
    const double dev = std::remainder(k.state.psi_rad - e->reference_course_rad, 2 * M_PI);
    const double sp = std::hypot(k.state.u_mps, k.state.v_mps);
    maxdev = std::max(maxdev, std::abs(dev));
    course += dt * ramp(std::abs(dev), half, half);
    speed += dt * ramp(std::abs(sp / e->reference_speed_mps - 1.0), 0.0,
                       p.colregs.stand_on_speed_tolerance);
  }
  std::printf(
      "   stand-on window for %s: %.0f-%.0f s (%.0f s), course part %.0f s, speed part %.0f s (x "
      "w_stand_on %.0f = %.0f), largest course deviation %.1f deg\n",
      id.c_str(), t0, t1, t1 - t0, course, speed, p.colregs.w_stand_on,
      p.colregs.w_stand_on * (course + speed), maxdev * 180 / M_PI);
}
void print(const char* name, const world::World& w, const plan::Problem& p,
           const plan::Trajectory& tr) {
  const Terms T = integrate(w, p, tr);
  const plan::VerifyResult m = plan::measure(w, p, tr, plan::dense_check_spacing_m(w.scenario()));
  std::printf(
      "%s: measure cost %.0f (rules %.0f); all knots: total %.0f = time %.0f + domain %.0f + "
      "rudder %.0f + rules %.0f + routeing %.0f\n",
      name, m.cost, m.rule_cost, T.total, T.time, T.domain, T.rudder, T.rules, T.routeing);
  std::printf(
      "   rule term integrals (unweighted or as stored, s): collision_risk %.1f not_apparent %.1f "
      "port_turn %.1f crossing_ahead %.1f passing_side %.1f stand_on %.1f\n",
      T.cr, T.na, T.pt, T.ca, T.ps, T.so);
  for (std::size_t i = 0; i < T.per_target.size(); ++i)
    if (std::abs(T.per_target[i]) > 1.0)
      std::printf("   rules with target %s: %.0f\n", w.scenario().targets[i].id.c_str(),
                  T.per_target[i]);
  stand_on_window(w, p, tr, target_id);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(
        stderr,
        "usage: cost_breakdown SCENARIO [PLANNING_TIME_S] [TARGET_ID] [trajectory.csv ...]\n");
    return 2;
  }
  const std::string path = argv[1];
  const double t = argc > 2 ? std::stod(argv[2]) : 3.0;
  target_id = argc > 3 ? argv[3] : "t06";
  smooth::Problem base = io::read_scenario(path);
  base.planner.seed = 1;
  smooth::Problem s1 = base;
  s1.planner.name = "sst";
  const smooth::FinalRoute a = smooth::plan_final_route(s1, smooth::deadline_for(s1, t));
  const plan::BaselineResult gb = plan::plan_grid_astar(base);
  const world::World gw(base);
  std::printf(
      "sst cost %.0f (planner %.0f), grid-astar cost %.0f, encounters in grid's problem %zu, in "
      "sst's %zu\n",
      a.cost(), a.plan.cost, gb.plan.cost, base.encounters.size(), a.problem->encounters.size());
  print("sst final, sst's problem", *a.world, *a.problem, a.route());
  print("sst planner route, sst's problem", *a.world, *a.problem, a.plan.trajectory);
  // The chart-wide guide sailed by the autopilot at the service speed (the planner's first route).
  const plan::GuideResult guide = plan::chart_guide(base);
  if (guide.found) {
    const plan::Trajectory gt = plan::to_trajectory(plan::sail_waypoints(
        base, plan::start_state(base), guide.waypoints_W, plan::SailModel::own_model));
    print("the guide sailed, sst's problem", *a.world, *a.problem, gt);
  }
  print("grid-astar, grid's problem", gw, base, gb.plan.trajectory);
  print("grid-astar, sst's problem", *a.world, *a.problem, gb.plan.trajectory);
  for (int i = 4; i < argc; ++i) {
    // trajectory.csv:
    // t_s,lat,lon,x_m,y_m,heading_deg,speed_kn,sway_mps,yaw_rate_deg_s,rudder_deg,...
    plan::Trajectory tr;
    std::FILE* f = std::fopen(argv[i], "r");
    char line[4096];
    if (!f || !std::fgets(line, sizeof line, f)) {
      std::fprintf(stderr, "cannot read %s\n", argv[i]);
      return 1;
    }
    while (std::fgets(line, sizeof line, f)) {
      double v[10];
      char* q = line;
      for (int j = 0; j < 10; ++j) {
        v[j] = std::strtod(q, &q);
        ++q;
      }
      motion::ShipState x;
      x.t_s = v[0];
      x.x_W_m = v[3];
      x.y_W_m = v[4];
      x.psi_rad = v[5] * M_PI / 180;
      x.u_mps = v[6] * 1852.0 / 3600;
      x.v_mps = v[7];
      x.r_radps = v[8] * M_PI / 180;
      x.delta_rad = v[9] * M_PI / 180;
      tr.push_back({x, 0.0});
    }
    std::fclose(f);
    print(argv[i], *a.world, *a.problem, tr);
  }
  const auto& sc = a.world->scenario();
  // Course and speed kept for t06: straight from the reference point on the reference course at the
  // reference speed; the first contact and the least clearance to areas along it.
  for (const auto& e : sc.encounters)
    if (sc.targets[e.target].id == target_id) {
      double least = 1e18;
      std::string id;
      double hit = -1;
      for (double s = 0; s < 6000; s += 10) {
        world::OwnPose pose;
        pose.p_W = {
            e.reference_x_W_m + e.reference_speed_mps * s * std::cos(e.reference_course_rad),
            e.reference_y_W_m + e.reference_speed_mps * s * std::sin(e.reference_course_rad)};
        pose.psi_rad = e.reference_course_rad;
        pose.speed_mps = e.reference_speed_mps;
        pose.t_s = e.reference_time_s + s;
        if (hit < 0 && plan::exact_contact(*a.world, pose, &id)) {
          hit = s;
          std::printf(
              "%s course and speed kept from (%.0f, %.0f) at %.0f s: contact with %s after %.0f s "
              "(%.0f m)\n",
              target_id.c_str(), e.reference_x_W_m, e.reference_y_W_m, e.reference_time_s,
              id.c_str(), s, s * e.reference_speed_mps);
        }
        if (hit < 0) least = std::min(least, plan::exact_clearance_m(*a.world, pose));
      }
      std::printf("   least clearance before that %.0f m\n", least);
    }
  for (const auto& e : sc.encounters)
    if (e.in_range)
      std::printf("sst encounter %s situation %d t_act %.0f ref course %.1f deg speed %.2f\n",
                  sc.targets[e.target].id.c_str(), int(e.situation), e.t_activation_s,
                  e.reference_course_rad * 57.2958, e.reference_speed_mps);
}
