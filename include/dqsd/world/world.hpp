#pragma once
// The world of one scenario: is the own ship at this pose and time clear, and by how much does it
// intrude on anyone's domain?
#include <memory>
#include <string>
#include <vector>

#include "dqsd/core/dqsd.hpp"
#include "dqsd/world/collision_world.hpp"
#include "dqsd/world/routeing_index.hpp"
#include "dqsd/world/scenario.hpp"
#include "dqsd/world/target_domain.hpp"

namespace dqsd::world {

/// The own ship at one instant.
struct OwnPose {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double psi_rad = 0.0;
  double speed_mps = 0.0;
  double rudder_order_rad = 0.0;
  double t_s = 0.0;
};

enum class IntrusionKind {
  area_in_own_domain,    ///< land, shoal or restricted area inside the own domain
  target_in_own_domain,  ///< a target's hull inside the own domain
  own_in_target_domain,  ///< the own hull inside a target's domain
};
const char* to_string(IntrusionKind kind);

struct Intrusion {
  IntrusionKind kind = IntrusionKind::area_in_own_domain;
  std::string id;       ///< area or target id
  double degree = 0.0;  ///< intrusion degree in (0, 1]: 1 - the smallest gauge over the intruder
};

/// Whether the hull touches anything and what intrudes on the domains at a pose: what the
/// planner's cost needs (World::intrusions).
struct IntrusionReport {
  bool hull_contact = false;
  std::string contact_id;  ///< what the hull touches (area or target id)
  std::vector<Intrusion> intrusions;

  double max_degree() const;
  double sum_of_degrees() const;
};

/// The intrusions and the clearances (World::query).
struct ClearanceReport : IntrusionReport {
  double min_clearance_m = 0.0;   ///< hull to nearest area or target hull (0 in contact)
  double area_clearance_m = 0.0;  ///< hull to nearest area
};

/// Built once per scenario; queries are const but reuse scratch FCL objects, so one World per
/// thread (construction is cheap next to planning).
class World {
 public:
  /// hull_margin_m inflates the own hull in hull_clear() on every side: a planner that checks
  /// states a distance d apart plans with d/2, so that the motion between checks stays clear.
  explicit World(Scenario scenario, double hull_margin_m = 0.0);
  /// A world for an updated scenario that keeps `statics`'s chart geometry (the convex
  /// decomposition and FCL tree) and own ship model, rebuilding only what the traffic, conditions
  /// and encounters change: for replanning, and for several planners on one chart. The map, the
  /// own ship and the hull margin must be those of `statics` (checked: std::invalid_argument
  /// otherwise). Each world has its own query objects, so worlds sharing one geometry may be used
  /// from separate threads (constructing one reads `statics` only).
  World(Scenario scenario, const World& statics);
  ~World();

  const Scenario& scenario() const { return scenario_; }
  const DqsdModel& own_model() const { return *own_model_; }
  const CollisionWorld& collision() const { return *collision_; }
  /// The map's routeing areas prepared for point queries (empty without any): the rule 9 and 10
  /// terms of the objective read them.
  const RouteingIndex& routeing() const { return *routeing_; }

  /// The own hull (rectangle L x B about midships) at a pose, W frame (no margin).
  domain::Polygon own_hull_W(const Eigen::Vector2d& p_W, double psi_rad) const;
  double hull_margin_m() const { return hull_margin_m_; }
  domain::Polygon target_hull_W(std::size_t i, const TargetPose& pose) const;
  /// Target i's pose at t: the scenario target's TargetShip::at, with a constant course's unit
  /// vector computed once (the same numbers; the hot loops call it for every target and state).
  TargetPose target_pose(std::size_t i, double t_s) const;
  /// Half the diagonal of target i's hull: the radius of the circle about its pose that holds it.
  double target_reach_m(std::size_t i) const { return traffic_[i].half_diagonal_m; }

  /// Ω at a point and time (zones, schedule, automatic congestion).
  Circumstances conditions_at(const Eigen::Vector2d& p_W, double t_s) const;

  DqsdParameters own_domain(const OwnPose& pose) const;
  domain::Qsd target_domain(std::size_t i, double t_s) const;

  /// Hull contact with areas or target hulls only (the planner's validity test).
  bool hull_clear(const OwnPose& pose, std::string* contact_id = nullptr) const;

  /// The full report: contact, clearances and every domain intrusion.
  ClearanceReport query(const OwnPose& pose) const;

  /// Contact and intrusions only: what the planner's cost needs.
  IntrusionReport intrusions(const OwnPose& pose) const;

 private:
  Scenario scenario_;
  double hull_margin_m_ = 0.0;
  std::shared_ptr<const DqsdModel> own_model_;
  std::shared_ptr<const CollisionWorld> collision_;
  std::shared_ptr<const RouteingIndex> routeing_;
  std::unique_ptr<CollisionWorld::Probe>
      probe_;  ///< this world's own: worlds sharing collision_ may run in parallel
  std::vector<TargetDomain> target_domains_;
  struct TrafficCache {
    bool constant_course = false;  ///< no track, fewer than two waypoints
    Eigen::Vector2d dir_W = Eigen::Vector2d::Zero();
    double half_diagonal_m = 0.0;
  };
  std::vector<TrafficCache> traffic_;
  void build_traffic();  ///< the targets' domains and traffic_
  HumanSubmodel human_;
  CircumstanceSubmodel circumstance_;
};

}  // namespace dqsd::world
