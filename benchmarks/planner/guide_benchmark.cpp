// The chart-wide guide (plan/guide.hpp): the shipped large map (313 areas, 3791 vertices, 82 km
// route) and a synthetic 1000 km chart (4000 islands of 8-14 vertices, 600-3000 m across, on a
// jittered grid; a corner-to-corner route of about 1400 km). The route issue asks for well under
// a second on a 1000 km chart.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/objective.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"

namespace {

using dqsd::plan::shortest_clear_path;

void BM_GuideLargeMap(benchmark::State& state) {
  const dqsd::smooth::Problem sc = dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/large.yaml");
  for (auto _ : state) {
    const auto g = shortest_clear_path(sc.map, sc.own.start_W, sc.goal.p_W, 507.0);
    benchmark::DoNotOptimize(g.length_m);
    state.counters["corner_nodes"] = g.corner_nodes;
    state.counters["edges_tested"] = g.edges_tested;
  }
}
BENCHMARK(BM_GuideLargeMap)->Unit(benchmark::kMillisecond);

// The planner's own entry: the clearance ladder, from the widest clearance down to one that
// connects.
void BM_ChartGuideLargeMap(benchmark::State& state) {
  const dqsd::smooth::Problem sc = dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/large.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(dqsd::plan::chart_guide(sc).length_m);
}
BENCHMARK(BM_ChartGuideLargeMap)->Unit(benchmark::kMillisecond);

dqsd::world::Map thousand_km_chart() {
  dqsd::world::Map m;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 63;  // 63 x 63 cells of ~15.9 km: about 4000 islands
  const double cell = 1.0e6 / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      dqsd::world::MapPolygon p;
      p.id = "i" + std::to_string(i) + "_" + std::to_string(j);
      const Eigen::Vector2d c((i + 0.2 + 0.6 * u(gen)) * cell, (j + 0.2 + 0.6 * u(gen)) * cell);
      const int k = 8 + static_cast<int>(7 * u(gen));
      const double r = 300.0 + 1200.0 * u(gen);
      for (int v = 0; v < k; ++v) {  // counter-clockwise
        const double a = 2.0 * dqsd::units::kPi * v / k;
        const double rr = r * (0.7 + 0.3 * u(gen));
        p.outer.emplace_back(c.x() + rr * std::cos(a), c.y() + rr * std::sin(a));
      }
      m.polygons.push_back(p);
    }
  }
  return m;
}

void BM_Guide1000kmChart(benchmark::State& state) {
  const dqsd::world::Map m = thousand_km_chart();
  for (auto _ : state) {
    const auto g = shortest_clear_path(m, {-5000.0, -5000.0}, {1.005e6, 1.005e6}, 500.0);
    benchmark::DoNotOptimize(g.length_m);
    state.counters["found"] = g.found;
    state.counters["corner_nodes"] = g.corner_nodes;
    state.counters["edges_tested"] = g.edges_tested;
    state.counters["length_km"] = g.length_m / 1000.0;
  }
}
BENCHMARK(BM_Guide1000kmChart)->Unit(benchmark::kMillisecond);

// Rules 9 and 10 (issue #29): the planner's guide and one cost-rate evaluation on the strait cell
// with its traffic separation scheme and fairway (arg 1) and without (arg 0), the state in the
// eastbound lane heading 090 (the objective's per-state routeing term: a box test per area).
std::string strait_cell(bool tss) {
  return std::string(DQSD_MAPS) +
         (tss ? "/strait-crossing-tss-s57.yaml" : "/strait-crossing-s57.yaml");
}

void BM_ChartGuideStraitTss(benchmark::State& state) {
  const dqsd::smooth::Problem sc = dqsd::io::read_scenario(strait_cell(state.range(0) != 0));
  for (auto _ : state) benchmark::DoNotOptimize(dqsd::plan::chart_guide(sc).length_m);
}
BENCHMARK(BM_ChartGuideStraitTss)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_CostRateStraitTss(benchmark::State& state) {
  const dqsd::smooth::Problem sc = dqsd::io::read_scenario(strait_cell(state.range(0) != 0));
  const dqsd::world::World w(sc);
  dqsd::motion::ShipState s;
  s.x_W_m = -2000.0;  // 1.182 N: in the eastbound lane (1.180-1.1975 N), 103.85 E
  s.y_W_m = 5560.0;
  s.psi_rad = dqsd::units::deg(90.0);
  s.u_mps = sc.own.speed_mps;
  s.t_s = 600.0;
  for (auto _ : state) benchmark::DoNotOptimize(dqsd::plan::cost_rate(w, sc, s).rate);
}
BENCHMARK(BM_CostRateStraitTss)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
