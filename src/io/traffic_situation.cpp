#include "dqsd/io/traffic_situation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/iso8601.hpp"
#include "dqsd/plan/route_quality.hpp"
#include "dqsd/ship/ship.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr double kKnot = units::kKnot_mps;
constexpr double kDeg = units::kDegree_rad;
constexpr double kNm = units::kNauticalMile_m;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The goal radius when the situation gives none (the schema has no such field): that of the
/// Imazu and open-sea YAML scenarios (maps/imazu/*.yaml, maps/open-sea-*.yaml), a project choice.
constexpr double kDefaultGoalRadius_m = 600.0;
/// A target without dimensions: the AIS reader's default size (io/ais.hpp, AisTargetOptions).
constexpr double kDefaultTargetLength_m = 100.0, kDefaultTargetBeam_m = 16.0;
/// Within this, an initial position is its first waypoint (ship-traffic-generator writes both).
constexpr double kSamePoint_m = 1.0;

/// RFC 6901: "~" and "/" in a key are escaped.
std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

/// A JSON object of the document, with its pointer; the problems found go to one list.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  void report(const std::string& pointer, const Json* value, const std::string& problem) {
    problems_.push_back({0, pointer.empty() ? "/" : pointer, value ? value->dump() : "", problem});
  }
  /// The same with the value as text (dqsd's own checks give it so).
  void report_text(const std::string& pointer, const std::string& value,
                   const std::string& problem) {
    problems_.push_back({0, pointer.empty() ? "/" : pointer, value, problem});
  }
  void throw_if_any() const {
    if (!problems_.empty()) throw InputError(file_, problems_);
  }
  std::vector<std::string> notes;
  std::vector<std::string> ignored;  ///< keys the schema does not define (it allows them)

 private:
  std::string file_;
  std::vector<InputError::Problem> problems_;
};

struct Obj {
  const Json* j = nullptr;
  std::string ptr;
  Reader* r = nullptr;

  std::string at(const std::string& key) const { return ptr + "/" + pointer_token(key); }
  const Json* get(const std::string& key) const {
    const auto it = j->find(key);
    return it == j->end() ? nullptr : &*it;
  }
  bool has(const std::string& key) const { return get(key) != nullptr; }
  void missing(const std::string& key, const std::string& type) const {
    r->report(at(key), nullptr, "required by the schema (" + type + ")");
  }
  /// Keys the schema does not name: allowed (additionalProperties), noted as ignored.
  void known(std::initializer_list<const char*> keys) const {
    for (auto it = j->begin(); it != j->end(); ++it) {
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; }))
        r->ignored.push_back(at(it.key()));
    }
  }
  std::optional<Obj> object(const std::string& key, bool required) const {
    const Json* v = get(key);
    if (!v) {
      if (required) missing(key, "an object");
      return std::nullopt;
    }
    if (!v->is_object()) {
      r->report(at(key), v, "expected an object");
      return std::nullopt;
    }
    return Obj{v, at(key), r};
  }
  /// A number within [lo, hi] (lo excluded if lo_open); NaN and infinities never pass.
  std::optional<double> number(const std::string& key, bool required, double lo = -kInf,
                               double hi = kInf, bool lo_open = false) const {
    const Json* v = get(key);
    if (!v) {
      if (required) missing(key, "a number");
      return std::nullopt;
    }
    if (!v->is_number()) {
      r->report(at(key), v, "expected a number");
      return std::nullopt;
    }
    const double x = v->get<double>();
    if (!std::isfinite(x)) {
      r->report(at(key), v, "must be finite");
      return std::nullopt;
    }
    if (x < lo || x > hi || (lo_open && x == lo)) {
      std::ostringstream range;
      range << "out of the schema's range " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
      r->report(at(key), v, range.str());
      return std::nullopt;
    }
    return x;
  }
  std::optional<long long> integer(const std::string& key, bool required, double lo,
                                   double hi) const {
    const Json* v = get(key);
    if (v && v->is_number() && !v->is_number_integer()) {
      const double x = v->get<double>();
      if (!std::isfinite(x) || x != std::floor(x)) {
        r->report(at(key), v, "expected an integer");
        return std::nullopt;
      }
    }
    const std::optional<double> x = number(key, required, lo, hi);
    if (!x) return std::nullopt;
    return static_cast<long long>(*x);
  }
  std::optional<std::string> string(const std::string& key, bool required) const {
    const Json* v = get(key);
    if (!v) {
      if (required) missing(key, "a string");
      return std::nullopt;
    }
    if (!v->is_string()) {
      r->report(at(key), v, "expected a string");
      return std::nullopt;
    }
    return v->get<std::string>();
  }
  /// An array whose elements are objects (each reported where it is not one).
  std::vector<Obj> objects(const std::string& key, bool required, std::size_t min_items) const {
    std::vector<Obj> out;
    const Json* v = get(key);
    if (!v) {
      if (required) missing(key, "an array");
      return out;
    }
    if (!v->is_array()) {
      r->report(at(key), v, "expected an array");
      return out;
    }
    if (v->size() < min_items)
      r->report(at(key), v, "needs at least " + std::to_string(min_items) + " item(s)");
    for (std::size_t i = 0; i < v->size(); ++i) {
      const std::string p = at(key) + "/" + std::to_string(i);
      if ((*v)[i].is_object())
        out.push_back(Obj{&(*v)[i], p, r});
      else
        r->report(p, &(*v)[i], "expected an object");
    }
    return out;
  }
};

