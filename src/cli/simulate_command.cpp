// `dqsd simulate SCENARIO`: the own ship plans, sails and replans among targets that act
// (sim/simulate.hpp, docs/simulate.md); writes tracks.geojson, tracks.csv, route.png, route.html
// and simulation.json.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "dqsd/helm/nmea_ship.hpp"
#include "dqsd/io/colregs_json.hpp"
#include "dqsd/io/iso8601.hpp"
#include "dqsd/io/nmea_transport.hpp"
#include "dqsd/io/route_picture.hpp"
#include "dqsd/io/route_replay.hpp"
#include "dqsd/io/route_writer.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/sim/simulate.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::cli {
namespace {

constexpr double kNm = units::kNauticalMile_m;

struct SimulateCommandOptions {
  std::string scenario;
  std::optional<double> replan_s;
  std::optional<double> deadline_s;
  std::optional<long long> iterations;
  std::optional<long long> seed;
  std::optional<double> time_limit_s;
  std::string planner_ship = "sailed";
  std::string out;
  bool json = false;
  bool replan_on_manoeuvre = false;
  // The NMEA loop (issue #31, item 3): the other end of `dqsd helm`.
  std::string nmea_in, nmea_out;
  double speed = 1.0;
  std::string start;
  bool force = false;
};

std::atomic<bool> g_stop{false};
extern "C" void simulate_on_signal(int /*signal*/) {
  g_stop = true;
}

sim::SimulationOptions simulation_options(const SimulateCommandOptions& o) {
  sim::SimulationOptions s;
  const auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw UsageError(std::string(name) + " = " + std::to_string(v) + ": must be > 0 s");
    return v;
  };
  if (o.replan_s) s.replan_interval_s = positive("--replan-s", *o.replan_s);
  if (o.deadline_s) s.deadline_s = positive("--deadline-s", *o.deadline_s);
  if (o.time_limit_s) s.time_limit_s = positive("--time-limit-s", *o.time_limit_s);
  if (o.iterations) {
    if (*o.iterations < 1 || *o.iterations > 1000000000LL)
      throw UsageError("--iterations = " + std::to_string(*o.iterations) + ": must be in [1, 1e9]");
    s.iterations = static_cast<int>(*o.iterations);
  }
  if (o.seed) {
    if (*o.seed < 0 || *o.seed > 4294967295LL)
      throw UsageError("--seed = " + std::to_string(*o.seed) + ": must be in [0, 4294967295]");
    s.seed = static_cast<unsigned>(*o.seed);
  }
  s.planner_ship =
      o.planner_ship == "scenario" ? sim::PlannerShip::scenario : sim::PlannerShip::sailed;
  s.replan_on_manoeuvre = o.replan_on_manoeuvre;
  if (s.step_s > s.replan_interval_s)
    throw UsageError("--replan-s = " + std::to_string(s.replan_interval_s) +
                     ": must be at least the step of " + std::to_string(s.step_s) + " s");
  return s;
}

