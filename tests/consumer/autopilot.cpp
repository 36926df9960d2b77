// A small autopilot outside the tree: reads a scenario, optionally AIS sentences, plans within a
// budget, smooths, and prints the route's summary. Exits 0 with a route, 1 without, 2 on bad input.
//   autopilot SCENARIO.yaml [AIS.nmea]
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "dqsd/io/ais.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/smooth/final_route.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: autopilot SCENARIO.yaml [AIS.nmea]\n");
    return 2;
  }
  try {
    dqsd::smooth::Problem sc = dqsd::io::read_scenario(argv[1]);
    if (argc > 2) {
      const dqsd::io::AisTargetCounts c = dqsd::io::add_ais_targets(
          &sc, dqsd::io::read_ais_file(argv[2]), {}, /*replace=*/true, argv[2]);
      std::printf("AIS: %d targets of %d vessels\n", c.targets, c.vessels);
    }
    sc.planner.iterations = 20000;  // repeatable; an autopilot would plan to its deadline
    const dqsd::smooth::FinalRoute r =
        dqsd::smooth::plan_final_route(std::move(sc), /*deadline_s=*/15.0);
    std::printf("plan: %s", dqsd::smooth::brief_report(r).c_str());  // what `dqsd plan` prints
    if (!r.has_route()) return 1;
    std::printf("%zu knots to sail\n", r.route().size());
    return 0;
  } catch (const dqsd::io::InputError& e) {  // a bad file
    std::fprintf(stderr, "autopilot: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // a bad in-memory value (smooth::require_valid)
    std::fprintf(stderr, "autopilot: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autopilot: internal error: %s\n", e.what());
    return 3;
  }
}
