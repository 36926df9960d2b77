#include "dqsd/sim/simulate.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dqsd/domain/polygon.hpp"
#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::sim {
namespace {

/// The budget and deadline of every plan of the loop (SimulationOptions::iterations).
struct Budget {
  int iterations = 0;
  double deadline_s = 0.0;
};

Budget budget(const plan::Problem& sc, const SimulationOptions& o) {
  Budget b;
  b.deadline_s = o.deadline_s.value_or(sc.planner.time_s);
  if (o.iterations > 0) {
    b.iterations = o.iterations;
  } else if (o.deadline_s) {
    b.iterations = 0;
  } else if (sc.planner.iterations > 0) {
    b.iterations = sc.planner.iterations;
  } else {
    b.iterations = kDefaultIterations;
  }
  return b;
}

void check_options(const SimulationOptions& o) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.replan_interval_s))
    throw std::invalid_argument("replan_interval_s = " + std::to_string(o.replan_interval_s) +
                                ": must be > 0 s");
  if (!positive(o.step_s) || o.step_s > o.replan_interval_s)
    throw std::invalid_argument("step_s = " + std::to_string(o.step_s) +
                                ": must be > 0 s and at most the replan interval");
  if (o.deadline_s && !positive(*o.deadline_s))
    throw std::invalid_argument("deadline_s = " + std::to_string(*o.deadline_s) +
                                ": must be > 0 s");
  if (o.time_limit_s && !positive(*o.time_limit_s))
    throw std::invalid_argument("time_limit_s = " + std::to_string(*o.time_limit_s) +
                                ": must be > 0 s");
  if (o.iterations < 0)
    throw std::invalid_argument("iterations = " + std::to_string(o.iterations) + ": must be >= 0");
}

Eigen::Vector2d position(const motion::ShipState& s) {
  return {s.x_W_m, s.y_W_m};
}

/// The waypoints a plan gives the autopilot: its course-control waypoints, else its knots thinned
/// to a ship length; none without a route.
std::vector<Eigen::Vector2d> plan_waypoints(const plan::PlanResult& r, double length_m) {
  const bool route =
      r.status == plan::PlanStatus::exact || r.status == plan::PlanStatus::approximate;
  if (!route) return {};
  if (r.waypoints_W.size() >= 2) return r.waypoints_W;
  std::vector<Eigen::Vector2d> wp = plan::route_waypoints(r.trajectory, length_m);
  return wp.size() >= 2 ? wp : std::vector<Eigen::Vector2d>{};
}

/// The loop's state between plans.
class Loop {
 public:
  Loop(const plan::Problem& sc, const SimulationOptions& o, SimulationResult& out)
      : sc_(sc),
        o_(o),
        out_(out),
        mmg_params_(motion::MmgParameters::kvlcc2()),
        loop_(plan::closed_loop_for(sc, sc.planner, sc.own.speed_mps)) {
    // The engine orders the plans may give (plan/closed_loop: full, 3/4, 1/2 ahead; the first is
    // the service speed): the MMG propeller at the revolutions that hold each speed on a straight
    // course.
    for (double u : loop_.speed_orders_mps)
      mmg_at_speed_.emplace_back(mmg_params_,
                                 motion::MmgModel::propeller_for_speed(mmg_params_, u));
    loop_.plant = [this](const motion::ShipState& x, double order, std::optional<double> speed,
                         double period_s) { return sail_period(x, order, speed, period_s); };
    for (const world::TargetShip& t : sc.targets) movers_.emplace_back(t, sc.colregs);
    least_.assign(sc.targets.size(), {std::numeric_limits<double>::infinity(), 0.0});
    const auto& part = sc.own.ship.particulars;
    own_hull_B_ = domain::hull_rectangle(part.length_m, part.beam_m);
    for (const world::TargetShip& t : sc.targets)
      target_hulls_B_.push_back(domain::hull_rectangle(t.length_m, t.beam_m));
  }

  std::vector<world::TargetShip> observed() const {
    std::vector<world::TargetShip> v;
    for (const TargetMover& m : movers_) v.push_back(m.as_observed());
    return v;
  }

