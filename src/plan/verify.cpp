#include "dqsd/plan/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "dqsd/motion/propagate.hpp"
#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::plan {
namespace {

struct Box {
  Eigen::Vector2d lo, hi;
};

Box box_of(const domain::Polygon& p) {
  Box b{Eigen::Vector2d(INFINITY, INFINITY), Eigen::Vector2d(-INFINITY, -INFINITY)};
  for (const auto& q : p) {
    b.lo = b.lo.cwiseMin(q);
    b.hi = b.hi.cwiseMax(q);
  }
  return b;
}

double box_gap(const Box& a, const Box& b) {
  const double dx = std::max({0.0, a.lo.x() - b.hi.x(), b.lo.x() - a.hi.x()});
  const double dy = std::max({0.0, a.lo.y() - b.hi.y(), b.lo.y() - a.hi.y()});
  return std::sqrt(dx * dx + dy * dy);  // not hypot: no overflow to guard against, and hot
}

}  // namespace

motion::ShipState start_state(const world::Scenario& sc) {
  motion::ShipState s;
  s.x_W_m = sc.own.start_W.x();
  s.y_W_m = sc.own.start_W.y();
  s.psi_rad = sc.own.heading_rad;
  s.u_mps = sc.own.speed_mps;
  return s;
}

motion::SwayYawModel own_model(const world::Scenario& s, double speed_mps) {
  return motion::SwayYawModel::of(s.own.ship, speed_mps, motion::SurgeMode::free);
}

/// The exact contact and clearance tests of the re-check, with the areas' bounding boxes computed
/// once per route rather than at every state, the targets' poses once per state, and each
/// target's exact polygon test only where the hulls' bounding circles (rectangles about midships:
/// radius half the diagonal) allow contact or a distance below the least so far.
class ExactChecks {
 public:
  explicit ExactChecks(const world::World& world) : world_(world) {
    const world::Scenario& sc = world.scenario();
    for (const auto& area : sc.map.polygons) boxes_.push_back(box_of(area.outer));
    own_radius_m_ =
        0.5 * std::hypot(sc.own.ship.particulars.length_m, sc.own.ship.particulars.beam_m);
  }

  bool contact(const world::OwnPose& pose, std::string* id) const {
    const domain::Polygon hull = world_.own_hull_W(pose.p_W, pose.psi_rad);
    const Box hb = box_of(hull);
    const auto& areas = world_.scenario().map.polygons;
    for (std::size_t a = 0; a < areas.size(); ++a) {
      if (box_gap(hb, boxes_[a]) > 0.0) continue;
      if (world::overlaps(hull, areas[a])) {
        if (id) *id = areas[a].id;
        return true;
      }
    }
    const std::vector<world::TargetPose>& poses = targets_at(pose.t_s);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (circle_gap_m(pose, poses[i], i) > 0.0) continue;
      if (world::rings_overlap(hull, world_.target_hull_W(i, poses[i]))) {
        if (id) *id = world_.scenario().targets[i].id;
        return true;
      }
    }
    return false;
  }

  double clearance_m(const world::OwnPose& pose) const {
    const domain::Polygon hull = world_.own_hull_W(pose.p_W, pose.psi_rad);
    const Box hb = box_of(hull);
    const auto& areas = world_.scenario().map.polygons;
    // The area with the nearest box first: its distance bounds the rest, most of which are then
    // skipped by their box gaps (lower bounds). The least distance is the same in any order.
    std::size_t nearest = 0;
    double nearest_gap = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < areas.size(); ++a) {
      const double g = box_gap(hb, boxes_[a]);
      if (g < nearest_gap) nearest_gap = g, nearest = a;
    }
    double best = areas.empty() ? std::numeric_limits<double>::infinity()
                                : world::distance(hull, areas[nearest]);
    for (std::size_t a = 0; a < areas.size(); ++a) {
      if (a == nearest || box_gap(hb, boxes_[a]) >= best) continue;
      best = std::min(best, world::distance(hull, areas[a]));
    }
    const std::vector<world::TargetPose>& poses = targets_at(pose.t_s);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (circle_gap_m(pose, poses[i], i) >= best) continue;  // a lower bound of the distance
      best = std::min(best, world::distance(hull, world_.target_hull_W(i, poses[i])));
    }
    return best;
  }

 private:
  /// The gap between the own hull's and target i's bounding circles (negative: they overlap).
  double circle_gap_m(const world::OwnPose& own, const world::TargetPose& t, std::size_t i) const {
    return (t.p_W - own.p_W).norm() - own_radius_m_ - world_.target_reach_m(i);
  }

  /// The targets' poses at t, computed once for the contact and the clearance test of a state.
  const std::vector<world::TargetPose>& targets_at(double t_s) const {
    if (!(t_s == poses_t_s_)) {
      poses_.resize(world_.scenario().targets.size());
      for (std::size_t i = 0; i < poses_.size(); ++i) poses_[i] = world_.target_pose(i, t_s);
      poses_t_s_ = t_s;
    }
    return poses_;
  }

  const world::World& world_;
  std::vector<Box> boxes_;
  double own_radius_m_ = 0.0;
  mutable std::vector<world::TargetPose> poses_;
  mutable double poses_t_s_ = std::numeric_limits<double>::quiet_NaN();
};