/// GeoPosition: WGS-84 lat and lon, degrees, both required.
std::optional<world::GeoPoint> position(const Obj& parent, const std::string& key, bool required) {
  const std::optional<Obj> p = parent.object(key, required);
  if (!p) return std::nullopt;
  p->known({"lat", "lon"});
  const auto lat = p->number("lat", true, -90.0, 90.0);
  const auto lon = p->number("lon", true, -180.0, 180.0);
  if (!lat || !lon) return std::nullopt;
  return world::GeoPoint{*lat, *lon};
}

struct Waypoint {
  std::optional<world::GeoPoint> geo;
  std::string ptr;
  std::optional<double> leg_sog_kn;  ///< the leg that ends here: leg.data.sog.value, else leg.sog
  std::string sog_ptr;
};

Waypoint waypoint(const Obj& w) {
  w.known({"position", "turnRadius", "leg"});
  Waypoint out;
  out.ptr = w.ptr;
  out.geo = position(w, "position", true);
  w.number("turnRadius", false);
  if (const auto leg = w.object("leg", false)) {
    leg->known({"starboardXtd", "portsideXtd", "sog", "data"});
    leg->number("starboardXtd", false);
    leg->number("portsideXtd", false);
    if (const auto s = leg->number("sog", false)) {
      out.leg_sog_kn = s;
      out.sog_ptr = leg->at("sog");
    }
    if (const auto data = leg->object("data", false)) {
      for (auto it = data->j->begin(); it != data->j->end(); ++it) {
        const auto point = data->object(it.key(), true);
        if (!point) continue;
        point->known({"value", "interpStart", "interpEnd", "interpMethod"});
        const auto value = point->number("value", false);
        point->number("interpStart", false);
        point->number("interpEnd", false);
        point->string("interpMethod", false);
        if (it.key() == "sog" && value) {  // "leg.data.sog shall take priority over leg.sog"
          out.leg_sog_kn = value;
          out.sog_ptr = point->at("value");
        }
      }
    }
  }
  return out;
}

/// OwnShip and TargetShip: static (required), initial, waypoints (required, at least one).
struct Ship {
  std::string ptr;
  std::optional<long long> id;
  std::optional<long long> mmsi;
  std::optional<std::string> name;
  std::optional<double> length_m, width_m, draught_m;
  std::optional<world::GeoPoint> initial;
  std::optional<double> sog_kn, cog_deg, heading_deg;
  std::vector<Waypoint> waypoints;
};

