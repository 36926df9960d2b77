#include "dqsd/io/route_replay.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dqsd/io/colregs_json.hpp"
#include "dqsd/io/picture_frame.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io {
namespace {

using Json = nlohmann::ordered_json;

/// Metres, rounded to a decimetre: the page draws at chart scale.
double dm(double v) {
  return std::round(v * 10.0) / 10.0;
}

/// A world point (x north, y east) as the page's [east, north].
Json en(const Eigen::Vector2d& p_W) {
  return Json::array({dm(p_W.y()), dm(p_W.x())});
}

Json ring_json(const domain::Polygon& ring) {
  Json out = Json::array();
  for (const auto& p : ring) out.push_back(en(p));
  return out;
}

/// A body-frame polygon (x forward, y starboard) as [[forward, starboard], ...].
Json body_json(const domain::Polygon& polygon_B) {
  Json out = Json::array();
  for (const auto& q : polygon_B) out.push_back(Json::array({dm(q.x()), dm(q.y())}));
  return out;
}

/// Body-frame polygons stored once each; frames refer to them by index.
class PolygonTable {
 public:
  int index(const domain::Polygon& polygon_B) {
    Json j = body_json(polygon_B);
    std::string key = j.dump();
    const auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int i = static_cast<int>(polygons_.size());
    polygons_.push_back(std::move(j));
    index_.emplace(std::move(key), i);
    return i;
  }
  const Json& json() const { return polygons_; }

 private:
  Json polygons_ = Json::array();
  std::map<std::string, int> index_;
};

/// The route's state at t (clamped to its times): position linear between knots, the heading
/// along the shorter arc; speed and rudder order (what the domain depends on) of the nearer knot.
motion::ShipState state_at(const plan::Trajectory& route, double t_s) {
  if (t_s <= route.front().state.t_s) return route.front().state;
  if (t_s >= route.back().state.t_s) return route.back().state;
  const auto it =
      std::upper_bound(route.begin(), route.end(), t_s,
                       [](double t, const plan::TrajectoryPoint& k) { return t < k.state.t_s; });
  const motion::ShipState& b = it->state;
  const motion::ShipState& a = std::prev(it)->state;
  const double span = b.t_s - a.t_s;
  const double f = span > 0.0 ? (t_s - a.t_s) / span : 0.0;
  motion::ShipState s = f < 0.5 ? a : b;
  s.t_s = t_s;
  s.x_W_m = a.x_W_m + f * (b.x_W_m - a.x_W_m);
  s.y_W_m = a.y_W_m + f * (b.y_W_m - a.y_W_m);
  const double turn = std::remainder(b.psi_rad - a.psi_rad, 2.0 * units::kPi);
  s.psi_rad = a.psi_rad + f * turn;
  return s;
}

/// The frame times: from the route's first time to its last.
std::vector<double> frame_times(const plan::Trajectory& route, const ReplayOptions& o) {
  if (!(o.frame_interval_s >= 0.0) || !std::isfinite(o.frame_interval_s))
    throw std::invalid_argument("route replay: frame interval " +
                                std::to_string(o.frame_interval_s) + " s must be >= 0");
  if (route.empty()) return {0.0};
  const double t0 = route.front().state.t_s, t1 = route.back().state.t_s;
  const double span = std::max(0.0, t1 - t0);
  const double dt = o.frame_interval_s > 0.0 ? o.frame_interval_s : std::max(5.0, span / 400.0);
  std::vector<double> times;
  for (int k = 0; t0 + k * dt < t1 - 1e-9; ++k) times.push_back(t0 + k * dt);
  times.push_back(t1);
  return times;
}

/// The frame of the picture, [east_min, north_min, east_max, north_max]: the start, the goal, the
/// chart, the route and the targets while they are near the own ship; widened to an aspect of at
/// most 2:1, with a margin.
Json view_box(const world::Scenario& sc, const std::vector<Eigen::Vector2d>& own,
              const std::vector<std::vector<Eigen::Vector2d>>& targets, double near_m) {
  Eigen::Vector2d lo = sc.own.start_W.cwiseMin(sc.goal.p_W),
                  hi = sc.own.start_W.cwiseMax(sc.goal.p_W);
  const auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& a : sc.map.polygons)
    for (const auto& p : a.outer) grow(p);
  for (const auto& p : own) grow(p);
  for (const auto& track : targets)
    for (std::size_t k = 0; k < track.size() && k < own.size(); ++k)
      if ((track[k] - own[k]).norm() <= near_m) grow(track[k]);
  const Eigen::Vector2d pad = 0.05 * (hi - lo) + Eigen::Vector2d::Constant(1000.0);
  lo -= pad;
  hi += pad;
  Eigen::Vector2d size = hi - lo;
  const Eigen::Vector2d mid = 0.5 * (hi + lo);
  size = size.cwiseMax(Eigen::Vector2d::Constant(0.5 * size.maxCoeff()));
  lo = mid - 0.5 * size;
  hi = mid + 0.5 * size;
  return Json::array({dm(lo.y()), dm(lo.x()), dm(hi.y()), dm(hi.x())});
}

