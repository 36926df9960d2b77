#include "plot.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "dqsd/io/input_error.hpp"
#include "dqsd/units.hpp"

namespace dqsd::io::plot {
namespace {

void set(cairo_t* cr, const Rgb& c, double a = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, a);
}

void text_at(cairo_t* cr, double x, double y, const std::string& t, double size, double align = 0.0,
             bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, t.c_str());
}

/// "Nice" tick positions over [a, b]: about five, at 1, 2 or 5 times a power of ten.
std::vector<double> ticks(double a, double b) {
  const double raw = (b - a) / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 1.5   ? mag
                      : raw / mag < 3.5 ? 2 * mag
                      : raw / mag < 7.5 ? 5 * mag
                                        : 10 * mag;
  std::vector<double> t;
  for (double v = std::ceil(a / step - 1e-9) * step; v <= b + 1e-9 * step; v += step)
    t.push_back(v);
  return t;
}

}  // namespace

std::string fmt(double v) {
  std::ostringstream o;
  o << (std::abs(v) < 1e-12 ? 0.0 : v);
  return o.str();
}

Rgb viridis(double t) {
  static const Rgb k[9] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                           {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                           {0.135, 0.659, 0.518}, {0.478, 0.821, 0.318}, {0.993, 0.906, 0.144}};
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  const double w = t - i;
  return {k[i].r + w * (k[i + 1].r - k[i].r), k[i].g + w * (k[i + 1].g - k[i].g),
          k[i].b + w * (k[i + 1].b - k[i].b)};
}

Rgb palette(int i) {
  static const Rgb p[8] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17},
                           {1.00, 0.50, 0.05}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                           {0.89, 0.47, 0.76}, {0.30, 0.30, 0.30}};
  return p[((i % 8) + 8) % 8];
}

void title(cairo_t* cr, const Style& s, double x, double y, const std::string& t, double size) {
  if (!s.text) return;
  set(cr, {0, 0, 0});
  text_at(cr, x, y, t, size, 0.0, true);
}

void axes(cairo_t* cr, const Style& s, const Panel& p, const std::string& xlabel,
          const std::string& ylabel, const std::string& panel_title) {
  set(cr, {0, 0, 0});
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, p.x_px, p.y_px, p.w_px, p.h_px);
  cairo_stroke(cr);
  for (double t : ticks(p.x0, p.x1)) {
    cairo_move_to(cr, p.px(t), p.y_px + p.h_px);
    cairo_line_to(cr, p.px(t), p.y_px + p.h_px + 4);
    cairo_stroke(cr);
    if (s.text) text_at(cr, p.px(t), p.y_px + p.h_px + 16, fmt(t), 10, 0.5);
  }
  for (double t : ticks(p.y0, p.y1)) {
    cairo_move_to(cr, p.x_px - 4, p.py(t));
    cairo_line_to(cr, p.x_px, p.py(t));
    cairo_stroke(cr);
    if (s.text) text_at(cr, p.x_px - 6, p.py(t) + 3.5, fmt(t), 10, 1.0);
  }
  if (!s.text) return;
  text_at(cr, p.x_px + p.w_px / 2, p.y_px + p.h_px + 32, xlabel, 11, 0.5);
  cairo_save(cr);
  cairo_translate(cr, p.x_px - 38, p.y_px + p.h_px / 2);
  cairo_rotate(cr, -units::kPi / 2);
  text_at(cr, 0, 0, ylabel, 11, 0.5);
  cairo_restore(cr);
  text_at(cr, p.x_px + p.w_px / 2, p.y_px - 8, panel_title, 12, 0.5, true);
}