Ship ship(const Obj& s) {
  Ship out;
  out.ptr = s.ptr;
  s.known({"static", "initial", "waypoints"});
  if (const auto st = s.object("static", true)) {
    st->known({"id", "mmsi", "imo", "name", "dimensions", "shipType", "stationType",
               "positionFixingDevice", "pathType", "initDelay", "sogMin", "sogMax"});
    out.id = st->integer("id", true, 0.0, 4294967296.0);
    out.mmsi = st->integer("mmsi", false, 100000000.0, 999999999.0);
    st->integer("imo", false, 1000000.0, 9999999.0);
    out.name = st->string("name", false);
    st->number("initDelay", false, 0.0);
    st->number("sogMin", false, 0.0);
    st->number("sogMax", false, 0.0);
    if (const auto d = st->object("dimensions", false)) {
      d->known({"length", "width", "height", "draught", "a", "b", "c", "d"});
      out.length_m = d->number("length", false, 0.0, kInf, true);
      out.width_m = d->number("width", false, 0.0, kInf, true);
      d->number("height", false, 0.0, kInf, true);
      out.draught_m = d->number("draught", false, 0.0, kInf, true);
      const auto a = d->number("a", false, 0.0, kInf, true),
                 b = d->number("b", false, 0.0, kInf, true);
      const auto c = d->number("c", false, 0.0, kInf, true),
                 e = d->number("d", false, 0.0, kInf, true);
      if (!out.length_m && a && b) out.length_m = *a + *b;  // "length shall be equal to A + B"
      if (!out.width_m && c && e) out.width_m = *c + *e;
    }
  }
  if (const auto in = s.object("initial", false)) {
    in->known({"position", "sog", "cog", "heading", "navStatus"});
    out.initial = position(*in, "position", false);
    out.sog_kn = in->number("sog", false, 0.0);
    out.cog_deg = in->number("cog", false, 0.0, 360.0);
    out.heading_deg = in->number("heading", false, 0.0, 360.0);
  }
  for (const Obj& w : s.objects("waypoints", true, 1)) out.waypoints.push_back(waypoint(w));
  return out;
}

bool complete(const Ship& s) {
  return std::all_of(s.waypoints.begin(), s.waypoints.end(),
                     [](const Waypoint& w) { return w.geo.has_value(); });
}

/// The planned speed of the leg that ends at waypoint `leg_end` (the last leg's beyond the last),
/// knots, and where it is written: the nearest leg at or before it that gives one.
std::optional<std::pair<double, std::string>> leg_speed(const std::vector<Waypoint>& wps,
                                                        std::size_t leg_end) {
  for (std::size_t k = std::min(leg_end, wps.size() - 1);; --k) {
    if (wps[k].leg_sog_kn) return std::make_pair(*wps[k].leg_sog_kn, wps[k].sog_ptr);
    if (k == 0) return std::nullopt;
  }
}

/// A dqsd scenario key (world::validate's, "targets[2].length_m") as the situation's pointer.
std::string pointer_of(const std::string& key, std::size_t own_waypoints) {
  if (key == "own_ship.start.speed_kn") return "/ownShip/initial/sog";
  if (key == "own_ship.start.heading_deg") return "/ownShip/initial/heading";
  if (key.rfind("own_ship", 0) == 0) return "/ownShip";
  if (key.rfind("goal", 0) == 0) return "/ownShip/waypoints/" + std::to_string(own_waypoints - 1);
  if (key.rfind("targets[", 0) == 0) {
    const std::size_t close = key.find(']');
    std::string base = "/targetShips/" + key.substr(8, close - 8);
    const std::string rest = key.substr(close + 1);
    if (rest == ".speed_kn") return base + "/initial/sog";
    if (rest == ".length_m") return base + "/static/dimensions/length";
    if (rest == ".beam_m") return base + "/static/dimensions/width";
    return base;
  }
  return "/";
}

