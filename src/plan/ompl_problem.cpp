#include "ompl_problem.hpp"

#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "dqsd/colregs/routeing_rules.hpp"
#include "dqsd/plan/closed_loop.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/units.hpp"

namespace dqsd::plan::detail {
namespace {

// Subspace indices and the layout of the real vector (v, r, δ, t).
constexpr unsigned kPosition = 0, kHeading = 1, kRest = 2;
constexpr unsigned kV = 0, kR = 1, kDelta = 2, kT = 3, kU = 4, kRestDims = 5;

/// Projection onto the position, for KPIECE1, EST and PDST (cells of a ship length).
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, double cell_m)
      : ob::ProjectionEvaluator(space), cell_m_(cell_m) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {cell_m_, cell_m_}; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* p = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
    projection(0) = p->values[0];
    projection(1) = p->values[1];
  }

 private:
  double cell_m_;
};

}  // namespace

motion::ShipState to_ship_state(const ob::State* s) {
  const auto* c = s->as<ob::CompoundState>();
  const auto* p = c->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const auto* h = c->as<ob::SO2StateSpace::StateType>(kHeading);
  const auto* r = c->as<ob::RealVectorStateSpace::StateType>(kRest);
  motion::ShipState ship;
  ship.x_W_m = p->values[0];
  ship.y_W_m = p->values[1];
  ship.psi_rad = h->value;
  ship.u_mps = r->values[kU];
  ship.v_mps = r->values[kV];
  ship.r_radps = r->values[kR];
  ship.delta_rad = r->values[kDelta];
  ship.t_s = r->values[kT];
  return ship;
}

void from_ship_state(const motion::ShipState& ship, ob::State* s) {
  auto* c = s->as<ob::CompoundState>();
  auto* p = c->as<ob::RealVectorStateSpace::StateType>(kPosition);
  auto* h = c->as<ob::SO2StateSpace::StateType>(kHeading);
  auto* r = c->as<ob::RealVectorStateSpace::StateType>(kRest);
  p->values[0] = ship.x_W_m;
  p->values[1] = ship.y_W_m;
  h->value = std::remainder(ship.psi_rad, 2.0 * units::kPi);  // SO(2) keeps (-π, π]
  r->values[kV] = ship.v_mps;
  r->values[kR] = ship.r_radps;
  r->values[kDelta] = ship.delta_rad;
  r->values[kT] = ship.t_s;
  r->values[kU] = ship.u_mps;
}

ob::StateSpacePtr make_state_space(const SpaceBounds& b, double length_m) {
  auto position = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds pb(2);
  pb.setLow(0, b.lo_W.x());
  pb.setLow(1, b.lo_W.y());
  pb.setHigh(0, b.hi_W.x());
  pb.setHigh(1, b.hi_W.y());
  position->setBounds(pb);
  auto rest = std::make_shared<ob::RealVectorStateSpace>(kRestDims);
  ob::RealVectorBounds rb(kRestDims);
  rb.setLow(kV, -20.0);  // sway and yaw rate: generous physical bounds, never binding
  rb.setHigh(kV, 20.0);
  rb.setLow(kR, -0.5);
  rb.setHigh(kR, 0.5);
  rb.setLow(kDelta, -b.max_rudder_rad);
  rb.setHigh(kDelta, b.max_rudder_rad);
  rb.setLow(kT, 0.0);
  rb.setHigh(kT, b.max_time_s);
  rb.setLow(kU, 0.0);  // surge: from stopped to above the service speed, never binding
  rb.setHigh(kU, 2.0 * b.max_speed_mps);
  rest->setBounds(rb);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  // Distance: metres of position, plus a ship length per radian of heading; the rest hardly counts.
  space->addSubspace(position, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), length_m);
  space->addSubspace(rest, 1e-3);
  space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get(), length_m));
  return space;
}