  /// Records a plan and takes its waypoints if it has a route.
  void adopt(const plan::PlanResult& r, const std::vector<world::TargetShip>& traffic, double t_s,
             const motion::ShipState& now) {
    PlanRecord rec;
    rec.t_s = t_s;
    rec.status = r.status;
    rec.planning_time_s = r.planning_time_s;
    const std::vector<Eigen::Vector2d> wp = plan_waypoints(r, sc_.own.ship.particulars.length_m);
    rec.adopted = !wp.empty();
    rec.waypoints_W = wp;
    rec.trajectory = r.trajectory;
    for (const world::TargetShip& t : traffic) {
      rec.sides.push_back(rec.adopted
                              ? passing_side(r.trajectory, t, sc_.colregs.activation_range_m)
                              : PassingSide::none);
    }
    if (rec.adopted) {
      waypoints_ = wp;
      leg_speeds_ =
          wp.size() == r.leg_speeds_mps.size() + 1 ? r.leg_speeds_mps : std::vector<double>{};
      first_leg_m_ = r.waypoints_W.size() >= 2 ? r.first_leg_m : 0.0;
    } else {
      out_.diagnostics.push_back("t = " + std::to_string(t_s) + " s: " + plan::to_string(r.status) +
                                 (waypoints_.empty() ? ", steering straight for the goal"
                                                     : ", keeping the previous waypoints"));
      if (waypoints_.empty()) {
        waypoints_ = {position(now), sc_.goal.p_W};
        leg_speeds_.clear();
        first_leg_m_ = 0.0;
      } else {
        plan::RemainingLegs left =
            plan::remaining_legs(waypoints_, leg_speeds_, position(now), first_leg_m_);
        waypoints_ = std::move(left.waypoints_W);
        leg_speeds_ = std::move(left.leg_speeds_mps);
        first_leg_m_ = left.first_leg_m;
      }
    }
    out_.plans.push_back(std::move(rec));
  }

  /// Sails from `s` until t_end (or the goal, a contact, the end of the waypoints); returns the
  /// last state. The plan's legs and speed orders are sailed as the planner sails them (the
  /// line-of-sight course orders and wheel-over points of plan::course_orders_along, the heading
  /// autopilot), but the orders drive the MMG ship (sail_period). The targets move along.
  motion::ShipState sail(const motion::ShipState& s, double t_end) {
    last_ = s;
    t_end_ = t_end;
    interrupted_ = false;
    if (waypoints_.size() < 2) waypoints_ = {position(s), sc_.goal.p_W};
    const double L = sc_.own.ship.particulars.length_m;
    const double stop = t_end - 1e-9;
    plan::course_orders_along(loop_, s, waypoints_, sc_.goal, L, leg_speeds_, {}, stop,
                              first_leg_m_);
    if (!finished_ && !interrupted_ && last_.t_s < stop) {
      // The legs ended, or could not be followed, before t_end: straight for the goal.
      waypoints_ = {position(last_), sc_.goal.p_W};
      leg_speeds_.clear();
      first_leg_m_ = 0.0;
      plan::course_orders_along(loop_, last_, waypoints_, sc_.goal, L, {}, {}, stop);
      if (!finished_ && last_.t_s < stop) finished_ = true;  // cannot move on
    }
    return last_;
  }

  /// One autopilot period on the MMG ship (the engine at the speed order's revolutions), in the
  /// simulator's integration steps; each step's state is added (the targets move with it). After
  /// the run has finished the ship is held where it is, so the orders stop; a period is cut at
  /// the end of the present sail().
  motion::ShipState sail_period(const motion::ShipState& x, double order,
                                std::optional<double> speed, double period_s) {
    if (finished_ || interrupted_) {
      motion::ShipState held = x;
      held.t_s = std::numeric_limits<double>::infinity();  // ends course_orders_along at once
      return held;
    }
    const motion::MmgModel* m = &mmg_at_speed_[loop_.speed_order_index(speed)];
    motion::ShipState st = x;
    const double t_end = std::min(x.t_s + period_s, t_end_);  // a period cut at the replan
    while (st.t_s < t_end - 1e-9 && !finished_) {
      st = m->rk4_step(st, order, std::min(o_.step_s, t_end - st.t_s));
      add(st);
      last_ = st;
      if (target_manoeuvred()) {
        interrupted_ = true;  // replan from here (SimulationOptions::replan_on_manoeuvre)
        break;
      }
    }
    return st;
  }

