// `dqsd helm SCENARIO --nmea-in URI --nmea-out URI [--fast]`: the route planner as a process an
// autopilot talks to over NMEA 0183 (issue #31; helm/helm.hpp does the work, this wires the
// transports, the clock and the files).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "dqsd/helm/helm.hpp"
#include "dqsd/io/input_error.hpp"
#include "dqsd/io/nmea_transport.hpp"
#include "dqsd/io/scenario_file.hpp"

namespace dqsd::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void helm_on_signal(int /*signal*/) {
  g_stop = true;
}

struct HelmCommandOptions {
  std::string scenario;
  std::string nmea_in, nmea_out;
  bool fast = false;
  double replan_s = 30.0;
  double deadline_s = 1.0;
  std::optional<double> first_deadline_s;
  std::optional<long long> iterations;
  std::optional<long long> seed;
  double stale_fix_s = 10.0;
  double ais_lost_s = 120.0;
  double status_s = 60.0;
  double output_s = 1.0;
  double lookahead_m = 0.0;
  double arrival_m = 0.0;
  std::string talker = "EC";
  double ais_range_nm = 10.0;
  double ais_max_age_s = 600.0;
  std::string rtz_out;
  bool force = false;
  std::string clock;  ///< wall (default for a live input) or stream
};

double positive(const char* name, double v, bool zero_ok = false) {
  if (!std::isfinite(v) || v < 0.0 || (!zero_ok && v == 0.0))
    throw UsageError(std::string(name) + " = " + std::to_string(v) + ": must be " +
                     (zero_ok ? ">= 0" : "> 0"));
  return v;
}

helm::HelmOptions helm_options(const HelmCommandOptions& o, const plan::Problem& sc) {
  helm::HelmOptions h;
  h.replan_s = positive("--replan-s", o.replan_s);
  h.deadline_s = positive("--deadline-s", o.deadline_s);
  h.first_deadline_s =
      positive("--first-deadline-s", o.first_deadline_s.value_or(sc.planner.time_s));
  h.stale_fix_s = positive("--stale-fix-s", o.stale_fix_s);
  h.ais_lost_s = positive("--ais-lost-s", o.ais_lost_s, true);
  h.status_s = positive("--status-s", o.status_s, true);
  h.output_s = positive("--output-s", o.output_s, true);
  h.lookahead_m = positive("--lookahead-m", o.lookahead_m, true);
  h.arrival_m = positive("--arrival-m", o.arrival_m, true);
  if (o.talker.size() != 2 || !std::isupper(static_cast<unsigned char>(o.talker[0])) ||
      !std::isupper(static_cast<unsigned char>(o.talker[1])))
    throw UsageError("--talker = '" + o.talker + "': must be two upper-case letters");
  h.talker = o.talker;
  h.ais.range_m = positive("--ais-range-nm", o.ais_range_nm) * units::kNauticalMile_m;
  h.ais.max_age_s = positive("--ais-max-age-s", o.ais_max_age_s);
  return h;
}

/// Writes the RTZ to a temporary name beside the path and renames it: complete or absent.
void write_rtz(const std::string& path, const std::string& rtz) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path tmp = p.parent_path() / ("." + p.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << rtz;
    if (!out) throw io::InputError(tmp.string(), 0, "--rtz-out", path, "could not write the file");
  }
  fs::rename(tmp, p);
}