Json encounters_json(const colregs::Evaluation& ev) {
  Json out = Json::array();
  for (const colregs::TargetEvaluation& t : ev.targets) {
    Json j = target_evaluation_json(t);
    if (!t.encounter.in_range) j["activation_time_s"] = nullptr;  // the page reads null as "never"
    out.push_back(j);
  }
  return out;
}

Json chart_json(const world::Scenario& sc) {
  Json areas = Json::array();
  for (const auto& a : sc.map.polygons) {
    Json rings = Json::array({ring_json(a.outer)});
    for (const auto& h : a.holes) rings.push_back(ring_json(h));
    areas.push_back({{"kind", world::to_string(a.kind)}, {"rings", rings}});
  }
  Json zones = Json::array();
  for (const auto& z : sc.conditions.zones)
    zones.push_back({{"name", z.name}, {"ring", ring_json(z.polygon_W)}});
  // Ships' routeing (world/routeing.hpp), drawn as the route picture draws it: areas with their
  // kind, lines, and arrows along each directed area's axis at three points inside it.
  Json routeing = Json::array();
  for (const world::RouteingArea& a : sc.map.routeing) {
    Json r = {{"kind", world::to_string(a.kind)}};
    if (a.is_area()) {
      Json rings = Json::array({ring_json(a.outer)});
      for (const auto& h : a.holes) rings.push_back(ring_json(h));
      r["rings"] = rings;
    } else {
      r["line"] = ring_json(a.line);
    }
    routeing.push_back(r);
  }
  Json arrows = Json::array();
  for (const auto& [tail, head] :
       routeing_arrows(world::RouteingIndex(sc.map.routeing), units::kNauticalMile_m))
    arrows.push_back(Json::array({en(tail), en(head)}));
  return {{"areas", areas}, {"zones", zones}, {"routeing", routeing}, {"arrows", arrows}};
}