  /// Whether a target's course or speed now is off the ones seen at the last plan by more than
  /// the options' manoeuvre thresholds.
  bool target_manoeuvred() const {
    if (!o_.replan_on_manoeuvre) return false;
    for (std::size_t i = 0; i < movers_.size() && i < seen_at_plan_.size(); ++i) {
      const world::TargetPose now = movers_[i].pose(), then = seen_at_plan_[i];
      const double dpsi = std::abs(std::remainder(now.psi_rad - then.psi_rad, 2.0 * units::kPi));
      const double dv = std::abs(now.speed_mps - then.speed_mps);
      if (dpsi > o_.manoeuvre_course_rad ||
          dv > std::max(0.5, o_.manoeuvre_speed * std::max(now.speed_mps, then.speed_mps)))
        return true;
    }
    return false;
  }

  /// The targets' poses as the last plan saw them.
  void remember_targets() {
    seen_at_plan_.clear();
    for (const TargetMover& m : movers_) seen_at_plan_.push_back(m.pose());
  }

  bool interrupted() const { return interrupted_; }

  /// One sailed state: the targets move to its time (seeing the own ship's previous state), then
  /// the distances, contacts and the goal are checked.
  void add(const motion::ShipState& s) {
    if (out_.own_track.empty()) {
      out_.own_track.push_back(s);
      return;
    }
    const motion::ShipState& prev = out_.own_track.back();
    for (TargetMover& m : movers_) m.step(prev, s.t_s - prev.t_s);
    out_.own_track.push_back(s);
    const Eigen::Vector2d p = position(s);
    const domain::Polygon own_hull = domain::to_world(own_hull_B_, p, s.psi_rad);
    for (std::size_t i = 0; i < movers_.size(); ++i) {
      const world::TargetPose tp = movers_[i].pose();
      const double d = (tp.p_W - p).norm();
      if (d < least_[i].first) least_[i] = {d, s.t_s};
      const double reach = 0.5 * (sc_.own.ship.particulars.length_m + sc_.targets[i].length_m);
      if (d <= reach && world::rings_overlap(
                            own_hull, domain::to_world(target_hulls_B_[i], tp.p_W, tp.psi_rad))) {
        contact(s.t_s, sc_.targets[i].id);
      }
    }
    // The chart every 10 steps (a ship length takes well over 10 steps at sea speeds).
    if (++since_chart_check_ >= 10) {
      since_chart_check_ = 0;
      for (const world::MapPolygon& a : sc_.map.polygons) {
        if (world::overlaps(own_hull, a)) contact(s.t_s, a.id);
      }
    }
    if ((p - sc_.goal.p_W).norm() <= sc_.goal.radius_m) {
      out_.status = SimulationStatus::reached_goal;
      finished_ = true;
    }
  }

  void contact(double t_s, const std::string& with) {
    if (out_.contact) return;
    out_.contact = Contact{t_s, with};
    out_.status = SimulationStatus::contact;
    finished_ = true;
  }

  bool finished() const { return finished_; }
  const std::vector<TargetMover>& movers() const { return movers_; }
  const std::vector<std::pair<double, double>>& least() const { return least_; }

 private:
  const plan::Problem& sc_;
  const SimulationOptions& o_;
  SimulationResult& out_;
  motion::MmgParameters mmg_params_;
  std::vector<motion::MmgModel> mmg_at_speed_;  ///< one per loop_.speed_orders_mps
  plan::ClosedLoop loop_;  ///< the planner's autopilot and wheel-over, driving the MMG ship
  motion::ShipState last_;
  double t_end_ = 0.0;  ///< where the present sail() ends
  std::vector<TargetMover> movers_;
  std::vector<std::pair<double, double>> least_;  ///< per target: distance, time
  std::vector<world::TargetPose> seen_at_plan_;   ///< remember_targets()
  bool interrupted_ = false;  ///< the present sail() stopped for a target's manoeuvre
  domain::Polygon own_hull_B_;
  std::vector<domain::Polygon> target_hulls_B_;
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> leg_speeds_;  ///< one per leg of waypoints_, or none (the service speed)
  double first_leg_m_ = 0.0;        ///< plan::PlanResult::first_leg_m of waypoints_
  int since_chart_check_ = 0;
  bool finished_ = false;
};

}  // namespace

const char* to_string(SimulationStatus s) {
  switch (s) {
    case SimulationStatus::reached_goal:
      return "reached_goal";
    case SimulationStatus::time_limit:
      return "time_limit";
    case SimulationStatus::contact:
      return "contact";
  }
  return "?";
}

const char* to_string(PlannerShip s) {
  return s == PlannerShip::sailed ? "sailed" : "scenario";
}

