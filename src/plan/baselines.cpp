#include "dqsd/plan/baselines.hpp"

#include <ompl/base/Goal.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "dqsd/motion/turning.hpp"
#include "dqsd/plan/planner_registry.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"
#include "dubins.hpp"
#include "ompl_problem.hpp"

namespace dqsd::plan {
namespace {

namespace og = ompl::geometric;
using namespace detail;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Distance from a point to the map's areas and to the targets' hulls at t = 0 (0 inside).
double point_clearance(const world::World& w, const Eigen::Vector2d& p, double within_m) {
  double best = within_m;
  const auto& coll = w.collision();
  const Eigen::Vector2d box(within_m, within_m);
  const auto to_polygon = [&p](const domain::Polygon& poly) {
    if (domain::contains(poly, p)) return 0.0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d e = poly[(i + 1) % n] - a;
      const double t = std::clamp((p - a).dot(e) / std::max(1e-12, e.squaredNorm()), 0.0, 1.0);
      d = std::min(d, (p - (a + t * e)).norm());
    }
    return d;
  };
  for (std::size_t piece : coll.pieces_near(p - box, p + box))
    best = std::min(best, to_polygon(coll.piece(piece)));
  for (std::size_t i = 0; i < w.scenario().targets.size(); ++i) {
    best = std::min(best, to_polygon(w.target_hull_W(i, w.scenario().targets[i].at(0.0))));
  }
  return best;
}

/// Sails the waypoints and measures the track like a planned route.
void sail_and_measure(const world::World& w, const Problem& options,
                      const std::vector<Eigen::Vector2d>& wp, BaselineResult* res) {
  const world::Scenario& sc = w.scenario();
  PlanResult* out = &res->plan;
  res->waypoints_W = wp;
  res->planned_length_m = 0.0;
  for (std::size_t k = 1; k < wp.size(); ++k) res->planned_length_m += (wp[k] - wp[k - 1]).norm();
  const motion::TrackKeepingResult sailed =
      sail_waypoints(sc, start_state(sc), wp, SailModel::own_model);
  res->max_cross_track_m = sailed.max_cross_track_m;
  res->rms_cross_track_m = sailed.rms_cross_track_m;
  out->trajectory = to_trajectory(sailed);
  const VerifyResult m = measure(w, options, out->trajectory, dense_check_spacing_m(sc));
  out->cost = out->planner_cost = m.cost;
  out->min_clearance_m = m.min_clearance_m;
  out->max_intrusion_degree = m.max_intrusion_degree;
  out->goal_distance_m = m.goal_distance_m;
  out->duration_s = duration_s(out->trajectory);
  out->length_m = path_length_m(out->trajectory);
  if (!m.clear) {
    out->status = PlanStatus::failed_check;
    out->diagnostics.push_back("the sailed track touches '" + m.contact_id +
                               "' at t = " + std::to_string(m.contact_time_s.value_or(0.0)) + " s");
  } else {
    out->status =
        sailed.completed && m.goal_distance_m <= 0.0 ? PlanStatus::exact : PlanStatus::approximate;
  }
}

/// Uniform SE(2) samples from a locally seeded generator.
class Se2Sampler : public ob::StateSampler {
 public:
  Se2Sampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* s) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    auto* q = s->as<ob::SE2StateSpace::StateType>();
    q->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
    q->setYaw(rng_.uniformReal(-units::kPi, units::kPi));
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double d) override {
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* q = s->as<ob::SE2StateSpace::StateType>();
    q->setXY(n->getX() + rng_.uniformReal(-d, d), n->getY() + rng_.uniformReal(-d, d));
    q->setYaw(n->getYaw() + rng_.uniformReal(-units::kPi, units::kPi));
    space_->enforceBounds(s);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double sd) override {
    const auto* n = mean->as<ob::SE2StateSpace::StateType>();
    auto* q = s->as<ob::SE2StateSpace::StateType>();
    q->setXY(rng_.gaussian(n->getX(), sd), rng_.gaussian(n->getY(), sd));
    q->setYaw(rng_.uniformReal(-units::kPi, units::kPi));
    space_->enforceBounds(s);
  }
};

