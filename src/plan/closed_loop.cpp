#include "dqsd/plan/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "dqsd/motion/propagate.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"

namespace dqsd::plan {

motion::ShipState ClosedLoop::step(const motion::ShipState& s, double course_order_rad,
                                   double* order, std::optional<double> speed_order_mps) const {
  const double o = pilot.order(s, course_order_rad);
  if (order) *order = o;
  if (plant) return plant(s, o, speed_order_mps, period_s);
  if (!speed_order_mps) return motion::propagate(model, s, o, period_s, max_rk4_step_s);
  // The speed order's model (the nearest of the orders): the propeller at the revolutions that
  // hold that speed on a straight course; the surge equation takes the ship there.
  return motion::propagate(speed_models[speed_order_index(speed_order_mps)], s, o, period_s,
                           max_rk4_step_s);
}

std::size_t ClosedLoop::speed_order_index(std::optional<double> speed_order_mps) const {
  std::size_t k = 0;
  if (!speed_order_mps) return k;
  for (std::size_t i = 1; i < speed_orders_mps.size(); ++i) {
    if (std::abs(speed_orders_mps[i] - *speed_order_mps) <
        std::abs(speed_orders_mps[k] - *speed_order_mps))
      k = i;
  }
  return k;
}

ClosedLoop closed_loop_for(const world::Scenario& sc, const PlannerOptions& planner,
                           double speed_mps) {
  const auto& part = sc.own.ship.particulars;
  const double max_rudder = std::min(planner.autopilot_rudder_rad, part.rudder.max_rad);
  ClosedLoop loop{own_model(sc, speed_mps),
                  motion::HeadingAutopilot::for_ship(part.length_m, speed_mps, max_rudder),
                  {},
                  {},
                  dense_check_spacing_m(sc) / (speed_mps / 0.9),
                  1.0,
                  0.0,
                  {}};
  // The steady turn: the rudder limit held for 40 minutes (far beyond the yaw time constant).
  motion::ShipState s;
  s.u_mps = speed_mps;
  s = motion::propagate(loop.model, s, max_rudder, 2400.0, 1.0);
  loop.turn_radius_m = std::hypot(s.u_mps, s.v_mps) / std::max(1e-6, std::abs(s.r_radps));
  for (double f : kSpeedOrderFractions) {
    const double u = f * speed_mps;
    loop.speed_orders_mps.push_back(u);
    loop.speed_models.push_back(own_model(sc, u));
  }
  return loop;
}

std::optional<std::vector<ControlSegment>> course_orders_along(
    const ClosedLoop& loop, const motion::ShipState& start, const std::vector<Eigen::Vector2d>& wp,
    const world::Goal& goal, double L, const std::vector<double>& leg_speeds,
    const std::vector<double>& turn_radii, double stop_at_s, double first_leg_m) {
  using Vec = Eigen::Vector2d;
  constexpr double kOrderStep_rad = 0.5 * units::kDegree_rad;
  constexpr double kTurnPhase_rad = 5.0 * units::kDegree_rad;
  constexpr double kGoalInside =
      0.99;  // a percent inside the disk, so rounding never leaves it out
  std::vector<ControlSegment> out;
  if (wp.size() < 2) return out;
  motion::ShipState s = start;
  const double speed = std::max(0.1, start.u_mps);
  const double lookahead = 2.0 * L;
  const double R = loop.turn_radius_m;
  // The radius of the turn at waypoint i: the rudder-limit turn's R unless a wider one is given.
  const auto radius_at = [&](std::size_t i) {
    return i < turn_radii.size() ? std::max(R, turn_radii[i]) : R;
  };
  double chi_before = start.psi_rad;  // the course of the leg before (where a wide turn starts)
  for (std::size_t leg = 0; leg + 1 < wp.size(); ++leg) {
    Vec a = wp[leg];
    const Vec& b = wp[leg + 1];
    double len = (b - a).norm();
    if (len < 1e-6) continue;
    Vec t = (b - a) / len;
    double chi = std::atan2(t.y(), t.x());
    // A turn into this leg wider than R: the order sweeps from the leg before's course to this
    // one's, 1/ρ per metre sailed since the wheel-over.
    const double rho_in = leg >= 1 ? radius_at(leg) : R;
    const bool wide = leg >= 1 && rho_in > R;
    const double sweep = std::remainder(chi - chi_before, 2.0 * units::kPi);
    double swept_m = 0.0;
    // Turn first, then keep the track (a navigator's "alter to the new course, then steady"):
    // while the heading is more than kTurnPhase_rad off the leg, the order is the leg's course
    // itself; the leg's line then starts where the turn ended. Line-of-sight steering from the
    // leg's start instead would order up to 45° more to bring the ship back to a line it left in
    // its turn (the swing to 113° on a 60° alteration, docs/design.md §9).
    bool turning = std::abs(std::remainder(chi - s.psi_rad, 2.0 * units::kPi)) > kTurnPhase_rad;
    const bool last = leg + 2 == wp.size();
    double wheel_over = 0.0;
    if (!last) {
      const Vec dn = wp[leg + 2] - b;
      const double turn =
          std::abs(std::remainder(std::atan2(dn.y(), dn.x()) - chi, 2.0 * units::kPi));
      const double whole = leg == 0 ? std::max(len, first_leg_m) : len;
      const double cap = std::min(len, 0.5 * std::min(whole, dn.norm()));
      wheel_over = turn < 0.5 * units::kPi
                       ? std::min(cap, radius_at(leg + 1) * std::tan(0.5 * turn) + L)
                       : cap;
    }
    const std::optional<double> speed_order =
        leg < leg_speeds.size() ? std::optional<double>(leg_speeds[leg]) : std::nullopt;
    const double leg_speed = std::max(0.1, std::min(speed, speed_order.value_or(speed)));
    const Vec p0(s.x_W_m, s.y_W_m);
    const double widest = std::max(rho_in, last ? R : radius_at(leg + 1));
    int budget =
        static_cast<int>(2.0 * ((b - p0).norm() + 2.0 * widest) / leg_speed / loop.period_s) + 50;
    while (true) {
      const Vec p(s.x_W_m, s.y_W_m);
      const double along = (p - a).dot(t);
      if (last) {
        const double to_goal = (p - goal.p_W).norm();
        if (to_goal <= kGoalInside * goal.radius_m)
          break;  // the goal is reached on entering its disk
      } else if (along >= len - wheel_over) {
        break;
      }
      if (s.t_s >= stop_at_s) return out;
      if (--budget < 0) return std::nullopt;
      if (turning &&
          std::abs(std::remainder(chi - s.psi_rad, 2.0 * units::kPi)) <= kTurnPhase_rad) {
        turning = false;
        if ((b - p).norm() > L) {
          a = p;
          len = (b - a).norm();
          t = (b - a) / len;
          chi = std::atan2(t.y(), t.x());
        }
      }
      const double e = t.x() * (p - a).y() - t.y() * (p - a).x();  // + to starboard of the leg
      double los = turning ? chi : chi + std::atan(-e / lookahead);
      if (turning && wide && std::abs(sweep) > swept_m / rho_in)
        los = chi_before + std::copysign(swept_m / rho_in, sweep);
      if (out.empty() || !out.back().course_order_rad ||
          out.back().speed_order_mps != speed_order ||
          std::abs(std::remainder(los - *out.back().course_order_rad, 2.0 * units::kPi)) >
              kOrderStep_rad) {
        out.push_back({0.0, 0.0, std::remainder(los, 2.0 * units::kPi), speed_order});
      }
      s = loop.step(s, *out.back().course_order_rad, nullptr, speed_order);
      out.back().duration_s += loop.period_s;
      swept_m += (Vec(s.x_W_m, s.y_W_m) - p).norm();
    }
    chi_before = chi;
  }
  return out;
}

std::size_t nearest_leg(const std::vector<Eigen::Vector2d>& wp, const Eigen::Vector2d& p) {
  std::size_t leg = 0;
  double nearest = INFINITY;
  for (std::size_t i = 0; i + 1 < wp.size(); ++i) {
    const Eigen::Vector2d& a = wp[i];
    const Eigen::Vector2d d = wp[i + 1] - a;
    const double t = std::clamp((p - a).dot(d) / std::max(1e-9, d.squaredNorm()), 0.0, 1.0);
    const double dist = (a + t * d - p).norm();
    if (dist < nearest) {
      nearest = dist;
      leg = i;
    }
  }
  return leg;
}

RemainingLegs remaining_legs(const std::vector<Eigen::Vector2d>& wp,
                             const std::vector<double>& speeds, const Eigen::Vector2d& p,
                             double first_leg_m) {
  RemainingLegs r;
  if (wp.size() < 2) return r;
  const std::size_t leg = nearest_leg(wp, p);
  r.first_leg_m = (wp[leg + 1] - wp[leg]).norm();
  if (leg == 0) r.first_leg_m = std::max(r.first_leg_m, first_leg_m);
  r.waypoints_W = {p};
  r.waypoints_W.insert(r.waypoints_W.end(), wp.begin() + static_cast<long>(leg) + 1, wp.end());
  if (speeds.size() + 1 == wp.size())
    r.leg_speeds_mps.assign(speeds.begin() + static_cast<long>(leg), speeds.end());
  return r;
}

}  // namespace dqsd::plan
