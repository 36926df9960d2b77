// `dqsd colregs ROUTE.geojson --scenario S`: the COLREGs evaluation of a route (issue #14).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dqsd/io/colregs_json.hpp"
#include "dqsd/io/route_reader.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "route_check_json.hpp"

namespace dqsd::cli {
namespace {

struct ColregsCommandOptions {
  std::string route;
  std::string scenario;
  bool json = false;
};

int run(const ColregsCommandOptions& o) {
  const smooth::Problem sc = io::read_scenario(o.scenario);
  const colregs::Track route = io::read_route_geojson(o.route, sc.projection);
  print_map_warnings(sc.map);
  const colregs::Evaluation ev = colregs::evaluate(sc, sc.colregs, route);
  plan::Trajectory sailed;
  for (const motion::ShipState& st : route) sailed.push_back({st, 0.0});
  const colregs::RouteCheck rc =
      check_sailed_route(sc.map, sailed, sc.own.ship.particulars.length_m);
  if (o.json) {
    nlohmann::ordered_json j = io::colregs_json(ev);
    j["route_check"] = route_check_json(rc, sc.projection);  // issue #29: a new member, last
    std::cout << j.dump(2) << "\n";
    return kDone;
  }
  std::cout << "route '" << o.route << "' against scenario '" << sc.name << "': ";
  if (ev.compliance) {
    std::cout << "compliance " << 100.0 * *ev.compliance << " % (" << ev.violations << " violation"
              << (ev.violations == 1 ? "" : "s") << ")";
  } else {
    std::cout << "no encounter the rules apply to";
  }
  if (ev.least_dcpa_m)
    std::cout << ", least distance " << *ev.least_dcpa_m / units::kNauticalMile_m << " nm";
  std::cout << "\n";
  for (const colregs::TargetEvaluation& t : ev.targets) {
    std::cout << "  " << t.target << ": " << world::to_string(t.encounter.situation) << " ("
              << world::to_string(world::role_of(t.encounter.situation)) << "), CPA "
              << t.dcpa_m / units::kNauticalMile_m << " nm at t = " << t.tcpa_s
              << " s: " << colregs::to_string(t.verdict) << "\n";
    for (const colregs::Check& c : t.reasons)
      std::cout << "    " << c.check << ": " << c.detail << "\n";
    for (const std::string& n : t.notes) std::cout << "    note: " << n << "\n";
  }
  for (const colregs::TrafficSeparationFault& f : ev.traffic_separation) {
    std::cout << "  rule " << f.rule << " " << f.check << " in '" << f.area_id
              << "' at t = " << f.t_s << " s: " << f.detail << "\n";
  }
  if (!sc.map.routeing.empty() || rc.failed_legs > 0) print_route_check(rc, std::cout);
  return kDone;
}

}  // namespace

Action add_colregs_command(CLI::App& app) {
  auto o = std::make_shared<ColregsCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "colregs",
      "Evaluate a route's COLREGs compliance (rules 13-17) against a scenario's targets");
  cmd->add_option("route", o->route, "A route.geojson written by dqsd plan")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenario", o->scenario, "The scenario the route was planned in (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--json", o->json,
                "Print JSON: one entry per target and the colregs_compliance summary");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
