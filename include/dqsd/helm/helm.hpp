#pragma once
// The helm (issue #31, items 2 and 4): a route planner an autopilot talks to over NMEA 0183. It
// takes the own ship's sentences (RMC, GGA, VTG, HDT/THS, ROT, RSA) and AIS as they arrive,
// plans with plan::Planner on the first fix, replans on a period and at once on a new risk, and
// says what to steer on the active leg (APB, RMB, XTE, BOD, BWC), the route as RTZ when it
// changes, and alarms (ALR, TXT). No sockets and no clock here: the caller feeds lines and says
// what time it is (docs/cli.md, `dqsd helm`), so the whole helm runs in tests on recorded lines.
// Plans run in step() or, with HelmOptions::background_plans, in a thread of their own that only
// the planner is shared with; the Helm itself is used from one thread.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "dqsd/io/ais.hpp"
#include "dqsd/io/nmea.hpp"
#include "dqsd/plan/planner.hpp"
#include "dqsd/plan/problem.hpp"

namespace dqsd::world {
class World;
}

namespace dqsd::helm {

struct HelmOptions {
  double replan_s = 30.0;         ///< replan this often (helm clock)
  double deadline_s = 1.0;        ///< wall-clock deadline of a replan (unless iterations)
  double first_deadline_s = 5.0;  ///< wall-clock deadline of the first plan (unless iterations)
  double stale_fix_s = 10.0;      ///< a fix older than this is stale: hold the route, alarm
  double ais_lost_s = 120.0;      ///< no AIS sentence for this long: alarm (0: never)
  double output_s = 1.0;          ///< steering sentences at most this often
  double status_s = 60.0;         ///< a status TXT (the counts) this often (0: never)
  double alarm_repeat_s = 30.0;   ///< an active alarm's ALR is repeated this often
  double lookahead_m = 0.0;       ///< LOS lookahead for the heading to steer; 0: 2 L
  double arrival_m = 0.0;         ///< arrival circle of a waypoint; 0: 1 L
  std::string talker = "EC";      ///< talker of every sentence written (EC: ECDIS)
  io::AisTargetOptions ais;       ///< range and age of AIS targets (planning time: now)
  /// Plan in a thread of its own: step() starts a plan and a later step() adopts it, so that a
  /// live input is read on while the planner works. Off: step() returns when the plan is done
  /// (recordings: the same run every time).
  bool background_plans = false;
};

/// The helm's alarms, with their ALR numbers.
enum class Alarm { no_route = 1, goal_unreachable = 2, stale_fix = 3, ais_lost = 4 };
const char* to_string(Alarm a);

/// Wall-clock times of the replans (the first plan left out), in 1 ms bins up to 2 s and the
/// largest exactly: fixed memory however long the helm runs.
struct ReplanTimes {
  static constexpr int kBins = 2001;  ///< 0 ... 2000 ms; the last bin also holds longer ones
  std::array<long, kBins> per_ms{};
  long count = 0;
  double max_s = 0.0;
  void add(double seconds);
  /// The nearest-rank quantile q of the times, s (to the bin's upper edge); 0 without any.
  double quantile_s(double q) const;
};

/// What the helm has seen and done, counted.
struct HelmCounts {
  long lines = 0;          ///< non-empty lines fed
  long own_ship = 0;       ///< own-ship sentences decoded (all of RMC ... RSA)
  long fixes = 0;          ///< of them, valid position fixes (RMC A, GGA quality > 0)
  long ais = 0;            ///< AIS sentences with a good checksum (to the AIS decoder)
  long bad_checksum = 0;   ///< dropped: the checksum does not match
  long malformed = 0;      ///< dropped: not a sentence, or a known one whose fields do not parse
  long unknown = 0;        ///< dropped: a well-formed sentence the helm does not use
  long plans = 0;          ///< plans and replans run
  long risk_replans = 0;   ///< of them, at once for a new risk
  long failed_plans = 0;   ///< of them, without a route (the previous route held)
  long route_changes = 0;  ///< routes adopted that differ from the one before
  long alarms_raised = 0;  ///< alarm activations
  long sentences_written = 0;
  long ais_dropped = 0;  ///< AIS reports beyond physical limits (too fast, position jumps)
  ReplanTimes replan_times;
};

/// What one step writes.
struct HelmOutput {
  std::vector<std::string> sentences;  ///< complete sentences, without CR/LF
  std::optional<std::string> rtz;      ///< the route as RTZ, when it changed
};

/// The active route, for tests and status: waypoints (W frame) and the leg being sailed.
struct ActiveRoute {
  int number = 0;  ///< 1 for the first route, +1 for every change
  std::vector<Eigen::Vector2d> waypoints_W;
  std::size_t leg = 1;  ///< the destination waypoint's index
};

class Helm {
 public:
  /// The scenario gives the chart, the own ship, the goal and the options; its targets (if any)
  /// are taken at its `time:` (else at the first fix) and dead-reckoned; AIS adds to them.
  /// Invalid options: std::invalid_argument naming them.
  Helm(plan::Problem scenario, HelmOptions options);
  ~Helm();
  Helm(const Helm&) = delete;
  Helm& operator=(const Helm&) = delete;