/// A route as a timed track (world::TargetShip::track), for the planner's prediction: each point
/// reached after the legs before it at their speeds, with two poses there (the course of the leg
/// before, then of the leg after) so that the heading turns at the point. A leg at speed 0 ends it
/// (the ship stays there); after the end, at() dead-reckons at the last leg's course and speed.
std::vector<world::TimedPose> timed_route(const std::vector<world::RoutePoint>& route) {
  std::vector<world::TimedPose> track;
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < route.size(); ++k) {
    const Eigen::Vector2d leg = route[k + 1].p_W - route[k].p_W;
    if (leg.norm() < kSamePoint_m) continue;  // a repeated waypoint: no course of its own
    const double course = std::atan2(leg.y(), leg.x()), v = route[k].speed_mps;
    track.push_back({t, {route[k].p_W, course, v}});
    if (v <= 0.0) return track;
    t += leg.norm() / v;
    track.push_back({t, {route[k + 1].p_W, course, v}});
  }
  return track;
}

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

/// The own ship's model: the preset nearest in length to the situation's (the default preset
/// without a length). The situation's particulars do not change the model (its derivatives are
/// estimated from the preset's hull, ship/).
ship::Ship own_model(const Ship& s, std::vector<std::string>& notes) {
  std::string name = ship::default_preset_name();
  if (s.length_m) {
    double best = kInf;
    for (const std::string& n : ship::preset_names()) {
      const double d = std::abs(ship::preset(n).particulars.length_m - *s.length_m);
      if (d < best) best = d, name = n;
    }
  }
  ship::Ship model = ship::preset(name);
  const ship::Particulars& p = model.particulars;
  std::string given = "the situation gives no dimensions";
  if (s.length_m || s.width_m || s.draught_m) {
    given = "the situation gives";
    if (s.length_m) given += " length " + fixed(*s.length_m, 1) + " m";
    if (s.width_m) given += " width " + fixed(*s.width_m, 1) + " m";
    if (s.draught_m) given += " draught " + fixed(*s.draught_m, 1) + " m";
  }
  notes.push_back("own ship: model and particulars of preset '" + name + "' (L " +
                  fixed(p.length_m, 1) + " m, B " + fixed(p.beam_m, 1) + " m, d " +
                  fixed(p.draft_m, 1) + " m; " + given +
                  (s.length_m ? ", the preset nearest in length" : ", the default preset") + ")");
  return model;
}

