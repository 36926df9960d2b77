// `dqsd track`: sail a planned route with the LOS autopilot on the Nomoto model or the reference.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/route_reader.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/io/ship_file.hpp"
#include "dqsd/motion/mmg_model.hpp"
#include "dqsd/motion/propagate.hpp"
#include "dqsd/motion/track_keeping.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::cli {
namespace {

constexpr double kKnot = units::kKnot_mps;
constexpr double kDeg = units::kDegree_rad;

struct TrackOptions {
  std::string route;
  std::string model = "nomoto";
  std::string ship = ship::default_preset_name();
  std::string scenario;
  std::optional<double> speed_kn;  ///< none: the route's first speed
  bool json = false;
};

int run_checked(const TrackOptions& o);

int run(const TrackOptions& o) {
  try {
    return run_checked(o);
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(o.route, 0, "", "",
                         std::string("not a route.geojson of dqsd plan: ") + e.what());
  }
}

/// The route's waypoints, planned duration and first speed, from an RTZ or S-421 file.
struct ReadRoute {
  std::vector<world::GeoPoint> points;
  std::optional<double> planned_s;  ///< none: the route has no times
  std::optional<double> speed_kn;
};

ReadRoute read_exchange(const std::string& path) {
  ReadRoute r;
  const std::vector<io::RouteWaypoint> wps = io::read_exchange_route(path);
  for (const auto& w : wps) r.points.push_back(w.position);
  if (wps.front().eta_unix_s && wps.back().eta_unix_s)
    r.planned_s = *wps.back().eta_unix_s - *wps.front().eta_unix_s;
  if (wps.front().speed_kn) r.speed_kn = *wps.front().speed_kn;
  return r;
}

ReadRoute read_geojson(const TrackOptions& o) {
  std::ifstream in(o.route);
  if (!in) throw io::InputError(o.route, 0, "", "", "route file not found");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(o.route, 0, "", "", std::string("not valid JSON: ") + e.what());
  }
  const nlohmann::json* line = nullptr;
  if (!j.is_object() || !j.contains("features") || !j["features"].is_array()) {
    throw io::InputError(o.route, 0, "features", "", "not a GeoJSON FeatureCollection");
  }
  for (const auto& f : j["features"]) {
    if (f.contains("geometry") && f["geometry"].value("type", "") == "LineString") {
      line = &f;
      break;
    }
  }
  if (!line)
    throw io::InputError(o.route, 0, "features", "",
                         "no LineString feature (a route.geojson of dqsd plan)");
  const auto& coords = (*line)["geometry"]["coordinates"];
  if (!coords.is_array() || coords.size() < 2)
    throw io::InputError(o.route, 0, "coordinates", "", "needs at least 2 positions");
  ReadRoute r;
  for (const auto& c : coords) r.points.push_back({c[1].get<double>(), c[0].get<double>()});
  const auto& props = (*line)["properties"];
  if (props.contains("t_s"))
    r.planned_s = props["t_s"].back().get<double>() - props["t_s"][0].get<double>();
  if (props.contains("speed_kn")) r.speed_kn = props["speed_kn"][0].get<double>();
  return r;
}

