#include "dqsd/io/scenario_file.hpp"

#include <cmath>
#include <filesystem>

#include "dqsd/io/geojson.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/ship_file.hpp"
#include "dqsd/world/exact_geometry.hpp"
#include "dqsd/world/polygon_ops.hpp"
#include "yaml_mapping.hpp"

namespace dqsd::io {
namespace {

constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kDeg = M_PI / 180.0;

world::GeoPoint geo_point(Mapping& m) {
  return {m.in_range("lat", -90.0, 90.0), m.in_range("lon", -180.0, 180.0)};
}

NavigatorState navigator_values(Mapping& m) {
  return {m.in_range("skill", -1.0, 0.0), m.in_range("physical", -1.0, 0.0),
          m.in_range("mental", -1.0, 0.0)};
}

world::NavigatorSchedule navigator(const YAML::Node& node, const std::string& file,
                                   const std::string& path) {
  world::NavigatorSchedule s;
  if (node.IsSequence()) {
    double last = -INFINITY;
    for (std::size_t i = 0; i < node.size(); ++i) {
      Mapping e(node[i], file, path + "[" + std::to_string(i) + "]");
      const double t = e.number("t_s");
      if (t < last) e.fail("t_s", "schedule times must not decrease");
      last = t;
      s.entries.push_back({t, navigator_values(e)});
      e.finish();
    }
    if (s.entries.empty()) throw InputError(file, Mapping::line(node), path, "", "empty schedule");
  } else {
    Mapping m(node, file, path);
    s.entries.push_back({0.0, navigator_values(m)});
    m.finish();
  }
  return s;
}

void read_override(Mapping& m, world::CircumstanceOverride& o) {
  if (m.has("visibility")) o.visibility = m.in_range("visibility", 0.0, 1.0);
  if (m.has("wind")) o.wind = m.in_range("wind", 0.0, 1.0);
  if (m.has("wave")) o.wave = m.in_range("wave", 0.0, 1.0);
  if (m.has("congestion")) o.congestion = m.in_range("congestion", 0.0, 1.0);
}

domain::Polygon lonlat_polygon(const YAML::Node& node, const std::string& file,
                               const std::string& path, const world::LocalProjection& proj) {
  if (!node.IsSequence() || node.size() < 3) {
    throw InputError(file, Mapping::line(node), path, "", "a polygon needs at least 3 [lon, lat] points");
  }
  domain::Polygon poly;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node p = node[i];
    double lon = 0.0, lat = 0.0;
    if (!p.IsSequence() || p.size() != 2 || !YAML::convert<double>::decode(p[0], lon) ||
        !YAML::convert<double>::decode(p[1], lat) || !std::isfinite(lon) || !std::isfinite(lat) ||
        std::abs(lon) > 180.0 || std::abs(lat) > 90.0) {
      throw InputError(file, Mapping::line(p), path + "[" + std::to_string(i) + "]", "",
                       "expected [lon, lat] with |lon| <= 180 and |lat| <= 90");
    }
    poly.push_back(proj.to_local({lat, lon}));
  }
  if (poly.size() > 3 && poly.front() == poly.back()) poly.pop_back();  // closed or not: both fine
  if (domain::signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  world::MapPolygon check{path, world::AreaKind::restricted, poly, {}};
  const std::string reason = world::invalid_reason(check);
  if (!reason.empty()) throw InputError(file, Mapping::line(node), path, "", "invalid polygon: " + reason);
  return poly;
}

ship::Ship ship_from(Mapping& m, const std::filesystem::path& dir, const std::string& default_preset) {
  const bool has_preset = m.has("preset"), has_file = m.has("ship_file");
  if (has_preset && has_file) m.fail("ship_file", "give either preset or ship_file, not both");
  if (has_file) return read_ship_file((dir / m.text("ship_file")).string());
  const std::string name = has_preset ? m.text("preset") : default_preset;
  try {
    return ship::preset(name);
  } catch (const std::invalid_argument& e) {
    m.fail("preset", e.what());
  }
}

}  // namespace

namespace {
world::Scenario read_scenario_unchecked(const std::string& path);
}  // namespace

world::Scenario read_scenario(const std::string& path) {
  try {
    return read_scenario_unchecked(path);
  } catch (const YAML::Exception& e) {
    // yaml-cpp conversions the strict reader did not anticipate (e.g. a mapping used as a key).
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "", "unexpected YAML content: " + e.msg);
  }
}

namespace {
world::Scenario read_scenario_unchecked(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", "", "scenario file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "", "not valid YAML: " + e.msg);
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  Mapping top(root, path, "");
  world::Scenario sc;
  sc.source = path;
  sc.name = top.text("name");

