#include "dqsd/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::world {
namespace {

constexpr double kKnot = 1852.0 / 3600.0;
// Automatic congestion (ConditionField): N targets within this radius give ω₄ = min(1, N / 10).
constexpr double kCongestionRadius_m = 3.0 * 1852.0;
constexpr double kCongestionSaturation = 10.0;
// Lowest speed at which a domain is evaluated: eq. (5) and eq. (11) are singular at V = 0.
constexpr double kMinDomainSpeed_mps = 1.0 * kKnot;
constexpr int kDomainPolygonVertices = 32;

Eigen::Vector2d to_body(const Eigen::Vector2d& p_W, double psi, const Eigen::Vector2d& q_W) {
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Vector2d d = q_W - p_W;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

domain::Polygon to_world(const domain::Polygon& poly_B, const Eigen::Vector2d& p_W, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  domain::Polygon out;
  out.reserve(poly_B.size());
  for (const auto& q : poly_B) out.emplace_back(p_W.x() + c * q.x() - s * q.y(), p_W.y() + s * q.x() + c * q.y());
  return out;
}

domain::Polygon rectangle(double length, double beam) { return domain::hull_rectangle(length, beam); }

}  // namespace

const char* to_string(IntrusionKind kind) {
  switch (kind) {
    case IntrusionKind::area_in_own_domain: return "area_in_own_domain";
    case IntrusionKind::target_in_own_domain: return "target_in_own_domain";
    case IntrusionKind::own_in_target_domain: return "own_in_target_domain";
  }
  return "unknown";
}

double ClearanceReport::max_degree() const {
  double m = 0.0;
  for (const auto& i : intrusions) m = std::max(m, i.degree);
  return m;
}

double ClearanceReport::sum_of_degrees() const {
  double s = 0.0;
  for (const auto& i : intrusions) s += i.degree;
  return s;
}

double min_f_over_polygon(const domain::Qsd& qsd, const domain::Polygon& poly_B) {
  if (domain::contains(poly_B, Eigen::Vector2d::Zero())) return 0.0;
  constexpr double kGolden = 0.6180339887498949;
  constexpr int kIterations = 40;  // bracket shrinks to 0.618^40 ≈ 4e-9 of the edge
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = poly_B.size(); i < n; ++i) {
    const Eigen::Vector2d a = poly_B[i], b = poly_B[(i + 1) % n];
    const auto f = [&](double t) { return qsd.f(a + t * (b - a)); };
    double lo = 0.0, hi = 1.0;
    double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int k = 0; k < kIterations; ++k) {
      if (f1 < f2) {
        hi = x2; x2 = x1; f2 = f1; x1 = hi - kGolden * (hi - lo); f1 = f(x1);
      } else {
        lo = x1; x1 = x2; f1 = f2; x2 = lo + kGolden * (hi - lo); f2 = f(x2);
      }
    }
    best = std::min({best, f1, f2, f(0.0), f(1.0)});
  }
  return best;
}

double intrusion_degree(const domain::Qsd& qsd, const Eigen::Vector2d& p_W, double psi_rad,
                        const domain::Polygon& polygon_W) {
  domain::Polygon poly_B;
  poly_B.reserve(polygon_W.size());
  for (const auto& q : polygon_W) poly_B.push_back(to_body(p_W, psi_rad, q));
  const double f = min_f_over_polygon(qsd, poly_B);
  return std::max(0.0, 1.0 - std::pow(f, 1.0 / qsd.k()));
}