bool exact_contact(const world::World& world, const world::OwnPose& pose, std::string* id) {
  return ExactChecks(world).contact(pose, id);
}

double exact_clearance_m(const world::World& world, const world::OwnPose& pose) {
  return ExactChecks(world).clearance_m(pose);
}

double dense_check_spacing_m(const world::Scenario& s) {
  return kDenseCheckSpacingOverL * s.own.ship.particulars.length_m;
}

VerifyResult verify(const world::World& world, const Problem& problem,
                    const motion::ShipState& start, const std::vector<ControlSegment>& controls,
                    const VerifyOptions& options) {
  const world::Scenario& sc = world.scenario();
  const double speed = start.u_mps;
  const motion::SwayYawModel model =
      own_model(sc, sc.own.speed_mps);  // the engine at the service speed
  const ClosedLoop loop = closed_loop_for(
      sc, problem.planner, sc.own.speed_mps);  // speed orders are fractions of the service speed
  const double spacing =
      options.check_spacing_m > 0.0 ? options.check_spacing_m : dense_check_spacing_m(sc);
  // The path speed exceeds the surge speed by the drift: 0.9 u covers drift angles up to 25°.
  const double check_dt = spacing / (speed / 0.9);

  VerifyResult r;
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  const ExactChecks exact(world);
  motion::ShipState s = start;
  double last_rate = 0.0, last_rules = 0.0, last_knot_t = -INFINITY;
  bool first = true;
  // Checks a state: contact, clearance, intrusions; returns the objective's rate there.
  const auto visit = [&](const motion::ShipState& st) {
    const world::OwnPose pose = objective_pose(problem.planner, st);
    std::string id;
    if (r.clear && (options.exact ? exact.contact(pose, &id) : !world.hull_clear(pose, &id))) {
      r.clear = false;
      r.contact_id = id;
      r.contact_time_s = st.t_s;
    }
    if (options.exact) r.min_clearance_m = std::min(r.min_clearance_m, exact.clearance_m(pose));
    const CostRate c = cost_rate(world, problem, st);
    r.max_intrusion_degree = std::max(r.max_intrusion_degree, c.max_degree);
    return std::pair{c.rate, c.rules};
  };
  // Moves from the current state, a knot that holds `order`, to `next`, checking it.
  const auto commit = [&](double order, const motion::ShipState& next, bool last_of_segment,
                          std::optional<double> speed_order = std::nullopt) {
    if (first) {
      std::tie(last_rate, last_rules) = visit(s);
      r.trajectory.push_back({s, order, speed_order});
      last_knot_t = s.t_s;
      first = false;
    } else if (!r.trajectory.empty() && r.trajectory.back().state.t_s == s.t_s) {
      r.trajectory.back().rudder_order_rad = order;  // the order changes at this knot
      r.trajectory.back().speed_order_mps = speed_order;
    }
    const double t0 = s.t_s;
    s = next;
    const auto [rate, rules] = visit(s);
    r.cost += 0.5 * (rate + last_rate) * (s.t_s - t0);
    r.rule_cost += 0.5 * (rules + last_rules) * (s.t_s - t0);
    last_rate = rate;
    last_rules = rules;
    if (options.knot_spacing_s <= 0.0 || s.t_s - last_knot_t >= options.knot_spacing_s - 1e-9 ||
        last_of_segment) {
      r.trajectory.push_back({s, order, speed_order});
      last_knot_t = s.t_s;
    }
  };
  // Open loop: a step of h under a held rudder order. Closed loop: one autopilot period.
  const auto advance = [&](double order, double h, bool last_of_segment) {
    commit(order, motion::propagate(model, s, order, h, options.max_rk4_step_s), last_of_segment);
  };
  const auto advance_closed = [&](double course, std::optional<double> speed_order,
                                  bool last_of_segment) {
    double order = 0.0;
    const motion::ShipState next = loop.step(s, course, &order, speed_order);
    commit(order, next, last_of_segment, speed_order);
  };
  for (const ControlSegment& c : controls) {
    if (!options.exact && !r.clear) break;
    if (c.course_order_rad) {
      const int n = std::max(1, static_cast<int>(std::lround(c.duration_s / loop.period_s)));
      for (int i = 0; i < n; ++i)
        advance_closed(*c.course_order_rad, c.speed_order_mps, i + 1 == n);
      continue;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(c.duration_s / check_dt - 1e-9)));
    for (int i = 0; i < n; ++i) advance(c.rudder_order_rad, c.duration_s / n, i + 1 == n);
  }
  if (controls.empty()) {
    visit(s);
    r.trajectory.push_back({s, 0.0});
  }
  r.goal_distance_m =
      std::max(0.0, (Eigen::Vector2d(s.x_W_m, s.y_W_m) - sc.goal.p_W).norm() - sc.goal.radius_m);
  return r;
}