/// SE(2) with Dubins curves as the local planner (dubins.hpp): forward motion only, the distance
/// the shorter of the two directions (as OMPL's DubinsStateSpace), not a metric.
class DubinsSpace : public ob::SE2StateSpace {
 public:
  explicit DubinsSpace(double radius) : radius_(radius) {}
  bool isMetricSpace() const override { return false; }
  bool hasSymmetricDistance() const override { return true; }
  bool hasSymmetricInterpolate() const override { return false; }
  double distance(const ob::State* a, const ob::State* b) const override {
    const Pose2 p = pose(a), q = pose(b);
    return radius_ *
           std::min(shortest_dubins(p, q, radius_).total(), shortest_dubins(q, p, radius_).total());
  }
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    const Pose2 p = pose(from);
    const DubinsPath path = shortest_dubins(p, pose(to), radius_);
    const Pose2 r =
        dubins_point(p, path, radius_, std::clamp(t, 0.0, 1.0) * path.total() * radius_);
    auto* s = state->as<StateType>();
    s->setXY(r.x, r.y);
    s->setYaw(r.theta);
  }

 private:
  double radius_;
  static Pose2 pose(const ob::State* s) {
    const auto* q = s->as<StateType>();
    return {q->getX(), q->getY(), q->getYaw()};
  }
};

/// The goal disk in the plane (heading free).
class PlaneGoal : public ob::GoalRegion {
 public:
  PlaneGoal(const ob::SpaceInformationPtr& si, const world::Goal& g)
      : ob::GoalRegion(si), goal_(g) {
    setThreshold(1e-6);
  }
  double distanceGoal(const ob::State* s) const override {
    const auto* q = s->as<ob::SE2StateSpace::StateType>();
    return std::max(
        0.0, std::hypot(q->getX() - goal_.p_W.x(), q->getY() - goal_.p_W.y()) - goal_.radius_m);
  }

 private:
  world::Goal goal_;
};

template <class P>
class SeededGeometric : public P {
 public:
  SeededGeometric(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

double safety_of(const world::Scenario& sc, const BaselineOptions& o) {
  return o.safety_radius_m > 0.0 ? o.safety_radius_m : 2.0 * sc.own.ship.particulars.length_m;
}

}  // namespace

BaselineResult plan_dubins_rrtstar(const Problem& sc, double deadline_s, const BaselineOptions& o) {
  const auto t0 = Clock::now();
  BaselineResult res;
  PlanResult& out = res.plan;
  out.planner = "rrtstar-dubins";
  out.seed = sc.planner.seed == 0 ? 1 : sc.planner.seed;
  configure_ompl_once();
  const world::World w(sc);
  const auto& part = sc.own.ship.particulars;
  const double U = sc.own.speed_mps, L = part.length_m, safety = safety_of(sc, o);
  const motion::SwayYawModel model = own_model(sc, U);
  const motion::SteadyTurn turn =
      motion::solve_steady_turn(model, part.rudder.max_rad, 0.0, U / (3.0 * L));
  const double radius =
      turn.converged && std::abs(turn.r_radps) > 0.0 ? U / std::abs(turn.r_radps) : 3.0 * L;
  out.diagnostics.push_back("Dubins turning radius " + std::to_string(radius) + " m, safety zone " +
                            std::to_string(safety) + " m");

  auto space = std::make_shared<DubinsSpace>(radius);
  const world::Extent e = world::planning_extent(sc);
  ob::RealVectorBounds b(2);
  b.setLow(0, e.lo_W.x());
  b.setLow(1, e.lo_W.y());
  b.setHigh(0, e.hi_W.x());
  b.setHigh(1, e.hi_W.y());
  space->setBounds(b);
  auto seeds = std::make_shared<SeedStream>(out.seed);
  space->setStateSamplerAllocator([seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<Se2Sampler>(s, seeds->next());
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&w, safety](const ob::State* s) {
    const auto* q = s->as<ob::SE2StateSpace::StateType>();
    return point_clearance(w, {q->getX(), q->getY()}, safety) >= safety;
  });
  // Checks a ship length apart: with the zone 2 L wide, a point between checks keeps 1.5 L.
  si->setStateValidityCheckingResolution(L / space->getMaximumExtent());
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::SE2StateSpace> start(space);
  start->setXY(sc.own.start_W.x(), sc.own.start_W.y());
  start->setYaw(sc.own.heading_rad);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<PlaneGoal>(si, sc.goal));
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  pdef->setIntermediateSolutionCallback(
      [&out, t0](const ob::Planner*, const std::vector<const ob::State*>&, ob::Cost) {
        if (!out.first_solution_time_s) out.first_solution_time_s = seconds_since(t0);
      });
  auto planner = std::make_shared<SeededGeometric<og::RRTstar>>(si, seeds->next());
  planner->setProblemDefinition(pdef);
  planner->setup();
  if (!si->isValid(start.get())) {
    out.diagnostics.push_back("the start is inside the fixed safety zone of an obstacle");
    out.planning_time_s = seconds_since(t0);
    return res;
  }
  const int budget = sc.planner.iterations;
  int count = 0;
  const ob::PlannerTerminationCondition ptc =
      budget > 0 ? ob::PlannerTerminationCondition([&count, budget] { return ++count > budget; })
                 : ob::timedPlannerTerminationCondition(deadline_s);
  const ob::PlannerStatus st = planner->solve(ptc);
  out.planning_time_s = seconds_since(t0);
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    out.diagnostics.push_back("RRT* found no path into the goal");
    return res;
  }
  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  path.interpolate(std::max<unsigned>(2u, static_cast<unsigned>(path.length() / (0.5 * L))));
  std::vector<Eigen::Vector2d> wp;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* q = path.getState(static_cast<unsigned>(i))->as<ob::SE2StateSpace::StateType>();
    const Eigen::Vector2d p(q->getX(), q->getY());
    if (wp.empty() || (p - wp.back()).norm() >= L || i + 1 == path.getStateCount()) wp.push_back(p);
  }
  out.diagnostics.push_back("planned path " + std::to_string(path.length()) + " m");
  sail_and_measure(w, sc, wp, &res);
  return res;
}

