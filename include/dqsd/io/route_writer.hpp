#pragma once
// Route outputs: GeoJSON (route with per-vertex data, domain polygons), GPX 1.1 route, CSV.
#include <string>

#include "dqsd/plan/options.hpp"
#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::io {

/// GeoJSON FeatureCollection: a LineString with per-vertex arrays t_s, speed_kn, rudder_deg
/// (order), heading_deg, R_fore_m, R_aft_m, R_starb_m, R_port_m (C·Q), C, k; and the own domain as
/// Polygons every domain_interval_s (property t_s), kind "own_domain". The own DQSD here and in
/// trajectory_csv is the objective's, with the evasive rudder of `planner` (plan/objective.hpp).
std::string route_geojson(const world::World& w, const plan::PlannerOptions& planner,
                          const plan::Trajectory& t, const std::string& name,
                          double domain_interval_s = 300.0);

/// GPX 1.1 <rte>: the start, each knot where the rudder order changes side or by > 5°, a point at
/// least every 10 minutes, and the end.
std::string route_gpx(const world::World& w, const plan::Trajectory& t, const std::string& name);

/// One row per knot: t_s, lat_deg, lon_deg, x_m, y_m, heading_deg, speed_kn, sway_mps,
/// yaw_rate_deg_s, rudder_deg, rudder_order_deg, R_fore_m, R_aft_m, R_starb_m, R_port_m, C, k.
std::string trajectory_csv(const world::World& w, const plan::PlannerOptions& planner,
                           const plan::Trajectory& t);

/// Writes `contents` to dir/name through a temporary file and a rename, so a file is either
/// complete or absent.
void write_file_atomically(const std::string& dir, const std::string& name,
                           const std::string& contents);

/// Makes an output directory. An existing non-empty directory is an InputError unless force.
void prepare_output_dir(const std::string& dir, bool force);

}  // namespace dqsd::io
