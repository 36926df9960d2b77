#pragma once
// The OMPL adapter (internal to src/plan): state space, propagator, validity, objective, goal.
// State: position (R², m), heading (SO(2)), and (v, r, δ, t, u) in one real vector; control: the
// rudder order, or the course and speed orders. One conversion pair, to_ship_state /
// from_ship_state, and control_values for a control's orders.
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <chrono>
#include <random>
#include <vector>

#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/plan/problem.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::plan::detail {

namespace ob = ompl::base;
namespace oc = ompl::control;

/// OMPL's log level (none: the library never prints) and its global seed, once per process.
void configure_ompl_once();

motion::ShipState to_ship_state(const ob::State* s);
void from_ship_state(const motion::ShipState& ship, ob::State* s);

/// A control's orders: [0] the rudder order, or the course order and [1] the speed order.
inline const double* control_values(const oc::Control* c) {
  return c->as<oc::RealVectorControlSpace::ControlType>()->values;
}

/// Bounds of the state space: the box around the map, start and goal, and the time horizon.
struct SpaceBounds {
  Eigen::Vector2d lo_W, hi_W;
  double max_time_s = 0.0;
  double max_rudder_rad = 0.0;
  double max_speed_mps = 0.0;
};

ob::StateSpacePtr make_state_space(const SpaceBounds& b, double length_m);

/// Hull contact (and, with domain_hard, any intrusion) makes a state invalid.
class ShipValidityChecker : public ob::StateValidityChecker {
 public:
  ShipValidityChecker(const oc::SpaceInformationPtr& si, const world::World& w, bool domain_hard);
  bool isValid(const ob::State* s) const override;

 private:
  const world::World& world_;
  bool domain_hard_;
};

/// ∫ (w_time + w_domain Σ intrusion degrees + w_rudder (δ/δ_max)²) dt, trapezoid over the two
/// states of a motion (SST's cost sees states only, so time is in the state).
class DomainObjective : public ob::OptimizationObjective {
 public:
  /// The weights are `options`' (held by reference, as the world).
  DomainObjective(const ob::SpaceInformationPtr& si, const world::World& w, const Problem& options);
  ob::Cost stateCost(const ob::State* s) const override;
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override;
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override;

 private:
  double rate(const ob::State* s) const;
  const world::World& world_;
  const Problem& options_;
};

/// Seeds for one planning call's OMPL random number generators, drawn in order from its own
/// stream: planners in different threads then never share OMPL's process-wide seed sequence, and
/// the same seed gives the same route in any thread (docs/design.md §8).
class SeedStream {
 public:
  explicit SeedStream(unsigned seed) : gen_(seed) {}
  std::uint_fast32_t next() { return static_cast<std::uint_fast32_t>(gen_() | 1u); }

 private:
  std::mt19937 gen_;
};

/// A corridor to bias sampling toward (the guide): with probability `share`, the position is
/// drawn about a point taken uniformly along the polyline, with a normal spread of sigma_m.
struct Corridor {
  std::vector<Eigen::Vector2d> polyline_W;
  double sigma_m = 0.0;
  double share = 0.0;
};

/// Uniform and local sampling of the compound ship state (position, heading, v/r/δ/t) from a
/// locally seeded generator; uniform samples are biased toward the corridor, if one is given.
class ShipStateSampler : public ob::StateSampler {
 public:
  ShipStateSampler(const ob::StateSpace* space, std::uint_fast32_t seed, double length_m,
                   Corridor corridor = {});
  void sampleUniform(ob::State* s) override;
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* s, const ob::State* mean, double std_dev) override;

 private:
  double length_m_;
  Corridor corridor_;
  std::vector<double> cumulative_m_;  // along the corridor
  void clamp_rest(ob::State* s) const;
};

/// Uniform rudder orders from a locally seeded generator.
class RudderSampler : public oc::ControlSampler {
 public:
  RudderSampler(const oc::ControlSpace* space, std::uint_fast32_t seed);
  void sample(oc::Control* c) override;
};

/// A speed order drawn from the closed loop's set (full half of the time); the control space's
/// second dimension's upper bound is the full speed.
double speed_order(ompl::RNG& rng, const oc::ControlSpace* space);

/// Uniform course orders and speed orders from the set (course control; what SST, KPIECE1 and PDST
/// draw).
class CourseSampler : public oc::ControlSampler {
 public:
  CourseSampler(const oc::ControlSpace* space, std::uint_fast32_t seed);
  void sample(oc::Control* c) override;
};

/// Directed expansion for course control (closed-loop RRT, Kuwata et al. 2009): the course order
/// toward the target state's position, held until the ship has sailed the distance to it (in
/// whole propagation steps, within the control-duration limits) or the motion turns invalid.
/// RRT, EST and PDST call it (docs/design.md §9). The target state is overwritten with the state
/// reached.
class CourseDirectedSampler : public oc::DirectedControlSampler {
 public:
  CourseDirectedSampler(const oc::SpaceInformation* si, double speed_mps, std::uint_fast32_t seed);
  unsigned int sampleTo(oc::Control* control, const ob::State* source, ob::State* dest) override;
  unsigned int sampleTo(oc::Control* control, const oc::Control* previous, const ob::State* source,
                        ob::State* dest) override;

 private:
  double speed_mps_;
  double previous_speed_ = 0.0;
  ompl::RNG rng_;
};

/// An OMPL control planner whose own generator is seeded locally.
template <class P>
class Seeded : public P {
 public:
  Seeded(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

/// oc::SST with its witnesses' storage freed. OMPL 1.5.2's SST allocates a state and a control for
/// every witness (SST::Witness(si) is a Motion(si)) and its freeMemory() deletes the witnesses
/// without freeing either: two allocations leak per witness, about 80 kB per 0.25 s replan on the
/// large map (found by the soak's heap growth and valgrind's leak check). Freed here, before
/// SST's own destructor or clear() deletes the witness objects.
class WitnessFreeingSst : public Seeded<oc::SST> {
 public:
  using Seeded<oc::SST>::Seeded;
  ~WitnessFreeingSst() override { free_witness_storage(); }
  void clear() override {
    free_witness_storage();
    oc::SST::clear();
  }

 private:
  void free_witness_storage() {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_) si_->freeState(w->state_);
      if (w->control_) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};

/// The goal disk; remembers when it was first reached (time to first solution).
class GoalDisk : public ob::GoalSampleableRegion {
 public:
  GoalDisk(const ob::SpaceInformationPtr& si, const world::Goal& goal);
  double distanceGoal(const ob::State* s) const override;
  bool isSatisfied(const ob::State* s, double* distance) const override;
  bool isSatisfied(const ob::State* s) const override { return isSatisfied(s, nullptr); }
  void sampleGoal(ob::State* s) const override;
  unsigned int maxSampleCount() const override { return 1u << 30; }

  void seed(std::uint_fast32_t s) { rng_.setLocalSeed(s); }
  void start_clock() {
    start_ = std::chrono::steady_clock::now();
    first_s_ = -1.0;
  }
  double first_reached_s() const { return first_s_; }

 private:
  world::Goal goal_;
  mutable ompl::RNG rng_;
  mutable ob::StateSamplerPtr sampler_;
  std::chrono::steady_clock::time_point start_;
  mutable double first_s_ = -1.0;
};

}  // namespace dqsd::plan::detail