namespace {

/// The grid of the A* baseline: cells over the extent, blocked where the centre is within the
/// safety distance of an obstacle.
struct Grid {
  Eigen::Vector2d lo;
  double cell = 0.0;
  int nx = 0, ny = 0;
  std::vector<char> blocked;

  Eigen::Vector2d centre(int i, int j) const {
    return Eigen::Vector2d(lo.x() + (i + 0.5) * cell, lo.y() + (j + 0.5) * cell);
  }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j);
  }
  std::pair<int, int> cell_of(const Eigen::Vector2d& p) const {
    return std::make_pair(std::clamp(static_cast<int>((p.x() - lo.x()) / cell), 0, nx - 1),
                          std::clamp(static_cast<int>((p.y() - lo.y()) / cell), 0, ny - 1));
  }
  /// Line of sight over free cells (checked every quarter cell).
  bool free_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * cell))));
    for (int k = 0; k <= n; ++k) {
      const auto [ci, cj] = cell_of(a + (b - a) * (static_cast<double>(k) / n));
      if (blocked[index(ci, cj)]) return false;
    }
    return true;
  }
};

/// Cells of cell_m (0: half a ship length), coarser if there would be more than 4 million.
Grid make_grid(const world::World& w, const world::Extent& e, double cell_m, double safety) {
  constexpr double kMaxCells = 4e6;
  Grid grid;
  grid.lo = e.lo_W;
  double cell = cell_m > 0.0 ? cell_m : 0.5 * w.scenario().own.ship.particulars.length_m;
  const Eigen::Vector2d span = e.hi_W - e.lo_W;
  cell = std::max(cell, std::sqrt(span.x() * span.y() / kMaxCells));
  grid.cell = cell;
  grid.nx = static_cast<int>(std::ceil(span.x() / cell));
  grid.ny = static_cast<int>(std::ceil(span.y() / cell));
  grid.blocked.resize(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny));
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j)
      grid.blocked[grid.index(i, j)] = point_clearance(w, grid.centre(i, j), safety) < safety;
  }
  return grid;
}

