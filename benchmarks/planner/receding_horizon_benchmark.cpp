// Receding-horizon replanning (issue #17): plan once; then, until the goal, sail 60 s on the MMG
// reference model (KVLCC2, motion/mmg_model.hpp) with the track-keeping autopilot along the
// current route's waypoints, feed the own state and the targets' states to Planner::replan with a
// 0.5 s deadline, and follow what it returns. Counters:
//   latency_median_ms, latency_max_ms   wall-clock time of replan() calls
//   overhead_median_ms, overhead_max_ms the same beyond the deadline (the floor: median <= 50 ms)
//   course_jump_median_deg, _max_deg    continuity at the splice: the course the new route orders
//                                       from the ship's position against the course of the leg the
//                                       old route had it on there
// The autopilot follows the planned track (knots a ship length apart, as plan::sail does).
//   min_clearance_m                     of the sailed hull to land, shoal, restricted areas and
//   target
//                                       hulls (world::World::query every 10 s of the sailed track)
//   reached_goal, replans, failed_replans, sailed_s
// A failed replan keeps the old route. The MMG propeller is set for the scenario's speed and held
// (the routes' speed orders are not sailed). A benchmark, never a timed test.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/motion/track_keeping.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"

namespace {

using dqsd::motion::ShipState;
using Points = std::vector<Eigen::Vector2d>;

const char* const kMaps[] = {"strait-crossing.yaml", "large.yaml", "open-sea-multi-ship.yaml"};
constexpr double kSailInterval_s = 60.0;
constexpr double kReplanDeadline_s = 0.5;
constexpr int kMaxCycles = 400;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double max_of(const std::vector<double>& v) {
  return v.empty() ? std::numeric_limits<double>::quiet_NaN()
                   : *std::max_element(v.begin(), v.end());
}

/// The leg of a polyline nearest to p (index of its first point).
std::size_t nearest_leg(const Points& wp, const Eigen::Vector2d& p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < wp.size(); ++i) {
    const Eigen::Vector2d d = wp[i + 1] - wp[i];
    const double s = std::clamp((p - wp[i]).dot(d) / std::max(d.squaredNorm(), 1e-9), 0.0, 1.0);
    const double dist = (wp[i] + s * d - p).norm();
    if (dist < best_d) best_d = dist, best = i;
  }
  return best;
}

/// What is left to sail from p: p, then the waypoints after the nearest leg's start.
Points remaining(const Points& wp, const Eigen::Vector2d& p) {
  Points out{p};
  for (std::size_t i = nearest_leg(wp, p) + 1; i < wp.size(); ++i) out.push_back(wp[i]);
  return out;
}

double leg_course(const Points& wp, std::size_t i) {
  const Eigen::Vector2d d = wp[i + 1] - wp[i];
  return std::atan2(d.y(), d.x());
}

double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * dqsd::units::kPi));
}

/// The ordered legs: the route's waypoints (course control), else its knots a ship length apart.
Points legs_of(const dqsd::plan::PlanResult& r, double length_m) {
  return r.waypoints_W.size() >= 2 ? r.waypoints_W
                                   : dqsd::plan::route_waypoints(r.trajectory, length_m);
}

void BM_RecedingHorizon(benchmark::State& state) {
  const dqsd::smooth::Problem sc =
      dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kMaps[state.range(0)]);
  const double L = sc.own.ship.particulars.length_m;
  const dqsd::world::World world(
      sc);  // the traffic keeps its courses: one world for the clearances
  const dqsd::motion::MmgParameters mmg_p = dqsd::motion::MmgParameters::kvlcc2();
  const dqsd::motion::MmgModel mmg(
      mmg_p, dqsd::motion::MmgModel::propeller_for_speed(mmg_p, sc.own.speed_mps));
  const dqsd::motion::StepFunction step = [&mmg](const ShipState& s, double d, double dt) {
    return mmg.rk4_step(s, d, dt);
  };
  std::vector<double> latency, overhead, jump;
  double min_clearance = std::numeric_limits<double>::infinity(), sailed = 0.0;
  int replans = 0, failed = 0, reached = 0;
  for (auto _ : state) {
    dqsd::plan::Planner planner(sc);
    const dqsd::plan::PlanResult first = planner.plan(5.0);
    if (!first.has_route()) {
      state.SkipWithError("the first plan found no route");
      return;
    }
    ShipState own = first.trajectory.front().state;
    // Sailed along the planned track (its knots a ship length apart, as plan::sail does), so that
    // the turns are sailed where the plan turns rather than cut by the autopilot's circle of
    // acceptance at the legs' corners; the ordered legs measure the splice.
    Points route = dqsd::plan::route_waypoints(first.trajectory, L);
    Points legs = legs_of(first, L);
    for (int cycle = 0; cycle < kMaxCycles; ++cycle) {
      dqsd::motion::TrackKeepingOptions opt;
      opt.ship_length_m = L;
      opt.max_rudder_rad = sc.own.ship.particulars.rudder.max_rad;
      opt.max_time_s = own.t_s + kSailInterval_s;
      const Points ahead = remaining(route, {own.x_W_m, own.y_W_m});
      if (ahead.size() < 2) break;
      const dqsd::motion::TrackKeepingResult leg = dqsd::motion::keep_track(step, own, ahead, opt);
      for (std::size_t i = 0; i < leg.track.size(); i += 20) {  // 0.5 s steps: every 10 s
        const ShipState& s = leg.track[i];
        const dqsd::world::ClearanceReport c =
            world.query({{s.x_W_m, s.y_W_m}, s.psi_rad, s.u_mps, 0.0, s.t_s});
        min_clearance = std::min(min_clearance, c.min_clearance_m);
      }
      own = leg.track.back();
      const Eigen::Vector2d p{own.x_W_m, own.y_W_m};
      if (leg.completed || (p - sc.goal.p_W).norm() <= sc.goal.radius_m) {
        reached += (p - sc.goal.p_W).norm() <= sc.goal.radius_m + 2.0 * L;
        break;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const dqsd::plan::PlanResult again = planner.replan(own, sc.targets, kReplanDeadline_s);
      const double took = seconds_since(t0);
      ++replans;
      latency.push_back(took);
      overhead.push_back(std::max(0.0, took - kReplanDeadline_s));
      if (!again.has_route()) {
        ++failed;
        continue;
      }
      const Points next_legs = legs_of(again, L);
      jump.push_back(angle_between(leg_course(next_legs, 0), leg_course(remaining(legs, p), 0)));
      legs = next_legs;
      route = dqsd::plan::route_waypoints(again.trajectory, L);
    }
    sailed = own.t_s;
  }
  state.counters["latency_median_ms"] = 1e3 * median(latency);
  state.counters["latency_max_ms"] = 1e3 * max_of(latency);
  state.counters["overhead_median_ms"] = 1e3 * median(overhead);
  state.counters["overhead_max_ms"] = 1e3 * max_of(overhead);
  state.counters["course_jump_median_deg"] = dqsd::units::to_deg(median(jump));
  state.counters["course_jump_max_deg"] = dqsd::units::to_deg(max_of(jump));
  state.counters["min_clearance_m"] = min_clearance;
  state.counters["reached_goal"] = reached;
  state.counters["replans"] = replans;
  state.counters["failed_replans"] = failed;
  state.counters["sailed_s"] = sailed;
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_RecedingHorizon)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