/// The page's data: the chart, the frames of every ship and the encounters.
Json replay_json(const world::World& w, const plan::PlannerOptions& planner,
                 const plan::Trajectory& route, const colregs::Evaluation& evaluation,
                 const ReplayOptions& o) {
  const world::Scenario& sc = w.scenario();
  const std::vector<double> times = frame_times(route, o);
  Json j;
  j["title"] = o.title;
  j["target_tracks"] = o.sailed_tracks ? "sailed" : "predicted";
  j["times"] = times;
  j["chart"] = chart_json(sc);
  j["start"] = en(sc.own.start_W);
  j["goal"] = {{"p", en(sc.goal.p_W)}, {"radius_m", sc.goal.radius_m}};

  std::vector<Eigen::Vector2d> own_positions;
  Json own;
  own["name"] = sc.own.ship.particulars.name;
  own["hull"] = body_json(w.own_hull_W(Eigen::Vector2d::Zero(), 0.0));
  PolygonTable own_domains;
  Json own_frames = Json::array();
  for (const double t : times) {
    motion::ShipState s;
    if (route.empty()) {
      s.t_s = t;
      s.x_W_m = sc.own.start_W.x();
      s.y_W_m = sc.own.start_W.y();
      s.psi_rad = sc.own.heading_rad;
    } else {
      s = state_at(route, t);
    }
    own_positions.emplace_back(s.x_W_m, s.y_W_m);
    Json frame = {dm(s.y_W_m), dm(s.x_W_m), std::round(units::to_deg(s.psi_rad) * 10.0) / 10.0};
    if (route.empty()) {
      frame.push_back(nullptr);
    } else {
      const world::OwnPose pose = plan::objective_pose(planner, s);
      frame.push_back(own_domains.index(w.own_domain(pose).domain().boundary_polygon(48)));
    }
    own_frames.push_back(frame);
  }
  own["domains"] = own_domains.json();
  own["frames"] = own_frames;
  Json own_route = Json::array();
  for (const auto& k : route) own_route.push_back(en({k.state.x_W_m, k.state.y_W_m}));
  own["route"] = own_route;
  j["own"] = own;

  Json targets = Json::array();
  std::vector<std::vector<Eigen::Vector2d>> target_positions;
  for (std::size_t i = 0; i < sc.targets.size(); ++i) {
    const world::TargetShip& ts = sc.targets[i];
    Json t;
    t["id"] = ts.id;
    t["hull"] = body_json(w.target_hull_W(i, world::TargetPose{}));
    PolygonTable domains;
    Json frames = Json::array();
    std::vector<Eigen::Vector2d>& positions = target_positions.emplace_back();
    for (const double time : times) {
      const world::TargetPose pose = ts.at(time);
      positions.push_back(pose.p_W);
      frames.push_back({dm(pose.p_W.y()), dm(pose.p_W.x()),
                        std::round(units::to_deg(pose.psi_rad) * 10.0) / 10.0,
                        domains.index(w.target_domain(i, time).boundary_polygon(48))});
    }
    t["domains"] = domains.json();
    t["frames"] = frames;
    targets.push_back(t);
  }
  j["targets"] = targets;
  j["view"] = view_box(sc, own_positions, target_positions, o.frame_range_m);
  j["encounters"] = encounters_json(evaluation);
  j["colregs_compliance"] = evaluation.compliance ? Json(*evaluation.compliance) : Json();
  // The route's own rule 10 faults (colregs/traffic_separation.hpp), listed under the encounters.
  Json rule10 = Json::array();
  for (const colregs::TrafficSeparationFault& f : evaluation.traffic_separation) {
    rule10.push_back({{"check", f.check},
                      {"rule", f.rule},
                      {"area", f.area_id},
                      {"t_s", f.t_s},
                      {"detail", f.detail}});
  }
  j["traffic_separation"] = rule10;
  return j;
}