std::string fresh_output_dir(const std::string& name, unsigned seed) {
  // A new directory next to the working directory, as `dqsd plan` chooses it: never one that
  // exists already.
  const std::string base = "dqsd-out/" + name + "-simulate-seed" + std::to_string(seed);
  std::string dir = base;
  for (int i = 2; std::filesystem::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

/// The floors (docs/simulate.md), each with what was measured and whether it is met.
nlohmann::ordered_json floors_json(const sim::SimulationResult& r) {
  nlohmann::ordered_json f;
  f["no_contact"] = !r.contact.has_value();
  // Least distance: 0.5 nm, or 0.3 nm from a target that should have given way and did not (the
  // own ship stands on, or head-on, and the target never altered).
  bool distance_met = true;
  int encounters = 0;
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const sim::TargetReport& t = r.targets[i];
    const world::Situation s = r.evaluation.targets[i].encounter.situation;
    if (s != world::Situation::none) ++encounters;
    const bool target_should_act =
        world::role_of(s) == world::OwnRole::stand_on || s == world::Situation::head_on;
    const double floor_nm = target_should_act && !t.altered_at_s ? 0.3 : 0.5;
    if (t.least_distance_m < floor_nm * kNm) distance_met = false;
  }
  f["least_distance"] = distance_met;
  f["course_reversals"] = r.course_reversals <= 2 * std::max(1, encounters);
  f["passing_side_changes"] = r.passing_side_changes == 0;
  const double ratio_floor = r.targets.size() >= 2 ? 1.4 : 1.25;
  f["passage_ratio_floor"] = ratio_floor;
  f["passage_ratio"] =
      r.status == sim::SimulationStatus::reached_goal && r.passage_ratio <= ratio_floor;
  return f;
}

nlohmann::ordered_json summary_json(const world::Scenario& sc, const sim::SimulationResult& r,
                                    const std::string& out_dir) {
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["status"] = sim::to_string(r.status);
  j["seed"] = r.seed;
  j["iterations_per_plan"] = r.iterations > 0 ? nlohmann::json(r.iterations) : nlohmann::json();
  j["deadline_per_plan_s"] = optional_json(r.deadline_s);
  j["replan_interval_s"] = r.replan_interval_s;
  j["manoeuvre_replans"] = r.manoeuvre_replans;
  j["planner_ship"] = sim::to_string(r.planner_ship);
  j["own_ship"] = r.actual.own.ship.particulars.name;
  j["time_limit_s"] = r.time_limit_s;
  j["passage_time_s"] = r.passage_time_s;
  j["straight_time_s"] = r.straight_time_s;
  j["passage_ratio"] = r.passage_ratio;
  j["least_distance_m"] = optional_json(r.least_distance_m);
  j["least_distance_nm"] =
      r.least_distance_m ? nlohmann::json(*r.least_distance_m / kNm) : nlohmann::json();
  j["contact"] = r.contact ? nlohmann::json({{"t_s", r.contact->t_s}, {"with", r.contact->with}})
                           : nlohmann::json();
  j["course_reversals"] = r.course_reversals;
  j["turn_direction_changes"] = r.turn_direction_changes;
  j["replans"] = r.replans;
  j["passing_side_changes"] = r.passing_side_changes;
  j["floors"] = floors_json(r);
  nlohmann::ordered_json targets = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const sim::TargetReport& t = r.targets[i];
    const colregs::TargetEvaluation& ev = r.evaluation.targets[i];
    nlohmann::ordered_json tj;
    tj["id"] = t.id;
    tj["behaviour"] = world::to_string(t.behaviour);
    tj["situation"] = world::to_string(ev.encounter.situation);
    tj["verdict"] = colregs::to_string(ev.verdict);
    nlohmann::ordered_json reasons = nlohmann::ordered_json::array();
    for (const colregs::Check& c : ev.reasons) reasons.push_back(c.check + ": " + c.detail);
    tj["reasons"] = reasons;
    tj["least_distance_m"] = t.least_distance_m;
    tj["least_distance_nm"] = t.least_distance_m / kNm;
    tj["least_distance_time_s"] = t.least_distance_time_s;
    tj["passing_side_changes"] = t.passing_side_changes;
    nlohmann::ordered_json sides = nlohmann::ordered_json::array();
    for (const sim::PlanRecord& p : r.plans) sides.push_back(sim::to_string(p.sides[i]));
    tj["passing_sides"] = sides;
    if (t.behaviour == world::BehaviourKind::give_way) {
      tj["give_way"] = {{"situation_seen", world::to_string(t.give_way_situation)},
                        {"altered_at_s", optional_json(t.altered_at_s)},
                        {"returned_at_s", optional_json(t.returned_at_s)}};
    }
    targets.push_back(tj);
  }
  j["targets"] = targets;
  nlohmann::ordered_json plans = nlohmann::ordered_json::array();
  for (const sim::PlanRecord& p : r.plans) {
    plans.push_back({{"t_s", p.t_s},
                     {"status", plan::to_string(p.status)},
                     {"planning_time_s", p.planning_time_s},
                     {"adopted", p.adopted},
                     {"waypoints", p.waypoints_W.size()}});
  }
  j["plans"] = plans;
  j["colregs"] = io::colregs_json(r.evaluation);
  j["wall_time_s"] = r.wall_time_s;
  j["output_dir"] = out_dir;
  j["diagnostics"] = r.diagnostics;
  return j;
}

/// One ship's states for the writers: time, position, heading and speed.
struct Row {
  double t_s, x_m, y_m, heading_rad, speed_mps;
};

std::vector<Row> own_rows(const sim::SimulationResult& r) {
  std::vector<Row> rows;
  for (const motion::ShipState& s : r.own_track)
    rows.push_back({s.t_s, s.x_W_m, s.y_W_m, s.psi_rad, std::hypot(s.u_mps, s.v_mps)});
  return rows;
}

std::vector<Row> target_rows(const world::TargetShip& t) {
  std::vector<Row> rows;
  for (const world::TimedPose& p : t.track)
    rows.push_back({p.t_s, p.pose.p_W.x(), p.pose.p_W.y(), p.pose.psi_rad, p.pose.speed_mps});
  return rows;
}