  // Own ship first: the default origin is its start.
  Mapping own = top.child("own_ship");
  sc.own.ship = ship_from(own, dir, ship::default_preset_name());
  Mapping start = own.child("start");
  const world::GeoPoint start_geo = geo_point(start);
  const double heading_deg = start.number("heading_deg");
  const double speed_kn = start.number("speed_kn");
  if (speed_kn <= 0.0 || speed_kn > 50.0) start.fail("speed_kn", "must be in (0, 50] kn");
  start.finish();
  if (own.has("navigator")) {
    sc.own.navigator = navigator(own.get("navigator"), path, "own_ship.navigator");
  } else {
    sc.own.navigator.entries.push_back({0.0, NavigatorState{}});
  }
  if (own.has("mmsi")) {  // the own ship's AIS identity, so that its own reports are not a target
    const double mmsi = own.in_range("mmsi", 1.0, 999999999.0);
    if (mmsi != std::floor(mmsi)) own.fail("mmsi", "must be a whole number (9 digits)");
    sc.own.mmsi = static_cast<std::uint32_t>(mmsi);
  }
  own.finish();

  world::GeoPoint origin = start_geo;
  if (top.has("origin")) {
    Mapping o = top.child("origin");
    origin = geo_point(o);
    o.finish();
  }
  sc.projection = world::LocalProjection(origin);
  sc.own.start_W = sc.projection.to_local(start_geo);
  sc.own.heading_rad = heading_deg * kDeg;
  sc.own.speed_mps = speed_kn * kKnot;

  if (top.has("map")) {
    const std::string map_path = (dir / top.text("map")).string();
    if (!std::filesystem::exists(map_path)) {
      top.fail("map", "map file not found: " + map_path);
    }
    sc.map = read_geojson_map(map_path, sc.projection);
  }

  Mapping goal = top.child("goal");
  sc.goal.p_W = sc.projection.to_local(geo_point(goal));
  sc.goal.radius_m = goal.positive("radius_m");
  goal.finish();

