#pragma once
// WGS84 latitude/longitude to local metres about an origin (world frame W: x north, y east).
#include <Eigen/Core>
#include <memory>

namespace dqsd::world {

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// Azimuthal equidistant projection on the WGS84 ellipsoid (GeographicLib, Karney 2013): the
/// distance and azimuth from the origin to every point are the geodesic ones, and the scale error
/// elsewhere is below 1e-5 within 50 km of the origin. Longitudes are unwrapped about the origin,
/// so a map across the antimeridian projects continuously.
class LocalProjection {
 public:
  explicit LocalProjection(GeoPoint origin);
  ~LocalProjection() = default;
  LocalProjection(const LocalProjection&);
  LocalProjection& operator=(const LocalProjection&);

  Eigen::Vector2d to_local(const GeoPoint& p) const;  ///< p_W = (north, east) m
  GeoPoint to_geo(const Eigen::Vector2d& p_W) const;
  const GeoPoint& origin() const { return origin_; }

 private:
  GeoPoint origin_;
};

/// Geodesic distance on WGS84 (GeographicLib), m: the reference the projection is tested against.
double geodesic_distance_m(const GeoPoint& a, const GeoPoint& b);

}  // namespace dqsd::world
