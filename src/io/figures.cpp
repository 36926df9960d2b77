#include "dqsd/io/figures.hpp"

#include <cmath>
#include <stdexcept>

#include "dqsd/core/signals.hpp"
#include "dqsd/domain/classic_domains.hpp"
#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/units.hpp"
#include "plot.hpp"

namespace dqsd::io {
namespace {

constexpr double kKnot = units::kKnot_mps;
constexpr double kDeg = units::kDegree_rad;

/// A body-frame domain polygon in plot axes: x to starboard (right), y forward (up), metres.
domain::Polygon for_plot(const domain::Polygon& poly_B, double dx = 0.0) {
  domain::Polygon out;
  for (const auto& p : poly_B) out.emplace_back(p.y() + dx, p.x());
  return out;
}

DqsdInputs inputs(double v_kn, double d_deg, NavigatorState xi, Circumstances om) {
  return {v_kn * kKnot, d_deg * kDeg, xi, om};
}

void figure1(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  plot::title(cr, s, 20, 26,
              "Figure 1 - ship submodel Q(V, delta0) of " +
                  m.ship_submodel().ship().particulars.name +
                  " (eq. 11-15; Xi = 0, Omega = (1,0,0,0))");
  const char* names[4] = {"R_fore (m)", "R_aft (m)", "R_starb (m)", "R_port (m)"};
  for (int i = 0; i < 4; ++i) {
    const int row = i / 2;  // two panels per row
    plot::Panel p{70.0 + (i % 2) * W / 2, 70.0 + row * 330.0, W / 2 - 170, 250, 5, 25, 5, 35};
    plot::heatmap(
        cr, s, p, 40, 30,
        [&](double v, double d) {
          const domain::Radii q = m.ship_submodel().evaluate(v * kKnot, d * kDeg).Q;
          return i == 0 ? q.fore_m : i == 1 ? q.aft_m : i == 2 ? q.starb_m : q.port_m;
        },
        names[i]);
    plot::axes(cr, s, p, "speed V (kn)", "rudder delta0 (deg)", names[i]);
  }
}

void figure2(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  plot::title(cr, s, 20, 26,
              "Figure 2 - human submodel k(Xi) (eq. 16-21; the third input at -0.5)");
  const char* axis[3] = {"skill", "physical", "mental"};
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int i = 0; i < 3; ++i) {
    plot::Panel p{70.0 + i * W / 3, 70, W / 3 - 150, 250, -1, 0, -1, 0};
    plot::heatmap(
        cr, s, p, 30, 30,
        [&](double a, double b) {
          double x[3] = {-0.5, -0.5, -0.5};
          x[pairs[i][0]] = a;
          x[pairs[i][1]] = b;
          return m.human_submodel().k({x[0], x[1], x[2]});
        },
        "k");
    plot::axes(cr, s, p, axis[pairs[i][0]], axis[pairs[i][1]],
               std::string("k(") + axis[pairs[i][0]] + ", " + axis[pairs[i][1]] + ")");
  }
}

void figure3(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  plot::title(cr, s, 20, 26,
              "Figure 3 - circumstance submodel C(Omega) (eq. 22-25; the other inputs at 0.5)");
  const char* axis[4] = {"visibility", "wind", "wave", "congestion"};
  int k = 0;
  for (int a = 0; a < 4; ++a) {
    for (int b = a + 1; b < 4; ++b, ++k) {
      const int row = k / 3;  // three panels per row
      plot::Panel p{70.0 + (k % 3) * W / 3, 70.0 + row * 330.0, W / 3 - 150, 250, 0, 1, 0, 1};
      plot::heatmap(
          cr, s, p, 30, 30,
          [&](double u, double v) {
            double w[4] = {0.5, 0.5, 0.5, 0.5};
            w[a] = u;
            w[b] = v;
            return m.circumstance_submodel().C({w[0], w[1], w[2], w[3]});
          },
          "C");
      plot::axes(cr, s, p, axis[a], axis[b], std::string("C(") + axis[a] + ", " + axis[b] + ")");
    }
  }
}

void figure4(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  plot::title(cr, s, 20, 26,
              "Figure 4 - stationary DQSD shapes of " + m.ship_submodel().ship().particulars.name +
                  " (delta0 = 35 deg)");
  const double speeds[3] = {15, 20, 25};
  const Circumstances om[2] = {{1, 0, 0, 0}, {0, 1, 1, 1}};
  const double xis[3] = {0.0, -0.2, -1.0};
  double reach = 0.0;
  for (const auto& o : om) {
    for (double v : speeds) {
      const domain::Radii r = m.evaluate(inputs(v, 35, {0, 0, 0}, o)).radii();
      reach = std::max({reach, r.fore_m, r.aft_m, r.starb_m, r.port_m});
    }
  }
  reach *= 1.1;
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < 3; ++col) {
      plot::Panel p{70.0 + col * W / 3,
                    70.0 + row * 360.0,
                    W / 3 - 110,
                    W / 3 - 110,
                    -reach,
                    reach,
                    -reach,
                    reach};
      p.h_px = std::min(p.h_px, 280.0);
      p.w_px = p.h_px;
      for (int i = 0; i < 3; ++i) {
        const domain::Qsd q =
            m.evaluate(inputs(speeds[col], 35, {xis[i], xis[i], xis[i]}, om[row])).domain();
        plot::shape(cr, p, for_plot(q.boundary_polygon(180)), plot::palette(i));
      }
      const std::string t = "V = " + plot::fmt(speeds[col]) + " kn, Omega = (" +
                            plot::fmt(om[row].visibility) + "," + plot::fmt(om[row].wind) + "," +
                            plot::fmt(om[row].wave) + "," + plot::fmt(om[row].congestion) + ")";
      plot::axes(cr, s, p, "starboard (m)", "ahead (m)", t);
    }
  }
  plot::legend(cr, s, W - 180, 90,
               {{"Xi = 0", plot::palette(0)},
                {"Xi = -0.2", plot::palette(1)},
                {"Xi = -1", plot::palette(2)}});
}