/// OMPL's own generators draw from a process-wide seed sequence; every generator that decides a
/// route is re-seeded from the Planner's seed (SeedStream), so the global seed is fixed once only
/// for the rest (GNAT's pivots, which do not change exact nearest neighbours), and the library
/// never prints (docs/design.md §4).
void configure_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(1);
  });
}

ShipStateSampler::ShipStateSampler(const ob::StateSpace* space, std::uint_fast32_t seed,
                                   double length_m, Corridor corridor)
    : ob::StateSampler(space), length_m_(length_m), corridor_(std::move(corridor)) {
  rng_.setLocalSeed(seed);
  double along = 0.0;
  for (std::size_t i = 0; i < corridor_.polyline_W.size(); ++i) {
    if (i > 0) along += (corridor_.polyline_W[i] - corridor_.polyline_W[i - 1]).norm();
    cumulative_m_.push_back(along);
  }
}

void ShipStateSampler::sampleUniform(ob::State* s) {
  const auto* cs = space_->as<ob::CompoundStateSpace>();
  auto* c = s->as<ob::CompoundState>();
  const auto& pb = cs->getSubspace(kPosition)->as<ob::RealVectorStateSpace>()->getBounds();
  const auto& rb = cs->getSubspace(kRest)->as<ob::RealVectorStateSpace>()->getBounds();
  auto* p = c->as<ob::RealVectorStateSpace::StateType>(kPosition);
  for (unsigned i = 0; i < 2; ++i) p->values[i] = rng_.uniformReal(pb.low[i], pb.high[i]);
  c->as<ob::SO2StateSpace::StateType>(kHeading)->value = rng_.uniformReal(-units::kPi, units::kPi);
  auto* r = c->as<ob::RealVectorStateSpace::StateType>(kRest);
  for (unsigned i = 0; i < kRestDims; ++i) r->values[i] = rng_.uniformReal(rb.low[i], rb.high[i]);
  if (cumulative_m_.size() >= 2 && cumulative_m_.back() > 0.0 &&
      rng_.uniform01() < corridor_.share) {
    // A point along the corridor, then a normal spread about it.
    const double at = rng_.uniformReal(0.0, cumulative_m_.back());
    const std::size_t i = static_cast<std::size_t>(
        std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), at) - cumulative_m_.begin());
    const std::size_t k = std::clamp<std::size_t>(i, 1, cumulative_m_.size() - 1);
    const double seg = cumulative_m_[k] - cumulative_m_[k - 1];
    const double f = seg > 0.0 ? (at - cumulative_m_[k - 1]) / seg : 0.0;
    const Eigen::Vector2d q =
        corridor_.polyline_W[k - 1] + f * (corridor_.polyline_W[k] - corridor_.polyline_W[k - 1]);
    for (unsigned j = 0; j < 2; ++j) {
      p->values[j] = std::clamp(rng_.gaussian(q[j], corridor_.sigma_m), pb.low[j], pb.high[j]);
    }
  }
}

void ShipStateSampler::clamp_rest(ob::State* s) const {
  const auto* cs = space_->as<ob::CompoundStateSpace>();
  cs->getSubspace(kPosition)->enforceBounds(s->as<ob::CompoundState>()->components[kPosition]);
  cs->getSubspace(kHeading)->enforceBounds(s->as<ob::CompoundState>()->components[kHeading]);
  cs->getSubspace(kRest)->enforceBounds(s->as<ob::CompoundState>()->components[kRest]);
}

// Near and Gaussian sampling move the position by the distance, the heading by distance / L (the
// heading's weight in the distance), and resample the rest (its weight is tiny).
void ShipStateSampler::sampleUniformNear(ob::State* s, const ob::State* near, double distance) {
  sampleUniform(s);
  const auto* n = near->as<ob::CompoundState>();
  auto* c = s->as<ob::CompoundState>();
  auto* p = c->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const auto* q = n->as<ob::RealVectorStateSpace::StateType>(kPosition);
  for (unsigned i = 0; i < 2; ++i)
    p->values[i] = q->values[i] + rng_.uniformReal(-distance, distance);
  c->as<ob::SO2StateSpace::StateType>(kHeading)->value =
      n->as<ob::SO2StateSpace::StateType>(kHeading)->value +
      rng_.uniformReal(-distance, distance) / length_m_;
  clamp_rest(s);
}

