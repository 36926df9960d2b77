// `dqsd plan`: plan a route for a scenario and write it out.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "dqsd/io/route_picture.hpp"
#include "dqsd/io/route_writer.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/planner.hpp"

namespace dqsd::cli {
namespace {

struct PlanOptions {
  std::string scenario = DQSD_DEFAULT_SCENARIO;
  std::string planner;
  double time_s = NAN;
  long long seed = -1;
  long long iterations = -1;
  std::string out;
  bool no_smooth = false;
  bool json = false;
  bool force = false;
  bool first_solution = false;
};

std::string fresh_output_dir(const std::string& name, unsigned seed) {
  // A new directory next to the working directory: never one that exists already.
  const std::string base = "dqsd-out/" + name + "-seed" + std::to_string(seed);
  std::string dir = base;
  for (int i = 2; std::filesystem::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

int run(const PlanOptions& o) {
  world::Scenario sc = io::read_scenario(o.scenario);
  if (!o.planner.empty()) sc.planner.name = o.planner;
  if (!std::isnan(o.time_s)) {
    if (!(o.time_s > 0.0) || !std::isfinite(o.time_s)) throw UsageError("--time = " + std::to_string(o.time_s) + ": must be > 0 s");
    sc.planner.time_s = o.time_s;
  }
  if (o.seed >= 0) {
    if (o.seed > 4294967295LL) throw UsageError("--seed = " + std::to_string(o.seed) + ": must fit in 32 bits");
    sc.planner.seed = static_cast<unsigned>(o.seed);
  }
  if (o.iterations >= 0) {
    if (o.iterations == 0 || o.iterations > 1000000000LL) throw UsageError("--iterations must be in [1, 1e9]");
    sc.planner.iterations = static_cast<int>(o.iterations);
  }
  if (o.no_smooth) sc.smoothing.enabled = false;
  if (o.first_solution) sc.planner.stop_at_first_solution = true;
  const std::string name = sc.name;
  const double deadline = sc.planner.time_s;
  const std::string out_dir = o.out.empty() ? fresh_output_dir(name, sc.planner.seed) : o.out;
  io::prepare_output_dir(out_dir, o.force || o.out.empty());

  plan::Planner planner(std::move(sc));
  const plan::PlanResult r = planner.plan(deadline);
  const world::World world(planner.scenario());
  const bool written = !r.trajectory.empty();
  if (written) {
    io::write_file_atomically(out_dir, "route.geojson", io::route_geojson(world, r.trajectory, name));
    io::write_file_atomically(out_dir, "route.gpx", io::route_gpx(world, r.trajectory, name));
    io::write_file_atomically(out_dir, "trajectory.csv", io::trajectory_csv(world, r.trajectory));
    io::write_route_picture(world, r.trajectory, out_dir, "route",
                            name + ": " + plan::to_string(r.status) + " route (" + r.planner + ", seed " +
                                std::to_string(r.seed) + ")");
  }
  nlohmann::ordered_json j;
  j["status"] = plan::to_string(r.status);
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["planning_time_s"] = r.planning_time_s;
  j["first_solution_time_s"] = r.first_solution_time_s;
  j["cost"] = r.cost;
  j["planner_cost"] = r.planner_cost;
  j["duration_s"] = r.duration_s;
  j["length_m"] = r.length_m;
  j["min_clearance_m"] = std::isfinite(r.min_clearance_m) ? nlohmann::json(r.min_clearance_m) : nlohmann::json();
  j["max_intrusion_degree"] = r.max_intrusion_degree;
  j["goal_distance_m"] = r.goal_distance_m;
  j["rudder_reversals"] = plan::rudder_reversals(r.trajectory);
  j["smoothing_status"] = planner.scenario().smoothing.enabled ? "not_implemented" : "skipped";
  j["output_dir"] = written ? nlohmann::json(out_dir) : nlohmann::json();
  j["diagnostics"] = r.diagnostics;
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "scenario '" << name << "': " << plan::to_string(r.status) << " (" << r.planner
              << ", seed " << r.seed << ", " << r.planning_time_s << " s)\n";
    if (written) {
      std::cout << "  " << r.length_m << " m in " << r.duration_s << " s, cost " << r.cost
                << ", min clearance " << r.min_clearance_m << " m, max intrusion degree "
                << r.max_intrusion_degree << "\n  written to " << out_dir << "/\n";
    }
    for (const auto& d : r.diagnostics) std::cout << "  note: " << d << "\n";
  }
  return r.has_route() ? kDone : kNoRoute;
}

}  // namespace

Action add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan a route for a scenario (default: the shipped default)");
  cmd->add_option("scenario", o->scenario, "Scenario file (YAML)")->capture_default_str();
  cmd->add_option("--planner", o->planner, "sst (default), rrt, kpiece, est or pdst");
  cmd->add_option("--time", o->time_s, "Planning deadline, s (default: the scenario's)");
  cmd->add_option("--seed", o->seed, "Random seed (default: the scenario's; echoed in the output)");
  cmd->add_option("--iterations", o->iterations, "Iteration budget instead of the deadline (repeatable)");
  cmd->add_option("--out", o->out, "Output directory (default: a new dqsd-out/NAME-seedN)");
  cmd->add_flag("--force", o->force, "Write into an existing non-empty --out directory");
  cmd->add_flag("--no-smooth", o->no_smooth, "Skip trajectory smoothing");
  cmd->add_flag("--first-solution", o->first_solution, "Stop at the first exact solution (not anytime)");
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
