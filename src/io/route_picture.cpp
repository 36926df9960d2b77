#include "dqsd/io/route_picture.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dqsd/io/input_error.hpp"
#include "dqsd/io/picture_frame.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io {
namespace {

constexpr double kNm = units::kNauticalMile_m;

struct Rgb {
  double r, g, b;
};
const Rgb kWater{0.86, 0.93, 0.98}, kLand{0.87, 0.80, 0.62}, kShoal{0.70, 0.85, 0.90},
    kRestricted{0.75, 0.20, 0.60}, kFog{0.55, 0.55, 0.60}, kRoute{0.85, 0.10, 0.10},
    kUnsmoothed{0.35, 0.35, 0.35}, kOwnDomain{0.10, 0.30, 0.80}, kTarget{0.15, 0.15, 0.15},
    kTargetDomain{0.95, 0.55, 0.05}, kStart{0.10, 0.60, 0.20}, kGoal{0.10, 0.60, 0.20},
    // Ships' routeing in violet, as ECDIS draws it (IHO S-52's traffic-routeing magenta-violet),
    // a bluer tone than the restricted areas'.
    kRouteing{0.50, 0.25, 0.70};

/// World (x north, y east) to picture pixels (u right = east, v down = south).
struct View {
  Eigen::Vector2d lo, hi;  // W-frame extent
  double scale = 1.0;      // px per m
  double margin_px = 40.0, header_px = 40.0;
  double u(const Eigen::Vector2d& p) const { return margin_px + (p.y() - lo.y()) * scale; }
  double v(const Eigen::Vector2d& p) const { return header_px + (hi.x() - p.x()) * scale; }
};

void set(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

/// An open path through the points (world frame).
void polyline_path(cairo_t* cr, const View& view, const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0) {
      cairo_move_to(cr, view.u(points[i]), view.v(points[i]));
    } else {
      cairo_line_to(cr, view.u(points[i]), view.v(points[i]));
    }
  }
}

void ring_path(cairo_t* cr, const View& view, const domain::Polygon& ring) {
  polyline_path(cr, view, ring);
  cairo_close_path(cr);
}

/// The route's positions, for a path.
std::vector<Eigen::Vector2d> positions(const plan::Trajectory& route) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(route.size());
  for (const auto& k : route) out.emplace_back(k.state.x_W_m, k.state.y_W_m);
  return out;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

