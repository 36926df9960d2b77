#pragma once
// The clock of one solve (internal to src/plan): the stage times for the diagnostics and the
// search budget (iterations or a deadline) that every stage of the anytime search stops by.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace dqsd::plan::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Where the time of one solve went, stage by stage, for the diagnostics (an integrator tuning a
/// deadline wants to know).
class StageClock {
 public:
  explicit StageClock(Clock::time_point t0) : t0_(t0) {}
  void done(const char* what) {
    const double now = seconds_since(t0_);
    stages_.emplace_back(what, now - last_);
    last_ = now;
  }
  std::string text() const {
    std::string times = "time (ms):";
    for (const auto& [what, t] : stages_)
      times += " " + std::string(what) + " " + std::to_string(std::lround(1e3 * t)) + ";";
    times.pop_back();
    return times;
  }

 private:
  Clock::time_point t0_;
  double last_ = 0.0;
  std::vector<std::pair<const char*, double>> stages_;
};

/// The anytime search's allowance: an iteration budget (the same route on any machine) or a
/// deadline. With a deadline every stage stops early enough to finish the candidate in hand:
/// sailing it and its exact re-check, whose cost is the longest re-check seen in this call
/// (`checked`). Without that reserve a replan on a large chart returned several hundred ms late
/// (receding_horizon_benchmark).
class SearchBudget {
 public:
  /// reserve_s: the longest re-check expected before one is seen in this call (e.g. that of the
  /// previous replan), so that the first stages already stop in time for it.
  SearchBudget(int iterations, double deadline_s, Clock::time_point t0, double reserve_s = 0.0)
      : budget_(iterations), deadline_s_(deadline_s), finish_s_(reserve_s), t0_(t0) {}
  /// OMPL's termination test: one iteration counted, or the deadline less the time to sail,
  /// screen and re-check the route of the path in hand (as stage_done).
  bool planner_done() { return budget_ > 0 ? ++count_ > budget_ : time_up(1.0, step_s()); }
  /// A shortcut screening (it counts as 200 iterations) within num/den of the budget or deadline.
  bool shortcuts_done(int num, int den) {
    if (budget_ > 0) {
      count_ += 200;
      return count_ > budget_ * num / den;
    }
    return time_up(static_cast<double>(num) / den, finish_s_);
  }
  /// A stage that is not counted in iterations (the guide's seed and its repairs, the standard
  /// alterations) within num/den of the deadline, keeping the reserve for the candidate in hand.
  /// With an iteration budget it never stops them (the routes stay those of the budget alone).
  /// Its next step sails and screens a route (screen_s, if known, else as long as a re-check) and
  /// may then re-check it; both are estimates (on a busy machine a step took up to twice its
  /// estimate, replan_latency_benchmark), so twice their sum is kept back.
  bool stage_done(int num, int den) const {
    return budget_ <= 0 && time_up(static_cast<double>(num) / den, step_s());
  }
  /// How long sailing and screening one route is expected to take (e.g. the replan's kept route).
  void expect_screen(double seconds) { screen_s_ = seconds; }
  /// Past the deadline less one re-check: a candidate's re-check would end late (deadline only).
  /// route_s: the candidate's duration, whose re-check is estimated at the longest rate seen (or
  /// expected, expect_rate) per second of route when that is longer.
  bool no_time_to_check(double route_s = 0.0) const {
    return budget_ <= 0 && time_up(1.0, std::max(finish_s_, std::max(rate_, rate0_) * route_s));
  }
  /// The re-check time per second of route expected before one is seen (the last calls').
  void expect_rate(double s_per_s) { rate0_ = s_per_s; }
  /// The longest re-check time per second of route sailed seen in this call (0: none seen).
  double check_rate() const { return rate_; }
  /// A re-check of a route of duration route_s took `seconds`: the reserve is the longest.
  void checked(double seconds, double route_s = 0.0) {
    finish_s_ = std::max(finish_s_, seconds);
    if (route_s > 0.0) rate_ = std::max(rate_, seconds / route_s);
  }

 private:
  double step_s() const {
    return 2.0 * (screen_s_ > 0.0 ? screen_s_ + finish_s_ : 2.0 * finish_s_);
  }
  bool time_up(double fraction, double reserve_s) const {
    return seconds_since(t0_) + reserve_s > fraction * deadline_s_;
  }
  int budget_, count_ = 0;
  double deadline_s_, finish_s_ = 0.0, rate_ = 0.0, rate0_ = 0.0, screen_s_ = 0.0;
  Clock::time_point t0_;
};

}  // namespace dqsd::plan::detail