// The page: markup and style, then the data (JSON), then the script that draws it. No network:
// everything the page needs is in it. The script is in two literals only because clang-tidy 14
// (bugprone-argument-comment) crashed on this file with it in one.
constexpr const char* kHead = R"PAGE(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>dqsd replay</title>
<script>
// Any error while the page runs is shown, and marked for the headless test (data-error).
window.addEventListener("error", function (ev) {
  document.documentElement.dataset.error = "1";
  var box = document.getElementById("replay-error");
  if (box) { box.hidden = false; box.textContent += "error: " + ev.message + "\n"; }
});
window.addEventListener("unhandledrejection", function (ev) {
  document.documentElement.dataset.error = "1";
});
</script>
<style>
  html, body { margin: 0; height: 100%; font: 13px/1.35 sans-serif; color: #222; background: #fff; }
  body { display: flex; flex-direction: column; }
  header { padding: 6px 12px; border-bottom: 1px solid #ccc; }
  header h1 { font-size: 16px; margin: 0; }
  main { flex: 1; display: flex; min-height: 0; }
  #chart { flex: 1; min-width: 0; background: #dcedfa; }
  aside { width: 460px; overflow: auto; padding: 8px 12px; border-left: 1px solid #ccc; }
  .controls { display: flex; align-items: center; gap: 8px; }
  #slider { flex: 1; }
  #play { width: 74px; }
  #clock { font-variant-numeric: tabular-nums; margin: 4px 0 8px; }
  table { border-collapse: collapse; width: 100%; margin-top: 4px; }
  th, td { border-bottom: 1px solid #ddd; padding: 3px 4px; text-align: left; vertical-align: top; }
  td.num { text-align: right; font-variant-numeric: tabular-nums; }
  td.now { white-space: nowrap; }
  .violation { color: #b00020; font-weight: bold; }
  .compliant { color: #1b7a2b; font-weight: bold; }
  .not_applicable { color: #666; }
  .reasons { font-size: 11px; color: #555; }
  tr.enc { cursor: pointer; }
  tr.enc:hover { background: #f3f3f3; }
  .legend span.sw { display: inline-block; width: 18px; height: 10px; margin-right: 5px; vertical-align: middle; }
  .legend div { margin: 2px 0; }
  h2 { font-size: 14px; margin: 12px 0 2px; }
  .hint { font-size: 11px; color: #666; margin-top: 4px; }
  #chart { touch-action: none; cursor: grab; }
  #replay-error { color: #fff; background: #b00020; padding: 4px 12px; white-space: pre-wrap; }
</style>
</head>
<body>
<div id="replay-error" hidden></div>
<header><h1 id="title"></h1></header>
<main>
<svg id="chart" xmlns="http://www.w3.org/2000/svg" preserveAspectRatio="xMidYMid meet"></svg>
<aside>
  <div class="controls">
    <button id="play" type="button">&#9654; play</button>
    <input id="slider" type="range" min="0" max="1" step="1" value="0" aria-label="time">
    <select id="speed" aria-label="playback speed">
      <option value="30">30&times;</option><option value="60">60&times;</option>
      <option value="120" selected>120&times;</option><option value="300">300&times;</option>
      <option value="600">600&times;</option>
    </select>
  </div>
  <div id="clock"></div>
  <div class="legend" id="legend"></div>
  <div class="hint">On the chart: the wheel zooms, a drag pans, a double click shows it all.</div>
  <h2>Encounters</h2>
  <div id="compliance"></div>
  <table id="encounters"><thead><tr><th>target</th><th>situation</th><th>rules</th>
    <th>least</th><th>verdict</th><th>now</th></tr></thead><tbody></tbody></table>
</aside>
</main>
<script type="application/json" id="replay-data">)PAGE";

constexpr const char* kScript = R"PAGE(</script>
<script>
"use strict";
(function () {
  var data = JSON.parse(document.getElementById("replay-data").textContent);
  var NS = "http://www.w3.org/2000/svg";
  var NM = 1852;
  var svg = document.getElementById("chart");
  var slider = document.getElementById("slider");
  var playButton = document.getElementById("play");
  var speed = document.getElementById("speed");
  var times = data.times;
  var t0 = times[0], t1 = times[times.length - 1];
  var colours = { land: "#ddcc9e", shoal: "#b3d9e6", restricted: "#bf3399", fog: "#8c8c99",
                  routeing: "#8040b3",
                  route: "#d91a1a", own: "#1a4dcc", target: "#262626", targetDomain: "#f28c0d",
                  start: "#1a9933" };

  function el(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  // The page's coordinates: east right, north up (SVG's y is -north).
  function pts(ring) {
    return ring.map(function (p) { return p[0] + "," + (-p[1]); }).join(" ");
  }
  function ringPath(ring) { return "M" + pts(ring).replace(/ /g, " L") + " Z"; }
  function bodyPts(poly) {  // [forward, starboard] -> unrotated page coordinates
    return poly.map(function (q) { return q[1] + "," + (-q[0]); }).join(" ");
  }
  function fmtTime(s) {
    s = Math.round(s);
    var h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
    var two = function (v) { return (v < 10 ? "0" : "") + v; };
    return (h > 0 ? h + ":" + two(m) : m) + ":" + two(r);
  }
  function nm(m) { return (m / NM).toFixed(2) + " nm"; }

  document.title = data.title + " — dqsd replay";
  document.getElementById("title").textContent = data.title;
  var v = data.view;  // [east_min, north_min, east_max, north_max]
  // The viewBox: the whole frame at first; the wheel zooms, a drag pans, a double click resets.
  var vb = {};
  function resetView() { vb = { x: v[0], y: -v[3], w: v[2] - v[0], h: v[3] - v[1] }; }
  function setView() { svg.setAttribute("viewBox", [vb.x, vb.y, vb.w, vb.h].join(" ")); }
  resetView();
  setView();
  var thin = { "vector-effect": "non-scaling-stroke" };
  function attrs(extra) { var a = {}; for (var k in thin) a[k] = thin[k]; for (k in extra) a[k] = extra[k]; return a; }

  // The static layer: chart areas, condition zones, tracks, the route, start and goal.
  var chart = el("g", {}, svg);
  // Ships' routeing under the land, violet as an ECDIS draws it (the route picture's colours).
  data.chart.routeing.forEach(function (r) {
    if (r.line) {
      el("polyline", attrs({ points: pts(r.line), fill: "none", stroke: colours.routeing,
        "stroke-width": 1.5, "stroke-dasharray": "8 4" }), chart);
      return;
    }
    var zone = r.kind === "separation_zone" || r.kind === "inshore_zone";
    var a = { d: r.rings.map(ringPath).join(" "), fill: colours.routeing,
      "fill-opacity": zone ? 0.28 : 0.07, "fill-rule": "evenodd", stroke: colours.routeing,
      "stroke-opacity": 0.8, "stroke-width": zone ? 1 : 1.2 };
    if (r.kind !== "tss_lane" && !zone) a["stroke-dasharray"] = "8 4";
    el("path", attrs(a), chart);
  });
  data.chart.arrows.forEach(function (ab) {
    var a = ab[0], b = ab[1];
    var dx = b[0] - a[0], dy = b[1] - a[1], len = Math.sqrt(dx * dx + dy * dy) || 1;
    var ux = dx / len, uy = dy / len, h = 0.3 * len, w = 0.15 * len;
    el("line", attrs({ x1: a[0], y1: -a[1], x2: b[0], y2: -b[1], stroke: colours.routeing,
      "stroke-width": 2 }), chart);
    el("polygon", { points: [b[0] + "," + (-b[1]),
      (b[0] - h * ux + w * uy) + "," + (-(b[1] - h * uy - w * ux)),
      (b[0] - h * ux - w * uy) + "," + (-(b[1] - h * uy + w * ux))].join(" "),
      fill: colours.routeing }, chart);
  });
  data.chart.areas.forEach(function (a) {
    var d = a.rings.map(ringPath).join(" ");
    if (a.kind === "restricted") {
      el("path", attrs({ d: d, fill: colours.restricted, "fill-opacity": 0.12, "fill-rule": "evenodd",
        stroke: colours.restricted, "stroke-width": 1.5, "stroke-dasharray": "6 4" }), chart);
    } else {
      el("path", attrs({ d: d, fill: colours[a.kind] || "#ccc", "fill-rule": "evenodd",
        stroke: "#594d33", "stroke-width": 0.8 }), chart);
    }
  });
  data.chart.zones.forEach(function (z) {
    el("path", attrs({ d: ringPath(z.ring), fill: colours.fog, "fill-opacity": 0.25, stroke: colours.fog,
      "stroke-width": 1 }), chart);
  });
  data.targets.forEach(function (t) {
    el("polyline", attrs({ points: pts(t.frames), fill: "none", stroke: colours.target,
      "stroke-opacity": 0.6, "stroke-width": 1, "stroke-dasharray": "3 3" }), chart);
  });
  if (data.own.route.length > 1) {
    el("polyline", attrs({ points: pts(data.own.route), fill: "none", stroke: colours.route,
      "stroke-opacity": 0.35, "stroke-width": 2 }), chart);
  }
  var sailed = el("polyline", attrs({ points: "", fill: "none", stroke: colours.route, "stroke-width": 2.5 }), chart);
  var startMark = el("circle", attrs({ cx: data.start[0], cy: -data.start[1], r: 1, fill: colours.start }), chart);
  el("circle", attrs({ cx: data.goal.p[0], cy: -data.goal.p[1], r: Math.max(1, data.goal.radius_m),
    fill: "none", stroke: colours.start, "stroke-width": 2 }), chart);

  // The moving layer: per ship a group placed at its pose; domain, hull and a symbol of a fixed
  // size on screen (the hull alone is a few pixels at chart scale).
  var verdictOf = {};
  data.encounters.forEach(function (e) { verdictOf[e.target] = e.verdict; });
  function makeShip(ship, colour, domainColour, domainFill, label) {
    var g = el("g", { "class": "ship" }, svg);
    var dom = el("polygon", attrs({ points: "", fill: domainFill, "fill-opacity": domainFill === "none" ? 0 : 0.12,
      stroke: domainColour, "stroke-width": 1.5 }), g);
    var symbol = el("polygon", attrs({ points: "", fill: colour, stroke: "#fff", "stroke-width": 1 }), g);
    var hull = el("polygon", attrs({ points: bodyPts(ship.hull), fill: colour }), g);
    var text = el("text", { fill: colour, "font-weight": "bold" }, svg);
    text.textContent = label;
    return { ship: ship, label: label, g: g, dom: dom, symbol: symbol, hull: hull, text: text, domain: -1 };
  }
  var ships = data.targets.map(function (t) {
    return makeShip(t, colours.target, colours.targetDomain, colours.targetDomain, t.id);
  });
  var own = makeShip(data.own, colours.route, colours.own, colours.own, "own");
  ships.push(own);

  // The pose at time t, between two frames: position linear, heading on the shorter arc; the
  // domain of the nearer frame.
  function frameIndex(t) {
    var lo = 0, hi = times.length - 1;
    if (t <= times[0]) return 0;
    if (t >= times[hi]) return hi;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (times[mid] <= t) lo = mid; else hi = mid; }
    return lo;
  }
  function poseAt(frames, t) {
    var i = frameIndex(t), j = Math.min(i + 1, frames.length - 1);
    var a = frames[i], b = frames[j];
    var f = j > i ? (t - times[i]) / (times[j] - times[i]) : 0;
    f = Math.max(0, Math.min(1, f));
    var turn = ((b[2] - a[2]) % 360 + 540) % 360 - 180;
    return { e: a[0] + f * (b[0] - a[0]), n: a[1] + f * (b[1] - a[1]), psi: a[2] + f * turn,
             domain: f < 0.5 ? a[3] : b[3], index: i };
  }

  function metresPerPixel() {
    var box = svg.getBoundingClientRect();
    if (box.width <= 0 || box.height <= 0) return Math.max(vb.w, vb.h) / 800;
    return Math.max(vb.w / box.width, vb.h / box.height);
  }
  // A screen point (CSS pixels) in the chart's coordinates.
  function toChart(clientX, clientY) {
    var ctm = svg.getScreenCTM();
    if (!ctm) return { x: vb.x, y: vb.y + vb.h };
    var pt = svg.createSVGPoint();
    pt.x = clientX; pt.y = clientY;
    return pt.matrixTransform(ctm.inverse());
  }

  // The scale bar (nautical miles) and the north mark, bottom left; their size follows the screen.
  var scaleBar = el("path", attrs({ d: "", fill: "none", stroke: "#000", "stroke-width": 3 }), svg);
  var scaleText = el("text", { fill: "#000" }, svg);
  var northText = el("text", { fill: "#000", "font-weight": "bold" }, svg);
  northText.textContent = "N \u2191";
  function drawScale(mpp) {
    var want = 140 * mpp / NM, bar = 0.1;
    [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50].forEach(function (c) { if (c <= want) bar = c; });
    var box = svg.getBoundingClientRect();
    var corner = toChart(box.left + 20, box.bottom - 20);
    var x = corner.x, y = corner.y, len = bar * NM;
    scaleBar.setAttribute("d", "M" + x + "," + y + " L" + (x + len) + "," + y);
    scaleText.setAttribute("x", x); scaleText.setAttribute("y", y - 8 * mpp);
    scaleText.setAttribute("font-size", 12 * mpp);
    scaleText.textContent = bar + " nm";
    northText.setAttribute("x", x); northText.setAttribute("y", y - 28 * mpp);
)PAGE";
constexpr const char* kScriptEnd = R"PAGE(    northText.setAttribute("font-size", 14 * mpp);
  }

  var rows = [];
  var current = t0;
  function draw(t) {
    current = Math.max(t0, Math.min(t1, t));
    var mpp = metresPerPixel();
    var s = 7 * mpp;  // the symbol: 14 px long
    var symbolPts = [[2 * s, 0], [-s, -0.8 * s], [-s, 0.8 * s]];
    startMark.setAttribute("r", 6 * mpp);
    drawScale(mpp);
    var positions = [];
    ships.forEach(function (sh) {
      var p = poseAt(sh.ship.frames, current);
      positions.push(p);
      sh.g.setAttribute("transform", "translate(" + p.e + "," + (-p.n) + ") rotate(" + p.psi + ")");
      if (p.domain !== sh.domain) {
        sh.domain = p.domain;
        sh.dom.setAttribute("points", p.domain === null ? "" : bodyPts(sh.ship.domains[p.domain]));
      }
      sh.symbol.setAttribute("points", bodyPts(symbolPts));
      sh.text.setAttribute("x", p.e + 9 * mpp);
      sh.text.setAttribute("y", -p.n - 9 * mpp);
      sh.text.setAttribute("font-size", 12 * mpp);
    });
    // Where the ships are (metres east and north) and where the chart is on the screen (CSS
    // pixels), for the headless test.
    document.documentElement.dataset.ships = JSON.stringify(ships.map(function (sh, k) {
      return { id: sh.label, e: Math.round(positions[k].e), n: Math.round(positions[k].n) };
    }));
    var box = svg.getBoundingClientRect();
    document.documentElement.dataset.chart =
      [box.left, box.top, box.right, box.bottom].map(Math.round).join(",");
    var ownPose = positions[positions.length - 1];
    var upTo = [];
    for (var k = 0; k <= ownPose.index; ++k) upTo.push(data.own.frames[k]);
    upTo.push([ownPose.e, ownPose.n]);
    sailed.setAttribute("points", data.own.route.length > 1 ? pts(upTo) : "");
    rows.forEach(function (r) {
      var i = r.target, p = positions[i];
      var d = Math.hypot(p.e - ownPose.e, p.n - ownPose.n);
      r.now.textContent = nm(d);
    });
    slider.value = String(Math.round(current - t0));
    document.getElementById("clock").textContent =
      "t = " + fmtTime(current - t0) + " of " + fmtTime(t1 - t0) + " (" + Math.round(current - t0) + " s)";
    document.documentElement.dataset.t = String(Math.round(current - t0));
  }

  // The legend and the encounter list.
  var legend = document.getElementById("legend");
  [[colours.land, "land"], [colours.shoal, "shoal"], [colours.restricted, "restricted area"],
   [colours.fog, "condition zone (fog)"]].concat(data.chart.routeing.length ?
   [[colours.routeing, "routeing (lane, zone)"]] : []).concat([
   [colours.route, "own route (sailed so far: solid)"],
   [colours.own, "own DQSD"], [colours.targetDomain, "target domain"],
   [colours.target, "target track (" + data.target_tracks + ", dashed)"]]).forEach(function (x) {
    var div = document.createElement("div");
    var sw = document.createElement("span");
    sw.className = "sw"; sw.style.background = x[0];
    div.appendChild(sw); div.appendChild(document.createTextNode(x[1]));
    legend.appendChild(div);
  });
  var compliance = document.getElementById("compliance");
  compliance.textContent = data.colregs_compliance === null ? "COLREGs compliance: none judged"
    : "COLREGs compliance: " + data.colregs_compliance.toFixed(2);
  var tbody = document.querySelector("#encounters tbody");
  data.encounters.forEach(function (e) {
    var i = data.targets.findIndex(function (t) { return t.id === e.target; });
    var tr = document.createElement("tr");
    tr.className = "enc";
    tr.title = "go to the least distance";
    function cell(text, cls) {
      var td = document.createElement("td");
      td.textContent = text;
      if (cls) td.className = cls;
      tr.appendChild(td);
      return td;
    }
    cell(e.target);
    var role = e.own_role !== "none" && e.situation.indexOf(e.own_role) < 0 ? " (own " + e.own_role + ")" : "";
    cell((e.situation + role).replace(/_/g, " "));
    cell(e.rules.join(", "));
    cell(nm(e.dcpa_m) + " at\u00a0" + fmtTime(e.tcpa_s), "num");
    cell(e.verdict.replace(/_/g, " "), e.verdict);
    var now = cell("", "num now");
    tbody.appendChild(tr);
    var more = e.reasons.map(function (r) { return r.check + ": " + r.detail; }).concat(e.notes);
    if (more.length > 0) {
      var tr2 = document.createElement("tr");
      var td = document.createElement("td");
      td.colSpan = 6; td.className = "reasons"; td.textContent = more.join("; ");
      tr2.appendChild(td);
      tbody.appendChild(tr2);
    }
    tr.addEventListener("click", function () { stop(); draw(t0 + e.tcpa_s); writeHash(); });
    if (i >= 0) rows.push({ target: i, now: now });
  });
  // The route's own rule 10 faults: one row each, a click goes to where it starts.
  data.traffic_separation.forEach(function (f) {
    var tr = document.createElement("tr");
    tr.className = "enc";
    tr.title = "go to where it starts";
    var td = document.createElement("td");
    td.colSpan = 6; td.className = "reasons violation";
    td.textContent = "rule " + f.rule + " " + f.check.replace(/_/g, " ") + " in " + f.area +
      " at " + fmtTime(f.t_s) + ": " + f.detail;
    tr.appendChild(td);
    tbody.appendChild(tr);
    tr.addEventListener("click", function () { stop(); draw(t0 + f.t_s); writeHash(); });
  });

  // The time: the slider, the URL's hash (#t=SECONDS from the start) and the play button.
  slider.min = "0";
  slider.max = String(Math.max(1, Math.round(t1 - t0)));
  function readHash() {
    var m = /(?:^#|&)t=([0-9.]+)/.exec(location.hash);
    return m ? t0 + parseFloat(m[1]) : null;
  }
  function writeHash() {
    history.replaceState(null, "", "#t=" + Math.round(current - t0));
  }
  slider.addEventListener("input", function () { stop(); draw(t0 + parseFloat(slider.value)); writeHash(); });
  window.addEventListener("hashchange", function () { var t = readHash(); if (t !== null) draw(t); });
  window.addEventListener("resize", function () { draw(current); });
  var playing = false, last = null;
  function stop() { playing = false; playButton.innerHTML = "&#9654; play"; }
  function step(now) {
    if (!playing) return;
    if (last !== null) draw(current + (now - last) / 1000 * parseFloat(speed.value));
    last = now;
    if (current >= t1) { stop(); writeHash(); return; }
    requestAnimationFrame(step);
  }
  playButton.addEventListener("click", function () {
    if (playing) { stop(); writeHash(); return; }
    if (current >= t1) current = t0;
    playing = true; last = null; playButton.innerHTML = "&#10074;&#10074; pause";
    requestAnimationFrame(step);
  });

  svg.addEventListener("wheel", function (ev) {
    ev.preventDefault();
    var p = toChart(ev.clientX, ev.clientY), k = ev.deltaY < 0 ? 0.8 : 1.25;
    vb = { x: p.x - (p.x - vb.x) * k, y: p.y - (p.y - vb.y) * k, w: vb.w * k, h: vb.h * k };
    setView(); draw(current);
  }, { passive: false });
  var drag = null;
  svg.addEventListener("pointerdown", function (ev) {
    drag = { x: ev.clientX, y: ev.clientY, vb: vb, mpp: metresPerPixel() };
    svg.setPointerCapture(ev.pointerId);
  });
  svg.addEventListener("pointermove", function (ev) {
    if (!drag) return;
    vb = { x: drag.vb.x - (ev.clientX - drag.x) * drag.mpp, y: drag.vb.y - (ev.clientY - drag.y) * drag.mpp,
           w: drag.vb.w, h: drag.vb.h };
    setView(); draw(current);
  });
  svg.addEventListener("pointerup", function () { drag = null; });
  svg.addEventListener("dblclick", function () { resetView(); setView(); draw(current); });

  var start = readHash();
  draw(start === null ? t0 : start);
  document.documentElement.dataset.ready = "1";
})();
</script>
</body>
</html>
)PAGE";

}  // namespace

std::string route_replay_html(const world::World& w, const plan::PlannerOptions& planner,
                              const plan::Trajectory& route, const colregs::Evaluation& evaluation,
                              const ReplayOptions& options) {
  std::string data = replay_json(w, planner, route, evaluation, options)
                         .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  // Inside a <script> element no "</script" nor "<!--" may appear: every '<' (only ever inside a
  // JSON string) is written as its escape.
  std::string escaped;
  escaped.reserve(data.size());
  for (const char c : data) {
    if (c == '<') {
      escaped += "\\u003c";
    } else {
      escaped += c;
    }
  }
  return std::string(kHead) + escaped + kScript + kScriptEnd;
}

}  // namespace dqsd::io