void figure5(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  plot::title(cr, s, 20, 26,
              "Figure 5 - Q(t) and k(t) of " + m.ship_submodel().ship().particulars.name +
                  " under the time-varying signals of Section 4");
  const InputSignal sig = paper_section4_signal();
  std::vector<double> t, rf, ra, rs, rp, k;
  for (double x = 0.0; x <= 20.0 + 1e-9; x += 0.05) {
    const DqsdParameters d = m.evaluate(sig(x));
    t.push_back(x);
    rf.push_back(d.ship.Q.fore_m);
    ra.push_back(d.ship.Q.aft_m);
    rs.push_back(d.ship.Q.starb_m);
    rp.push_back(d.ship.Q.port_m);
    k.push_back(d.k);
  }
  const double top = *std::max_element(rf.begin(), rf.end()) * 1.1;
  plot::Panel a{80, 70, W - 320, 260, 0, 20, 0, top};
  plot::line(cr, a, t, rf, plot::palette(0));
  plot::line(cr, a, t, ra, plot::palette(1));
  plot::line(cr, a, t, rs, plot::palette(2));
  plot::line(cr, a, t, rp, plot::palette(3));
  plot::axes(cr, s, a, "time t (s)", "radius (m)", "scale quaternion Q(t)");
  plot::legend(cr, s, W - 220, 90,
               {{"R_fore", plot::palette(0)},
                {"R_aft", plot::palette(1)},
                {"R_starb", plot::palette(2)},
                {"R_port", plot::palette(3)},
                {"k", plot::palette(4)}});
  plot::Panel b{80, 400, W - 320, 200, 0, 20, 1.0, 1.9};
  plot::line(cr, b, t, k, plot::palette(4));
  plot::axes(cr, s, b, "time t (s)", "k", "shape index k(t)");
}

void figure6(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  plot::title(cr, s, 20, 26,
              "Figure 6 - ten DQSD shapes of " + m.ship_submodel().ship().particulars.name +
                  " along the time axis (Section 4 signals, t = 0, 2, ..., 18 s)");
  const InputSignal sig = paper_section4_signal();
  double reach = 0.0;
  std::vector<domain::Qsd> shapes;
  for (int i = 0; i < 10; ++i) {
    shapes.push_back(m.evaluate(sig(2.0 * i)).domain());
    const domain::Radii& r = shapes.back().radii();
    reach = std::max({reach, r.fore_m, r.aft_m, r.starb_m, r.port_m});
  }
  const double step = 2.2 * reach;  // horizontal room per instant, m
  plot::Panel p{80,        70,         W - 120,      (W - 120) * 2.6 * reach / (10 * step),
                -step / 2, 9.5 * step, -1.3 * reach, 1.3 * reach};
  for (int i = 0; i < 10; ++i)
    plot::shape(cr, p,
                for_plot(shapes[static_cast<std::size_t>(i)].boundary_polygon(180), i * step),
                plot::palette(i));
  plot::axes(cr, s, p, "starboard offset (m); each shape is centred at its instant t = 2i s",
             "ahead (m)", "DQSD(t)");
}