/// Every `every_s` of time (and the last row).
std::vector<Row> thinned(const std::vector<Row>& rows, double every_s) {
  std::vector<Row> out;
  for (const Row& row : rows) {
    if (out.empty() || row.t_s >= out.back().t_s + every_s - 1e-9) out.push_back(row);
  }
  if (!rows.empty() && out.back().t_s != rows.back().t_s) out.push_back(rows.back());
  return out;
}

std::string tracks_geojson(const sim::SimulationResult& r) {
  const world::LocalProjection& proj = r.actual.projection;
  nlohmann::ordered_json features = nlohmann::ordered_json::array();
  const auto feature = [&](const std::string& id, const std::string& role,
                           const std::string& behaviour, const std::vector<Row>& all) {
    const std::vector<Row> rows = thinned(all, 10.0);
    nlohmann::ordered_json coords = nlohmann::ordered_json::array(),
                           times = nlohmann::ordered_json::array(),
                           speeds = nlohmann::ordered_json::array(),
                           headings = nlohmann::ordered_json::array();
    for (const Row& row : rows) {
      const world::GeoPoint g = proj.to_geo({row.x_m, row.y_m});
      coords.push_back({g.lon_deg, g.lat_deg});
      times.push_back(row.t_s);
      speeds.push_back(row.speed_mps / units::kKnot_mps);
      headings.push_back(units::to_deg(row.heading_rad));
    }
    nlohmann::ordered_json props = {{"ship", id}, {"role", role}};
    if (!behaviour.empty()) props["behaviour"] = behaviour;
    props["t_s"] = times;
    props["speed_kn"] = speeds;
    props["heading_deg"] = headings;
    features.push_back({{"type", "Feature"},
                        {"properties", props},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}});
  };
  feature("own", "own", "", own_rows(r));
  for (const world::TargetShip& t : r.actual.targets)
    feature(t.id, "target", world::to_string(t.behaviour.kind), target_rows(t));
  return nlohmann::ordered_json({{"type", "FeatureCollection"}, {"features", features}}).dump(1) +
         "\n";
}

/// One row per ship and second: ship, t_s, lat_deg, lon_deg, x_m, y_m, heading_deg, speed_kn.
std::string tracks_csv(const sim::SimulationResult& r) {
  const world::LocalProjection& proj = r.actual.projection;
  std::ostringstream os;
  os << std::setprecision(10) << "ship,t_s,lat_deg,lon_deg,x_m,y_m,heading_deg,speed_kn\n";
  const auto write = [&](const std::string& id, const std::vector<Row>& all) {
    for (const Row& row : thinned(all, 1.0)) {
      const world::GeoPoint g = proj.to_geo({row.x_m, row.y_m});
      os << id << "," << row.t_s << "," << g.lat_deg << "," << g.lon_deg << "," << row.x_m << ","
         << row.y_m << "," << units::to_deg(row.heading_rad) << ","
         << row.speed_mps / units::kKnot_mps << "\n";
    }
  };
  write("own", own_rows(r));
  for (const world::TargetShip& t : r.actual.targets) write(t.id, target_rows(t));
  return os.str();
}

void write_outputs(const std::string& dir, const sim::SimulationResult& r,
                   const nlohmann::ordered_json& j) {
  io::write_file_atomically(dir, "tracks.geojson", tracks_geojson(r));
  io::write_file_atomically(dir, "tracks.csv", tracks_csv(r));
  io::write_file_atomically(dir, "simulation.json", j.dump(2) + "\n");
  // The picture: the sailed track as the route, the targets along their actual tracks.
  plan::Trajectory sailed;
  for (const motion::ShipState& s : r.own_track) sailed.push_back({s, s.delta_rad});
  const world::World w(r.actual);
  const std::string title = r.actual.name + ": simulated (" + sim::to_string(r.status) + ", " +
                            std::to_string(r.replans) + " replans, seed " + std::to_string(r.seed) +
                            ")";
  io::PictureOptions po;
  po.observation_range_m = r.actual.colregs.observation_range_m;
  io::write_route_picture(w, r.actual.planner, sailed, dir, "route", title, po);
  // The replay: the targets along what they sailed (r.actual's tracks), the evaluation's verdicts.
  io::ReplayOptions replay;
  replay.title = title;
  replay.sailed_tracks = true;
  io::write_file_atomically(
      dir, "route.html", io::route_replay_html(w, r.actual.planner, sailed, r.evaluation, replay));
}