int run_checked(const TrackOptions& o) {
  const ReadRoute route = io::is_exchange_route(o.route) ? read_exchange(o.route) : read_geojson(o);
  std::unique_ptr<world::Scenario> sc;
  if (!o.scenario.empty()) sc = std::make_unique<world::Scenario>(io::read_scenario(o.scenario));
  const world::LocalProjection proj =
      sc ? sc->projection : world::LocalProjection(route.points.front());
  std::vector<Eigen::Vector2d> wp;
  for (const auto& g : route.points) wp.push_back(proj.to_local(g));
  const std::optional<double> planned_s = route.planned_s;
  const double speed_kn = o.speed_kn ? *o.speed_kn : route.speed_kn.value_or(0.0);
  if (!(speed_kn > 0.0 && speed_kn <= 50.0))
    throw UsageError("--speed-kn: give a speed in (0, 50] kn (the route has none)");
  const double V = speed_kn * kKnot;

  motion::ShipState start;
  start.x_W_m = wp[0].x();
  start.y_W_m = wp[0].y();
  start.psi_rad = std::atan2(wp[1].y() - wp[0].y(), wp[1].x() - wp[0].x());
  start.u_mps = V;
  motion::TrackKeepingOptions opt;
  motion::StepFunction step;
  std::unique_ptr<motion::SwayYawModel> nomoto;
  std::unique_ptr<motion::MmgModel> mmg;
  double L = 0.0, B = 0.0;
  if (o.model == "nomoto") {
    const ship::Ship s = io::load_ship(o.ship);
    L = s.particulars.length_m;
    B = s.particulars.beam_m;
    opt.max_rudder_rad = s.particulars.rudder.max_rad;
    nomoto = std::make_unique<motion::SwayYawModel>(
        motion::SwayYawModel::of(s, V, motion::SurgeMode::free));
    step = [m = nomoto.get()](const motion::ShipState& s0, double d, double dt) {
      return motion::rk4_step(*m, s0, d, dt);
    };
  } else {
    const motion::MmgParameters p = motion::MmgParameters::kvlcc2();
    L = p.L;
    B = p.B;
    mmg = std::make_unique<motion::MmgModel>(p, motion::MmgModel::propeller_for_speed(p, V));
    step = [m = mmg.get()](const motion::ShipState& s0, double d, double dt) {
      return m->rk4_step(s0, d, dt);
    };
  }
  opt.ship_length_m = L;
  const motion::TrackKeepingResult r = motion::keep_track(step, start, wp, opt);
  nlohmann::ordered_json out;
  out["model"] = o.model == "nomoto" ? "nomoto (" + o.ship + ")" : "reference (MMG KVLCC2)";
  out["completed"] = r.completed;
  out["max_cross_track_m"] = r.max_cross_track_m;
  out["rms_cross_track_m"] = r.rms_cross_track_m;
  out["duration_s"] = r.duration_s;
  out["time_error_s"] = planned_s ? nlohmann::json(r.duration_s - *planned_s) : nlohmann::json();
  out["mean_abs_rudder_deg"] = r.mean_abs_rudder_rad / kDeg;
  out["rudder_reversals"] = r.rudder_reversals;
  if (sc) {
    bool clear = true;
    for (std::size_t i = 0; i < r.track.size() && clear; i += 4) {
      const auto& s = r.track[i];
      const domain::Polygon hull =
          domain::to_world(domain::hull_rectangle(L, B), {s.x_W_m, s.y_W_m}, s.psi_rad);
      for (const auto& a : sc->map.polygons)
        if (world::overlaps(hull, a)) clear = false;
    }
    out["stayed_clear"] = clear;
  } else {
    out["stayed_clear"] = nullptr;
  }
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "sailed " << o.route << " with " << out["model"].get<std::string>()
              << ": max cross-track " << r.max_cross_track_m << " m, rms " << r.rms_cross_track_m
              << " m, " << r.duration_s << " s"
              << (planned_s ? " (planned " + std::to_string(*planned_s) + " s)" : "")
              << ", mean |rudder| " << r.mean_abs_rudder_rad / kDeg << " deg, "
              << r.rudder_reversals << " rudder reversals"
              << (sc ? (out["stayed_clear"].get<bool>() ? ", clear of the chart's areas"
                                                        : ", TOUCHED an area")
                     : "")
              << "\n";
  }
  return r.completed ? kDone : kNoRoute;
}

}  // namespace

Action add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand("track",
                                     "Sail a route (route.geojson, .rtz or .s421.gml) with a LOS "
                                     "autopilot and report how well it follows");
  cmd->add_option("route", o->route,
                  "route.geojson, route.rtz or route.s421.gml written by dqsd plan (or any RTZ "
                  "1.0-1.2 route, or S-421 1.0 GML route plan)")
      ->required();
  cmd->add_option("--model", o->model, "nomoto (the planner's model) or reference (MMG KVLCC2)")
      ->check(CLI::IsMember({"nomoto", "reference"}))
      ->capture_default_str();
  cmd->add_option("--ship", o->ship, "Ship for the nomoto model")->capture_default_str();
  cmd->add_option("--scenario", o->scenario,
                  "Scenario of the route: also check the hull against its chart");
  cmd->add_option("--speed-kn", o->speed_kn, "Speed (default: the route's first speed_kn)");
  cmd->add_flag("--json", o->json, "Print JSON");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