double wall_unix_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int run(const HelmCommandOptions& o) {
  smooth::Problem sc = io::read_scenario(o.scenario);
  if (o.iterations) {
    if (*o.iterations < 1 || *o.iterations > 1000000000LL)
      throw UsageError("--iterations = " + std::to_string(*o.iterations) + ": must be in [1, 1e9]");
    sc.planner.iterations = static_cast<int>(*o.iterations);
  }
  if (o.seed) {
    if (*o.seed < 0 || *o.seed > 4294967295LL)
      throw UsageError("--seed = " + std::to_string(*o.seed) + ": must be in [0, 4294967295]");
    sc.planner.seed = static_cast<unsigned>(*o.seed);
  }
  helm::HelmOptions options = helm_options(o, sc);
  const io::NmeaUri in_uri = io::parse_nmea_uri(o.nmea_in, "--nmea-in");
  const io::NmeaUri out_uri = io::parse_nmea_uri(o.nmea_out, "--nmea-out");
  const bool recorded = in_uri.kind == io::NmeaUri::Kind::file;
  if (!o.clock.empty() && o.clock != "wall" && o.clock != "stream")
    throw UsageError("--clock = '" + o.clock + "': must be wall or stream");
  if (recorded && o.clock == "wall")
    throw UsageError("--clock = 'wall': a file input runs on its own times (stream)");
  const bool stream_clock = recorded || o.clock == "stream";
  if (o.fast && !recorded)
    throw UsageError("--fast needs a file for --nmea-in (got '" + o.nmea_in + "')");
  if (!o.rtz_out.empty() && std::filesystem::exists(o.rtz_out) && !o.force)
    throw UsageError("--rtz-out = '" + o.rtz_out +
                     "': the file exists (give --force to overwrite it)");
  if (!o.rtz_out.empty() && in_uri.kind == io::NmeaUri::Kind::file &&
      std::filesystem::exists(o.rtz_out) && std::filesystem::equivalent(o.rtz_out, in_uri.path))
    throw UsageError("--rtz-out = '" + o.rtz_out + "': is the input file");
  std::unique_ptr<io::NmeaInput> in = io::open_nmea_input(in_uri, "--nmea-in");
  std::unique_ptr<io::NmeaOutput> out = io::open_nmea_output(out_uri, "--nmea-out", o.force);
  // A live input is read on while the planner works; a recording plans in step (repeatable).
  options.background_plans = !recorded;
  helm::Helm h(std::move(sc), options);

  g_stop = false;
  std::signal(SIGINT, helm_on_signal);
  std::signal(SIGTERM, helm_on_signal);

  // The clock: a recorded stream runs on its sentences' own times (RMC), as fast as it can with
  // --fast, else paced to the wall clock from its first time; a live stream runs on UTC now.
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<double> first_sentence_time;
  std::optional<double> now;
  const auto emit = [&](const helm::HelmOutput& r) {
    for (const std::string& s : r.sentences) out->write(s);
    if (r.rtz && !o.rtz_out.empty()) write_rtz(o.rtz_out, *r.rtz);
    out->flush();
  };
  std::string line;
  while (!g_stop) {
    const io::NmeaInput::Result r = in->read(&line, 0.25);
    if (r == io::NmeaInput::Result::end) break;
    if (stream_clock) {
      if (r == io::NmeaInput::Result::line) {
        h.feed(line, now.value_or(0.0));
        now = h.sentence_time_unix_s();
        if (now && !first_sentence_time) first_sentence_time = now;
        if (now && recorded && !o.fast) {
          const double ahead =
              (*now - *first_sentence_time) -
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
          if (ahead > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
        }
      }
    } else {
      now = wall_unix_s();
      if (r == io::NmeaInput::Result::line) h.feed(line, *now);
    }
    if (now) emit(h.step(*now));
  }
  if (now) {
    emit(h.step(*now));
    emit(h.finish(*now));
  }
  out->flush();
  std::cerr << "dqsd helm: " << h.status_text() << "\n  in: " << in->describe()
            << "\n  out: " << out->describe() << "\n";
  if (!h.route()) {
    std::cerr << "dqsd helm: no route was found";
    if (const auto& p = h.last_plan()) {
      std::cerr << " (" << plan::to_string(p->status) << ")";
      for (const auto& d : p->diagnostics) std::cerr << "; " << d;
    } else {
      std::cerr << " (no fix to plan from)";
    }
    std::cerr << "\n";
    return kNoRoute;
  }
  return kDone;
}

}  // namespace

Action add_helm_command(CLI::App& app) {
  auto o = std::make_shared<HelmCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "helm", "Plan and replan from NMEA 0183 own-ship and AIS sentences; steer an autopilot");
  cmd->add_option("scenario", o->scenario, "Scenario file (YAML): chart, own ship, goal, options")
      ->required();
  cmd->add_option("--nmea-in", o->nmea_in,
                  "Input: a file, '-', tcp://HOST:PORT, tcp-listen://HOST:PORT or udp://HOST:PORT")
      ->required();
  cmd->add_option("--nmea-out", o->nmea_out,
                  "Output: a file (refused if it exists, unless --force), '-', tcp://, "
                  "tcp-listen:// or udp://")
      ->required();
  cmd->add_flag("--fast", o->fast,
                "With a file input: run on the sentences' own times as fast as possible, exit at "
                "its end");
  cmd->add_option("--replan-s", o->replan_s, "Replan every this many seconds")
      ->capture_default_str();
  cmd->add_option("--deadline-s", o->deadline_s, "Wall-clock deadline of a replan, s")
      ->capture_default_str();
  cmd->add_option("--first-deadline-s", o->first_deadline_s,
                  "Deadline of the first plan, s (default: the scenario's planner.time_s)");
  cmd->add_option("--iterations", o->iterations,
                  "Iteration budget of every plan instead of the deadlines (repeatable)");
  cmd->add_option("--seed", o->seed, "Random seed (default: the scenario's)");
  cmd->add_option("--stale-fix-s", o->stale_fix_s,
                  "A fix older than this is stale: alarm, hold the route")
      ->capture_default_str();
  cmd->add_option("--ais-lost-s", o->ais_lost_s,
                  "Alarm when no AIS sentence came for this long, s (0: never)")
      ->capture_default_str();
  cmd->add_option("--status-s", o->status_s, "A status TXT (the counts) this often, s (0: never)")
      ->capture_default_str();
  cmd->add_option("--output-s", o->output_s, "Steering sentences at most this often, s")
      ->capture_default_str();
  cmd->add_option("--lookahead-m", o->lookahead_m,
                  "Line-of-sight lookahead for the heading to steer, m (0: two ship lengths)")
      ->capture_default_str();
  cmd->add_option("--arrival-m", o->arrival_m,
                  "Arrival circle of a waypoint, m (0: one ship length)")
      ->capture_default_str();
  cmd->add_option("--talker", o->talker, "Talker of the sentences written")->capture_default_str();
  cmd->add_option("--ais-range-nm", o->ais_range_nm,
                  "Keep AIS targets within this distance of the line from the ship to the goal")
      ->capture_default_str();
  cmd->add_option("--ais-max-age-s", o->ais_max_age_s, "Leave out AIS reports older than this, s")
      ->capture_default_str();
  cmd->add_option("--rtz-out", o->rtz_out,
                  "Write the route as RTZ here whenever it changes (refused if it exists, unless "
                  "--force)");
  cmd->add_flag("--force", o->force, "Overwrite an existing --nmea-out or --rtz-out file");
  cmd->add_option("--clock", o->clock,
                  "wall (a live input's default: UTC now) or stream (the sentences' own times, "
                  "e.g. from a simulator running faster than real time)");
  return [o] { return run(*o); };
}

}  // namespace dqsd::cli
