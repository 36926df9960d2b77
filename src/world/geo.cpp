#include "dqsd/world/geo.hpp"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace dqsd::world {

LocalProjection::LocalProjection(GeoPoint origin) : origin_(origin) {}

LocalProjection::LocalProjection(const LocalProjection&) = default;
LocalProjection& LocalProjection::operator=(const LocalProjection&) = default;

Eigen::Vector2d LocalProjection::to_local(const GeoPoint& p) const {
  static const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
  double east = 0.0, north = 0.0, azimuth = 0.0, scale = 0.0;
  projection.Forward(origin_.lat_deg, origin_.lon_deg, p.lat_deg, p.lon_deg, east, north, azimuth,
                     scale);
  return {north, east};
}

GeoPoint LocalProjection::to_geo(const Eigen::Vector2d& p_W) const {
  static const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
  double lat = 0.0, lon = 0.0, azimuth = 0.0, scale = 0.0;
  projection.Reverse(origin_.lat_deg, origin_.lon_deg, p_W.y(), p_W.x(), lat, lon, azimuth, scale);
  return {lat, lon};
}

double geodesic_distance_m(const GeoPoint& a, const GeoPoint& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
  return s12;
}

}  // namespace dqsd::world