/// The chart areas (holes cut out with the even-odd rule) and the condition zones.
void draw_areas(cairo_t* cr, const View& view, const world::Scenario& sc) {
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (const auto& a : sc.map.polygons) {
    ring_path(cr, view, a.outer);
    for (const auto& h : a.holes) ring_path(cr, view, h);
    if (a.kind == world::AreaKind::restricted) {
      set(cr, kRestricted, 0.12);
      cairo_fill_preserve(cr);
      set(cr, kRestricted);
      const double dash[] = {6.0, 4.0};
      cairo_set_dash(cr, dash, 2, 0.0);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    } else {
      set(cr, a.kind == world::AreaKind::land ? kLand : kShoal);
      cairo_fill_preserve(cr);
      set(cr, {0.35, 0.30, 0.20});
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
    }
  }
  for (const auto& z : sc.conditions.zones) {
    ring_path(cr, view, z.polygon_W);
    set(cr, kFog, 0.25);
    cairo_fill_preserve(cr);
    set(cr, kFog);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
}

/// An arrowhead-tipped line from a to b (world frame), in the current source.
void arrow(cairo_t* cr, const View& view, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double ua = view.u(a), va = view.v(a), ub = view.u(b), vb = view.v(b);
  const double ang = std::atan2(vb - va, ub - ua), head = 9.0;
  cairo_move_to(cr, ua, va);
  cairo_line_to(cr, ub, vb);
  cairo_stroke(cr);
  cairo_move_to(cr, ub, vb);
  cairo_line_to(cr, ub - head * std::cos(ang - 0.45), vb - head * std::sin(ang - 0.45));
  cairo_line_to(cr, ub - head * std::cos(ang + 0.45), vb - head * std::sin(ang + 0.45));
  cairo_close_path(cr);
  cairo_fill(cr);
}

/// The chart's routeing objects (world/routeing.hpp), under the land: traffic lanes outlined with
/// arrows along their direction of traffic (both ways for two-way ones), separation zones and
/// inshore traffic zones filled, fairways and other areas outlined, boundaries and tracks as
/// dashed lines. None on a map without them.
void draw_routeing(cairo_t* cr, const View& view, const world::World& w) {
  using world::RouteingKind;
  for (const world::RouteingArea& a : w.scenario().map.routeing) {
    const double dash[] = {8.0, 4.0};
    if (!a.is_area()) {
      set(cr, kRouteing, 0.9);
      cairo_set_line_width(cr, 1.5);
      cairo_set_dash(cr, dash, 2, 0.0);
      polyline_path(cr, view, a.line);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
      continue;
    }
    ring_path(cr, view, a.outer);
    for (const auto& h : a.holes) ring_path(cr, view, h);
    const bool zone =
        a.kind == RouteingKind::separation_zone || a.kind == RouteingKind::inshore_zone;
    set(cr, kRouteing, zone ? 0.28 : 0.07);
    cairo_fill_preserve(cr);
    set(cr, kRouteing, 0.8);
    cairo_set_line_width(cr, zone ? 1.0 : 1.2);
    if (a.kind != RouteingKind::tss_lane && !zone) cairo_set_dash(cr, dash, 2, 0.0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  // Direction arrows of at most 120 px.
  set(cr, kRouteing, 0.9);
  cairo_set_line_width(cr, 2.0);
  for (const auto& [tail, head] : routeing_arrows(w.routeing(), 60.0 / view.scale))
    arrow(cr, view, tail, head);
}

/// Targets: predicted tracks over the passage, hulls and domains at the domain instants.
void draw_targets(cairo_t* cr, const View& view, const world::World& w, double t_end,
                  const PictureOptions& o) {
  const world::Scenario& sc = w.scenario();
  for (std::size_t i = 0; i < sc.targets.size(); ++i) {
    const auto& t = sc.targets[i];
    set(cr, kTarget, 0.6);
    const double dash[] = {3.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_width(cr, 1.0);
    std::vector<Eigen::Vector2d> track;
    for (double s = 0.0; s <= t_end; s += std::max(10.0, t_end / 200.0))
      track.push_back(t.at(s).p_W);
    polyline_path(cr, view, track);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    for (double s = 0.0; s <= t_end + 1e-9; s += o.domain_interval_s) {
      const world::TargetPose pose = t.at(s);
      ring_path(
          cr, view,
          domain::to_world(w.target_domain(i, s).boundary_polygon(48), pose.p_W, pose.psi_rad));
      set(cr, kTargetDomain, 0.9);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      ring_path(cr, view, w.target_hull_W(i, pose));
      set(cr, kTarget);
      cairo_fill(cr);
    }
    const Eigen::Vector2d p0 = t.at(0.0).p_W;
    set(cr, kTarget);
    text(cr, view.u(p0) + 6, view.v(p0) - 6, t.id, 11.0);
  }
}

/// The planner's route before smoothing (dashed), the own DQSD along the route, then the route.
void draw_routes(cairo_t* cr, const View& view, const world::World& w,
                 const plan::PlannerOptions& planner, const plan::Trajectory& route,
                 const PictureOptions& o) {
  if (!o.before_smoothing.empty()) {
    set(cr, kUnsmoothed);
    cairo_set_line_width(cr, 1.5);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    polyline_path(cr, view, positions(o.before_smoothing));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  if (!route.empty()) {
    double next = 0.0;
    for (const auto& k : route) {
      if (k.state.t_s + 1e-9 < next) continue;
      next = k.state.t_s + o.domain_interval_s;
      const world::OwnPose pose =
          plan::objective_pose(planner, k.state);  // the domain planned with
      ring_path(cr, view,
                domain::to_world(w.own_domain(pose).domain().boundary_polygon(64), pose.p_W,
                                 pose.psi_rad));
      set(cr, kOwnDomain, 0.08);
      cairo_fill_preserve(cr);
      set(cr, kOwnDomain, 0.9);
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
      ring_path(cr, view, w.own_hull_W(pose.p_W, pose.psi_rad));
      set(cr, kRoute);
      cairo_fill(cr);
    }
    set(cr, kRoute);
    cairo_set_line_width(cr, 2.0);
    polyline_path(cr, view, positions(route));
    cairo_stroke(cr);
  }
}

void draw_start_and_goal(cairo_t* cr, const View& view, const world::Scenario& sc) {
  set(cr, kStart);
  cairo_new_sub_path(cr);
  cairo_arc(cr, view.u(sc.own.start_W), view.v(sc.own.start_W), 6.0, 0, 2 * units::kPi);
  cairo_fill(cr);
  text(cr, view.u(sc.own.start_W) + 8, view.v(sc.own.start_W) + 16, "start", 12.0, true);
  set(cr, kGoal);
  cairo_set_line_width(cr, 2.0);
  cairo_new_sub_path(cr);
  cairo_arc(cr, view.u(sc.goal.p_W), view.v(sc.goal.p_W),
            std::max(4.0, sc.goal.radius_m * view.scale), 0, 2 * units::kPi);
  cairo_stroke(cr);
  text(cr, view.u(sc.goal.p_W) + 8, view.v(sc.goal.p_W) - 8, "goal", 12.0, true);
}

/// The title (its size reduced to fit the width), the scale bar (nautical miles) and the north
/// arrow.
void draw_title_scale_north(cairo_t* cr, const View& view, double width, double height,
                            const std::string& title, const ship::Particulars& part) {
  set(cr, {0, 0, 0});
  const std::string line = title + " — own ship " + part.name + " (L " +
                           std::to_string(static_cast<int>(std::lround(part.length_m))) + " m)";
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 16.0);
  cairo_text_extents_t e;
  cairo_text_extents(cr, line.c_str(), &e);
  const double room = width - 2 * view.margin_px;
  const double size = e.x_advance > room ? std::max(8.0, 16.0 * room / e.x_advance) : 16.0;
  text(cr, view.margin_px, 26, line, size, true);
  const double span_nm = (view.hi.y() - view.lo.y()) / kNm;
  const double bar_nm = span_nm > 40   ? 10
                        : span_nm > 16 ? 5
                        : span_nm > 6  ? 2
                        : span_nm > 3  ? 1
                                       : 0.5;
  const double bar_px = bar_nm * kNm * view.scale;
  const double bx = view.margin_px + 20, by = height - view.margin_px - 20;
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, bx, by);
  cairo_line_to(cr, bx + bar_px, by);
  cairo_stroke(cr);
  std::ostringstream label;
  label << bar_nm << " nm";
  text(cr, bx, by - 8, label.str(), 12.0);
  const double nx = view.margin_px + 30, ny = view.header_px + 60;
  cairo_new_path(cr);
  cairo_move_to(cr, nx, ny - 40);
  cairo_line_to(cr, nx - 10, ny);
  cairo_line_to(cr, nx + 10, ny);
  cairo_close_path(cr);
  cairo_fill(cr);
  text(cr, nx - 5, ny + 16, "N", 14.0, true);
}

/// The legend in the top right corner, or in the bottom right one when fewer of the route's
/// knots, the start and the goal are under it there.
void draw_legend(cairo_t* cr, const View& view, double width, double height,
                 const world::Scenario& sc, const plan::Trajectory& route,
                 const PictureOptions& o) {
  struct Entry {
    Rgb c;
    const char* name;
    bool line;
  };
  std::vector<Entry> entries = {{kLand, "land", false},
                                {kShoal, "shoal", false},
                                {kRestricted, "restricted area", false},
                                {kFog, "condition zone (fog)", false}};
  if (!sc.map.routeing.empty()) entries.push_back({kRouteing, "routeing (lane, zone)", false});
  entries.push_back(
      {kRoute, o.before_smoothing.empty() ? "planned route" : "smoothed route", true});
  if (!o.before_smoothing.empty())
    entries.push_back({kUnsmoothed, "planner's route (dashed)", true});
  entries.insert(entries.end(), {{kOwnDomain, "own DQSD", true},
                                 {kTargetDomain, "target domain", true},
                                 {kTarget, "target track", true}});
  const double box_h = static_cast<double>(entries.size()) * 20 + 8;
  const double lx = width - view.margin_px - 190;
  const auto under = [&](double top) {  // knots, start and goal under a box from `top` down
    int n = 0;
    const auto count = [&](const Eigen::Vector2d& p) {
      const double u = view.u(p), v = view.v(p);
      n += u >= lx - 10 && u <= lx + 170 && v >= top && v <= top + box_h ? 1 : 0;
    };
    for (const auto& k : route) count({k.state.x_W_m, k.state.y_W_m});
    count(sc.own.start_W);
    count(sc.goal.p_W);
    return n;
  };
  const double top = view.header_px + 6, bottom = height - view.margin_px - 6 - box_h;
  double ly = (under(bottom) < under(top) ? bottom : top) + 14;
  set(cr, {1, 1, 1}, 0.85);
  cairo_rectangle(cr, lx - 10, ly - 14, 180, box_h);
  cairo_fill(cr);
  for (const auto& e : entries) {
    set(cr, e.c);
    if (e.line) {
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, lx, ly - 4);
      cairo_line_to(cr, lx + 24, ly - 4);
      cairo_stroke(cr);
    } else {
      cairo_rectangle(cr, lx, ly - 10, 24, 12);
      cairo_fill(cr);
    }
    set(cr, {0, 0, 0});
    text(cr, lx + 32, ly, e.name, 12.0);
    ly += 20;
  }
}

void draw(cairo_t* cr, const View& view, double width, double height, const world::World& w,
          const plan::PlannerOptions& planner, const plan::Trajectory& route,
          const std::string& title, const PictureOptions& o) {
  const world::Scenario& sc = w.scenario();
  set(cr, {1, 1, 1});
  cairo_paint(cr);
  set(cr, kWater);
  cairo_rectangle(cr, view.margin_px, view.header_px, width - 2 * view.margin_px,
                  height - view.header_px - view.margin_px);
  cairo_fill_preserve(cr);
  cairo_save(cr);
  cairo_clip(cr);  // everything of the chart stays inside its frame
  draw_routeing(cr, view, w);
  draw_areas(cr, view, sc);
  const double t_end = route.empty() ? 3600.0 : route.back().state.t_s;
  draw_targets(cr, view, w, t_end, o);
  draw_routes(cr, view, w, planner, route, o);
  draw_start_and_goal(cr, view, sc);
  cairo_new_path(cr);
  cairo_restore(cr);  // end of the chart's clip

  // Title, scale bar (nautical miles), north arrow, legend.
  draw_title_scale_north(cr, view, width, height, title, sc.own.ship.particulars);
  draw_legend(cr, view, width, height, sc, route, o);
}

}  // namespace

void write_route_picture(const world::World& w, const plan::PlannerOptions& planner,
                         const plan::Trajectory& route, const std::string& dir,
                         const std::string& stem, const std::string& title,
                         const PictureOptions& o) {
  if (o.size_px < 200 || o.size_px > 10000)
    throw std::invalid_argument("write_route_picture: size_px = " + std::to_string(o.size_px) +
                                ": must be in [200, 10000]");
  const PictureFrame frame =
      picture_frame(w.scenario(), route, o.observation_range_m, o.before_smoothing);
  View view;
  view.lo = frame.lo_W;
  view.hi = frame.hi_W;
  // The longer side is size_px; the margins are added to both (the aspect only comes closer to 1).
  const double chart_px = o.size_px - 2 * view.margin_px;
  view.scale = chart_px / std::max(frame.east_m(), frame.north_m());
  const double width = std::round(2 * view.margin_px + frame.east_m() * view.scale);
  const double height = std::round(view.header_px + view.margin_px + frame.north_m() * view.scale);
  namespace fs = std::filesystem;
  const std::string png_tmp = (fs::path(dir) / ("." + stem + ".png.tmp")).string();
  const std::string svg_tmp = (fs::path(dir) / ("." + stem + ".svg.tmp")).string();
  {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                                    static_cast<int>(height));
    cairo_t* cr = cairo_create(s);
    draw(cr, view, width, height, w, planner, route, title, o);
    cairo_destroy(cr);
    const cairo_status_t st = cairo_surface_write_to_png(s, png_tmp.c_str());
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS)
      throw InputError(png_tmp, 0, "", "", "could not write the PNG picture");
  }
  {
    cairo_surface_t* s = cairo_svg_surface_create(svg_tmp.c_str(), width, height);
    cairo_t* cr = cairo_create(s);
    draw(cr, view, width, height, w, planner, route, title, o);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    const cairo_status_t st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS)
      throw InputError(svg_tmp, 0, "", "", "could not write the SVG picture");
  }
  fs::rename(png_tmp, fs::path(dir) / (stem + ".png"));
  fs::rename(svg_tmp, fs::path(dir) / (stem + ".svg"));
}

}  // namespace dqsd::io