smooth::Problem build(const Ship& own, const std::vector<Ship>& targets, Reader& r,
                      const std::string& name, std::optional<double> time_unix_s) {
  smooth::Problem sc;
  sc.source = r.file();
  sc.name = name;
  sc.time_unix_s = time_unix_s;
  const std::vector<Waypoint>& wps = own.waypoints;
  const world::GeoPoint start = own.initial ? *own.initial : *wps.front().geo;
  sc.projection = world::LocalProjection(start);  // the YAML default: the own start
  sc.own.start_W = sc.projection.to_local(start);
  // The first waypoint ahead of the start.
  std::size_t next = 0;
  while (next < wps.size() &&
         (sc.projection.to_local(*wps[next].geo) - sc.own.start_W).norm() < kSamePoint_m)
    ++next;
  if (next == wps.size()) {
    r.report(own.ptr + "/waypoints", nullptr,
             "no waypoint away from the start: the last waypoint is the goal");
    r.throw_if_any();
  }
  const Eigen::Vector2d ahead = sc.projection.to_local(*wps[next].geo) - sc.own.start_W;
  if (own.heading_deg) {
    sc.own.heading_rad = *own.heading_deg * kDeg;
  } else if (own.cog_deg) {
    sc.own.heading_rad = *own.cog_deg * kDeg;
  } else {
    sc.own.heading_rad = std::atan2(ahead.y(), ahead.x());
    r.notes.push_back("own ship: no initial heading or cog; heading toward waypoint " +
                      std::to_string(next));
  }
  if (own.sog_kn) {
    sc.own.speed_mps = *own.sog_kn * kKnot;
  } else if (const auto v = leg_speed(wps, next)) {
    sc.own.speed_mps = v->first * kKnot;
  } else {
    r.report(own.ptr + "/initial/sog", nullptr,
             "no speed: give initial.sog or the first leg's sog (knots)");
  }
  sc.own.ship = own_model(own, r.notes);
  if (own.mmsi) sc.own.mmsi = static_cast<std::uint32_t>(*own.mmsi);
  sc.own.navigator.entries.push_back({0.0, NavigatorState{}});  // the YAML default
  sc.goal.p_W = sc.projection.to_local(*wps.back().geo);
  sc.goal.radius_m = kDefaultGoalRadius_m;
  r.notes.push_back("goal: the last own waypoint, radius " + fixed(kDefaultGoalRadius_m, 0) +
                    " m (dqsd's default; the schema has none)");
  if (wps.size() - next > 1) {
    r.notes.push_back(std::to_string(wps.size() - next - 1) +
                      " intermediate own waypoint(s) not used: dqsd plans from the start to the "
                      "last waypoint");
  }

  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Ship& t = targets[i];
    world::TargetShip target;
    target.id = t.id ? std::to_string(*t.id) : std::to_string(i);
    for (const auto& other : sc.targets) {
      if (other.id == target.id)
        r.report(t.ptr + "/static/id", nullptr, "duplicate ship id " + target.id);
    }
    target.length_m = t.length_m.value_or(kDefaultTargetLength_m);
    target.beam_m = t.width_m.value_or(kDefaultTargetBeam_m);
    if (!t.length_m || !t.width_m) {
      r.notes.push_back("target " + target.id + ": no " +
                        (t.length_m  ? "width"
                         : t.width_m ? "length"
                                     : "length or width") +
                        ", the AIS reader's default size used (" +
                        fixed(kDefaultTargetLength_m, 0) + " x " + fixed(kDefaultTargetBeam_m, 0) +
                        " m)");
    }
    // The route: the initial position (if apart from the first waypoint), then the waypoints.
    const world::GeoPoint t_start = t.initial ? *t.initial : *t.waypoints.front().geo;
    std::vector<world::RoutePoint> route;
    world::RoutePoint first;
    first.p_W = sc.projection.to_local(t_start);
    std::size_t k0 = 0;
    while (k0 < t.waypoints.size() &&
           (sc.projection.to_local(*t.waypoints[k0].geo) - first.p_W).norm() < kSamePoint_m)
      ++k0;
    // A route point's speed holds from there to the next (docs/simulate.md): the planned speed
    // of the leg that leaves it, else the initial sog (at the start) or the speed before.
    if (t.sog_kn && *t.sog_kn * kKnot > world::kMaxTargetSpeed_mps) {
      const Json value = *t.sog_kn;
      r.report(t.ptr + "/initial/sog", &value, "above 50 kn (world::kMaxTargetSpeed_mps)");
    }
    for (const Waypoint& w : t.waypoints) {
      if (w.leg_sog_kn && *w.leg_sog_kn * kKnot > world::kMaxTargetSpeed_mps) {
        const Json value = *w.leg_sog_kn;
        r.report(w.sog_ptr, &value, "a leg speed above 50 kn (world::kMaxTargetSpeed_mps)");
      }
    }
    const auto first_leg = k0 < t.waypoints.size() ? leg_speed(t.waypoints, k0) : std::nullopt;
    if (first_leg) {
      first.speed_mps = first_leg->first * kKnot;
    } else if (t.sog_kn) {
      first.speed_mps = *t.sog_kn * kKnot;  // its range: world::validate
    } else {
      r.report(t.ptr + "/initial/sog", nullptr,
               "no speed: give initial.sog or the legs' sog (knots)");
      continue;
    }
    route.push_back(first);
    for (std::size_t k = k0; k < t.waypoints.size(); ++k) {
      world::RoutePoint p;
      p.p_W = sc.projection.to_local(*t.waypoints[k].geo);
      const auto v = leg_speed(t.waypoints, k + 1);
      p.speed_mps = v ? v->first * kKnot : route.back().speed_mps;
      route.push_back(p);
    }
    target.start_W = first.p_W;
    target.speed_mps = first.speed_mps;
    if (route.size() >= 2) {
      // As the YAML reader's behaviour route: the first point is the start, its speed the speed
      // there, the course toward the second.
      target.behaviour.kind = world::BehaviourKind::route;
      target.behaviour.route = route;
      const Eigen::Vector2d d = route[1].p_W - route[0].p_W;
      target.course_rad = std::atan2(d.y(), d.x());
      // Unlike a YAML route target (predicted on its first course), the planner predicts it
      // along its legs at their speeds; dqsd simulate sails the route itself (sim/targets).
      target.track = timed_route(route);
    } else if (t.cog_deg || t.heading_deg) {
      target.course_rad = (t.cog_deg ? *t.cog_deg : *t.heading_deg) * kDeg;
    } else {
      r.report(t.ptr + "/initial/cog", nullptr,
               "one waypoint at the start and no initial cog or heading: no course");
    }
    sc.targets.push_back(target);
  }
  r.throw_if_any();
  // dqsd's own checks of the scenario's values (the YAML reader's), by the situation's pointers.
  for (const world::OptionProblem& p : smooth::scenario_problems(sc)) {
    r.report_text(pointer_of(p.key, wps.size()), p.value, p.problem + " (dqsd's " + p.key + ")");
  }
  r.throw_if_any();
  for (std::size_t i = 0; i < sc.targets.size(); ++i) {
    if (const auto conflict = world::target_conflict(sc, sc.targets[i])) {
      r.report(conflict->at_goal ? own.ptr + "/waypoints/" + std::to_string(wps.size() - 1)
                                 : "/targetShips/" + std::to_string(i),
               nullptr, conflict->problem);
    }
  }
  r.throw_if_any();
  return sc;
}

