// A small autopilot outside the tree: reads a scenario, optionally AIS sentences, plans within a
// budget, smooths, and prints the route's summary. Exits 0 with a route, 1 without, 2 on bad input.
//   autopilot SCENARIO.yaml [AIS.nmea]
#include <cstdio>
#include <exception>

#include "dqsd/io/ais.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/smooth/smoother.hpp"
#include "dqsd/world/world.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: autopilot SCENARIO.yaml [AIS.nmea]\n");
    return 2;
  }
  try {
    dqsd::world::Scenario sc = dqsd::io::read_scenario(argv[1]);
    if (argc > 2) {
      const dqsd::io::AisTargetCounts c =
          dqsd::io::add_ais_targets(&sc, dqsd::io::read_ais_file(argv[2]), {}, /*replace=*/true, argv[2]);
      std::printf("AIS: %d targets of %d vessels\n", c.targets, c.vessels);
    }
    sc.planner.iterations = 20000;  // repeatable; an autopilot would plan to its deadline
    dqsd::plan::Planner planner(std::move(sc));
    const dqsd::plan::PlanResult r = planner.plan(/*deadline_s=*/10.0);
    std::printf("plan: %s, %.0f m, %.0f s, min clearance %.0f m\n", dqsd::plan::to_string(r.status), r.length_m,
                r.duration_s, r.min_clearance_m);
    if (!r.has_route()) return 1;
    const dqsd::world::World world(planner.scenario());
    const dqsd::smooth::SmoothResult s = dqsd::smooth::smooth(world, r.trajectory);
    std::printf("smoothing: %s, cost %.1f -> %.1f\n", dqsd::smooth::to_string(s.status), s.cost_before, s.cost_after);
    return 0;
  } catch (const dqsd::io::InputError& e) {
    std::fprintf(stderr, "autopilot: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autopilot: internal error: %s\n", e.what());
    return 3;
  }
}
