// Replanning latency at an autopilot's rate (issue #31 item 1): plan once (2 s), then step the own
// ship along the route in hand (its planned state 10 s later, as an autopilot that sails the plan
// exactly) and replan from there with a 0.25 s deadline, over and over; a passage that reaches
// the goal starts again from the scenario's start, until at least 1000 replans. The traffic keeps
// its courses (the scenario's targets). Counters of BM_ReplanLatency:
//   replans, failed_replans       replan() calls and those that returned no route
//   p50_ms, p99_ms, max_ms        wall-clock time of the replan() calls
//   over_deadline                 replans that took longer than the deadline
// DQSD_REPLANS=N replans N times instead of 1000 (a quick look). With DQSD_REPLAN_VERBOSE set, each
// replan over the deadline prints its diagnostics (stage times). BM_ReplanQuality plans afresh (a
// new Planner on the same chart, no route to keep) from 20 states evenly along the route planned
// with 2 s, with 0.25, 0.5 and 2 s, and reports the median and worst cost ratio of 0.25 s against
// the others and the mean COLREGs compliance at each deadline (routes without a judged encounter
// left out of the compliance). A benchmark, never a timed test.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/verify.hpp"
#include "dqsd/world/world.hpp"

namespace {

using dqsd::motion::ShipState;

const char* const kMaps[] = {"large.yaml", "strait-crossing.yaml", "open-sea-multi-ship.yaml"};
constexpr double kDeadline_s = 0.25;
constexpr double kStep_s = 10.0;
constexpr int kMinReplans = 1000;
constexpr int kQualityStates = 20;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  // The nearest-rank quantile: the smallest value with at least q of the values at or below it.
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const auto i = static_cast<std::size_t>(std::max(rank, 1.0)) - 1;
  return v[std::min(i, v.size() - 1)];
}

dqsd::smooth::Problem read(int which) {
  return dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/" + kMaps[which]);
}

/// The planned state at time t (the first knot at or after it), if the route lasts that long.
std::optional<ShipState> state_at(const dqsd::plan::Trajectory& tr, double t) {
  for (const auto& k : tr)
    if (k.state.t_s >= t) return k.state;
  return std::nullopt;
}

bool in_goal(const dqsd::world::Scenario& sc, const ShipState& s) {
  return (Eigen::Vector2d(s.x_W_m, s.y_W_m) - sc.goal.p_W).norm() <= sc.goal.radius_m;
}

/// Walks passages of `sc` replanning every kStep_s; calls visit(state) before each replan.
template <class Visit>
void passages(const dqsd::smooth::Problem& sc, int replans_wanted, std::vector<double>* latency,
              int* failed, Visit visit) {
  int replans = 0;
  while (replans < replans_wanted) {
    dqsd::plan::Planner planner(sc);
    dqsd::plan::PlanResult current = planner.plan(2.0);
    if (!current.has_route()) return;
    ShipState own = current.trajectory.front().state;
    while (replans < replans_wanted) {
      const auto next = state_at(current.trajectory, own.t_s + kStep_s);
      if (!next || in_goal(sc, *next)) break;
      own = *next;
      visit(own);
      const auto t0 = std::chrono::steady_clock::now();
      dqsd::plan::PlanResult again = planner.replan(own, sc.targets, kDeadline_s);
      const double took = seconds_since(t0);
      if (latency) latency->push_back(took);
      if (const char* v = std::getenv("DQSD_REPLAN_VERBOSE");
          v && (took > kDeadline_s || *v == 'a')) {  // where the time went
        std::fprintf(stderr, "replan at t = %.0f s took %.0f ms:", own.t_s, 1e3 * took);
        for (const auto& d : again.diagnostics) std::fprintf(stderr, " | %s", d.c_str());
        std::fprintf(stderr, "\n");
      }
      ++replans;
      if (again.has_route()) {
        current = std::move(again);
        continue;
      }
      if (failed) ++*failed;
      if (std::getenv("DQSD_REPLAN_VERBOSE")) {  // why it failed
        std::fprintf(stderr, "replan at t = %.0f s failed (%s):", own.t_s,
                     dqsd::plan::to_string(again.status));
        for (const auto& d : again.diagnostics) std::fprintf(stderr, " | %s", d.c_str());
        std::fprintf(stderr, "\n");
      }
    }
  }
}