TrafficSituation from_json(const Json& root, const std::string& file) {
  Reader r(file);
  if (!root.is_object()) {
    r.report("", &root, "expected a TrafficSituation object");
    r.throw_if_any();
  }
  const Obj top{&root, "", &r};
  top.known(
      {"version", "title", "description", "startTime", "ownShip", "targetShips", "environment"});
  const auto version = top.string("version", true);
  const auto title = top.string("title", false);
  top.string("description", false);
  std::optional<double> time_unix_s;
  if (const auto t = top.string("startTime", false)) {
    time_unix_s = parse_iso8601_utc(*t);
    if (!time_unix_s)
      r.report("/startTime", top.get("startTime"), "expected ISO 8601 like 2025-06-15T08:30:00Z");
  }
  std::optional<Ship> own;
  if (const auto o = top.object("ownShip", true)) own = ship(*o);
  std::vector<Ship> targets;
  for (const Obj& t : top.objects("targetShips", false, 0)) targets.push_back(ship(t));
  top.object("environment", false);
  r.throw_if_any();
  if (!complete(*own) ||
      !std::all_of(targets.begin(), targets.end(), [](const Ship& s) { return complete(s); }))
    r.throw_if_any();  // (a position's problem is reported already)

  if (version && version->rfind("0.2.", 0) != 0) {
    r.notes.push_back("version " + *version + ": read as maritime-schema " +
                      kMaritimeSchemaVersion);
  }
  if (root.contains("environment"))
    r.notes.push_back("/environment not used: the conditions are dqsd's defaults");
  if (!r.ignored.empty()) {
    std::string list;
    for (const std::string& k : r.ignored) list += (list.empty() ? "" : ", ") + k;
    r.notes.push_back("keys not in maritime-schema " + std::string(kMaritimeSchemaVersion) +
                      ", ignored: " + list);
  }
  const std::string name = title ? *title : std::filesystem::path(file).stem().string();
  TrafficSituation out;
  out.problem = build(*own, targets, r, name, time_unix_s);
  out.notes = r.notes;
  return out;
}

/// nlohmann's parse error as an InputError with the line of its byte offset.
Json parse(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError(source, line, "", "", std::string("not valid JSON: ") + e.what());
  } catch (const Json::exception& e) {  // e.g. out_of_range 406, a number beyond a double
    throw InputError(source, 0, "", "", std::string("not valid JSON: ") + e.what());
  }
}

std::string read_text(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", "", "file not found");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) throw InputError(path, 0, "", "", "cannot read the file");
  return s.str();
}

OrderedJson geo_json(const world::GeoPoint& g) {
  // 7 decimals: about a centimetre.
  return {{"lat", std::round(g.lat_deg * 1e7) / 1e7}, {"lon", std::round(g.lon_deg * 1e7) / 1e7}};
}

double round_to(double v, double step) {
  return std::round(v / step) * step;
}

