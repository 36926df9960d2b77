#include "dqsd/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "dqsd/domain/qsd_polygon.hpp"
#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::world {
namespace {

// Automatic congestion (ConditionField): N targets within this radius give ω₄ = min(1, N / 10).
constexpr double kCongestionRadius_m = 3.0 * units::kNauticalMile_m;
constexpr double kCongestionSaturation = 10.0;

using domain::intrusion_degree;
using domain::to_world;

domain::Polygon rectangle(double length, double beam) {
  return domain::hull_rectangle(length, beam);
}

}  // namespace

const char* to_string(IntrusionKind kind) {
  switch (kind) {
    case IntrusionKind::area_in_own_domain:
      return "area_in_own_domain";
    case IntrusionKind::target_in_own_domain:
      return "target_in_own_domain";
    case IntrusionKind::own_in_target_domain:
      return "own_in_target_domain";
  }
  return "unknown";
}

double IntrusionReport::max_degree() const {
  double m = 0.0;
  for (const auto& i : intrusions) m = std::max(m, i.degree);
  return m;
}

double IntrusionReport::sum_of_degrees() const {
  double s = 0.0;
  for (const auto& i : intrusions) s += i.degree;
  return s;
}

World::World(Scenario scenario, double hull_margin_m)
    : scenario_(std::move(scenario)), hull_margin_m_(hull_margin_m) {
  if (!(hull_margin_m >= 0.0) || !std::isfinite(hull_margin_m)) {
    throw std::invalid_argument("hull margin must be finite and >= 0, got " +
                                std::to_string(hull_margin_m));
  }
  own_model_ = std::make_shared<const DqsdModel>(ShipSubmodel(scenario_.own.ship));
  const auto& p = scenario_.own.ship.particulars;
  collision_ = std::make_shared<const CollisionWorld>(
      scenario_.map, rectangle(p.length_m + 2.0 * hull_margin_m_, p.beam_m + 2.0 * hull_margin_m_));
  probe_ = std::make_unique<CollisionWorld::Probe>(collision_->make_probe());
  routeing_ = std::make_shared<const RouteingIndex>(scenario_.map.routeing);
  build_traffic();
}

namespace {

/// The same chart: the same areas in the same order with the same rings (what the decomposition
/// was built from).
bool same_map(const Map& a, const Map& b) {
  if (a.polygons.size() != b.polygons.size()) return false;
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    const MapPolygon &x = a.polygons[i], &y = b.polygons[i];
    if (x.id != y.id || x.kind != y.kind || x.outer != y.outer || x.holes != y.holes) return false;
  }
  return true;
}

}  // namespace

World::World(Scenario scenario, const World& statics)
    : scenario_(std::move(scenario)),
      hull_margin_m_(statics.hull_margin_m_),
      own_model_(statics.own_model_),
      collision_(statics.collision_),
      probe_(std::make_unique<CollisionWorld::Probe>(collision_->make_probe())) {
  const auto &p = scenario_.own.ship.particulars, &q = statics.scenario_.own.ship.particulars;
  if (p.name != q.name || p.length_m != q.length_m || p.beam_m != q.beam_m) {
    throw std::invalid_argument(
        "World: the own ship differs from the one the shared geometry was built for");
  }
  if (!same_map(scenario_.map, statics.scenario_.map)) {
    throw std::invalid_argument(
        "World: the map differs from the one the shared geometry was built for");
  }
  // Rebuilt, not shared: same_map compares the obstacles only, and this is cheap.
  routeing_ = std::make_shared<const RouteingIndex>(scenario_.map.routeing);
  build_traffic();
}

void World::build_traffic() {
  std::map<std::string, std::unique_ptr<const ShipSubmodel>> by_ship;  // one per ship name
  for (const TargetShip& t : scenario_.targets) {
    const ShipSubmodel* model = nullptr;
    if (t.ship) {
      auto& m = by_ship[t.ship->particulars.name];
      if (!m) m = std::make_unique<const ShipSubmodel>(*t.ship);
      model = m.get();
    }
    target_domains_.emplace_back(t, model, human_, circumstance_.max_C());
    TrafficCache c;
    c.constant_course = t.track.empty() && t.waypoints_W.size() < 2;
    c.dir_W = Eigen::Vector2d(std::cos(t.course_rad), std::sin(t.course_rad));
    c.half_diagonal_m = 0.5 * std::hypot(t.length_m, t.beam_m);
    traffic_.push_back(c);
  }
}

TargetPose World::target_pose(std::size_t i, double t_s) const {
  const TargetShip& t = scenario_.targets[i];
  const TrafficCache& c = traffic_[i];
  if (!c.constant_course) return t.at(t_s);
  TargetPose pose;  // TargetShip::at's constant course, with its unit vector kept
  pose.speed_mps = t.speed_mps;
  pose.p_W = t.start_W + t.speed_mps * t_s * c.dir_W;
  pose.psi_rad = t.course_rad;
  return pose;
}

World::~World() = default;

domain::Polygon World::own_hull_W(const Eigen::Vector2d& p_W, double psi_rad) const {
  const auto& p = scenario_.own.ship.particulars;
  return to_world(rectangle(p.length_m, p.beam_m), p_W, psi_rad);
}

domain::Polygon World::target_hull_W(std::size_t i, const TargetPose& pose) const {
  const TargetShip& t = scenario_.targets[i];
  return to_world(rectangle(t.length_m, t.beam_m), pose.p_W, pose.psi_rad);
}

Circumstances World::conditions_at(const Eigen::Vector2d& p_W, double t_s) const {
  Circumstances c = scenario_.conditions.at(p_W, t_s);
  if (scenario_.conditions.congestion_auto) {
    int n = 0;
    for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
      if ((target_pose(i, t_s).p_W - p_W).norm() <= kCongestionRadius_m) ++n;
    }
    c.congestion = std::min(1.0, n / kCongestionSaturation);
  }
  return c;
}

