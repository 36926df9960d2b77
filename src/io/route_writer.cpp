#include "dqsd/io/route_writer.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io {
namespace {

constexpr double kKnot = units::kKnot_mps;
constexpr double kDeg = units::kDegree_rad;

/// The pose of the objective (δ₀ = the evasive rudder): the domains written are the ones planned
/// with.
world::OwnPose pose_of(const plan::PlannerOptions& planner, const plan::TrajectoryPoint& p) {
  return plan::objective_pose(planner, p.state);
}

double heading_deg(double psi) {
  double d = std::fmod(psi / kDeg, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

double round_to(double v, double q) {
  return std::round(v / q) * q;
}

}  // namespace

std::string route_geojson(const world::World& w, const plan::PlannerOptions& planner,
                          const plan::Trajectory& t, const std::string& name,
                          double domain_interval_s) {
  using nlohmann::json;
  const auto& proj = w.scenario().projection;
  json coords = json::array(), ts = json::array(), kn = json::array(), rud = json::array(),
       hdg = json::array(), rf = json::array(), ra = json::array(), rs = json::array(),
       rp = json::array(), cc = json::array(), kk = json::array();
  json features = json::array();
  double next_domain_t = -1.0;
  for (const auto& p : t) {
    const world::GeoPoint g = proj.to_geo({p.state.x_W_m, p.state.y_W_m});
    coords.push_back({round_to(g.lon_deg, 1e-7), round_to(g.lat_deg, 1e-7)});
    ts.push_back(round_to(p.state.t_s, 1e-3));
    kn.push_back(round_to(std::hypot(p.state.u_mps, p.state.v_mps) / kKnot, 1e-3));
    rud.push_back(round_to(p.rudder_order_rad / kDeg, 1e-3));
    hdg.push_back(round_to(heading_deg(p.state.psi_rad), 1e-3));
    const DqsdParameters d = w.own_domain(pose_of(planner, p));
    const domain::Radii r = d.radii();
    rf.push_back(round_to(r.fore_m, 1e-2));
    ra.push_back(round_to(r.aft_m, 1e-2));
    rs.push_back(round_to(r.starb_m, 1e-2));
    rp.push_back(round_to(r.port_m, 1e-2));
    cc.push_back(round_to(d.C, 1e-6));
    kk.push_back(round_to(d.k, 1e-6));
    if (p.state.t_s >= next_domain_t) {
      next_domain_t = p.state.t_s + domain_interval_s;
      json ring = json::array();
      const double c = std::cos(p.state.psi_rad), s = std::sin(p.state.psi_rad);
      auto poly = d.domain().boundary_polygon(48);
      poly.push_back(poly.front());
      for (const auto& q : poly) {
        const world::GeoPoint gq = proj.to_geo(
            {p.state.x_W_m + c * q.x() - s * q.y(), p.state.y_W_m + s * q.x() + c * q.y()});
        ring.push_back({round_to(gq.lon_deg, 1e-7), round_to(gq.lat_deg, 1e-7)});
      }
      features.push_back(
          {{"type", "Feature"},
           {"properties", {{"kind", "own_domain"}, {"t_s", round_to(p.state.t_s, 1e-3)}}},
           {"geometry", {{"type", "Polygon"}, {"coordinates", json::array({ring})}}}});
    }
  }
  json route = {{"type", "Feature"},
                {"properties",
                 {{"kind", "route"},
                  {"name", name},
                  {"t_s", ts},
                  {"speed_kn", kn},
                  {"rudder_deg", rud},
                  {"heading_deg", hdg},
                  {"R_fore_m", rf},
                  {"R_aft_m", ra},
                  {"R_starb_m", rs},
                  {"R_port_m", rp},
                  {"C", cc},
                  {"k", kk}}},
                {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}};
  features.insert(features.begin(), route);
  // The waypoints a navigator would enter, from the sailed track (plan::leg_waypoints).
  const auto wps = plan::leg_waypoints(t, w.scenario().own.ship.particulars.length_m);
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const world::GeoPoint g = proj.to_geo(wps[i].p_W);
    features.push_back(
        {{"type", "Feature"},
         {"properties",
          {{"kind", "waypoint"},
           {"index", i},
           {"t_s", round_to(wps[i].t_s, 1e-3)},
           {"course_deg", round_to(heading_deg(wps[i].course_rad), 1e-3)},
           {"speed_kn", round_to(wps[i].speed_mps / kKnot, 1e-3)},
           {"turn_radius_m", round_to(wps[i].turn_radius_m, 1e-1)}}},
         {"geometry",
          {{"type", "Point"},
           {"coordinates", {round_to(g.lon_deg, 1e-7), round_to(g.lat_deg, 1e-7)}}}}});
  }
  return json({{"type", "FeatureCollection"}, {"features", features}}).dump(1) + "\n";
}

std::string route_gpx(const world::World& w, const plan::Trajectory& t, const std::string& name) {
  const auto& proj = w.scenario().projection;
  std::ostringstream o;
  o << std::setprecision(9);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<gpx version=\"1.1\" creator=\"dqsd\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
    << "  <rte>\n    <name>" << name << "</name>\n";
  double last_order = NAN, last_t = -INFINITY;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto& p = t[i];
    const bool turn = std::isnan(last_order) ||
                      std::abs(p.rudder_order_rad - last_order) > 5.0 * kDeg ||
                      (p.rudder_order_rad > 0) != (last_order > 0);
    if (!(turn || p.state.t_s - last_t >= 600.0 || i + 1 == t.size())) continue;
    last_order = p.rudder_order_rad;
    last_t = p.state.t_s;
    const world::GeoPoint g = proj.to_geo({p.state.x_W_m, p.state.y_W_m});
    o << "    <rtept lat=\"" << g.lat_deg << "\" lon=\"" << g.lon_deg << "\"><name>WP"
      << std::setw(3) << std::setfill('0') << ++n << std::setfill(' ')
      << "</name><desc>t=" << std::setprecision(6) << p.state.t_s << " s</desc></rtept>\n"
      << std::setprecision(9);
  }
  o << "  </rte>\n</gpx>\n";
  return o.str();
}

