// How far past its deadline planning and smoothing return (issue #9): the overrun is the time
// after the deadline spent finishing the pass in hand (the dense re-check of a candidate; for the
// smoother, the Ipopt iteration in hand and the re-simulation). Reported as counters in seconds;
// a benchmark, never a timed test.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/smooth/smoother.hpp"

namespace {

const char* const kMaps[] = {"strait-crossing.yaml", "large.yaml"};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Arguments: map index, deadline in ms.
void BM_PlanningOverrun(benchmark::State& state) {
  dqsd::smooth::Problem sc =
      dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kMaps[state.range(0)]);
  const double deadline = static_cast<double>(state.range(1)) / 1000.0;
  double worst = 0.0, sum = 0.0;
  int n = 0;
  for (auto _ : state) {
    dqsd::plan::Planner planner(sc);
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(planner.plan(deadline));
    const double over = seconds_since(t0) - deadline;
    worst = std::max(worst, over);
    sum += over;
    ++n;
  }
  state.counters["overrun_max_s"] = worst;
  state.counters["overrun_mean_s"] = sum / n;
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_PlanningOverrun)
    ->ArgsProduct({{0, 1}, {200, 1000}})
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

void BM_SmoothingOverrun(benchmark::State& state) {
  dqsd::smooth::Problem sc =
      dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kMaps[state.range(0)]);
  sc.planner.iterations = 60000;
  dqsd::plan::Planner planner(sc);
  const dqsd::plan::PlanResult planned = planner.plan(1e6);
  // The smoother's deadline applies without an iteration budget (with one it runs to its counts).
  dqsd::smooth::Problem timed{planner.problem(), sc.smoothing};
  timed.planner.iterations = 0;
  timed.smoothing.time_s = static_cast<double>(state.range(1)) / 1000.0;
  const dqsd::world::World world(timed);
  double worst = 0.0, sum = 0.0;
  int n = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(dqsd::smooth::smooth(world, timed, planned.trajectory));
    const double over = seconds_since(t0) - timed.smoothing.time_s;
    worst = std::max(worst, over);
    sum += over;
    ++n;
  }
  state.counters["overrun_max_s"] = worst;
  state.counters["overrun_mean_s"] = sum / n;
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_SmoothingOverrun)
    ->ArgsProduct({{0, 1}, {200, 1000}})
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

}  // namespace
