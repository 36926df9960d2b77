#pragma once
// A small plotting layer over Cairo for the figures (internal to src/io): panels with axes,
// heat maps with a colour bar, lines, and closed shapes. Drawn once per surface (PNG and SVG).
#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "dqsd/domain/polygon.hpp"

namespace dqsd::io::plot {

/// A number as the shortest of %g's forms (ostream default precision 6), "0" for |v| < 1e-12.
std::string fmt(double v);

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// Perceptually ordered colour map (viridis, sampled at 9 points and interpolated).
Rgb viridis(double t);
/// Distinct colours for lines and shapes.
Rgb palette(int i);

/// A rectangle of the picture with data ranges on x and y.
struct Panel {
  double x_px = 0, y_px = 0, w_px = 0, h_px = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double px(double x) const { return x_px + (x - x0) / (x1 - x0) * w_px; }
  double py(double y) const { return y_px + h_px - (y - y0) / (y1 - y0) * h_px; }
};

struct Style {
  bool text = true;  ///< false draws no text (the golden test compares geometry only)
};

void title(cairo_t* cr, const Style& s, double x, double y, const std::string& text,
           double size = 15);
void axes(cairo_t* cr, const Style& s, const Panel& p, const std::string& xlabel,
          const std::string& ylabel, const std::string& panel_title);
/// f(x, y) over the panel on an nx x ny grid; colour from [lo, hi]; a colour bar to the right.
void heatmap(cairo_t* cr, const Style& s, const Panel& p, int nx, int ny,
             const std::function<double(double, double)>& f, const std::string& bar_label);
void line(cairo_t* cr, const Panel& p, const std::vector<double>& x, const std::vector<double>& y,
          const Rgb& c, double width = 1.8);
void shape(cairo_t* cr, const Panel& p, const domain::Polygon& poly, const Rgb& c,
           double width = 1.6, bool dashed = false);
void legend(cairo_t* cr, const Style& s, double x, double y,
            const std::vector<std::pair<std::string, Rgb>>& items);

/// Draws with `draw(cr)` onto a PNG and an SVG surface of width x height and writes
/// dir/stem.png and dir/stem.svg through temporary files.
void write_png_svg(const std::string& dir, const std::string& stem, double width, double height,
                   const std::function<void(cairo_t*)>& draw);

}  // namespace dqsd::io::plot