std::string trajectory_csv(const world::World& w, const plan::PlannerOptions& planner,
                           const plan::Trajectory& t) {
  const auto& proj = w.scenario().projection;
  std::ostringstream o;
  o << "t_s,lat_deg,lon_deg,x_m,y_m,heading_deg,speed_kn,sway_mps,yaw_rate_deg_s,rudder_deg,"
       "rudder_order_deg,R_fore_m,R_aft_m,R_starb_m,R_port_m,C,k\n";
  o << std::fixed;
  for (const auto& p : t) {
    const world::GeoPoint g = proj.to_geo({p.state.x_W_m, p.state.y_W_m});
    const DqsdParameters d = w.own_domain(pose_of(planner, p));
    const domain::Radii r = d.radii();
    o << std::setprecision(3) << p.state.t_s << ',' << std::setprecision(7) << g.lat_deg << ','
      << g.lon_deg << ',' << std::setprecision(2) << p.state.x_W_m << ',' << p.state.y_W_m << ','
      << std::setprecision(3) << heading_deg(p.state.psi_rad) << ','
      << std::hypot(p.state.u_mps, p.state.v_mps) / kKnot << ',' << std::setprecision(4)
      << p.state.v_mps << ',' << p.state.r_radps / kDeg << ',' << std::setprecision(3)
      << p.state.delta_rad / kDeg << ',' << p.rudder_order_rad / kDeg << ',' << std::setprecision(2)
      << r.fore_m << ',' << r.aft_m << ',' << r.starb_m << ',' << r.port_m << ','
      << std::setprecision(6) << d.C << ',' << d.k << '\n';
  }
  return o.str();
}

void write_file_atomically(const std::string& dir, const std::string& name,
                           const std::string& contents) {
  const std::filesystem::path final_path = std::filesystem::path(dir) / name;
  const std::filesystem::path tmp = std::filesystem::path(dir) / ("." + name + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << contents;
    if (!out) throw InputError(tmp.string(), 0, "", "", "could not write the output file");
  }
  std::filesystem::rename(tmp, final_path);
}

void prepare_output_dir(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir))
      throw InputError(dir, 0, "--out", dir, "exists and is not a directory");
    if (!fs::is_empty(dir) && !force) {
      throw InputError(dir, 0, "--out", dir,
                       "exists and is not empty; give --force to overwrite its files");
    }
  } else {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
      throw InputError(dir, 0, "--out", dir, "could not create the directory: " + ec.message());
  }
}

}  // namespace dqsd::io
