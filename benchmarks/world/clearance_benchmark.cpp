// The clearance query (hull contact, clearance, every domain intrusion) on the shipped maps.
#include <benchmark/benchmark.h>

#include <random>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"

namespace {

const char* const kScenarios[] = {"strait-crossing.yaml", "archipelago.yaml", "large.yaml"};

std::vector<dqsd::world::OwnPose> poses(const dqsd::world::World& w, int n) {
  // Poses scattered along the straight line from start to goal (where a planner looks), with
  // random headings; the same sequence for every map size.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0), a(-dqsd::units::kPi, dqsd::units::kPi),
      off(-3000.0, 3000.0);
  const auto& s = w.scenario();
  std::vector<dqsd::world::OwnPose> out;
  while (static_cast<int>(out.size()) < n) {
    dqsd::world::OwnPose p;
    const double f = u(rng);
    p.p_W = s.own.start_W + f * (s.goal.p_W - s.own.start_W) + Eigen::Vector2d(off(rng), off(rng));
    p.psi_rad = a(rng);
    p.speed_mps = s.own.speed_mps;
    p.t_s = 3000.0 * f;
    out.push_back(p);
  }
  return out;
}

void BM_ClearanceQuery(benchmark::State& state) {
  const dqsd::world::World w(
      dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kScenarios[state.range(0)]));
  const auto p = poses(w, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.query(p[i]));
    i = (i + 1) & 1023;
  }
  state.SetLabel(std::string(kScenarios[state.range(0)]) + ", " +
                 std::to_string(w.collision().piece_count()) + " convex pieces, " +
                 std::to_string(w.scenario().targets.size()) + " targets");
}
BENCHMARK(BM_ClearanceQuery)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_HullClear(benchmark::State& state) {
  const dqsd::world::World w(
      dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kScenarios[state.range(0)]));
  const auto p = poses(w, 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.hull_clear(p[i]));
    i = (i + 1) & 1023;
  }
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(BM_HullClear)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

// Replanning (issue #17): a world from scratch against one for new traffic that keeps the chart
// geometry and the own ship model (World's sharing constructor), on the large map (867 convex
// pieces, 24 targets); floor for the update: 5 ms.
void BM_WorldFromScratchLarge(benchmark::State& state) {
  const dqsd::world::Scenario sc = dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/large.yaml");
  for (auto _ : state) {
    const dqsd::world::World w(sc);
    benchmark::DoNotOptimize(&w);
  }
}
BENCHMARK(BM_WorldFromScratchLarge)->Unit(benchmark::kMillisecond);

void BM_WorldNewTrafficLarge(benchmark::State& state) {
  const dqsd::world::Scenario sc = dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/large.yaml");
  const dqsd::world::World statics(sc);
  dqsd::world::Scenario moved = sc;
  for (auto& t : moved.targets)
    t.start_W += Eigen::Vector2d(100.0, -50.0);  // a minute of new AIS reports
  for (auto _ : state) {
    const dqsd::world::World w(moved, statics);
    benchmark::DoNotOptimize(&w);
  }
}
BENCHMARK(BM_WorldNewTrafficLarge)->Unit(benchmark::kMillisecond);

}  // namespace