void ShipStateSampler::sampleGaussian(ob::State* s, const ob::State* mean, double std_dev) {
  sampleUniform(s);
  const auto* n = mean->as<ob::CompoundState>();
  auto* c = s->as<ob::CompoundState>();
  auto* p = c->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const auto* q = n->as<ob::RealVectorStateSpace::StateType>(kPosition);
  for (unsigned i = 0; i < 2; ++i) p->values[i] = rng_.gaussian(q->values[i], std_dev);
  c->as<ob::SO2StateSpace::StateType>(kHeading)->value =
      rng_.gaussian(n->as<ob::SO2StateSpace::StateType>(kHeading)->value, std_dev / length_m_);
  clamp_rest(s);
}

RudderSampler::RudderSampler(const oc::ControlSpace* space, std::uint_fast32_t seed)
    : oc::ControlSampler(space) {
  rng_.setLocalSeed(seed);
}

void RudderSampler::sample(oc::Control* c) {
  const auto& b = space_->as<oc::RealVectorControlSpace>()->getBounds();
  c->as<oc::RealVectorControlSpace::ControlType>()->values[0] =
      rng_.uniformReal(b.low[0], b.high[0]);
}

CourseSampler::CourseSampler(const oc::ControlSpace* space, std::uint_fast32_t seed)
    : oc::ControlSampler(space) {
  rng_.setLocalSeed(seed);
}

void CourseSampler::sample(oc::Control* c) {
  auto* v = c->as<oc::RealVectorControlSpace::ControlType>()->values;
  v[0] = rng_.uniformReal(-units::kPi, units::kPi);
  v[1] = speed_order(rng_, space_);
}

double speed_order(ompl::RNG& rng, const oc::ControlSpace* space) {
  // Full speed half of the time, the reduced orders a quarter each (the bounds hold the range).
  const auto& b = space->as<oc::RealVectorControlSpace>()->getBounds();
  const double full = b.high[1], u = rng.uniform01();
  if (b.low[1] >= full) return full;  // speed orders off
  const double fraction = u < 0.5    ? kSpeedOrderFractions[0]
                          : u < 0.75 ? kSpeedOrderFractions[1]
                                     : kSpeedOrderFractions[2];
  return fraction * full;
}

CourseDirectedSampler::CourseDirectedSampler(const oc::SpaceInformation* si, double speed_mps,
                                             std::uint_fast32_t seed)
    : oc::DirectedControlSampler(si), speed_mps_(speed_mps) {
  rng_.setLocalSeed(seed);
}

unsigned int CourseDirectedSampler::sampleTo(oc::Control* control, const ob::State* source,
                                             ob::State* dest) {
  const auto* a =
      source->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const auto* b = dest->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const double dx = b->values[0] - a->values[0], dy = b->values[1] - a->values[1];
  auto* v = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  v[0] = std::atan2(dy, dx);
  v[1] = previous_speed_ > 0.0 && rng_.uniform01() < 0.8
             ? previous_speed_
             : speed_order(rng_, si_->getControlSpace().get());
  // The distance in propagation steps at the surge speed (the speed is constant in this model).
  const double step_m = std::max(0.1, speed_mps_) * si_->getPropagationStepSize();
  const unsigned lo = si_->getMinControlDuration(), hi = si_->getMaxControlDuration();
  const unsigned steps =
      std::clamp(static_cast<unsigned>(std::ceil(std::hypot(dx, dy) / step_m)), lo, hi);
  return si_->propagateWhileValid(source, control, steps, dest);
}