/// The counters of a run of replans: how many, how many failed, the latency percentiles and the
/// replans over the deadline.
void latency_counters(const std::vector<double>& latency, int failed, benchmark::State& state) {
  state.counters["replans"] = static_cast<double>(latency.size());
  state.counters["failed_replans"] = failed;
  state.counters["p50_ms"] = 1e3 * quantile(latency, 0.5);
  state.counters["p99_ms"] = 1e3 * quantile(latency, 0.99);
  state.counters["max_ms"] = 1e3 * quantile(latency, 1.0);
  state.counters["over_deadline"] = static_cast<double>(
      std::count_if(latency.begin(), latency.end(), [](double t) { return t > kDeadline_s; }));
}

void BM_ReplanLatency(benchmark::State& state) {
  const dqsd::smooth::Problem sc = read(static_cast<int>(state.range(0)));
  std::vector<double> latency;
  int failed = 0;
  const char* wanted = std::getenv("DQSD_REPLANS");  // fewer for a quick look
  const int replans = wanted ? std::max(1, std::atoi(wanted)) : kMinReplans;
  for (auto _ : state) passages(sc, replans, &latency, &failed, [](const ShipState&) {});
  latency_counters(latency, failed, state);
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_ReplanLatency)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);

/// Resident memory of this process, MiB (/proc/self/statm's second field, in pages).
double resident_mib() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return std::numeric_limits<double>::quiet_NaN();
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  if (n != 2) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

/// The soak (issue #31 item 5, in the library): the large map with 50 targets (its 24, and the
/// same ships half an hour and an hour behind, i.e. dead-reckoned back along their courses, two
/// of them twice), replanned every 10 simulated seconds at the 0.25 s deadline for 6 simulated
/// hours (2160 replans; a passage that reaches the goal starts again with a new Planner).
/// Counters: the latency percentiles, failed replans, and the resident memory after the first
/// simulated hour and at the end (rss_growth_after_1h: their ratio less one). DQSD_SOAK_HOURS=H
/// sails H hours instead.
/// The soak's traffic: the large map with 50 targets (see BM_ReplanSoak).
dqsd::smooth::Problem soak_scenario() {
  dqsd::smooth::Problem sc = read(0);
  const std::size_t n0 = sc.targets.size();
  for (std::size_t i = 0; sc.targets.size() < 50; ++i) {
    dqsd::world::TargetShip t = sc.targets[i % n0];
    const double back_s = i < n0 ? 1800.0 : 3600.0;
    t.start_W -=
        back_s * t.speed_mps * Eigen::Vector2d(std::cos(t.course_rad), std::sin(t.course_rad));
    t.id += i < n0 ? "-30min" : "-60min";
    if (!t.waypoints_W.empty()) continue;  // only ships on a constant course are shifted
    sc.targets.push_back(std::move(t));
  }
  return sc;
}

void BM_ReplanSoak(benchmark::State& state) {
  const dqsd::smooth::Problem sc = soak_scenario();
  const char* hours = std::getenv("DQSD_SOAK_HOURS");
  const double sail_h = hours ? std::max(0.1, std::atof(hours)) : 6.0;
  const int replans = static_cast<int>(std::lround(sail_h * 3600.0 / kStep_s));
  const int first_hour = static_cast<int>(std::lround(3600.0 / kStep_s));
  std::vector<double> latency;
  int failed = 0, seen = 0;
  double rss_1h = std::numeric_limits<double>::quiet_NaN();
  for (auto _ : state) {
    passages(sc, replans, &latency, &failed, [&](const ShipState&) {
      if (++seen == first_hour) rss_1h = resident_mib();
      if (std::getenv("DQSD_REPLAN_VERBOSE") && seen % (first_hour / 2) == 0)
        std::fprintf(stderr, "resident after %d replans: %.1f MiB (heap in use %.1f MiB)\n", seen,
                     resident_mib(), static_cast<double>(mallinfo2().uordblks) / (1 << 20));
    });
  }
  const double rss_end = resident_mib();
  state.counters["targets"] = static_cast<double>(sc.targets.size());
  latency_counters(latency, failed, state);
  state.counters["rss_1h_mib"] = rss_1h;
  state.counters["rss_end_mib"] = rss_end;
  state.counters["rss_growth_after_1h"] = rss_end / rss_1h - 1.0;
}
BENCHMARK(BM_ReplanSoak)->Iterations(1)->Unit(benchmark::kSecond);