/// `dqsd simulate --nmea-in --nmea-out`: the simulated ship steered by a helm over NMEA, paced at
/// --speed times real time; prints what happened.
int run_nmea(const SimulateCommandOptions& o) {
  if (o.nmea_in.empty() || o.nmea_out.empty())
    throw UsageError("--nmea-in and --nmea-out go together (the helm's output and input)");
  if (o.replan_s || o.deadline_s || o.iterations || o.seed || !o.out.empty() ||
      o.planner_ship != "sailed")
    throw UsageError(
        "--replan-s, --deadline-s, --iterations, --seed, --planner-ship and --out are the "
        "simulator's own "
        "planner's; with --nmea-in the helm at the other end plans");
  if (!(o.speed > 0.0) || !std::isfinite(o.speed) || o.speed > 1000.0)
    throw UsageError("--speed = " + std::to_string(o.speed) + ": must be in (0, 1000]");
  const smooth::Problem sc = io::read_scenario(o.scenario);
  helm::NmeaShipOptions so;
  if (o.time_limit_s) {
    if (!(*o.time_limit_s > 0.0) || !std::isfinite(*o.time_limit_s))
      throw UsageError("--time-limit-s = " + std::to_string(*o.time_limit_s) + ": must be > 0 s");
    so.time_limit_s = *o.time_limit_s;
  }
  if (!o.start.empty()) {
    const std::optional<double> t = io::parse_iso8601_utc(o.start);
    if (!t)
      throw UsageError("--start = '" + o.start + "': expected ISO 8601 like 2026-12-15T21:30:00Z");
    so.start_unix_s = *t;
  } else {
    so.start_unix_s = sc.time_unix_s.value_or(std::floor(
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
            .count()));
  }
  const io::NmeaUri in_uri = io::parse_nmea_uri(o.nmea_in, "--nmea-in");
  const io::NmeaUri out_uri = io::parse_nmea_uri(o.nmea_out, "--nmea-out");
  std::unique_ptr<io::NmeaInput> in = io::open_nmea_input(in_uri, "--nmea-in");
  std::unique_ptr<io::NmeaOutput> out = io::open_nmea_output(out_uri, "--nmea-out", o.force);
  helm::NmeaShip ship(sc, so);
  g_stop = false;
  std::signal(SIGINT, simulate_on_signal);
  std::signal(SIGTERM, simulate_on_signal);
  // One simulated second at a time; its sentences go out, then the helm's lines are read until
  // the wall clock reaches that second at --speed times real time.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall0 = Clock::now();
  bool input_ended = false;
  std::string line;
  while (!ship.finished() && !g_stop) {
    for (const std::string& s : ship.advance(1.0)) out->write(s);
    out->flush();
    const Clock::time_point due =
        wall0 + std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(ship.result().t_s / o.speed));
    while (!g_stop) {
      const double left = std::chrono::duration<double>(due - Clock::now()).count();
      if (left <= 0.0) break;
      if (input_ended) {
        std::this_thread::sleep_for(std::chrono::duration<double>(left));
        break;
      }
      const io::NmeaInput::Result r = in->read(&line, left);
      if (r == io::NmeaInput::Result::line) ship.feed(line);
      if (r == io::NmeaInput::Result::end) input_ended = true;
    }
  }
  out->flush();
  const helm::NmeaShipResult& r = ship.result();
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["status"] = g_stop && !ship.finished() ? "interrupted" : helm::to_string(r.status);
  if (!r.contact_with.empty()) j["contact"] = r.contact_with;
  j["t_s"] = r.t_s;
  j["least_distance_m"] =
      r.least_distance_m ? nlohmann::json(*r.least_distance_m) : nlohmann::json();
  j["least_distance_nm"] =
      r.least_distance_m ? nlohmann::json(*r.least_distance_m / kNm) : nlohmann::json();
  j["apb_steered"] = r.apb;
  j["apb_invalid"] = r.apb_invalid;
  j["xte_reports"] = r.xte;
  j["xte_max_m"] = r.xte_max_m;
  j["xte_rms_m"] = r.xte_rms_m;
  j["lines_in"] = r.lines;
  j["bad_lines_in"] = r.bad;
  j["speed"] = o.speed;
  j["in"] = in->describe();
  j["out"] = out->describe();
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "scenario '" << sc.name << "' over NMEA: " << j["status"].get<std::string>()
              << " after " << r.t_s << " s, least distance "
              << (r.least_distance_m ? *r.least_distance_m / kNm : 0.0) << " nm, " << r.apb
              << " APBs steered on, cross-track error max " << r.xte_max_m << " m, rms "
              << r.xte_rms_m << " m (" << r.xte << " XTEs)\n";
  }
  return kDone;
}