void comparison(cairo_t* cr, const DqsdModel& m, const plot::Style& s, double W) {
  const ship::Particulars& sp = m.ship_submodel().ship().particulars;
  plot::title(
      cr, s, 20, 26,
      "Classic domains and the DQSD of " + sp.name + " (16 kn, 35 deg, Xi = 0, Omega = (1,0,0,0))");
  const double L = sp.length_m;
  struct Item {
    std::string name;
    std::unique_ptr<domain::Domain> d;
    bool dashed;
  };
  std::vector<Item> items;
  items.push_back({"Fujii & Tanaka 1971", domain::fujii_tanaka_1971(L), true});
  items.push_back({"Goodwin 1975", domain::goodwin_1975(), true});
  items.push_back({"Coldwell 1983 head-on", domain::coldwell_1983_head_on(L), true});
  items.push_back({"Kijima & Furukawa blocking", domain::kijima_furukawa_blocking(L, 16.0), true});
  items.push_back({"Wang QSD eq. (4)-(5), k = 1.5",
                   std::make_unique<domain::Qsd>(domain::wang_radii(L, 16.0), 1.5), true});
  items.push_back(
      {"DQSD eq. (6)",
       std::make_unique<domain::Qsd>(m.evaluate(inputs(16, 35, {0, 0, 0}, {1, 0, 0, 0})).domain()),
       false});
  double reach = 0.0;
  for (const auto& it : items) {
    for (const auto& v : it.d->boundary_polygon(90)) reach = std::max(reach, v.norm());
  }
  reach *= 1.05;
  const double H = 560;
  plot::Panel p{80, 60, H, H, -reach, reach, -reach, reach};
  std::vector<std::pair<std::string, plot::Rgb>> legend;
  for (std::size_t i = 0; i < items.size(); ++i) {
    plot::shape(cr, p, for_plot(items[i].d->boundary_polygon(360)),
                plot::palette(static_cast<int>(i)), items[i].dashed ? 1.4 : 2.6, items[i].dashed);
    legend.push_back({items[i].name, plot::palette(static_cast<int>(i))});
  }
  plot::shape(cr, p, for_plot(domain::hull_rectangle(L, sp.beam_m)), {0, 0, 0}, 1.0);
  plot::axes(cr, s, p, "starboard (m)", "ahead (m)", "");
  plot::legend(cr, s, H + 140, 90, legend);
  (void)W;
}

}  // namespace

void write_figure(const DqsdModel& model, const std::string& stem, const std::string& dir,
                  const FigureOptions& o) {
  const plot::Style s{o.text};
  const double W = 1200.0;
  struct Spec {
    const char* stem;
    double h;
    void (*f)(cairo_t*, const DqsdModel&, const plot::Style&, double);
  };
  const Spec specs[] = {{"figure1", 740, figure1},      {"figure2", 380, figure2},
                        {"figure3", 740, figure3},      {"figure4", 780, figure4},
                        {"figure5", 660, figure5},      {"figure6", 0, figure6},
                        {"comparison", 680, comparison}};
  for (const auto& sp : specs) {
    if (stem != sp.stem) continue;
    double h = sp.h;
    if (h == 0.0) h = 260;  // figure 6: a wide strip
    plot::write_png_svg(dir, stem, W * o.scale, h * o.scale, [&](cairo_t* cr) {
      cairo_scale(cr, o.scale, o.scale);
      sp.f(cr, model, s, W);
    });
    return;
  }
  throw std::invalid_argument("unknown figure '" + stem + "'");
}

std::vector<std::string> write_figures(const DqsdModel& model, const std::string& dir,
                                       const FigureOptions& o) {
  std::vector<std::string> stems = {"figure1", "figure2", "figure3",   "figure4",
                                    "figure5", "figure6", "comparison"};
  for (const auto& s : stems) write_figure(model, s, dir, o);
  return stems;
}

}  // namespace dqsd::io
