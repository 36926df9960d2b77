#include "dqsd/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::world {
namespace {

constexpr double kKnot = units::kKnot_mps;
// Automatic congestion (ConditionField): N targets within this radius give ω₄ = min(1, N / 10).
constexpr double kCongestionRadius_m = 3.0 * 1852.0;
constexpr double kCongestionSaturation = 10.0;
// Lowest speed at which a domain is evaluated: eq. (5) and eq. (11) are singular at V = 0.
constexpr double kMinDomainSpeed_mps = 1.0 * kKnot;

Eigen::Vector2d to_body(const Eigen::Vector2d& p_W, double psi, const Eigen::Vector2d& q_W) {
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Vector2d d = q_W - p_W;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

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

double min_f_over_polygon(const domain::Qsd& qsd, const domain::Polygon& poly_B,
                          Eigen::Vector2d* argmin_B) {
  if (domain::contains(poly_B, Eigen::Vector2d::Zero())) {
    if (argmin_B) *argmin_B = Eigen::Vector2d::Zero();
    return 0.0;
  }
  // The root of the derivative is bracketed to 1e-9 of the clipped edge (a micrometre on a
  // kilometre edge); Illinois converges superlinearly, so the cap is rarely reached.
  constexpr double kRootTolerance = 1e-9;
  constexpr int kMaxRootIterations = 60;
  const domain::Radii& R = qsd.radii();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = poly_B.size(); i < n; ++i) {
    const Eigen::Vector2d a = poly_B[i], d = poly_B[(i + 1) % n] - a;
    // Clip the edge to the domain's bounding box [-R_aft, R_fore] x [-R_port, R_starb]
    // (Liang-Barsky): outside it f > 1, so only the clipped part can intrude.
    double t0 = 0.0, t1 = 1.0;
    const auto clip = [&](double p, double q) {  // p t <= q
      if (p == 0.0) return q >= 0.0;
      const double r = q / p;
      if (p < 0.0) {
        if (r > t1) return false;
        t0 = std::max(t0, r);
      } else {
        if (r < t0) return false;
        t1 = std::min(t1, r);
      }
      return true;
    };
    if (!clip(-d.x(), a.x() + R.aft_m) || !clip(d.x(), R.fore_m - a.x()) ||
        !clip(-d.y(), a.y() + R.port_m) || !clip(d.y(), R.starb_m - a.y())) {
      continue;
    }
    // f_k is convex and C¹ along the edge (a convex gauge raised to k >= 1), so its minimum is
    // at an end or where its derivative changes sign: regula falsi (Illinois) on the derivative.
    const double k = qsd.k();
    const auto slope = [&](double t) {
      const Eigen::Vector2d p = a + t * d;
      const double rx = p.x() >= 0.0 ? R.fore_m : -R.aft_m;  // signed radius: |x|/R = x/rx
      const double ry = p.y() >= 0.0 ? R.starb_m : -R.port_m;
      const double u = p.x() / rx, v = p.y() / ry;
      return k * (std::pow(u, k - 1.0) * d.x() / rx + std::pow(v, k - 1.0) * d.y() / ry);
    };
    double lo = t0, hi = t1, s_lo = slope(t0), s_hi = slope(t1);
    double t_min = s_lo >= 0.0 ? t0 : s_hi <= 0.0 ? t1 : 0.5 * (t0 + t1);
    if (s_lo < 0.0 && s_hi > 0.0) {
      int side = 0;
      for (int it = 0; it < kMaxRootIterations && hi - lo > kRootTolerance * (t1 - t0); ++it) {
        const double t = (lo * s_hi - hi * s_lo) / (s_hi - s_lo);
        const double st = slope(t);
        t_min = t;
        if (st > 0.0) {
          hi = t;
          s_hi = st;
          if (side == -1) s_lo *= 0.5;
          side = -1;
        } else if (st < 0.0) {
          lo = t;
          s_lo = st;
          if (side == 1) s_hi *= 0.5;
          side = 1;
        } else {
          break;
        }
      }
    }
    const double f = qsd.f(a + t_min * d);
    if (f < best) {
      best = f;
      if (argmin_B) *argmin_B = a + t_min * d;
    }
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
  build_traffic();
}

void World::build_traffic() {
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
  // Targets keep their speed and navigator: Q before the zoom, k and the reach bound are fixed.
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetShip& t = scenario_.targets[i];
    const double speed = std::max(t.speed_mps, kMinDomainSpeed_mps);
    // A target's rudder is unknown: δ₀ = 0, i.e. Δ of §5.5, its widest domain.
    TargetDomainParts parts;
    parts.Q = target_models_[i] ? target_models_[i]->ship_submodel().evaluate(speed, 0.0).Q
                                : domain::wang_radii(t.length_m, speed / kKnot);  // eq. (4)-(5)
    parts.k = human_.k(t.navigator);
    parts.reach_bound_m = circumstance_.max_C() * std::max({parts.Q.fore_m, parts.Q.aft_m,
                                                            parts.Q.starb_m, parts.Q.port_m});
    target_parts_.push_back(parts);
  }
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
  const TargetPose pose = scenario_.targets[i].at(t_s);
  const double C = circumstance_.C(conditions_at(pose.p_W, t_s));
  return domain::Qsd(target_parts_[i].Q.scaled(C), target_parts_[i].k);
}

bool World::hull_clear(const OwnPose& pose, std::string* contact_id) const {
  const int area = collision_->hull_contact(*probe_, pose.p_W, pose.psi_rad);
  if (area >= 0) {
    if (contact_id) *contact_id = scenario_.map.polygons[static_cast<std::size_t>(area)].id;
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
  ClearanceReport r = intrusions(pose);
  r.area_clearance_m = collision_->clearance_m(*probe_, pose.p_W, pose.psi_rad);
  r.min_clearance_m = r.area_clearance_m;
  const domain::Polygon hull = own_hull_W(pose.p_W, pose.psi_rad);
  const double own_half = 0.5 * std::hypot(scenario_.own.ship.particulars.length_m,
                                           scenario_.own.ship.particulars.beam_m);
  for (std::size_t i = 0; i < scenario_.targets.size(); ++i) {
    const TargetShip& t = scenario_.targets[i];
    const TargetPose tp = t.at(pose.t_s);
    // Bounding circles give a lower bound; the exact distance only where it could be smaller.
    const double lower =
        (tp.p_W - pose.p_W).norm() - own_half - 0.5 * std::hypot(t.length_m, t.beam_m);
    if (lower < r.min_clearance_m) {
      r.min_clearance_m = std::min(r.min_clearance_m, distance(hull, target_hull_W(i, tp)));
    }
  }
  if (r.hull_contact) r.min_clearance_m = 0.0;
  return r;
}

ClearanceReport World::intrusions(const OwnPose& pose) const {
  ClearanceReport r;
  r.hull_contact = !hull_clear(pose, &r.contact_id);
  r.min_clearance_m = r.area_clearance_m = std::numeric_limits<double>::quiet_NaN();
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
    const TargetPose tp = t.at(pose.t_s);
    const double gap = (tp.p_W - pose.p_W).norm();
    const double target_half = 0.5 * std::hypot(t.length_m, t.beam_m);
    if (gap <= own_reach + target_half) {
      const double d = intrusion_degree(own, pose.p_W, pose.psi_rad, target_hull_W(i, tp));
      if (d > 0.0) r.intrusions.push_back({IntrusionKind::target_in_own_domain, t.id, d});
    }
    if (gap <= target_parts_[i].reach_bound_m + own_half) {
      const domain::Qsd theirs = target_domain(i, pose.t_s);
      const double d = intrusion_degree(theirs, tp.p_W, tp.psi_rad, hull);
      if (d > 0.0) r.intrusions.push_back({IntrusionKind::own_in_target_domain, t.id, d});
    }
  }
  return r;
}

}  // namespace dqsd::world