SimulationResult simulate(const plan::Problem& scenario, const SimulationOptions& o) {
  check_options(o);
  const auto wall_start = std::chrono::steady_clock::now();
  plan::Problem sc = scenario;
  if (o.seed) sc.planner.seed = *o.seed;
  if (o.planner_ship == PlannerShip::sailed) {
    // The hull sailed (Loop's MMG model) at the scenario's speed, as the planner's own ship.
    const motion::MmgParameters p = motion::MmgParameters::kvlcc2();
    sc.own.ship = motion::MmgModel(p, motion::MmgModel::propeller_for_speed(p, sc.own.speed_mps))
                      .linearised_ship(sc.own.speed_mps);
  }
  const Budget b = budget(sc, o);
  sc.planner.iterations = b.iterations;

  SimulationResult out;
  out.seed = sc.planner.seed;
  out.iterations = b.iterations;
  if (b.iterations == 0) out.deadline_s = b.deadline_s;
  out.replan_interval_s = o.replan_interval_s;
  out.planner_ship = o.planner_ship;
  const double straight_m = std::max((sc.goal.p_W - sc.own.start_W).norm() - sc.goal.radius_m, 0.0);
  out.straight_time_s = straight_m / sc.own.speed_mps;
  out.time_limit_s = o.time_limit_s.value_or(3.0 * std::max(out.straight_time_s, o.step_s));

  Loop loop(sc, o, out);
  motion::ShipState s;
  s.x_W_m = sc.own.start_W.x();
  s.y_W_m = sc.own.start_W.y();
  s.psi_rad = sc.own.heading_rad;
  s.u_mps = sc.own.speed_mps;
  loop.add(s);

  // The planner sees the targets as observed (course and speed now), never their behaviours.
  plan::Problem planning = sc;
  planning.targets = loop.observed();
  plan::Planner planner(planning);
  loop.adopt(planner.plan(b.deadline_s), planning.targets, 0.0, s);
  loop.remember_targets();
  while (!loop.finished() && s.t_s < out.time_limit_s - 1e-9) {
    const double t_end = std::min(s.t_s + o.replan_interval_s, out.time_limit_s);
    s = loop.sail(s, t_end);
    if (loop.finished() || s.t_s >= out.time_limit_s - 1e-9) break;
    if (loop.interrupted()) ++out.manoeuvre_replans;
    const std::vector<world::TargetShip> traffic = loop.observed();
    loop.adopt(planner.replan(s, traffic, b.deadline_s), traffic, s.t_s, s);
    loop.remember_targets();
  }

  // What really happened: the targets' actual tracks, and the evaluation against them.
  out.actual = scenario;
  out.actual.own.ship = sc.own.ship;
  out.actual.planner.seed = sc.planner.seed;
  for (std::size_t i = 0; i < loop.movers().size(); ++i) {
    const TargetMover& m = loop.movers()[i];
    out.actual.targets[i].track = m.track();
    TargetReport rep;
    rep.id = m.target().id;
    rep.behaviour = m.target().behaviour.kind;
    rep.least_distance_m = loop.least()[i].first;
    rep.least_distance_time_s = loop.least()[i].second;
    rep.give_way_situation = m.give_way_situation();
    rep.altered_at_s = m.altered_at_s();
    rep.returned_at_s = m.returned_at_s();
    std::vector<PassingSide> sides;
    for (const PlanRecord& p : out.plans) sides.push_back(p.sides[i]);
    rep.passing_side_changes = side_changes(sides);
    out.passing_side_changes += rep.passing_side_changes;
    if (!out.least_distance_m || rep.least_distance_m < *out.least_distance_m)
      out.least_distance_m = rep.least_distance_m;
    out.targets.push_back(rep);
  }
  out.evaluation = colregs::evaluate(out.actual, out.actual.colregs, out.own_track);
  out.replans = static_cast<int>(out.plans.size()) - 1;
  out.passage_time_s = out.own_track.back().t_s - out.own_track.front().t_s;
  out.passage_ratio = out.straight_time_s > 0.0 ? out.passage_time_s / out.straight_time_s : 0.0;
  out.course_reversals = course_reversals(out.own_track);
  std::vector<Eigen::Vector2d> path;
  for (const motion::ShipState& st : out.own_track) {
    if (path.empty() || (position(st) - path.back()).norm() >= sc.own.ship.particulars.length_m)
      path.push_back(position(st));
  }
  out.turn_direction_changes =
      plan::route_quality(path, sc.own.ship.particulars.length_m).course_reversals;
  out.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace dqsd::sim
