// Smoothing time per trajectory on each shipped map (the planner's route from a fixed seed and
// iteration budget, planned once), and one evaluation of the NLP's derivatives at 200 knots.
#include <benchmark/benchmark.h>

#include <map>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/smooth/smoother.hpp"
#include "nlp_evaluator.hpp"
#include "random_problem.hpp"

namespace {

const char* const kMaps[] = {
    "strait-crossing.yaml",        "archipelago.yaml",      "large.yaml",
    "open-sea-crossing-port.yaml", "open-sea-head-on.yaml", "open-sea-multi-ship.yaml"};

struct Planned {
  dqsd::smooth::Problem scenario;
  dqsd::plan::Trajectory route;
};

const Planned& planned(int i) {
  static std::map<int, Planned> cache;
  auto it = cache.find(i);
  if (it != cache.end()) return it->second;
  dqsd::smooth::Problem sc = dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kMaps[i]);
  sc.planner.iterations = 60000;
  sc.smoothing.time_s = 1e6;  // Ipopt's own stopping rules, not the clock
  dqsd::plan::Planner planner(sc);
  Planned p{sc, planner.plan(1e6).trajectory};
  return cache.emplace(i, std::move(p)).first->second;
}

void BM_SmoothRoute(benchmark::State& state) {
  const Planned& p = planned(static_cast<int>(state.range(0)));
  const dqsd::world::World world(p.scenario);
  dqsd::smooth::SmoothResult r;
  for (auto _ : state) {
    r = dqsd::smooth::smooth(world, p.scenario, p.route);
    benchmark::DoNotOptimize(r);
  }
  state.counters["knots"] = r.knots;
  state.counters["rounds"] = r.rounds;
  state.counters["ipopt_iterations"] = r.solver_iterations;
  state.counters["cost_gain_pct"] = 100.0 * (1.0 - r.cost_after / r.cost_before);
  state.SetLabel(std::string(kMaps[state.range(0)]) + ", " + dqsd::smooth::to_string(r.status));
}
BENCHMARK(BM_SmoothRoute)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->Iterations(1);

// One round's worth of derivative work at 200 knots, 5 RK4 steps each (20 s intervals): the
// Jacobian and Hessian of the Lagrangian from one jet pass.
void BM_NlpDerivatives200Knots(benchmark::State& state) {
  const dqsd::ship::Ship ship = dqsd::ship::preset("esso-osaka");
  const dqsd::motion::SwayYawModel model(ship, 7.0, dqsd::motion::YawTerms::with_nonlinear);
  const dqsd::smooth::SmoothingProblem P =
      dqsd::smooth::testing::random_problem(model, ship.particulars, 200, 5, 1);
  const dqsd::smooth::NlpEvaluator nlp(P);
  std::vector<double> x = nlp.starting_point();
  std::vector<double> jac(static_cast<std::size_t>(nlp.jacobian_nonzeros())),
      hess(static_cast<std::size_t>(nlp.hessian_nonzeros())),
      lambda(static_cast<std::size_t>(nlp.constraints()), 0.1);
  for (auto _ : state) {
    x[0] += 1e-9;  // a new point each time (no cached jets)
    nlp.jacobian_values(x.data(), jac.data());
    nlp.hessian_values(x.data(), 1.0, lambda.data(), hess.data());
    benchmark::DoNotOptimize(hess.data());
  }
}
BENCHMARK(BM_NlpDerivatives200Knots)->Unit(benchmark::kMillisecond);

void BM_NlpValues200Knots(benchmark::State& state) {
  const dqsd::ship::Ship ship = dqsd::ship::preset("esso-osaka");
  const dqsd::motion::SwayYawModel model(ship, 7.0, dqsd::motion::YawTerms::with_nonlinear);
  const dqsd::smooth::SmoothingProblem P =
      dqsd::smooth::testing::random_problem(model, ship.particulars, 200, 5, 1);
  const dqsd::smooth::NlpEvaluator nlp(P);
  const std::vector<double> x = nlp.starting_point();
  std::vector<double> g(static_cast<std::size_t>(nlp.constraints()));
  for (auto _ : state) {
    benchmark::DoNotOptimize(nlp.objective(x.data()));
    nlp.constraint_values(x.data(), g.data());
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_NlpValues200Knots)->Unit(benchmark::kMillisecond);

}  // namespace
