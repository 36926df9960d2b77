// `dqsd plan`: plan a route for a scenario and write it out.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "ais_options.hpp"
#include "commands.hpp"
#include "dqsd/io/ais.hpp"
#include "dqsd/io/colregs_json.hpp"
#include "dqsd/io/route_picture.hpp"
#include "dqsd/io/route_replay.hpp"
#include "dqsd/io/route_rtz.hpp"
#include "dqsd/io/route_s421.hpp"
#include "dqsd/io/route_writer.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/io/traffic_situation.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/smooth/final_route.hpp"
#include "route_check_json.hpp"

namespace dqsd::cli {
namespace {

struct PlanOptions {
  std::string scenario = DQSD_DEFAULT_SCENARIO;
  std::string planner;
  std::optional<double> time_s;  ///< none: the scenario's (so are the next two)
  std::optional<long long> seed;
  std::optional<long long> iterations;
  std::string out;
  bool no_smooth = false;
  bool no_track = false;
  bool json = false;
  bool force = false;
  bool first_solution = false;
  std::string control;
  bool no_guide = false;
  std::string
      ais;  ///< an NMEA file of AIS sentences: targets added to (or replacing) the scenario's
  bool ais_replace = false;
  AisCliOptions ais_targets;
  std::string departure;      ///< ISO 8601 ETD for route.rtz; default --ais-time, time:, now
  std::string situation_out;  ///< the own route as a maritime-schema SituationOutput file
};

/// --situation-out must not name an existing file (unless --force) nor a missing directory:
/// checked before planning, so that nothing is planned for an output that cannot be written.
void check_situation_out(const PlanOptions& o) {
  if (o.situation_out.empty()) return;
  const std::filesystem::path p(o.situation_out);
  if (std::filesystem::is_directory(p))
    throw UsageError("--situation-out " + o.situation_out + ": is a directory");
  if (std::filesystem::exists(p) && !o.force)
    throw UsageError("--situation-out " + o.situation_out +
                     ": the file exists (--force overwrites it)");
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : ".";
  if (!std::filesystem::is_directory(dir))
    throw UsageError("--situation-out " + o.situation_out + ": no directory " + dir.string());
}

/// The own route in the situation output layout (io/traffic_situation.hpp), through a temporary
/// file and a rename.
void write_situation_out(const PlanOptions& o, const smooth::FinalRoute& f) {
  const std::filesystem::path p(o.situation_out);
  io::SituationOutputOptions so;
  so.system_version = "0.1.0";  // as `dqsd --version`
  so.start_time_unix_s = f.world->scenario().time_unix_s;
  io::write_file_atomically(p.has_parent_path() ? p.parent_path().string() : ".",
                            p.filename().string(),
                            io::situation_output_json(*f.world, f.route(), so));
}

std::string fresh_output_dir(const std::string& name, unsigned seed) {
  // A new directory next to the working directory: never one that exists already.
  const std::string base = "dqsd-out/" + name + "-seed" + std::to_string(seed);
  std::string dir = base;
  for (int i = 2; std::filesystem::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

/// The command line's planner and smoothing options over the scenario's.
void apply_options(const PlanOptions& o, smooth::Problem& sc) {
  if (!o.planner.empty()) sc.planner.name = o.planner;
  if (o.time_s) {
    if (!(*o.time_s > 0.0) || !std::isfinite(*o.time_s))
      throw UsageError("--time = " + std::to_string(*o.time_s) + ": must be > 0 s");
    sc.planner.time_s = *o.time_s;
  }
  if (o.seed) {
    if (*o.seed < 0 || *o.seed > 4294967295LL)
      throw UsageError("--seed = " + std::to_string(*o.seed) + ": must be in [0, 4294967295]");
    sc.planner.seed = static_cast<unsigned>(*o.seed);
  }
  if (o.iterations) {
    if (*o.iterations < 1 || *o.iterations > 1000000000LL)
      throw UsageError("--iterations = " + std::to_string(*o.iterations) + ": must be in [1, 1e9]");
    sc.planner.iterations = static_cast<int>(*o.iterations);
  }
  if (!o.control.empty()) {
    if (o.control != "course" && o.control != "rudder")
      throw UsageError("--control = '" + o.control + "': must be course or rudder");
    sc.planner.control =
        o.control == "course" ? plan::ControlMode::course : plan::ControlMode::rudder;
  }
  if (o.no_guide) sc.planner.guide = false;
  if (o.no_smooth) sc.smoothing.enabled = false;
  if (o.first_solution) sc.planner.stop_at_first_solution = true;
}

/// `--ais FILE`'s targets added to the scenario (their counts; none without --ais), and the
/// RTZ schedule's ETD: --departure, else --ais-time, else the scenario's time:, else now.
struct Traffic {
  std::optional<io::AisTargetCounts> ais;
  double departure_unix_s = 0.0;
};

Traffic add_traffic(const PlanOptions& o, world::Scenario& sc) {
  Traffic t;
  io::AisTargetOptions ais_options = ais_target_options(o.ais_targets, "ais-");
  const bool ais_time_given = ais_options.planning_time_unix_s.has_value();
  if (!ais_time_given) ais_options.planning_time_unix_s = sc.time_unix_s;
  if (!o.ais.empty()) {
    t.ais = io::add_ais_targets(&sc, io::read_ais_file(o.ais), ais_options, o.ais_replace, o.ais);
  } else if (o.ais_replace || ais_time_given) {
    throw UsageError("--ais-replace and --ais-time need --ais FILE");
  }
  std::optional<double> departure = ais_options.planning_time_unix_s;
  if (!o.departure.empty()) {
    departure = io::parse_iso8601_utc(o.departure);
    if (!departure)
      throw UsageError("--departure = '" + o.departure +
                       "': expected ISO 8601 like 2026-12-15T21:30:00Z");
  }
  t.departure_unix_s = departure.value_or(std::floor(
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()));
  return t;
}

/// The COLREGs evaluation of the route as written (after smoothing).
colregs::Evaluation evaluate_route(const smooth::FinalRoute& f) {
  return colregs::evaluate(f.world->scenario(), f.problem->colregs, plan::states_of(f.route()));
}

/// route.geojson, .gpx, .rtz, .s421.gml, trajectory.csv, the picture and the replay (route.html);
/// with smoothing, the planner's route as well, for comparison.
void write_route_files(const std::string& out_dir, const smooth::FinalRoute& f,
                       double departure_unix_s, const colregs::Evaluation& evaluation) {
  const world::World& world = *f.world;
  const plan::PlannerOptions& planner = f.problem->planner;
  const plan::PlanResult& r = f.plan;
  const plan::Trajectory& route = f.route();
  const std::string& name = world.scenario().name;
  const bool smoothed = f.smoothed();
  io::write_file_atomically(out_dir, "route.geojson",
                            io::route_geojson(world, planner, route, name));
  io::write_file_atomically(out_dir, "route.gpx", io::route_gpx(world, route, name));
  io::write_file_atomically(out_dir, "trajectory.csv", io::trajectory_csv(world, planner, route));
  io::RoutePlanOptions info;
  info.route_name = name;
  info.vessel_name = world.scenario().own.ship.particulars.name;
  info.vessel_mmsi = world.scenario().own.mmsi;
  info.departure_unix_s = departure_unix_s;
  // One route plan, two exchange formats: RTZ 1.2 and IHO S-421 1.0 (GML).
  const io::RoutePlan exchange = io::route_plan(world, route, info);
  io::write_file_atomically(out_dir, "route.rtz", io::route_rtz(exchange));
  io::write_file_atomically(out_dir, "route.s421.gml", io::route_s421(exchange));
  if (smoothed) {
    io::write_file_atomically(out_dir, "route-planned.geojson",
                              io::route_geojson(world, planner, r.trajectory, name + " (planner)"));
    io::write_file_atomically(out_dir, "trajectory-planned.csv",
                              io::trajectory_csv(world, planner, r.trajectory));
  }
  io::PictureOptions po;
  po.observation_range_m = f.problem->colregs.observation_range_m;
  if (smoothed) po.before_smoothing = r.trajectory;
  const std::string title = name + ": " + plan::to_string(r.status) +
                            (smoothed ? " smoothed" : "") + " route (" + r.planner + ", seed " +
                            std::to_string(r.seed) + ")";
  io::write_route_picture(world, planner, route, out_dir, "route", title, po);
  io::ReplayOptions replay;
  replay.title = title;
  io::write_file_atomically(out_dir, "route.html",
                            io::route_replay_html(world, planner, route, evaluation, replay));
}

/// The route's shape (plan/route_quality) and the guide's, into j.
void add_quality(const smooth::FinalRoute& f, nlohmann::ordered_json& j) {
  const plan::PlanResult& r = f.plan;
  const world::Scenario& sc = f.world->scenario();
  const plan::RouteQuality q = plan::route_quality(f.route(), sc.own.ship.particulars.length_m,
                                                   plan::reference_length_m(r.guide, sc.goal));
  j["length_ratio"] = q.length_ratio ? nlohmann::json(*q.length_ratio) : nlohmann::json();
  j["course_reversals"] = q.course_reversals;
  j["self_intersections"] = q.self_intersections;
  j["legs"] = q.legs;
  j["straight_fraction"] = q.straight_fraction;
  j["total_turn_deg"] = q.total_turn_deg;
  j["guide_length_m"] = r.guide.found ? nlohmann::json(r.guide.length_m) : nlohmann::json();
  j["guide_clearance_m"] = r.guide.found ? nlohmann::json(r.guide.clearance_m) : nlohmann::json();
  j["waypoints"] = r.waypoints_W.size();
  j["shortcuts"] = r.shortcuts;
}

void add_smoothing(const smooth::FinalRoute& f, nlohmann::ordered_json& j) {
  const smooth::SmoothResult& sm = f.smoothing;
  j["smoothing_status"] = smooth::smoothing_status(f);
  j["smoothing_time_s"] = sm.time_s;
  j["cost_before"] = sm.cost_before;
  j["cost_after"] = sm.cost_after;
  j["max_resim_deviation_m"] =
      f.smoothed() ? nlohmann::json(sm.max_resim_deviation_m) : nlohmann::json();
  j["rudder_reversals_before"] = sm.rudder_reversals_before;
  j["rudder_reversals_after"] = sm.rudder_reversals_after;
  j["smoothing_knots"] = sm.knots;
  j["smoothing_solver_status"] = smooth::to_string(sm.solver_status);
}

/// The route sailed by the autopilot on the own model and on the MMG reference.
nlohmann::ordered_json tracking_json(const smooth::FinalRoute& f) {
  nlohmann::ordered_json tr;
  for (plan::SailModel m : {plan::SailModel::own_model, plan::SailModel::mmg_reference}) {
    const motion::TrackKeepingResult t = plan::sail(f.world->scenario(), f.route(), m);
    tr[plan::to_string(m)] = {{"completed", t.completed},
                              {"max_cross_track_m", t.max_cross_track_m},
                              {"rms_cross_track_m", t.rms_cross_track_m},
                              {"rudder_reversals", t.rudder_reversals}};
  }
  return tr;
}

nlohmann::ordered_json ais_json(const io::AisTargetCounts& a) {
  return {{"vessels", a.vessels},
          {"targets", a.targets},
          {"own", a.own},
          {"no_position", a.no_position},
          {"stale", a.stale},
          {"out_of_range", a.out_of_range},
          {"default_size", a.default_size},
          {"stopped_by_status", a.stopped_by_status},
          {"no_course", a.no_course},
          {"too_fast", a.too_fast},
          {"position_jumps", a.position_jumps}};
}

/// Everything `--json` prints (the summary, smooth::brief_report, gives the same figures).
nlohmann::ordered_json result_json(const PlanOptions& o, const smooth::FinalRoute& f,
                                   const Traffic& traffic, const std::string& out_dir,
                                   const colregs::Evaluation& evaluation) {
  const plan::PlanResult& r = f.plan;
  const smooth::SmoothResult& sm = f.smoothing;
  const world::World& world = *f.world;
  const plan::Trajectory& route = f.route();
  const bool written = !route.empty();
  nlohmann::ordered_json j;
  j["status"] = plan::to_string(r.status);
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["planning_time_s"] = r.planning_time_s;
  j["control"] = plan::to_string(f.problem->planner.control);
  j["first_solution_time_s"] =
      r.first_solution_time_s ? nlohmann::json(*r.first_solution_time_s) : nlohmann::json();
  j["cost"] = sm.cost_after;
  j["planner_cost"] = r.planner_cost;
  j["duration_s"] = plan::duration_s(route);
  j["length_m"] = plan::path_length_m(route);
  const double clearance = f.min_clearance_m();
  j["min_clearance_m"] = std::isfinite(clearance) ? nlohmann::json(clearance) : nlohmann::json();
  j["max_intrusion_degree"] = f.max_intrusion_degree();
  j["goal_distance_m"] = r.goal_distance_m;
  j["rudder_reversals"] = plan::rudder_reversals(route);
  add_quality(f, j);
  add_smoothing(f, j);
  if (written && !o.no_track) j["tracking"] = tracking_json(f);
  // COLREGs: the evaluation of the route as written (after smoothing), and the encounters the
  // planner's rule costs were classified with (along the guide).
  j["colregs"] = io::colregs_json(evaluation);
  j["colregs_compliance"] = j["colregs"]["colregs_compliance"];
  // The ECDIS route check of the legs written (issue #29): a new member, after the others.
  j["route_check"] =
      route_check_json(check_sailed_route(world.scenario().map, route,
                                          world.scenario().own.ship.particulars.length_m),
                       world.scenario().projection);
  j["output_dir"] = written ? nlohmann::json(out_dir) : nlohmann::json();
  if (traffic.ais) j["ais"] = ais_json(*traffic.ais);
  j["diagnostics"] = r.diagnostics;
  return j;
}

/// The few lines `dqsd plan` prints without --json: the scenario's name before the route's brief
/// report (smooth::brief_report), where the files went, the AIS counts and the notes.
void print_summary(const smooth::FinalRoute& f, const Traffic& traffic, const std::string& out_dir,
                   const std::vector<std::string>& scenario_notes) {
  std::cout << "scenario '" << f.world->scenario().name << "': " << smooth::brief_report(f);
  for (const auto& n : scenario_notes) std::cout << "  situation: " << n << "\n";
  if (!f.route().empty()) std::cout << "  written to " << out_dir << "/\n";
  if (const auto& a = traffic.ais) {
    std::cout << "  AIS: " << a->targets << " targets of " << a->vessels << " vessels (" << a->own
              << " own, " << a->no_position << " without position, " << a->stale << " stale, "
              << a->out_of_range << " out of range, " << a->too_fast << " too fast, "
              << a->position_jumps << " position jumps dropped; " << a->default_size
              << " of default size)\n";
  }
  for (const auto& d : f.plan.diagnostics) std::cout << "  note: " << d << "\n";
  for (const auto& d : f.smoothing.diagnostics) std::cout << "  smoothing note: " << d << "\n";
}

int run(const PlanOptions& o) {
  check_situation_out(o);
  std::vector<std::string> notes;  // what a traffic situation's reader assumed
  smooth::Problem sc = io::read_scenario(o.scenario, &notes);
  print_map_warnings(sc.map);
  apply_options(o, sc);
  const Traffic traffic = add_traffic(o, sc);
  const std::string out_dir = o.out.empty() ? fresh_output_dir(sc.name, sc.planner.seed) : o.out;
  io::prepare_output_dir(out_dir, o.force || o.out.empty());

  // Plan, smooth (on by default; it returns the planner's route unless its own passes every
  // check and costs less) and pick the route, in one call (smooth/final_route.hpp).
  const double total_deadline = smooth::deadline_for(sc, sc.planner.time_s);
  const smooth::FinalRoute final_route = smooth::plan_final_route(std::move(sc), total_deadline);
  const colregs::Evaluation evaluation = evaluate_route(final_route);
  if (!final_route.route().empty())
    write_route_files(out_dir, final_route, traffic.departure_unix_s, evaluation);
  if (!final_route.route().empty() && !o.situation_out.empty()) write_situation_out(o, final_route);
  nlohmann::ordered_json j = result_json(o, final_route, traffic, out_dir, evaluation);
  if (!notes.empty()) j["situation_notes"] = notes;
  if (!o.situation_out.empty())
    j["situation_out"] =
        final_route.route().empty() ? nlohmann::json() : nlohmann::json(o.situation_out);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_summary(final_route, traffic, out_dir, notes);
    if (!final_route.route().empty() && !o.situation_out.empty())
      std::cout << "  own route (maritime-schema situation output): " << o.situation_out << "\n";
  }
  const plan::PlanResult& r = final_route.plan;
  if (!r.has_route()) {
    // Every exit 1 says why on stderr.
    std::cerr << "dqsd plan: no route (" << plan::to_string(r.status) << ")";
    for (const auto& d : r.diagnostics) std::cerr << "; " << d;
    std::cerr << "\n";
  }
  return r.has_route() ? kDone : kNoRoute;
}

}  // namespace

Action add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan a route for a scenario (default: the shipped default)");
  cmd->add_option("scenario", o->scenario,
                  "Scenario file (YAML), or a maritime-schema traffic situation (.json)")
      ->capture_default_str();
  cmd->add_option("--planner", o->planner, "rrt (default), sst, kpiece, est or pdst");
  cmd->add_option("--control", o->control,
                  "course (default: course orders held by the autopilot) or rudder");
  cmd->add_flag("--no-guide", o->no_guide,
                "Plan without the chart-wide guide (no seed, no sampling bias)");
  cmd->add_option("--time", o->time_s, "Planning deadline, s (default: the scenario's)");
  cmd->add_option("--seed", o->seed, "Random seed (default: the scenario's; echoed in the output)");
  cmd->add_option("--iterations", o->iterations,
                  "Iteration budget instead of the deadline (repeatable)");
  cmd->add_option("--out", o->out, "Output directory (default: a new dqsd-out/NAME-seedN)");
  cmd->add_flag("--force", o->force,
                "Write into an existing non-empty --out directory (and over --situation-out)");
  cmd->add_option("--situation-out", o->situation_out,
                  "Also write the own route as a maritime-schema (0.2.0) situation output JSON");
  cmd->add_flag("--no-smooth", o->no_smooth, "Skip trajectory smoothing");
  cmd->add_flag("--no-track", o->no_track,
                "Skip sailing the route with the autopilot (tracking in the JSON)");
  cmd->add_flag("--first-solution", o->first_solution,
                "Stop at the first exact solution (not anytime)");
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  cmd->add_option(
         "--ais", o->ais,
         "AIS sentences (NMEA 0183 !AIVDM/!AIVDO, one per line): their vessels become targets")
      ->check(CLI::ExistingFile);
  cmd->add_option(
      "--departure", o->departure,
      "ETD of route.rtz's schedule (ISO 8601; default: --ais-time, else the scenario's time:, else "
      "the time of planning)");
  cmd->add_flag("--ais-replace", o->ais_replace,
                "The AIS targets replace the scenario's (default: added to them)");
  add_ais_target_options(cmd, &o->ais_targets, "ais-");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
