// RK4 steps of the yaw model (the planner's propagator): linear and nonlinear with the surge
// speed held (the paper's model), and nonlinear with the surge equation (the planner's).
#include <benchmark/benchmark.h>

#include "dqsd/motion/propagate.hpp"

namespace {

void BM_Rk4Step(benchmark::State& state) {
  const dqsd::ship::Ship ship = dqsd::ship::preset("esso-osaka");
  const auto terms =
      state.range(0) ? dqsd::motion::YawTerms::with_nonlinear : dqsd::motion::YawTerms::linear;
  const auto surge = state.range(1) ? dqsd::motion::SurgeMode::free : dqsd::motion::SurgeMode::held;
  const dqsd::motion::SwayYawModel model(ship, 8.0, terms, surge);
  // A state in a turn; each iteration steps from it (a planner expands many states, not one
  // long track), so the numbers do not depend on where a long run would drift to.
  dqsd::motion::ShipState s;
  s.u_mps = 8.0;
  s.v_mps = -0.3;
  s.r_radps = 0.01;
  s.psi_rad = 1.0;
  s.delta_rad = 0.2;
  double order = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(order);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(dqsd::motion::rk4_step(model, s, order, 0.5));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step)->ArgNames({"nonlinear", "surge"})->Args({0, 0})->Args({1, 0})->Args({1, 1});

}  // namespace