/// An angle in [0, 360) degrees, as the schema's cog and heading.
double degrees_0_360(double rad) {
  double d = std::fmod(rad / kDeg, 360.0);
  if (d < 0.0) d += 360.0;
  d = round_to(d, 0.1);
  return d >= 360.0 ? 0.0 : d;
}

}  // namespace

TrafficSituation read_traffic_situation(const std::string& path) {
  return from_json(parse(read_text(path), path), path);
}

TrafficSituation read_traffic_situation_text(const std::string& text, const std::string& source) {
  return from_json(parse(text, source), source);
}

bool is_traffic_situation_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".json";
}

std::string situation_output_json(const world::World& w, const plan::Trajectory& route,
                                  const SituationOutputOptions& o) {
  const world::Scenario& sc = w.scenario();
  const std::vector<plan::LegWaypoint> wps =
      plan::leg_waypoints(route, sc.own.ship.particulars.length_m);
  OrderedJson waypoints = OrderedJson::array();
  for (std::size_t i = 0; i < wps.size(); ++i) {
    OrderedJson wp;
    wp["position"] = geo_json(sc.projection.to_geo(wps[i].p_W));
    if (i > 0) {
      if (wps[i].turn_radius_m > 0.0) wp["turnRadius"] = round_to(wps[i].turn_radius_m / kNm, 1e-3);
      // The leg into waypoint i is defined at waypoint i (schema: Waypoint.leg); its speed is
      // that of the leg that leaves waypoint i - 1.
      const double sog = round_to(wps[i - 1].speed_mps / kKnot, 0.01);
      wp["leg"] = {{"sog", sog}, {"data", {{"sog", {{"value", sog}}}}}};
    }
    waypoints.push_back(wp);
  }
  OrderedJson own;
  if (!route.empty()) {
    const motion::ShipState& s = route.front().state;
    // Course over ground: the heading turned by the drift angle atan2(v, u).
    own["position"] = geo_json(sc.projection.to_geo({s.x_W_m, s.y_W_m}));
    own["sog"] = round_to(std::hypot(s.u_mps, s.v_mps) / kKnot, 0.01);
    own["cog"] = degrees_0_360(s.psi_rad + std::atan2(s.v_mps, s.u_mps));
    own["heading"] = degrees_0_360(s.psi_rad);
  }
  OrderedJson event;
  event["time"] = iso8601_utc(o.start_time_unix_s.value_or(0.0));
  event["waypoints"] = waypoints;
  if (!own.empty()) event["ownShip"] = own;
  OrderedJson j;
  j["version"] = kMaritimeSchemaVersion;
  j["systemUnderTest"] = {
      {"configuration",
       {{"name", o.system_name}, {"vendor", "dqsd"}, {"version", o.system_version}}},
      {"eventData", OrderedJson::array({event})}};
  return j.dump(4) + "\n";
}

std::vector<SituationWaypoint> read_situation_output(const std::string& path) {
  const Json root = parse(read_text(path), path);
  Reader r(path);
  if (!root.is_object()) r.report("", &root, "expected a SituationOutput object");
  r.throw_if_any();
  const Obj top{&root, "", &r};
  top.string("version", true);
  std::vector<SituationWaypoint> out;
  const std::optional<Obj> sut = top.object("systemUnderTest", true);
  if (sut) {
    if (const auto c = sut->object("configuration", false)) {
      for (const char* k : {"name", "vendor", "version"}) c->string(k, true);
    }
    const std::vector<Obj> events = sut->objects("eventData", true, 1);
    for (const Obj& e : events) e.string("time", true);
    if (!events.empty()) {
      for (const Obj& w : events.back().objects("waypoints", true, 1)) {
        const Waypoint wp = waypoint(w);
        SituationWaypoint s;
        if (wp.geo) s.position = *wp.geo;
        s.sog_kn = wp.leg_sog_kn;
        const Json* radius = w.get("turnRadius");
        if (radius && radius->is_number()) s.turn_radius_nm = radius->get<double>();
        out.push_back(s);
      }
    }
  }
  r.throw_if_any();
  return out;
}

}  // namespace dqsd::io