  if (top.has("conditions")) {
    Mapping c = top.child("conditions");
    world::ConditionField& f = sc.conditions;
    if (c.has("visibility")) f.base.visibility = c.in_range("visibility", 0.0, 1.0);
    if (c.has("wind")) f.base.wind = c.in_range("wind", 0.0, 1.0);
    if (c.has("wave")) f.base.wave = c.in_range("wave", 0.0, 1.0);
    if (c.has("congestion")) {
      const YAML::Node n = c.get("congestion");
      if (n.IsScalar() && n.Scalar() == "auto") {
        f.congestion_auto = true;
      } else {
        f.base.congestion = c.in_range("congestion", 0.0, 1.0);
      }
    }
    if (c.has("schedule")) {
      const YAML::Node list = c.sequence("schedule");
      for (std::size_t i = 0; i < list.size(); ++i) {
        Mapping e(list[i], path, "conditions.schedule[" + std::to_string(i) + "]");
        world::ConditionChange change;
        change.t_s = e.number("t_s");
        read_override(e, change.values);
        e.finish();
        f.schedule.push_back(change);
      }
    }
    if (c.has("zones")) {
      const YAML::Node list = c.sequence("zones");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = "conditions.zones[" + std::to_string(i) + "]";
        Mapping z(list[i], path, at);
        world::ConditionZone zone;
        zone.name = z.text("name");
        zone.polygon_W = lonlat_polygon(z.get("polygon"), path, at + ".polygon", sc.projection);
        read_override(z, zone.values);
        z.finish();
        f.zones.push_back(zone);
      }
    }
    c.finish();
  }

  if (top.has("targets")) {
    const YAML::Node list = top.sequence("targets");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = "targets[" + std::to_string(i) + "]";
      Mapping t(list[i], path, at);
      world::TargetShip target;
      target.id = t.text("id");
      for (const auto& other : sc.targets) {
        if (other.id == target.id) t.fail("id", "duplicate target id");
      }
      if (t.has("preset") || t.has("ship_file")) target.ship = ship_from(t, dir, "");
      Mapping pos = t.child("position");
      target.start_W = sc.projection.to_local(geo_point(pos));
      pos.finish();
      target.speed_mps = t.in_range("speed_kn", 0.0, 50.0) * kKnot;
      const bool has_course = t.has("course_deg"), has_waypoints = t.has("waypoints");
      if (has_course == has_waypoints) t.fail("course_deg", "give exactly one of course_deg and waypoints");
      if (has_course) target.course_rad = t.number("course_deg") * kDeg;
      if (has_waypoints) {
        const YAML::Node wps = t.sequence("waypoints");
        target.waypoints_W.push_back(target.start_W);
        for (std::size_t w = 0; w < wps.size(); ++w) {
          Mapping wp(wps[w], path, at + ".waypoints[" + std::to_string(w) + "]");
          target.waypoints_W.push_back(sc.projection.to_local(geo_point(wp)));
          wp.finish();
        }
        if (wps.size() == 0) t.fail("waypoints", "needs at least one waypoint");
      }
      if (target.ship) {
        target.length_m = target.ship->particulars.length_m;
        target.beam_m = target.ship->particulars.beam_m;
        if (t.has("length_m")) target.length_m = t.positive("length_m");
        if (t.has("beam_m")) target.beam_m = t.positive("beam_m");
      } else {
        target.length_m = t.positive("length_m");
        target.beam_m = t.positive("beam_m");
      }
      if (t.has("navigator")) {
        Mapping n = t.child("navigator");
        target.navigator = navigator_values(n);
        n.finish();
      }
      t.finish();
      sc.targets.push_back(target);
    }
  }

  if (top.has("planner")) {
    Mapping p = top.child("planner");
    world::PlannerOptions& o = sc.planner;
    if (p.has("name")) o.name = p.text("name");
    if (p.has("time_s")) o.time_s = p.positive("time_s");
    if (p.has("seed")) {
      const double seed = p.in_range("seed", 0.0, 4294967295.0);
      if (seed != std::floor(seed)) p.fail("seed", "must be a whole number");
      o.seed = static_cast<unsigned>(seed);
      o.seed_given = true;
    }
    if (p.has("stop_at_first_solution")) o.stop_at_first_solution = p.boolean("stop_at_first_solution");
    if (p.has("iterations")) o.iterations = static_cast<int>(p.in_range("iterations", 1.0, 1e9));
    if (p.has("w_time")) o.w_time = p.in_range("w_time", 0.0, 1e9);
    if (p.has("w_domain")) o.w_domain = p.in_range("w_domain", 0.0, 1e9);
    if (p.has("w_rudder")) o.w_rudder = p.in_range("w_rudder", 0.0, 1e9);
    if (p.has("domain")) {
      const std::string d = p.text("domain");
      if (d != "soft" && d != "hard") p.fail("domain", "expected soft or hard");
      o.domain_hard = d == "hard";
    }
    if (p.has("control")) {
      const std::string c = p.text("control");
      if (c != "course" && c != "rudder") p.fail("control", "expected course or rudder");
      o.control = c == "course" ? world::ControlMode::course : world::ControlMode::rudder;
    }
    if (p.has("guide")) o.guide = p.boolean("guide");
    if (p.has("speed_orders")) o.speed_orders = p.boolean("speed_orders");
    if (p.has("evasive_rudder_deg")) o.evasive_rudder_rad = p.in_range("evasive_rudder_deg", 5.0, 45.0) * kDeg;
    if (p.has("autopilot_rudder_deg")) o.autopilot_rudder_rad = p.in_range("autopilot_rudder_deg", 5.0, 45.0) * kDeg;
    p.finish();
  }
  if (top.has("colregs")) {
    Mapping c = top.child("colregs");
    world::ColregsOptions& o = sc.colregs;
    const double nm = 1852.0;
    if (c.has("costs")) o.costs = c.boolean("costs");
    if (c.has("activation_range_nm")) o.activation_range_m = c.in_range("activation_range_nm", 0.1, 100.0) * nm;
    if (c.has("observation_range_nm")) o.observation_range_m = c.in_range("observation_range_nm", 0.1, 100.0) * nm;
    if (c.has("head_on_sector_deg")) o.head_on_sector_rad = c.in_range("head_on_sector_deg", 0.5, 45.0) * kDeg;
    if (c.has("overtaking_sector_deg")) o.overtaking_sector_rad = c.in_range("overtaking_sector_deg", 90.0, 180.0) * kDeg;
    if (c.has("risk_dcpa_nm")) o.risk_dcpa_m = c.in_range("risk_dcpa_nm", 0.01, 20.0) * nm;
    if (c.has("risk_tcpa_min")) o.risk_tcpa_s = c.in_range("risk_tcpa_min", 0.1, 1440.0) * 60.0;
    if (c.has("safe_passing_nm")) o.safe_passing_m = c.in_range("safe_passing_nm", 0.0, 20.0) * nm;
    if (c.has("bow_crossing_range_nm")) o.bow_crossing_range_m = c.in_range("bow_crossing_range_nm", 0.0, 20.0) * nm;
    if (c.has("apparent_course_change_deg")) o.apparent_course_change_rad = c.in_range("apparent_course_change_deg", 1.0, 90.0) * kDeg;
    if (c.has("apparent_speed_change")) o.apparent_speed_change = c.in_range("apparent_speed_change", 0.01, 1.0);
    if (c.has("late_action_tcpa_min")) o.late_action_tcpa_s = c.in_range("late_action_tcpa_min", 0.0, 1440.0) * 60.0;
    if (c.has("port_turn_tolerance_deg")) o.port_turn_tolerance_rad = c.in_range("port_turn_tolerance_deg", 0.0, 90.0) * kDeg;
    if (c.has("stand_on_course_tolerance_deg")) o.stand_on_course_tolerance_rad = c.in_range("stand_on_course_tolerance_deg", 0.0, 90.0) * kDeg;
    if (c.has("stand_on_speed_tolerance")) o.stand_on_speed_tolerance = c.in_range("stand_on_speed_tolerance", 0.0, 1.0);
    if (c.has("stand_on_action_range_nm")) o.stand_on_action_range_m = c.in_range("stand_on_action_range_nm", 0.0, 100.0) * nm;
    for (auto [key, field] : {std::pair<const char*, double*>{"w_collision_risk", &o.w_collision_risk},
                              {"w_not_apparent", &o.w_not_apparent}, {"w_port_turn", &o.w_port_turn}, {"w_crossing_ahead", &o.w_crossing_ahead},
                              {"w_passing_side", &o.w_passing_side}, {"w_stand_on", &o.w_stand_on}}) {
      if (c.has(key)) *field = c.in_range(key, 0.0, 1e9);
    }
    if (o.safe_passing_m > o.risk_dcpa_m) c.fail("safe_passing_nm", "must not exceed risk_dcpa_nm");
    if (o.observation_range_m < o.activation_range_m) c.fail("observation_range_nm", "must not be below activation_range_nm");
    if (o.stand_on_action_range_m > o.activation_range_m) c.fail("stand_on_action_range_nm", "must not exceed activation_range_nm");
    c.finish();
  }
  if (top.has("smoothing")) {
    Mapping s = top.child("smoothing");
    world::SmoothingOptions& o = sc.smoothing;
    const auto whole = [&s](const std::string& key, double lo, double hi) {
      const double v = s.in_range(key, lo, hi);
      if (v != std::floor(v)) s.fail(key, "must be a whole number");
      return static_cast<int>(v);
    };
    if (s.has("enabled")) o.enabled = s.boolean("enabled");
    if (s.has("time_s")) o.time_s = s.positive("time_s");
    if (s.has("max_knots")) o.max_knots = whole("max_knots", 4.0, 5000.0);
    if (s.has("knot_spacing_s")) o.knot_spacing_s = s.positive("knot_spacing_s");
    if (s.has("substep_s")) o.substep_s = s.positive("substep_s");
    if (s.has("w_rate")) o.w_rate = s.in_range("w_rate", 0.0, 1e9);
    if (s.has("trust_radius_m")) o.trust_radius_m = s.positive("trust_radius_m");
    if (s.has("clearance_margin_m")) o.clearance_margin_m = s.in_range("clearance_margin_m", 0.0, 1e5);
    if (s.has("rounds")) o.rounds = whole("rounds", 1.0, 100.0);
    if (s.has("max_iterations")) o.max_iterations = whole("max_iterations", 1.0, 1e6);
    if (s.has("tolerance")) o.tolerance = s.in_range("tolerance", 1e-12, 1.0);
    if (s.has("max_deviation_m")) o.max_deviation_m = s.positive("max_deviation_m");
    s.finish();
  }
  top.finish();

  // Start and goal must be in open water.
  const auto& part = sc.own.ship.particulars;
  const domain::Polygon hull =
      domain::to_world(domain::hull_rectangle(part.length_m, part.beam_m), sc.own.start_W, sc.own.heading_rad);
  for (const auto& area : sc.map.polygons) {
    if (world::overlaps(hull, area)) {
      throw InputError(path, Mapping::line(root["own_ship"]["start"]), "own_ship.start",
                       std::to_string(start_geo.lat_deg) + ", " + std::to_string(start_geo.lon_deg),
                       std::string("the own hull at the start touches ") + world::to_string(area.kind) +
                           " '" + area.id + "'");
    }
    if (world::contains(area, sc.goal.p_W)) {
      throw InputError(path, Mapping::line(root["goal"]), "goal", "",
                       std::string("the goal lies inside ") + world::to_string(area.kind) + " '" +
                           area.id + "'");
    }
  }
  // Nor inside a target ship at t = 0 (the goal: a ship at anchor; one under way has left by
  // the time the own ship arrives, as in the Imazu problems, where a target starts at the goal).
  for (const auto& t : sc.targets) {
    const std::optional<world::TargetConflict> conflict = world::target_conflict(sc, t);
    if (!conflict) continue;
    if (conflict->at_goal) throw InputError(path, Mapping::line(root["goal"]), "goal", "", conflict->problem);
    throw InputError(path, Mapping::line(root["own_ship"]["start"]), "own_ship.start",
                     std::to_string(start_geo.lat_deg) + ", " + std::to_string(start_geo.lon_deg), conflict->problem);
  }
  return sc;
}

}  // namespace

}  // namespace dqsd::io
