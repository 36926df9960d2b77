// `dqsd inspect`: what a scenario contains, and the clearance report for one pose.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "dqsd/colregs/evaluation.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/route_picture.hpp"
#include "dqsd/io/route_reader.hpp"
#include "dqsd/io/route_writer.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/guide.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"
#include "route_check_json.hpp"

namespace dqsd::cli {
namespace {

constexpr double kKnot = units::kKnot_mps;
constexpr double kDeg = units::kDegree_rad;

struct InspectOptions {
  std::string scenario;
  std::optional<double> at_time_s;
  std::vector<double> pose;        // lat, lon, heading_deg
  std::optional<double> speed_kn;  ///< none: the scenario's
  double rudder_deg = 0.0;
  bool json = false;
  std::string out;
  bool force = false;
  std::string route;
};

nlohmann::ordered_json report_json(const world::ClearanceReport& r) {
  nlohmann::ordered_json j;
  j["hull_contact"] = r.hull_contact;
  if (r.hull_contact) j["contact_id"] = r.contact_id;
  j["min_clearance_m"] =
      std::isfinite(r.min_clearance_m) ? nlohmann::json(r.min_clearance_m) : nlohmann::json();
  j["intrusions"] = nlohmann::json::array();
  for (const auto& i : r.intrusions) {
    j["intrusions"].push_back(
        {{"kind", world::to_string(i.kind)}, {"id", i.id}, {"degree", i.degree}});
  }
  return j;
}

/// `--route FILE`: a route (route.geojson or RTZ) measured against the scenario: contact,
/// clearance and intrusions at every L/8 of travel (the planner's exact re-check), its shape, and
/// its COLREGs evaluation, with the problem's options.
int inspect_route(const InspectOptions& o, const world::World& w, const plan::Problem& options) {
  const world::Scenario& s = w.scenario();
  const double L = s.own.ship.particulars.length_m;
  const double spacing = plan::dense_check_spacing_m(s);
  const std::vector<motion::ShipState> states =
      io::read_route(o.route, s.projection, s.own.speed_mps, spacing);
  if (states.size() < 2)
    throw io::InputError(o.route, 0, "", "", "a route needs at least two positions");
  plan::Trajectory t;
  for (const motion::ShipState& st : states) t.push_back({st, 0.0});
  const plan::VerifyResult m = plan::measure(w, options, t, spacing);
  const plan::GuideResult guide = plan::chart_guide(options);
  const Eigen::Vector2d end(states.back().x_W_m, states.back().y_W_m);
  const double to_goal = std::max(0.0, (end - s.goal.p_W).norm() - s.goal.radius_m);
  // The length ratio compares routes to the goal with the shortest clear path there.
  const plan::RouteQuality q = plan::route_quality(
      t, L, to_goal > 0.0 ? std::nullopt : plan::reference_length_m(guide, s.goal));
  const colregs::Evaluation e = colregs::evaluate(s, options.colregs, states);
  const colregs::RouteCheck rc = check_sailed_route(s.map, t, L);
  nlohmann::ordered_json j;
  j["route"] = o.route;
  j["states"] = states.size();
  j["length_m"] = q.length_m;
  j["duration_s"] = states.back().t_s - states.front().t_s;
  j["clear"] = m.clear;
  if (!m.clear) j["contact"] = {{"id", m.contact_id}, {"t_s", m.contact_time_s.value_or(0.0)}};
  j["min_clearance_m"] = m.min_clearance_m;
  j["max_intrusion_degree"] = m.max_intrusion_degree;
  j["goal_distance_m"] = to_goal;
  j["quality"] = {
      {"length_ratio", q.length_ratio ? nlohmann::json(*q.length_ratio) : nlohmann::json()},
      {"legs", q.legs},
      {"course_reversals", q.course_reversals},
      {"self_intersections", q.self_intersections},
      {"straight_fraction", q.straight_fraction}};
  j["colregs"] = {
      {"compliance", e.compliance ? nlohmann::json(*e.compliance) : nlohmann::json()},
      {"violations", e.violations},
      {"least_dcpa_m", e.least_dcpa_m ? nlohmann::json(*e.least_dcpa_m) : nlohmann::json()}};
  j["route_check"] = route_check_json(rc, s.projection);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "route " << o.route << ": " << q.length_m << " m in "
              << j["duration_s"].get<double>() << " s, "
              << (m.clear ? "clear" : "TOUCHES '" + m.contact_id + "'") << ", least clearance "
              << m.min_clearance_m << " m, largest domain intrusion " << m.max_intrusion_degree
              << "\n";
    std::cout << "ends " << to_goal << " m from the goal region; " << q.legs << " legs, "
              << q.course_reversals << " course reversals";
    if (q.length_ratio) std::cout << ", " << *q.length_ratio << " x the shortest clear path";
    std::cout << "\nCOLREGs: " << e.violations << " failed checks";
    if (e.compliance) std::cout << ", compliance " << *e.compliance;
    if (e.least_dcpa_m) std::cout << ", least distance to a target " << *e.least_dcpa_m << " m";
    std::cout << "\n";
    if (!s.map.routeing.empty() || rc.failed_legs > 0) print_route_check(rc, std::cout);
  }
  return m.clear ? kDone : kNoRoute;
}

/// `--pose LAT,LON,HEADING_DEG --at-time T`: the full clearance report at that pose.
int inspect_pose(const InspectOptions& o, const world::World& w) {
  const world::Scenario& s = w.scenario();
  if (o.pose.size() != 3) throw UsageError("--pose needs LAT,LON,HEADING_DEG");
  if (!o.at_time_s || !std::isfinite(*o.at_time_s) || *o.at_time_s < 0.0)
    throw UsageError("--at-time must be a time >= 0 s");
  if (std::abs(o.pose[0]) > 90.0 || std::abs(o.pose[1]) > 180.0 || !std::isfinite(o.pose[2])) {
    throw UsageError("--pose " + std::to_string(o.pose[0]) + "," + std::to_string(o.pose[1]) +
                     ": latitude must be in [-90, 90], longitude in [-180, 180]");
  }
  world::OwnPose pose;
  pose.p_W = s.projection.to_local({o.pose[0], o.pose[1]});
  pose.psi_rad = o.pose[2] * kDeg;
  pose.t_s = *o.at_time_s;
  pose.speed_mps = o.speed_kn ? *o.speed_kn * kKnot : s.own.speed_mps;
  if (!(pose.speed_mps > 0.0) || !std::isfinite(pose.speed_mps))
    throw UsageError("--speed-kn must be > 0");
  pose.rudder_order_rad = o.rudder_deg * kDeg;
  const world::ClearanceReport r = w.query(pose);
  if (o.json) {
    std::cout << report_json(r).dump(2) << "\n";
    return kDone;
  }
  std::cout << "hull contact: " << (r.hull_contact ? "yes (" + r.contact_id + ")" : "no") << "\n";
  std::cout << "min clearance: " << r.min_clearance_m << " m\n";
  for (const auto& i : r.intrusions) {
    std::cout << "intrusion: " << world::to_string(i.kind) << " " << i.id << " degree " << i.degree
              << "\n";
  }
  return kDone;
}

/// The map's polygons by kind and their extent in the local frame.
struct MapSummary {
  int land = 0, shoal = 0, restricted = 0;
  double min_n = INFINITY, max_n = -INFINITY, min_e = INFINITY, max_e = -INFINITY;
};

MapSummary map_summary(const world::Map& map) {
  MapSummary m;
  for (const auto& a : map.polygons) {
    (a.kind == world::AreaKind::land    ? m.land
     : a.kind == world::AreaKind::shoal ? m.shoal
                                        : m.restricted)++;
    for (const auto& p : a.outer) {
      m.min_n = std::min(m.min_n, p.x());
      m.max_n = std::max(m.max_n, p.x());
      m.min_e = std::min(m.min_e, p.y());
      m.max_e = std::max(m.max_e, p.y());
    }
  }
  return m;
}

nlohmann::ordered_json chart_json(const world::ChartSummary& c) {
  return {{"driver", c.driver},
          {"datasets", c.datasets},
          {"features_used", c.features_used},
          {"features_ignored", c.features_ignored},
          {"features_outside", c.features_outside},
          {"polygons_before", c.polygons_before},
          {"positions_before", c.positions_before},
          {"polygons_after", c.polygons_after},
          {"positions_after", c.positions_after},
          {"polygons_dropped", c.polygons_dropped},
          {"routeing_features", c.routeing_features},
          {"safety_depth_m", c.safety_depth_m},
          {"simplify_m", c.simplify_m}};
}

/// What the scenario holds and whether its start and goal are clear (`--json`'s object).
nlohmann::ordered_json scenario_json(const world::World& w, const MapSummary& m,
                                     const world::ClearanceReport& at_start, bool goal_clear) {
  const world::Scenario& s = w.scenario();
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["polygons"] = {{"land", m.land},
                   {"shoal", m.shoal},
                   {"restricted", m.restricted},
                   {"convex_pieces", w.collision().piece_count()}};
  // Ships' routeing objects by kind (issue #29); not obstacles, so not among the polygons.
  nlohmann::ordered_json routeing = nlohmann::ordered_json::object();
  for (const world::RouteingArea& a : s.map.routeing) {
    const char* k = world::to_string(a.kind);
    routeing[k] = routeing.value(k, 0) + 1;
  }
  j["routeing"] = routeing;
  j["targets"] = s.targets.size();
  j["condition_zones"] = s.conditions.zones.size();
  if (!s.map.polygons.empty()) {
    j["extent_m"] = {{"north_min", m.min_n},
                     {"north_max", m.max_n},
                     {"east_min", m.min_e},
                     {"east_max", m.max_e},
                     {"width_east_m", m.max_e - m.min_e},
                     {"height_north_m", m.max_n - m.min_n}};
  }
  j["safety_depth_m"] = world::safety_depth_m(s.own);
  if (s.map.chart) j["chart"] = chart_json(*s.map.chart);
  j["start_clear"] = !at_start.hull_contact;
  j["goal_clear"] = goal_clear;
  j["start_to_goal_m"] = (s.goal.p_W - s.own.start_W).norm();
  j["start_report"] = report_json(at_start);
  return j;
}

void print_scenario(const world::World& w, const MapSummary& m, const nlohmann::ordered_json& j) {
  const world::Scenario& s = w.scenario();
  std::cout << "scenario '" << s.name << "': " << m.land << " land, " << m.shoal << " shoal, "
            << m.restricted << " restricted polygons (" << w.collision().piece_count()
            << " convex pieces), " << s.targets.size() << " targets, " << s.conditions.zones.size()
            << " condition zones\n";
  std::cout << "safety depth " << j["safety_depth_m"].get<double>()
            << " m (shoal: charted depths below it)\n";
  if (s.map.chart) {
    const world::ChartSummary& c = *s.map.chart;
    std::cout << "chart (" << c.driver << ", " << c.datasets << " dataset"
              << (c.datasets == 1 ? "" : "s") << "): " << c.features_used << " features used, "
              << c.features_outside << " outside the extent, " << c.features_ignored << " ignored; "
              << c.polygons_before << " polygons / " << c.positions_before << " positions read, "
              << c.polygons_after << " / " << c.positions_after
              << " after clipping and simplifying to " << c.simplify_m << " m";
    if (c.polygons_dropped > 0)
      std::cout << " (" << c.polygons_dropped << " left invalid, dropped)";
    std::cout << "\n";
  }
  if (!s.map.routeing.empty()) {
    std::cout << "routeing objects (not obstacles): " << s.map.routeing.size() << " (";
    bool first = true;
    for (const auto& [kind, n] : j["routeing"].items()) {
      std::cout << (first ? "" : ", ") << n.get<int>() << " " << kind;
      first = false;
    }
    std::cout << ")\n";
  }
  if (!s.map.polygons.empty()) {
    std::cout << "extent: " << (m.max_n - m.min_n) << " m north-south x " << (m.max_e - m.min_e)
              << " m east-west\n";
  }
  std::cout << "start " << (j["start_clear"].get<bool>() ? "clear" : "NOT clear") << ", goal "
            << (j["goal_clear"].get<bool>() ? "clear" : "NOT clear") << ", "
            << j["start_to_goal_m"].get<double>() << " m apart\n";
}

int run(const InspectOptions& o) {
  const smooth::Problem sc = io::read_scenario(o.scenario);
  print_map_warnings(sc.map);
  const world::World w(sc);
  const world::Scenario& s = w.scenario();
  if (!o.route.empty()) return inspect_route(o, w, sc);
  if (!o.pose.empty() || o.at_time_s) return inspect_pose(o, w);
  if (!o.out.empty()) {
    io::prepare_output_dir(o.out, o.force);
    io::PictureOptions po;
    po.observation_range_m = sc.colregs.observation_range_m;
    io::write_route_picture(w, sc.planner, {}, o.out, "route", s.name + ": scenario", po);
  }
  world::OwnPose start;
  start.p_W = s.own.start_W;
  start.psi_rad = s.own.heading_rad;
  start.speed_mps = s.own.speed_mps;
  const bool goal_clear =
      std::none_of(s.map.polygons.begin(), s.map.polygons.end(),
                   [&](const auto& a) { return world::contains(a, s.goal.p_W); });
  const MapSummary m = map_summary(s.map);
  const nlohmann::ordered_json j = scenario_json(w, m, w.query(start), goal_clear);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_scenario(w, m, j);
  }
  return kDone;
}

}  // namespace

Action add_inspect_command(CLI::App& app) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* cmd =
      app.add_subcommand("inspect", "Summarise a scenario, or report the clearance of one pose");
  cmd->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--at-time", o->at_time_s, "Time of the pose, s from the scenario start");
  cmd->add_option("--pose", o->pose, "Own pose LAT,LON,HEADING_DEG")->delimiter(',')->expected(3);
  cmd->add_option("--speed-kn", o->speed_kn, "Own speed for the domain (default: the scenario's)");
  cmd->add_option("--rudder-deg", o->rudder_deg, "Rudder order for the domain (default 0)");
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->add_option("--out", o->out, "Also draw the scenario into DIR/route.png and DIR/route.svg");
  cmd->add_flag("--force", o->force, "Write into an existing non-empty --out directory");
  cmd->add_option("--route", o->route,
                  "Measure a route (route.geojson of dqsd plan, RTZ or S-421 GML) against the "
                  "scenario: "
                  "contact, clearance, intrusions, shape, COLREGs (exit 1 if it touches anything)");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