/// The exact re-check of a whole route on the soak's chart and traffic (the price of reporting a
/// kept route as exact): plan::measure at the dense spacing on the route planned with 2 s.
void BM_DenseRecheck(benchmark::State& state) {
  const dqsd::smooth::Problem sc = soak_scenario();
  dqsd::plan::Planner planner(sc);
  const dqsd::plan::PlanResult r = planner.plan(2.0);
  if (!r.has_route()) {
    state.SkipWithError("no route");
    return;
  }
  const dqsd::world::World world(sc);
  const double spacing = dqsd::plan::dense_check_spacing_m(sc);
  for (auto _ : state)
    benchmark::DoNotOptimize(dqsd::plan::measure(world, sc, r.trajectory, spacing));
  state.counters["route_km"] = r.length_m / 1e3;
  state.counters["knots"] = static_cast<double>(r.trajectory.size());
}
BENCHMARK(BM_DenseRecheck)->Unit(benchmark::kMillisecond);

void BM_ReplanQuality(benchmark::State& state) {
  const dqsd::smooth::Problem sc = read(static_cast<int>(state.range(0)));
  std::vector<ShipState> samples;
  std::vector<double> ratio_half, ratio_two, comp[3];
  int unrouted[3] = {0, 0, 0};
  for (auto _ : state) {
    // kQualityStates states evenly along the route planned with 2 s (its last twentieth left out).
    dqsd::plan::Planner chart(sc);
    const dqsd::plan::PlanResult first = chart.plan(2.0);
    if (!first.has_route()) {
      state.SkipWithError("the first plan found no route");
      return;
    }
    const double t_end = first.trajectory.back().state.t_s;
    for (int i = 0; i < kQualityStates; ++i) {
      if (auto s = state_at(first.trajectory, 0.95 * t_end * i / kQualityStates))
        samples.push_back(*s);
    }
    for (const ShipState& s : samples) {
      double cost[3];
      bool ok = true;
      const double deadlines[3] = {kDeadline_s, 0.5, 2.0};
      for (int i = 0; i < 3; ++i) {
        dqsd::plan::Planner p(sc, chart);  // no previous route: replan plans afresh from s
        const dqsd::plan::PlanResult r = p.replan(s, sc.targets, deadlines[i]);
        if (!r.has_route()) {
          ++unrouted[i];
          ok = false;
          continue;
        }
        cost[i] = r.cost;
        if (r.colregs.compliance) comp[i].push_back(*r.colregs.compliance);
      }
      if (!ok) continue;
      ratio_half.push_back(cost[0] / cost[1]);
      ratio_two.push_back(cost[0] / cost[2]);
    }
  }
  state.counters["states"] = static_cast<double>(samples.size());
  state.counters["cost_ratio_vs_0.5s_p50"] = quantile(ratio_half, 0.5);
  state.counters["cost_ratio_vs_0.5s_max"] = quantile(ratio_half, 1.0);
  state.counters["cost_ratio_vs_2s_p50"] = quantile(ratio_two, 0.5);
  state.counters["cost_ratio_vs_2s_max"] = quantile(ratio_two, 1.0);
  const char* names[3] = {"compliance_0.25s", "compliance_0.5s", "compliance_2s"};
  const char* none[3] = {"no_route_0.25s", "no_route_0.5s", "no_route_2s"};
  for (int i = 0; i < 3; ++i) {
    double mean = 0.0;
    for (double c : comp[i]) mean += c / static_cast<double>(comp[i].size());
    state.counters[names[i]] = comp[i].empty() ? std::numeric_limits<double>::quiet_NaN() : mean;
    state.counters[none[i]] = unrouted[i];
  }
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_ReplanQuality)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
