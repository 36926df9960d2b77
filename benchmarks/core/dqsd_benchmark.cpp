// A full DQSD update: Q(Θ), k(Ξ) and C(Ω) from the inputs (eq. 6).
#include <benchmark/benchmark.h>

#include "dqsd/core/dqsd.hpp"
#include "dqsd/core/signals.hpp"

namespace {

void run_update(benchmark::State& state, const dqsd::DqsdModel& model) {
  const dqsd::InputSignal signal = dqsd::paper_section4_signal();
  std::vector<dqsd::DqsdInputs> inputs;
  for (int i = 0; i < 1024; ++i) inputs.push_back(signal(0.02 * i));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.evaluate(inputs[i]));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DqsdUpdateCourseUnstableTanker(benchmark::State& state) {
  static const dqsd::DqsdModel model{dqsd::ShipSubmodel(dqsd::ship::preset("esso-osaka"))};
  run_update(state, model);
}
BENCHMARK(BM_DqsdUpdateCourseUnstableTanker);

void BM_HumanSubmodel(benchmark::State& state) {
  const dqsd::HumanSubmodel h;
  for (auto _ : state) benchmark::DoNotOptimize(h.k({-0.3, -0.2, -0.5}));
}
BENCHMARK(BM_HumanSubmodel);

void BM_CircumstanceSubmodel(benchmark::State& state) {
  const dqsd::CircumstanceSubmodel c;
  for (auto _ : state) benchmark::DoNotOptimize(c.C({0.4, 0.3, 0.2, 0.6}));
}
BENCHMARK(BM_CircumstanceSubmodel);

void BM_ShipSubmodelConstructionTanker(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(dqsd::ShipSubmodel(dqsd::ship::preset("esso-osaka")));
}
BENCHMARK(BM_ShipSubmodelConstructionTanker)->Unit(benchmark::kMillisecond);

}  // namespace