VerifyResult measure(const world::World& world, const Problem& problem, const Trajectory& states,
                     double check_spacing_m) {
  const world::Scenario& sc = world.scenario();
  VerifyResult r;
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  r.trajectory = states;
  const ExactChecks exact(world);
  double last_rate = 0.0, last_rules = 0.0, last_t = 0.0;
  Eigen::Vector2d last_p(INFINITY, INFINITY);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const motion::ShipState& st = states[i].state;
    const world::OwnPose pose = objective_pose(problem.planner, st);
    std::string id;
    if (r.clear && exact.contact(pose, &id)) {
      r.clear = false;
      r.contact_id = id;
      r.contact_time_s = st.t_s;
    }
    if (i + 1 < states.size() && i > 0 && (pose.p_W - last_p).norm() < check_spacing_m) continue;
    r.min_clearance_m = std::min(r.min_clearance_m, exact.clearance_m(pose));
    const CostRate c = cost_rate(world, problem, st);
    r.max_intrusion_degree = std::max(r.max_intrusion_degree, c.max_degree);
    const double rate = c.rate;
    if (std::isfinite(last_p.x())) {
      r.cost += 0.5 * (rate + last_rate) * (st.t_s - last_t);
      r.rule_cost += 0.5 * (c.rules + last_rules) * (st.t_s - last_t);
    }
    last_rate = rate;
    last_rules = c.rules;
    last_t = st.t_s;
    last_p = pose.p_W;
  }
  if (!states.empty()) {
    const motion::ShipState& s = states.back().state;
    r.goal_distance_m =
        std::max(0.0, (Eigen::Vector2d(s.x_W_m, s.y_W_m) - sc.goal.p_W).norm() - sc.goal.radius_m);
  }
  return r;
}

}  // namespace dqsd::plan
