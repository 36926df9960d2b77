// Point containment in a fixed QSD (the planner's inner loop).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dqsd/domain/qsd.hpp"

namespace {

// Points uniformly in the domain's bounding box grown by 50 %, so that all code paths run.
std::vector<Eigen::Vector2d> sample_points(const dqsd::domain::Radii& r, int n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-1.5 * r.aft_m, 1.5 * r.fore_m);
  std::uniform_real_distribution<double> y(-1.5 * r.port_m, 1.5 * r.starb_m);
  std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {x(rng), y(rng)};
  return p;
}

void BM_QsdContains(benchmark::State& state) {
  const dqsd::domain::Radii radii{1200.0, 870.0, 610.0, 470.0};
  const dqsd::domain::Qsd q(radii, 1.2 + 0.1 * static_cast<double>(state.range(0)));
  const auto points = sample_points(radii, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.contains(points[i]));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_QsdContains)->Arg(0)->Arg(6);

void BM_QsdIntrusionDegree(benchmark::State& state) {
  const dqsd::domain::Radii radii{1200.0, 870.0, 610.0, 470.0};
  const dqsd::domain::Qsd q(radii, 1.5);
  const auto points = sample_points(radii, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.intrusion_degree(points[i]));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_QsdIntrusionDegree);

void BM_QsdPolygon32(benchmark::State& state) {
  const dqsd::domain::Qsd q({1200.0, 870.0, 610.0, 470.0}, 1.5);
  for (auto _ : state) benchmark::DoNotOptimize(q.boundary_polygon(32));
}
BENCHMARK(BM_QsdPolygon32);

}  // namespace