/// A* over the free cells, from the start cell to the first cell whose centre is in the goal disk:
/// g in metres, h the straight distance to the goal disk; ties broken by cell index. The centres
/// of the path's cells, start first; empty if the goal cannot be reached.
std::vector<Eigen::Vector2d> astar_cells(const Grid& grid, int si, int sj,
                                         const world::Goal& goal) {
  const int nx = grid.nx, ny = grid.ny;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(grid.blocked.size(), inf);
  std::vector<std::size_t> parent(grid.blocked.size(), std::numeric_limits<std::size_t>::max());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const auto h = [&](int i, int j) {
    return std::max(0.0, (grid.centre(i, j) - goal.p_W).norm() - goal.radius_m);
  };
  g[grid.index(si, sj)] = 0.0;
  open.push({h(si, sj), grid.index(si, sj)});
  std::size_t reached = std::numeric_limits<std::size_t>::max();
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    const int i = static_cast<int>(c / static_cast<std::size_t>(ny)),
              j = static_cast<int>(c % static_cast<std::size_t>(ny));
    if (f > g[c] + h(i, j) + 1e-9) continue;  // stale entry
    if ((grid.centre(i, j) - goal.p_W).norm() <= goal.radius_m) {
      reached = c;
      break;
    }
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny ||
            grid.blocked[grid.index(a, b)])
          continue;
        const double ng = g[c] + grid.cell * std::hypot(di, dj);
        if (ng < g[grid.index(a, b)]) {
          g[grid.index(a, b)] = ng;
          parent[grid.index(a, b)] = c;
          open.push({ng + h(a, b), grid.index(a, b)});
        }
      }
    }
  }
  std::vector<Eigen::Vector2d> cells;
  if (reached == std::numeric_limits<std::size_t>::max()) return cells;
  for (std::size_t c = reached; c != std::numeric_limits<std::size_t>::max(); c = parent[c]) {
    cells.push_back(grid.centre(static_cast<int>(c / static_cast<std::size_t>(ny)),
                                static_cast<int>(c % static_cast<std::size_t>(ny))));
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

/// Line-of-sight shortcuts of a cell path: from each waypoint on to the farthest cell in sight.
std::vector<Eigen::Vector2d> line_of_sight(const Grid& grid,
                                           const std::vector<Eigen::Vector2d>& cells) {
  std::vector<Eigen::Vector2d> wp{cells.front()};
  std::size_t at = 0;
  while (at + 1 < cells.size()) {
    std::size_t next = at + 1;
    for (std::size_t k = cells.size() - 1; k > at + 1; --k) {
      if (grid.free_line(cells[at], cells[k])) {
        next = k;
        break;
      }
    }
    wp.push_back(cells[next]);
    at = next;
  }
  return wp;
}

}  // namespace

BaselineResult plan_grid_astar(const Problem& sc, const BaselineOptions& o) {
  const auto t0 = Clock::now();
  BaselineResult res;
  PlanResult& out = res.plan;
  out.planner = "grid-astar";
  out.seed = sc.planner.seed;
  const world::World w(sc);
  const double safety = safety_of(sc, o);
  const Grid grid = make_grid(w, world::planning_extent(sc), o.cell_m, safety);
  const auto [si, sj] = grid.cell_of(sc.own.start_W);
  out.diagnostics.push_back(std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                            " cells of " + std::to_string(grid.cell) +
                            " m, obstacles inflated by " + std::to_string(safety) + " m");
  if (grid.blocked[grid.index(si, sj)]) {
    out.diagnostics.push_back("the start is within the safety distance of an obstacle");
    out.planning_time_s = seconds_since(t0);
    return res;
  }
  std::vector<Eigen::Vector2d> cells = astar_cells(grid, si, sj, sc.goal);
  if (cells.empty()) {
    out.planning_time_s = seconds_since(t0);
    out.diagnostics.push_back("no grid path to the goal");
    return res;
  }
  cells.front() = sc.own.start_W;
  const std::vector<Eigen::Vector2d> wp = line_of_sight(grid, cells);
  out.planning_time_s = seconds_since(t0);
  out.first_solution_time_s = out.planning_time_s;
  double planned = 0.0;
  for (std::size_t k = 1; k < wp.size(); ++k) planned += (wp[k] - wp[k - 1]).norm();
  out.diagnostics.push_back("planned path " + std::to_string(planned) + " m, " +
                            std::to_string(wp.size()) + " waypoints");
  sail_and_measure(w, sc, wp, &res);
  return res;
}

}  // namespace dqsd::plan