World::World(Scenario scenario) : scenario_(std::move(scenario)) {
  own_model_ = std::make_unique<DqsdModel>(ShipSubmodel(scenario_.own.ship));
  std::map<std::string, std::shared_ptr<const DqsdModel>> by_ship;  // share a model per ship name
  for (const TargetShip& t : scenario_.targets) {
    if (!t.ship) {
      target_models_.push_back(nullptr);
      continue;
    }
    auto& model = by_ship[t.ship->particulars.name];
    if (!model) model = std::make_shared<DqsdModel>(ShipSubmodel(*t.ship));
    target_models_.push_back(model);
  }
  const auto& p = scenario_.own.ship.particulars;
  collision_ = std::make_unique<CollisionWorld>(scenario_.map, rectangle(p.length_m, p.beam_m));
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
    for (const TargetShip& t : scenario_.targets) {
      if ((t.at(t_s).p_W - p_W).norm() <= kCongestionRadius_m) ++n;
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
  const TargetShip& t = scenario_.targets[i];
  const TargetPose pose = t.at(t_s);
  const double speed = std::max(pose.speed_mps, kMinDomainSpeed_mps);
  const double C = circumstance_.C(conditions_at(pose.p_W, t_s));
  const double k = human_.k(t.navigator);
  if (target_models_[i]) {
    DqsdInputs in;
    in.speed_mps = speed;
    in.rudder_order_rad = 0.0;  // a target's rudder is unknown: Δ of §5.5, its widest domain
    in.navigator = t.navigator;
    return domain::Qsd(target_models_[i]->ship_submodel().evaluate(speed, 0.0).Q.scaled(C), k);
  }
  return domain::Qsd(domain::wang_radii(t.length_m, speed / kKnot).scaled(C), k);  // eq. (4)-(5)
}

bool World::hull_clear(const OwnPose& pose, std::string* contact_id) const {
  const int area = collision_->hull_contact(pose.p_W, pose.psi_rad);
  if (area >= 0) {
    if (contact_id) *contact_id = scenario_.map.polygons[static_cast<std::size_t>(area)].id;
    return false;
  }
  if (scenario_.targets.empty()) return true;
  const domain::Polygon hull = own_hull_W(pose.p_W, pose.psi_rad);
  const double own_reach = 0.5 * std::hypot(scenario_.own.ship.particulars.length_m,
                                            scenario_.own.ship.particulars.beam_m);
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetShip& t = scenario_.targets[i];
    const TargetPose tp = t.at(pose.t_s);
    if ((tp.p_W - pose.p_W).norm() > own_reach + 0.5 * std::hypot(t.length_m, t.beam_m)) continue;
    if (rings_overlap(hull, target_hull_W(i, tp))) {
      if (contact_id) *contact_id = t.id;
      return false;
    }
  }
  return true;
}

ClearanceReport World::query(const OwnPose& pose) const {
  ClearanceReport r;
  r.hull_contact = !hull_clear(pose, &r.contact_id);
  r.area_clearance_m = collision_->clearance_m(pose.p_W, pose.psi_rad);
  r.min_clearance_m = r.area_clearance_m;
  const domain::Polygon hull = own_hull_W(pose.p_W, pose.psi_rad);

  const domain::Qsd own = own_domain(pose).domain();
  const domain::Radii& R = own.radii();
  const double own_reach = std::max({R.fore_m, R.aft_m, R.starb_m, R.port_m});
  // Areas in the own domain: FCL finds the convex pieces overlapping the domain polygon (an
  // inscribed polygon, refined by the exact gauge minimisation below).
  const domain::Polygon domain_W =
      to_world(own.boundary_polygon(kDomainPolygonVertices), pose.p_W, pose.psi_rad);
  std::map<std::size_t, double> area_degree;
  for (std::size_t piece : collision_->pieces_overlapping(domain_W)) {
    const double d = intrusion_degree(own, pose.p_W, pose.psi_rad, collision_->piece(piece));
    double& best = area_degree[collision_->area_of_piece(piece)];
    best = std::max(best, d);
  }
  for (const auto& [area, degree] : area_degree) {
    if (degree > 0.0) r.intrusions.push_back({IntrusionKind::area_in_own_domain, scenario_.map.polygons[area].id, degree});
  }
  // Targets: bounding-circle culling, then exact tests.
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetShip& t = scenario_.targets[i];
    const TargetPose tp = t.at(pose.t_s);
    const domain::Polygon target_hull = target_hull_W(i, tp);
    r.min_clearance_m = std::min(r.min_clearance_m, distance(hull, target_hull));
    const double gap = (tp.p_W - pose.p_W).norm();
    const double target_half = 0.5 * std::hypot(t.length_m, t.beam_m);
    if (gap <= own_reach + target_half) {
      const double d = intrusion_degree(own, pose.p_W, pose.psi_rad, target_hull);
      if (d > 0.0) r.intrusions.push_back({IntrusionKind::target_in_own_domain, t.id, d});
    }
    const domain::Qsd theirs = target_domain(i, pose.t_s);
    const domain::Radii& Q = theirs.radii();
    const double their_reach = std::max({Q.fore_m, Q.aft_m, Q.starb_m, Q.port_m});
    const double own_half = 0.5 * std::hypot(scenario_.own.ship.particulars.length_m,
                                             scenario_.own.ship.particulars.beam_m);
    if (gap <= their_reach + own_half) {
      const double d = intrusion_degree(theirs, tp.p_W, tp.psi_rad, hull);
      if (d > 0.0) r.intrusions.push_back({IntrusionKind::own_in_target_domain, t.id, d});
    }
  }
  if (r.hull_contact) r.min_clearance_m = 0.0;
  return r;
}

}  // namespace dqsd::world