int run(const SimulateCommandOptions& o) {
  if (!o.nmea_in.empty() || !o.nmea_out.empty()) return run_nmea(o);
  std::vector<std::string> notes;  // what a traffic situation's reader assumed
  const smooth::Problem sc = io::read_scenario(o.scenario, &notes);
  for (const auto& n : notes) std::cerr << "dqsd simulate: situation: " << n << "\n";
  const sim::SimulationOptions so = simulation_options(o);
  const unsigned seed = so.seed.value_or(sc.planner.seed);
  const std::string out_dir = o.out.empty() ? fresh_output_dir(sc.name, seed) : o.out;
  io::prepare_output_dir(out_dir, false);  // never into an existing non-empty folder
  const sim::SimulationResult r = sim::simulate(sc, so);
  const nlohmann::ordered_json j = summary_json(sc, r, out_dir);
  write_outputs(out_dir, r, j);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return kDone;
  }
  std::cout << "scenario '" << sc.name << "': " << sim::to_string(r.status) << " after "
            << r.passage_time_s << " s (" << r.passage_ratio << " x straight), " << r.replans
            << " replans, least distance " << (r.least_distance_m ? *r.least_distance_m / kNm : 0.0)
            << " nm, " << r.course_reversals << " course reversals, " << r.passing_side_changes
            << " passing-side changes\n";
  std::cout << "  sailed on the MMG KVLCC2; planned for "
            << (r.planner_ship == sim::PlannerShip::sailed
                    ? "it (" + r.actual.own.ship.particulars.name + ")"
                    : "the scenario's own ship (" + r.actual.own.ship.particulars.name +
                          ", another hull: --planner-ship scenario)")
            << "\n";
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const colregs::TargetEvaluation& ev = r.evaluation.targets[i];
    std::cout << "  " << r.targets[i].id << " (" << world::to_string(r.targets[i].behaviour)
              << "): " << world::to_string(ev.encounter.situation) << ", "
              << colregs::to_string(ev.verdict) << ", least " << r.targets[i].least_distance_m / kNm
              << " nm\n";
    for (const colregs::Check& c : ev.reasons)
      std::cout << "    " << c.check << ": " << c.detail << "\n";
  }
  for (const colregs::TrafficSeparationFault& f : r.evaluation.traffic_separation) {
    std::cout << "  rule " << f.rule << " " << f.check << " in '" << f.area_id
              << "' at t = " << f.t_s << " s: " << f.detail << "\n";
  }
  std::cout << "  written to " << out_dir << "/\n";
  return kDone;
}

}  // namespace

Action add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Plan, sail and replan among targets that act (docs/simulate.md)");
  cmd->add_option("scenario", o->scenario, "Scenario file (YAML; targets may have behaviour:)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--replan-s", o->replan_s, "Replan every this many simulated seconds (60)");
  cmd->add_flag("--replan-on-manoeuvre", o->replan_on_manoeuvre,
                "Also replan at once when a target alters 10° or changes speed a quarter");
  CLI::Option* deadline =
      cmd->add_option("--deadline-s", o->deadline_s,
                      "Wall-clock limit of each plan and replan, s (not reproducible)");
  CLI::Option* iterations =
      cmd->add_option("--iterations", o->iterations,
                      "Iteration budget of each plan and replan (default: the scenario's, else " +
                          std::to_string(sim::kDefaultIterations) + ")");
  deadline->excludes(iterations);
  cmd->add_option("--seed", o->seed, "Random seed (default: the scenario's; echoed)");
  cmd->add_option("--time-limit-s", o->time_limit_s,
                  "Stop after this much simulated time (default: 3 x the straight passage)");
  cmd->add_option("--planner-ship", o->planner_ship,
                  "The own ship the plans are made for: sailed (the MMG KVLCC2 that sails them, "
                  "as its linearised model) or scenario (the scenario's own ship: another hull)")
      ->check(CLI::IsMember({"sailed", "scenario"}))
      ->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Output directory, new or empty (default: a new dqsd-out/NAME-simulate-seedN)");
  cmd->add_flag("--json", o->json, "Print simulation.json to stdout");
  cmd->add_option("--nmea-in", o->nmea_in,
                  "The other end of `dqsd helm`: read its APB/XTE from here (a file, '-', "
                  "tcp://, tcp-listen://, udp://)");
  cmd->add_option("--nmea-out", o->nmea_out, "... and write RMC, HDT, ROT and AIS here");
  cmd->add_option("--speed", o->speed, "With --nmea-in: simulated seconds per wall-clock second")
      ->capture_default_str();
  cmd->add_option(
      "--start", o->start,
      "With --nmea-in: UTC of t = 0 (ISO 8601; default the scenario's time:, else now)");
  cmd->add_flag("--force", o->force, "With --nmea-out FILE: overwrite an existing file");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