void heatmap(cairo_t* cr, const Style& s, const Panel& p, int nx, int ny,
             const std::function<double(double, double)>& f, const std::string& bar_label) {
  std::vector<double> v(static_cast<std::size_t>(nx * ny));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = p.x0 + (i + 0.5) / nx * (p.x1 - p.x0),
                   y = p.y0 + (j + 0.5) / ny * (p.y1 - p.y0);
      const double z = f(x, y);
      v[static_cast<std::size_t>(j * nx + i)] = z;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  const double span = hi > lo ? hi - lo : 1.0;
  const double cw = p.w_px / nx, ch = p.h_px / ny;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      set(cr, viridis((v[static_cast<std::size_t>(j * nx + i)] - lo) / span));
      cairo_rectangle(cr, p.x_px + i * cw, p.y_px + p.h_px - (j + 1) * ch, cw + 0.5, ch + 0.5);
      cairo_fill(cr);
    }
  }
  // Colour bar.
  const double bx = p.x_px + p.w_px + 10, bw = 12;
  for (int k = 0; k < 64; ++k) {
    set(cr, viridis(k / 63.0));
    cairo_rectangle(cr, bx, p.y_px + p.h_px * (1.0 - (k + 1) / 64.0), bw, p.h_px / 64.0 + 0.5);
    cairo_fill(cr);
  }
  set(cr, {0, 0, 0});
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, bx, p.y_px, bw, p.h_px);
  cairo_stroke(cr);
  if (!s.text) return;
  text_at(cr, bx + bw + 3, p.y_px + 8, fmt(std::round(hi * 1000) / 1000), 9);
  text_at(cr, bx + bw + 3, p.y_px + p.h_px, fmt(std::round(lo * 1000) / 1000), 9);
  text_at(cr, bx, p.y_px - 4, bar_label, 9);
}

void line(cairo_t* cr, const Panel& p, const std::vector<double>& x, const std::vector<double>& y,
          const Rgb& c, double width) {
  set(cr, c);
  cairo_set_line_width(cr, width);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, p.px(x[i]), p.py(y[i]));
    else
      cairo_line_to(cr, p.px(x[i]), p.py(y[i]));
  }
  cairo_stroke(cr);
}

void shape(cairo_t* cr, const Panel& p, const domain::Polygon& poly, const Rgb& c, double width,
           bool dashed) {
  set(cr, c);
  cairo_set_line_width(cr, width);
  if (dashed) {
    const double d[] = {5.0, 3.0};
    cairo_set_dash(cr, d, 2, 0.0);
  }
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, p.px(poly[i].x()), p.py(poly[i].y()));
    else
      cairo_line_to(cr, p.px(poly[i].x()), p.py(poly[i].y()));
  }
  cairo_close_path(cr);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void legend(cairo_t* cr, const Style& s, double x, double y,
            const std::vector<std::pair<std::string, Rgb>>& items) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    set(cr, items[i].second);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, x, y + 16.0 * static_cast<double>(i) - 4);
    cairo_line_to(cr, x + 22, y + 16.0 * static_cast<double>(i) - 4);
    cairo_stroke(cr);
    if (s.text) {
      set(cr, {0, 0, 0});
      text_at(cr, x + 28, y + 16.0 * static_cast<double>(i), items[i].first, 10.5);
    }
  }
}

void write_png_svg(const std::string& dir, const std::string& stem, double width, double height,
                   const std::function<void(cairo_t*)>& draw) {
  namespace fs = std::filesystem;
  const std::string png_tmp = (fs::path(dir) / ("." + stem + ".png.tmp")).string();
  const std::string svg_tmp = (fs::path(dir) / ("." + stem + ".svg.tmp")).string();
  const auto paint = [&](cairo_surface_t* s) {
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw(cr);
    cairo_destroy(cr);
  };
  cairo_surface_t* png = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                                    static_cast<int>(height));
  paint(png);
  const cairo_status_t st = cairo_surface_write_to_png(png, png_tmp.c_str());
  cairo_surface_destroy(png);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(png_tmp, 0, "", "", "could not write the PNG picture");
  cairo_surface_t* svg = cairo_svg_surface_create(svg_tmp.c_str(), width, height);
  paint(svg);
  cairo_surface_finish(svg);
  const cairo_status_t st2 = cairo_surface_status(svg);
  cairo_surface_destroy(svg);
  if (st2 != CAIRO_STATUS_SUCCESS)
    throw InputError(svg_tmp, 0, "", "", "could not write the SVG picture");
  fs::rename(png_tmp, fs::path(dir) / (stem + ".png"));
  fs::rename(svg_tmp, fs::path(dir) / (stem + ".svg"));
}

}  // namespace dqsd::io::plot