DqsdParameters World::own_domain(const OwnPose& pose) const {
  DqsdInputs in;
  in.speed_mps = std::max(pose.speed_mps, kMinDomainSpeed_mps);
  in.rudder_order_rad = pose.rudder_order_rad;
  in.navigator = scenario_.own.navigator.at(pose.t_s);
  in.conditions = conditions_at(pose.p_W, pose.t_s);
  return own_model_->evaluate(in);
}

domain::Qsd World::target_domain(std::size_t i, double t_s) const {
  const TargetPose pose = target_pose(i, t_s);
  const double C = circumstance_.C(conditions_at(pose.p_W, t_s));
  return target_domains_[i].at_zoom(C);
}

bool World::hull_clear(const OwnPose& pose, std::string* contact_id) const {
  if (const auto area = collision_->hull_contact(*probe_, pose.p_W, pose.psi_rad)) {
    if (contact_id) *contact_id = scenario_.map.polygons[*area].id;
    return false;
  }
  if (scenario_.targets.empty()) return true;
  const auto& part = scenario_.own.ship.particulars;
  const domain::Polygon hull =
      to_world(rectangle(part.length_m + 2.0 * hull_margin_m_, part.beam_m + 2.0 * hull_margin_m_),
               pose.p_W, pose.psi_rad);
  const double own_reach =
      0.5 * std::hypot(part.length_m + 2.0 * hull_margin_m_, part.beam_m + 2.0 * hull_margin_m_);
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetShip& t = scenario_.targets[i];
    const TargetPose tp = target_pose(i, pose.t_s);
    if ((tp.p_W - pose.p_W).norm() > own_reach + traffic_[i].half_diagonal_m) continue;
    if (rings_overlap(hull, target_hull_W(i, tp))) {
      if (contact_id) *contact_id = t.id;
      return false;
    }
  }
  return true;
}

ClearanceReport World::query(const OwnPose& pose) const {
  ClearanceReport r;
  static_cast<IntrusionReport&>(r) = intrusions(pose);  // then the clearances
  r.area_clearance_m = collision_->clearance_m(*probe_, pose.p_W, pose.psi_rad);
  r.min_clearance_m = r.area_clearance_m;
  const domain::Polygon hull = own_hull_W(pose.p_W, pose.psi_rad);
  const double own_half = 0.5 * std::hypot(scenario_.own.ship.particulars.length_m,
                                           scenario_.own.ship.particulars.beam_m);
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetPose tp = target_pose(i, pose.t_s);
    // Bounding circles give a lower bound; the exact distance only where it could be smaller.
    const double lower = (tp.p_W - pose.p_W).norm() - own_half - traffic_[i].half_diagonal_m;
    if (lower < r.min_clearance_m) {
      r.min_clearance_m = std::min(r.min_clearance_m, distance(hull, target_hull_W(i, tp)));
    }
  }
  if (r.hull_contact) r.min_clearance_m = 0.0;
  return r;
}

IntrusionReport World::intrusions(const OwnPose& pose) const {
  IntrusionReport r;
  r.hull_contact = !hull_clear(pose, &r.contact_id);
  const domain::Polygon hull = own_hull_W(pose.p_W, pose.psi_rad);
  const domain::Qsd own = own_domain(pose).domain();
  const domain::Radii& R = own.radii();
  const double own_reach = std::max({R.fore_m, R.aft_m, R.starb_m, R.port_m});
  const double own_half = 0.5 * std::hypot(scenario_.own.ship.particulars.length_m,
                                           scenario_.own.ship.particulars.beam_m);

  // Areas in the own domain: FCL's broad phase finds the convex pieces near the domain's bounding
  // box (W-aligned box around the rotated body box); the exact gauge minimisation decides.
  const domain::Polygon box_B{
      {R.fore_m, R.starb_m}, {-R.aft_m, R.starb_m}, {-R.aft_m, -R.port_m}, {R.fore_m, -R.port_m}};
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& c : to_world(box_B, pose.p_W, pose.psi_rad)) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  std::map<std::size_t, double> area_degree;
  for (std::size_t piece : collision_->pieces_near(*probe_, lo, hi)) {
    const double d = intrusion_degree(own, pose.p_W, pose.psi_rad, collision_->piece(piece));
    if (d > 0.0) {
      double& best = area_degree[collision_->area_of_piece(piece)];
      best = std::max(best, d);
    }
  }
  for (const auto& [area, degree] : area_degree) {
    r.intrusions.push_back(
        {IntrusionKind::area_in_own_domain, scenario_.map.polygons[area].id, degree});
  }
  // Targets: bounding-circle culling, then exact tests.
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetShip& t = scenario_.targets[i];
    const TargetPose tp = target_pose(i, pose.t_s);
    const double gap = (tp.p_W - pose.p_W).norm();
    const double target_half = traffic_[i].half_diagonal_m;
    if (gap <= own_reach + target_half) {
      const double d = intrusion_degree(own, pose.p_W, pose.psi_rad, target_hull_W(i, tp));
      if (d > 0.0) r.intrusions.push_back({IntrusionKind::target_in_own_domain, t.id, d});
    }
    if (gap <= target_domains_[i].reach_bound_m() + own_half) {
      const domain::Qsd theirs = target_domain(i, pose.t_s);
      const double d = intrusion_degree(theirs, tp.p_W, tp.psi_rad, hull);
      if (d > 0.0) r.intrusions.push_back({IntrusionKind::own_in_target_domain, t.id, d});
    }
  }
  return r;
}

}  // namespace dqsd::world