unsigned int CourseDirectedSampler::sampleTo(oc::Control* control, const oc::Control* previous,
                                             const ob::State* source, ob::State* dest) {
  // The speed order mostly stays what it was (a navigator changes speed rarely).
  previous_speed_ =
      previous ? previous->as<oc::RealVectorControlSpace::ControlType>()->values[1] : 0.0;
  const unsigned n = sampleTo(control, source, dest);
  previous_speed_ = 0.0;
  return n;
}

ShipValidityChecker::ShipValidityChecker(const oc::SpaceInformationPtr& si, const world::World& w,
                                         bool domain_hard)
    : ob::StateValidityChecker(si.get()), world_(w), domain_hard_(domain_hard) {}

bool ShipValidityChecker::isValid(const ob::State* s) const {
  if (!si_->satisfiesBounds(s)) return false;
  const motion::ShipState ship = to_ship_state(s);
  world::OwnPose pose{{ship.x_W_m, ship.y_W_m}, ship.psi_rad, ship.u_mps, ship.delta_rad, ship.t_s};
  if (!world_.hull_clear(pose)) return false;
  // Rule 10(b)(i): never against the flow of a lane (colregs/routeing_rules.hpp); the rest of
  // rules 9 and 10 is priced by the objective.
  if (!world_.routeing().empty() &&
      colregs::against_traffic(world_.routeing(), pose.p_W, pose.psi_rad))
    return false;
  return !domain_hard_ || world_.intrusions(pose).intrusions.empty();
}

DomainObjective::DomainObjective(const ob::SpaceInformationPtr& si, const world::World& w,
                                 const Problem& options)
    : ob::OptimizationObjective(si), world_(w), options_(options) {
  description_ = "time + domain intrusion + rudder effort";
}

double DomainObjective::rate(const ob::State* s) const {
  return cost_rate(world_, options_, to_ship_state(s)).rate;
}

ob::Cost DomainObjective::stateCost(const ob::State*) const {
  return identityCost();
}

ob::Cost DomainObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const double t1 =
      s1->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kRest)->values[kT];
  const double t2 =
      s2->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kRest)->values[kT];
  return ob::Cost(0.5 * (rate(s1) + rate(s2)) * std::abs(t2 - t1));
}

ob::Cost DomainObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  // Admissible: the straight line at the own speed, with nothing but the time weight.
  const auto* a = s1->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const auto* b = s2->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const double d = std::hypot(a->values[0] - b->values[0], a->values[1] - b->values[1]);
  return ob::Cost(options_.planner.w_time * d / world_.scenario().own.speed_mps);
}

GoalDisk::GoalDisk(const ob::SpaceInformationPtr& si, const world::Goal& goal)
    : ob::GoalSampleableRegion(si), goal_(goal) {
  // OMPL's GoalRegion tests distance < threshold (strictly); distanceGoal is 0 inside the disk.
  setThreshold(1e-6);
}

double GoalDisk::distanceGoal(const ob::State* s) const {
  const auto* p = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
  return std::max(
      0.0, std::hypot(p->values[0] - goal_.p_W.x(), p->values[1] - goal_.p_W.y()) - goal_.radius_m);
}

bool GoalDisk::isSatisfied(const ob::State* s, double* distance) const {
  const bool ok = ob::GoalRegion::isSatisfied(s, distance);
  if (ok && first_s_ < 0.0) {
    first_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  return ok;
}

void GoalDisk::sampleGoal(ob::State* s) const {
  if (!sampler_) sampler_ = si_->allocStateSampler();
  sampler_->sampleUniform(s);
  auto* p = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kPosition);
  const double a = rng_.uniformReal(-units::kPi, units::kPi),
               r = goal_.radius_m * std::sqrt(rng_.uniform01());
  p->values[0] = goal_.p_W.x() + r * std::cos(a);
  p->values[1] = goal_.p_W.y() + r * std::sin(a);
}

}  // namespace dqsd::plan::detail