  /// Takes one received line (receive_unix_s: when it arrived, for AIS without a tag block).
  void feed(std::string_view line, double receive_unix_s);
  /// The time of the latest own-ship sentence that carries one (RMC, GGA; RMC's date needed),
  /// Unix s: the clock of a recorded stream.
  std::optional<double> sentence_time_unix_s() const { return sentence_time_; }
  /// Does what is due at `now_unix_s`: a finished background plan adopted; the first plan, a
  /// replan (period or new risk; none while one is in flight); the fix's and AIS's alarms, the
  /// steering sentences, a status TXT.
  HelmOutput step(double now_unix_s);
  /// The counts as one line of text (also what the status TXT says).
  std::string status_text() const;
  /// The sentences that end a run: a plan in flight adopted, then the status TXT.
  HelmOutput finish(double now_unix_s);
  /// Waits for a plan in flight (background_plans) and adopts it; nothing if none.
  HelmOutput wait_for_plan(double now_unix_s);
  bool planning() const { return job_ != nullptr; }

  const HelmCounts& counts() const { return counts_; }
  const io::AisCounts& ais_counts() const { return ais_.counts(); }
  const std::optional<ActiveRoute>& route() const { return route_; }
  bool alarm_active(Alarm a) const { return active_.count(a) > 0; }
  /// The last plan's status and diagnostics (empty before the first).
  const std::optional<plan::PlanResult>& last_plan() const { return last_plan_; }

 private:
  struct Fix {
    double t_unix_s = 0.0;
    world::GeoPoint geo;
    Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  };
  void own_ship(const io::OwnShipReport& r);
  /// The targets at t_unix_s on the planner's clock (start_W where they were at t = 0), with a
  /// key each (AIS: the MMSI; the scenario's: its id) for the risk check.
  std::vector<world::TargetShip> traffic(double t_unix_s, const Eigen::Vector2d& own_W,
                                         std::vector<std::string>* keys = nullptr);
  motion::ShipState own_state(double now_unix_s) const;
  bool new_risk();
  struct Outcome;
  struct Job;
  void run_plan(double now_unix_s, bool for_risk, HelmOutput* out);
  void finish_plan(Outcome o, double now_unix_s, HelmOutput* out);
  void adopt(const plan::PlanResult& r, double now_unix_s, HelmOutput* out);
  void steering(bool valid, HelmOutput* out);
  void set_alarm(Alarm a, bool active, double now_unix_s, const std::string& detail,
                 HelmOutput* out);
  double time_of_day(double unix_s) const;

  plan::Problem scenario_;
  HelmOptions o_;
  io::AisTraffic ais_;
  std::unique_ptr<plan::Planner> planner_;
  std::optional<plan::PlanResult> last_plan_;
  std::optional<ActiveRoute> route_;
  HelmCounts counts_;

  std::optional<double> t0_unix_s_;  ///< the planner's t = 0
  std::optional<double> sentence_time_;
  std::optional<double> date_unix_s_;  ///< from the last RMC, for GGA's time of day
  std::optional<Fix> fix_;
  std::optional<double> sog_mps_, cog_rad_, heading_rad_, rot_radps_, rudder_rad_;
  std::optional<double> last_ais_unix_s_;
  std::optional<double> start_unix_s_;  ///< the first step's time
  std::optional<double> last_plan_unix_s_, last_output_unix_s_, last_status_unix_s_;
  std::optional<double> last_fix_used_unix_s_;  ///< the fix the last risk check used
  bool ais_since_check_ = false;                ///< AIS came after the last risk check
  std::set<std::string> risks_;                 ///< targets whose straight-line CPA is a risk
  std::map<Alarm, double> active_;              ///< active alarms and when their ALR was sent
  bool goal_reached_ = false;
  std::unique_ptr<world::World> rtz_world_;  ///< the chart for the RTZ writer
  /// A plan in flight (background_plans); declared last, so destroyed (and waited for) first,
  /// while the planner it uses still exists.
  std::unique_ptr<Job> job_;
};

}  // namespace dqsd::helm
