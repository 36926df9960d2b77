#include "dqsd/domain/classic_domains.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dqsd/domain/qsd.hpp"
#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/units.hpp"

namespace dqsd::domain {
namespace {

constexpr double kMetresPerNauticalMile = units::kNauticalMile_m;

void require_positive(double value, const std::string& what) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(what + " must be finite and > 0, got " + std::to_string(value));
  }
}

/// Bearing clockwise from ahead in [0, 2π): body y is to starboard, so atan2(y, x) is clockwise.
double relative_bearing(const Eigen::Vector2d& p_B) {
  const double b = std::atan2(p_B.y(), p_B.x());
  return b < 0.0 ? b + 2.0 * units::kPi : b;
}

}  // namespace

double GaugeDomain::intrusion_degree(const Eigen::Vector2d& p_B) const {
  return std::max(0.0, 1.0 - gauge(p_B));
}

Polygon GaugeDomain::boundary_polygon(int vertex_count) const {
  if (vertex_count < 3) {
    throw std::invalid_argument("a domain polygon needs at least 3 vertices, got " +
                                std::to_string(vertex_count));
  }
  Polygon polygon;
  polygon.reserve(static_cast<std::size_t>(vertex_count));
  for (int i = 0; i < vertex_count; ++i) {
    const double theta = 2.0 * units::kPi * i / vertex_count;
    const Eigen::Vector2d direction(std::cos(theta), std::sin(theta));
    polygon.push_back(direction / gauge(direction));
  }
  return polygon;
}

EllipseDomain::EllipseDomain(std::string name, double semi_along_m, double semi_across_m,
                             const Eigen::Vector2d& centre_B)
    : name_(std::move(name)), a_(semi_along_m), b_(semi_across_m), centre_B_(centre_B) {
  require_positive(a_, name_ + " semi-axis along");
  require_positive(b_, name_ + " semi-axis across");
  const double c = std::hypot(centre_B.x() / a_, centre_B.y() / b_);
  if (!(c < 1.0)) {
    throw std::invalid_argument(name_ + ": the ship must lie inside its ellipse (offset " +
                                std::to_string(centre_B.norm()) + " m)");
  }
}

double EllipseDomain::gauge(const Eigen::Vector2d& p_B) const {
  // p/s lies on the ellipse |p/s - c|_E = 1. With t = 1/s: t²|P|² - 2t P·C + |C|² - 1 = 0 in
  // coordinates scaled by the semi-axes; |C| < 1 makes the larger root positive.
  const Eigen::Vector2d P(p_B.x() / a_, p_B.y() / b_);
  const Eigen::Vector2d C(centre_B_.x() / a_, centre_B_.y() / b_);
  const double pp = P.squaredNorm();
  if (pp == 0.0) return 0.0;
  const double pc = P.dot(C);
  const double t = (pc + std::sqrt(pc * pc - pp * (C.squaredNorm() - 1.0))) / pp;
  return 1.0 / t;
}

double EllipseDomain::area_m2() const {
  return units::kPi * a_ * b_;
}

SectorDomain::SectorDomain(std::string name, double starboard_m, double astern_m, double port_m)
    : name_(std::move(name)), starboard_m_(starboard_m), astern_m_(astern_m), port_m_(port_m) {
  require_positive(starboard_m, name_ + " starboard radius");
  require_positive(astern_m, name_ + " astern radius");
  require_positive(port_m, name_ + " port radius");
}

double SectorDomain::gauge(const Eigen::Vector2d& p_B) const {
  const double bearing_deg = relative_bearing(p_B) * 180.0 / units::kPi;
  const double radius = bearing_deg < 112.5   ? starboard_m_
                        : bearing_deg < 247.5 ? astern_m_
                                              : port_m_;
  return p_B.norm() / radius;
}

double SectorDomain::area_m2() const {
  // Sector area ½ R² Δθ: 112.5°, 135° and 112.5°.
  const double deg = units::kDegree_rad;
  return 0.5 * (starboard_m_ * starboard_m_ * 112.5 * deg + astern_m_ * astern_m_ * 135.0 * deg +
                port_m_ * port_m_ * 112.5 * deg);
}

std::unique_ptr<Domain> fujii_tanaka_1971(double length_m, Waters waters) {
  require_positive(length_m, "Fujii-Tanaka length_m");
  const bool open = waters == Waters::open_sea;
  return std::make_unique<EllipseDomain>(
      open ? "fujii-tanaka-1971" : "fujii-tanaka-1971-restricted", (open ? 8.0 : 6.0) * length_m,
      (open ? 3.2 : 1.6) * length_m);
}

std::unique_ptr<Domain> goodwin_1975() {
  return std::make_unique<SectorDomain>("goodwin-1975", 0.85 * kMetresPerNauticalMile,
                                        0.45 * kMetresPerNauticalMile,
                                        0.70 * kMetresPerNauticalMile);
}

std::unique_ptr<Domain> coldwell_1983_head_on(double length_m, double lateral_offset_m) {
  require_positive(length_m, "Coldwell length_m");
  // The ship sits lateral_offset_m to port of the centre, i.e. the centre is to starboard (+y).
  return std::make_unique<EllipseDomain>("coldwell-1983-head-on", 6.1 * length_m, 3.9 * length_m,
                                         Eigen::Vector2d(0.0, lateral_offset_m));
}

std::unique_ptr<Domain> coldwell_1983_overtaking(double length_m) {
  require_positive(length_m, "Coldwell length_m");
  return std::make_unique<EllipseDomain>("coldwell-1983-overtaking", 6.0 * length_m,
                                         1.75 * length_m);
}

std::unique_ptr<Domain> davis_1980(double radius_m,
                                   const Eigen::Vector2d& ship_offset_from_centre_B) {
  return std::make_unique<EllipseDomain>("davis-1980", radius_m, radius_m,
                                         -ship_offset_from_centre_B);
}

std::unique_ptr<Domain> kijima_furukawa_blocking(double length_m, double speed_kn) {
  return std::make_unique<Qsd>(wang_radii(length_m, speed_kn), 2.0);
}

}  // namespace dqsd::domain
