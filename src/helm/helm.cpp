// The helm loop (include/dqsd/helm/helm.hpp): own-ship fix, targets, the active leg and the
// replan schedule, driven by the lines fed and the times given.
//
// Geometry is in the scenario's local frame W (x north, y east; world/geo.hpp: an azimuthal
// equidistant projection whose scale and azimuths are true to about 1e-5 within 50 km of its
// origin, so bearings and distances measured in W are those on WGS 84 to better than 0.001° and
// 1e-5 of the distance there). Legs are straight lines in W: within that accuracy the rhumb line
// RTZ writes (geometryType Loxodrome) on the few-nm legs the planner makes.
#include "dqsd/helm/helm.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <future>
#include <sstream>
#include <stdexcept>

#include "dqsd/colregs/encounters.hpp"
#include "dqsd/io/route_rtz.hpp"
#include "dqsd/plan/sail.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/world.hpp"

namespace dqsd::helm {

const char* to_string(Alarm a) {
  switch (a) {
    case Alarm::no_route:
      return "no route";
    case Alarm::goal_unreachable:
      return "goal unreachable";
    case Alarm::stale_fix:
      return "stale fix";
    case Alarm::ais_lost:
      return "AIS lost";
  }
  return "?";
}

namespace {

/// TXT text identifiers.
constexpr int kTextStatus = 1, kTextRoute = 2, kTextAlarm = 3;

double bearing_deg(const Eigen::Vector2d& d_W) {
  double b = units::to_deg(std::atan2(d_W.y(), d_W.x()));  // from north, clockwise
  if (b < 0.0) b += 360.0;
  return b;
}

void check_positive(double v, const char* name, bool zero_ok) {
  if (!std::isfinite(v) || v < 0.0 || (!zero_ok && v == 0.0))
    throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) + ": must be " +
                                (zero_ok ? ">= 0" : "> 0"));
}

/// Whether two routes are the same from here on: every waypoint after the new route's first
/// (the ship's position when it was planned) is within a metre of the old route's last ones.
bool same_route(const std::vector<Eigen::Vector2d>& old_wp,
                const std::vector<Eigen::Vector2d>& new_wp) {
  if (new_wp.size() < 2 || old_wp.size() < new_wp.size() - 1) return false;
  const std::size_t offset = old_wp.size() - (new_wp.size() - 1);
  if (offset == 0) return false;
  for (std::size_t i = 1; i < new_wp.size(); ++i) {
    if ((new_wp[i] - old_wp[offset + i - 1]).norm() > 1.0) return false;
  }
  return true;
}

}  // namespace

Helm::Helm(plan::Problem scenario, HelmOptions options)
    : scenario_(std::move(scenario)), o_(std::move(options)) {
  check_positive(o_.replan_s, "replan_s", false);
  check_positive(o_.deadline_s, "deadline_s", false);
  check_positive(o_.first_deadline_s, "first_deadline_s", false);
  check_positive(o_.stale_fix_s, "stale_fix_s", false);
  check_positive(o_.ais_lost_s, "ais_lost_s", true);
  check_positive(o_.output_s, "output_s", true);
  check_positive(o_.status_s, "status_s", true);
  check_positive(o_.alarm_repeat_s, "alarm_repeat_s", false);
  check_positive(o_.lookahead_m, "lookahead_m", true);
  check_positive(o_.arrival_m, "arrival_m", true);
  const std::string& t = o_.talker;
  if (t.size() != 2 || !std::isupper(static_cast<unsigned char>(t[0])) ||
      !std::isupper(static_cast<unsigned char>(t[1])))
    throw std::invalid_argument("talker = '" + t + "': must be two upper-case letters");
  const double length = scenario_.own.ship.particulars.length_m;
  if (o_.lookahead_m == 0.0) o_.lookahead_m = 2.0 * length;
  if (o_.arrival_m == 0.0) o_.arrival_m = length;
  if (!o_.ais.own_mmsi) o_.ais.own_mmsi = scenario_.own.mmsi;
}

double Helm::time_of_day(double unix_s) const {
  return unix_s - 86400.0 * std::floor(unix_s / 86400.0);
}

void Helm::feed(std::string_view line, double receive_unix_s) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' '))
    line.remove_suffix(1);
  if (line.empty() || line.front() == '#') return;  // blank lines and comments of a recording
  ++counts_.lines;
  const io::NmeaParsed p = io::parse_nmea(line);
  if (p.status == io::NmeaStatus::malformed) {
    ++counts_.malformed;
    return;
  }
  if (p.status == io::NmeaStatus::bad_checksum) {
    ++counts_.bad_checksum;
    return;
  }
  const io::NmeaSentence& s = p.sentence;
  if (s.start == '!' && (s.formatter == "VDM" || s.formatter == "VDO")) {
    ++counts_.ais;
    ais_.feed(line, receive_unix_s);
    last_ais_unix_s_ = receive_unix_s;
    ais_since_check_ = true;
    return;
  }
  io::OwnShipReport r;
  switch (io::decode_own_ship(s, &r)) {
    case io::OwnShipDecode::unknown:
      ++counts_.unknown;
      return;
    case io::OwnShipDecode::malformed:
      ++counts_.malformed;
      return;
    case io::OwnShipDecode::decoded:
      ++counts_.own_ship;
      own_ship(r);
      return;
  }
}

void Helm::own_ship(const io::OwnShipReport& r) {
  std::optional<double> t;
  if (r.date_unix_s) date_unix_s_ = r.date_unix_s;
  if (r.time_of_day_s && date_unix_s_) {
    t = *date_unix_s_ + *r.time_of_day_s;
    // GGA has no date: a time of day just after midnight belongs to the next day.
    if (!r.date_unix_s && sentence_time_ && *t < *sentence_time_ - 43200.0) *t += 86400.0;
    if (!sentence_time_ || *t > *sentence_time_) sentence_time_ = t;
  }
  if (!r.valid) return;  // a receiver without a fix, a heading sensor out: nothing to take
  if (r.lat_deg && r.lon_deg && t) {
    Fix f;
    f.t_unix_s = *t;
    f.geo = {*r.lat_deg, *r.lon_deg};
    f.p_W = scenario_.projection.to_local(f.geo);
    if (!fix_ || f.t_unix_s >= fix_->t_unix_s) fix_ = f;
    ++counts_.fixes;
  }
  if (r.sog_kn) sog_mps_ = *r.sog_kn * units::kKnot_mps;
  if (r.cog_deg && r.sog_kn && *r.sog_kn > 0.0) cog_rad_ = units::deg(*r.cog_deg);
  if (r.heading_deg) heading_rad_ = units::deg(*r.heading_deg);
  if (r.rot_deg_per_min) rot_radps_ = units::deg(*r.rot_deg_per_min) / 60.0;
  if (r.rudder_deg) rudder_rad_ = units::deg(*r.rudder_deg);
}

std::vector<world::TargetShip> Helm::traffic(double t_unix_s, const Eigen::Vector2d& own_W,
                                             std::vector<std::string>* keys) {
  const double t0 = t0_unix_s_.value_or(t_unix_s);
  const double since_t0 = t_unix_s - t0;
  std::vector<world::TargetShip> out;
  // The scenario's own targets: on its clock (its time:, else the first fix), dead-reckoned.
  const double scenario_t0 = scenario_.time_unix_s.value_or(t0);
  for (const world::TargetShip& t : scenario_.targets) {
    const world::TargetPose pose = t.at(t_unix_s - scenario_t0);
    world::TargetShip now = t;
    now.waypoints_W.clear();
    now.track.clear();
    now.course_rad = pose.psi_rad;
    now.speed_mps = pose.speed_mps;
    const Eigen::Vector2d v(std::cos(pose.psi_rad), std::sin(pose.psi_rad));
    now.start_W = pose.p_W - pose.speed_mps * since_t0 * v;
    out.push_back(std::move(now));
    if (keys) keys->push_back("scenario:" + t.id);
  }
  // AIS, dead-reckoned to now and projected back to the planner's t = 0 (replan's convention).
  io::AisTargetOptions ao = o_.ais;
  ao.planning_time_unix_s = t_unix_s;
  io::AisTargetCounts counts;
  std::vector<std::uint32_t> mmsis;
  std::vector<world::TargetShip> ais =
      ais_.targets(scenario_.projection, own_W, scenario_.goal.p_W, ao, &counts, &mmsis);
  counts_.ais_dropped = ais_.position_jumps() + counts.too_fast;
  for (std::size_t i = 0; i < ais.size(); ++i) {
    world::TargetShip& t = ais[i];
    t.start_W -=
        t.speed_mps * since_t0 * Eigen::Vector2d(std::cos(t.course_rad), std::sin(t.course_rad));
    out.push_back(std::move(t));
    if (keys) keys->push_back("mmsi:" + std::to_string(mmsis[i]));
  }
  return out;
}

motion::ShipState Helm::own_state(double t_unix_s) const {
  motion::ShipState s;
  s.t_s = t_unix_s - t0_unix_s_.value_or(t_unix_s);
  s.x_W_m = fix_->p_W.x();
  s.y_W_m = fix_->p_W.y();
  s.psi_rad = heading_rad_ ? *heading_rad_ : cog_rad_ ? *cog_rad_ : scenario_.own.heading_rad;
  s.u_mps = sog_mps_.value_or(scenario_.own.speed_mps);
  s.r_radps = rot_radps_.value_or(0.0);
  s.delta_rad = rudder_rad_.value_or(0.0);
  return s;
}

bool Helm::new_risk() {
  // A risk: the straight-line CPA (colregs::closest_approach) ahead within the scenario's risk
  // limits (colregs.risk_dcpa_nm, risk_tcpa_min), the own ship on her course and speed over
  // ground now. New: not a risk at the check before.
  const double t = fix_->t_unix_s;
  std::vector<std::string> keys;
  const std::vector<world::TargetShip> targets = traffic(t, fix_->p_W, &keys);
  const double course = cog_rad_ ? *cog_rad_ : heading_rad_.value_or(scenario_.own.heading_rad);
  const Eigen::Vector2d v_own = sog_mps_.value_or(scenario_.own.speed_mps) *
                                Eigen::Vector2d(std::cos(course), std::sin(course));
  const colregs::ColregsOptions& c = scenario_.colregs;
  std::set<std::string> now;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const world::TargetPose pose = targets[i].at(t - t0_unix_s_.value_or(t));
    const colregs::Cpa cpa =
        colregs::closest_approach(fix_->p_W, v_own, pose.p_W, colregs::velocity_W(pose));
    if (cpa.tcpa_s >= 0.0 && cpa.tcpa_s <= c.risk_tcpa_s && cpa.dcpa_m <= c.risk_dcpa_m)
      now.insert(keys[i]);
  }
  bool fresh = false;
  for (const std::string& k : now) fresh = fresh || risks_.count(k) == 0;
  risks_ = std::move(now);
  return fresh;
}

void Helm::set_alarm(Alarm a, bool active, double now_unix_s, const std::string& detail,
                     HelmOutput* out) {
  const bool was = active_.count(a) > 0;
  if (active == was) return;
  const std::string what = to_string(a);
  if (active) {
    active_[a] = now_unix_s;
    ++counts_.alarms_raised;
  } else {
    active_.erase(a);
  }
  out->sentences.push_back(
      io::format_alr(o_.talker, time_of_day(now_unix_s), static_cast<int>(a), active, false, what));
  for (std::string& s : io::format_txt(
           o_.talker, kTextAlarm,
           (active ? "alarm: " : "cleared: ") + what + (detail.empty() ? "" : ": " + detail)))
    out->sentences.push_back(std::move(s));
}

/// What a plan gives back: its result, and for the first plan the planner and the RTZ chart; or
/// why the fix or the traffic made no planning problem.
struct Helm::Outcome {
  plan::PlanResult result;
  std::unique_ptr<plan::Planner> planner;
  std::unique_ptr<world::World> world;
  std::optional<std::string> refused;
};

struct Helm::Job {
  std::future<Outcome> outcome;
};

void Helm::run_plan(double now_unix_s, bool for_risk, HelmOutput* out) {
  last_plan_unix_s_ = now_unix_s;
  ++counts_.plans;
  if (for_risk) ++counts_.risk_replans;
  const double t = fix_->t_unix_s;
  // The work, on copies: in the background only the planner itself is shared, and nothing else
  // touches it until the plan is adopted.
  std::function<Outcome()> work;
  if (!planner_) {
    // The first plan: from the fix, on a clock whose t = 0 is the fix's time.
    t0_unix_s_ = t;
    plan::Problem sc = scenario_;
    sc.own.start_W = fix_->p_W;
    sc.own.heading_rad = own_state(t).psi_rad;
    sc.targets = traffic(t, fix_->p_W);
    sc.time_unix_s = t;
    // The risks this plan is given are not new; one heard while it is in flight will be.
    (void)new_risk();
    work = [sc = std::move(sc), deadline = o_.first_deadline_s]() mutable {
      Outcome o;
      try {
        o.planner = std::make_unique<plan::Planner>(std::move(sc));
        o.result = o.planner->plan(deadline);
        o.world = std::make_unique<world::World>(o.planner->scenario());
      } catch (const std::invalid_argument& e) {
        o.planner.reset();
        o.refused = e.what();
      }
      return o;
    };
  } else {
    work = [p = planner_.get(), own = own_state(t), traffic = traffic(t, fix_->p_W),
            deadline = o_.deadline_s]() mutable {
      Outcome o;
      try {
        o.result = p->replan(own, std::move(traffic), deadline);
      } catch (const std::invalid_argument& e) {
        o.refused = e.what();
      }
      return o;
    };
  }
  if (o_.background_plans) {
    job_ = std::make_unique<Job>();
    job_->outcome = std::async(std::launch::async, std::move(work));
  } else {
    finish_plan(work(), now_unix_s, out);
  }
}

void ReplanTimes::add(double seconds) {
  const double ms = std::max(0.0, seconds * 1e3);
  // Bin b holds (b - 1, b] ms; a nanosecond's slack keeps 0.051 s (not exact in binary) in 51.
  const int bin = ms >= kBins - 1 ? kBins - 1 : static_cast<int>(std::ceil(ms - 1e-6));
  ++per_ms[static_cast<std::size_t>(bin)];
  ++count;
  max_s = std::max(max_s, seconds);
}

double ReplanTimes::quantile_s(double q) const {
  if (count == 0) return 0.0;
  const long rank = std::max(1L, static_cast<long>(std::ceil(q * static_cast<double>(count))));
  long seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += per_ms[static_cast<std::size_t>(b)];
    if (seen >= rank) return b == kBins - 1 ? max_s : std::min(1e-3 * b, max_s);
  }
  return max_s;
}

void Helm::finish_plan(Outcome o, double now_unix_s, HelmOutput* out) {
  if (planner_ && !o.refused) counts_.replan_times.add(o.result.planning_time_s);
  if (o.planner) planner_ = std::move(o.planner);
  if (o.world) rtz_world_ = std::move(o.world);
  if (!planner_) t0_unix_s_.reset();  // the first plan was refused: the next fix starts again
  plan::PlanResult r = std::move(o.result);
  if (o.refused) {
    // The fix or the traffic made no planning problem (the fix on land, a target on the own
    // ship): no route this time; the next period tries again.
    r = plan::PlanResult();
    r.status = plan::PlanStatus::no_solution;
    r.diagnostics.push_back(*o.refused);
  }
  adopt(r, now_unix_s, out);
}

Helm::~Helm() {
  if (job_ && job_->outcome.valid()) job_->outcome.wait();  // the planner outlives its work
}

HelmOutput Helm::wait_for_plan(double now_unix_s) {
  HelmOutput out;
  if (job_) {
    Outcome o = job_->outcome.get();
    job_.reset();
    finish_plan(std::move(o), now_unix_s, &out);
  }
  counts_.sentences_written += static_cast<long>(out.sentences.size());
  return out;
}

void Helm::adopt(const plan::PlanResult& r, double now_unix_s, HelmOutput* out) {
  const double length = scenario_.own.ship.particulars.length_m;
  std::vector<Eigen::Vector2d> wp;
  if (r.has_route()) {
    wp = r.waypoints_W.size() >= 2 ? r.waypoints_W : plan::route_waypoints(r.trajectory, length);
  }
  if (wp.size() >= 2) {
    set_alarm(Alarm::no_route, false, now_unix_s, "", out);
    set_alarm(Alarm::goal_unreachable, false, now_unix_s, "", out);
    if (!route_ || !same_route(route_->waypoints_W, wp)) {
      ActiveRoute a;
      a.number = route_ ? route_->number + 1 : 1;
      a.waypoints_W = wp;
      route_ = a;
      ++counts_.route_changes;
      if (rtz_world_ && !r.trajectory.empty()) {
        io::RtzOptions ro;
        ro.route_name = scenario_.name + " route " + std::to_string(a.number);
        ro.vessel_name = scenario_.own.ship.particulars.name;
        ro.vessel_mmsi = scenario_.own.mmsi;
        ro.departure_unix_s = t0_unix_s_.value_or(now_unix_s) + r.trajectory.front().state.t_s;
        out->rtz = io::route_rtz(*rtz_world_, r.trajectory, ro);
      }
      double len = 0.0;
      for (std::size_t i = 1; i < wp.size(); ++i) len += (wp[i] - wp[i - 1]).norm();
      char buf[160];
      std::snprintf(buf, sizeof buf, "route %d: %zu waypoints, %.1f nm", a.number, wp.size(),
                    len / units::kNauticalMile_m);
      for (std::string& s : io::format_txt(o_.talker, kTextRoute, buf))
        out->sentences.push_back(std::move(s));
    }
  } else {
    ++counts_.failed_plans;
    std::string why = plan::to_string(r.status);
    if (!r.diagnostics.empty()) why += ": " + r.diagnostics.front();
    if (r.status == plan::PlanStatus::unreachable) {
      set_alarm(Alarm::goal_unreachable, true, now_unix_s, why, out);
    } else if (!route_) {
      set_alarm(Alarm::no_route, true, now_unix_s, why, out);
    }
    if (route_) {
      for (std::string& s : io::format_txt(o_.talker, kTextRoute,
                                           "replan " + std::string(plan::to_string(r.status)) +
                                               ": holding route " + std::to_string(route_->number)))
        out->sentences.push_back(std::move(s));
    }
  }
  last_plan_ = r;
}

void Helm::steering(bool valid, HelmOutput* out) {
  ActiveRoute& a = *route_;
  const std::vector<Eigen::Vector2d>& wp = a.waypoints_W;
  const Eigen::Vector2d p = fix_->p_W;
  // The active leg's destination: the next waypoint whose arrival circle the ship has not
  // entered and whose perpendicular she has not passed (the last waypoint stays the destination).
  auto passed = [&](std::size_t i) {
    const Eigen::Vector2d d = wp[i] - wp[i - 1];
    const double len = d.norm();
    const double along = len > 0.0 ? (p - wp[i - 1]).dot(d) / len : 0.0;
    return (p - wp[i]).norm() <= o_.arrival_m || along >= len;
  };
  while (a.leg + 1 < wp.size() && passed(a.leg)) ++a.leg;
  const Eigen::Vector2d origin = wp[a.leg - 1], dest = wp[a.leg];
  const Eigen::Vector2d d = dest - origin;
  const double len = d.norm();
  const Eigen::Vector2d t_hat = len > 0.0 ? Eigen::Vector2d(d / len) : Eigen::Vector2d(1.0, 0.0);
  // Cross-track error, + to starboard of the leg: e = -(x - x_k) sin α + (y - y_k) cos α with α
  // the leg's course (Fossen 2011, Handbook of Marine Craft Hydrodynamics and Motion Control,
  // eq. 10.58, in NED); the heading to steer is line-of-sight guidance χ_d = α + atan(-e / Δ)
  // (ibid. eq. 10.73) with the lookahead Δ (the project's 2 L, as motion/track_keeping).
  const Eigen::Vector2d n_hat(-t_hat.y(), t_hat.x());
  const double e = (p - origin).dot(n_hat);
  const double alpha = std::atan2(t_hat.y(), t_hat.x());
  const double chi_d = alpha + std::atan2(-e, o_.lookahead_m);
  const Eigen::Vector2d to_dest = dest - p;
  io::LegSteering s;
  s.valid = valid;
  s.cross_track_nm = e / units::kNauticalMile_m;
  s.arrived = to_dest.norm() <= o_.arrival_m;
  s.perpendicular_passed = (p - origin).dot(t_hat) >= len;
  s.bearing_origin_to_destination_deg = bearing_deg(d);
  s.bearing_to_destination_deg = bearing_deg(to_dest);
  s.heading_to_steer_deg = units::to_deg(chi_d);
  s.range_nm = to_dest.norm() / units::kNauticalMile_m;
  // Velocity made good towards the destination: SOG cos(COG - bearing to it).
  const double course = cog_rad_ ? *cog_rad_ : heading_rad_.value_or(alpha);
  s.closing_speed_kn = sog_mps_.value_or(0.0) / units::kKnot_mps *
                       std::cos(course - std::atan2(to_dest.y(), to_dest.x()));
  char id[16];
  std::snprintf(id, sizeof id, "R%02dW%02zu", a.number % 100, a.leg - 1);
  s.origin_id = id;
  std::snprintf(id, sizeof id, "R%02dW%02zu", a.number % 100, a.leg);
  s.destination_id = id;
  s.destination = scenario_.projection.to_geo(dest);
  s.time_of_day_s = time_of_day(fix_->t_unix_s);
  out->sentences.push_back(io::format_apb(o_.talker, s));
  out->sentences.push_back(io::format_rmb(o_.talker, s));
  out->sentences.push_back(io::format_xte(o_.talker, s));
  out->sentences.push_back(io::format_bod(o_.talker, s));
  out->sentences.push_back(io::format_bwc(o_.talker, s));
}

HelmOutput Helm::step(double now) {
  HelmOutput out;
  if (!start_unix_s_) start_unix_s_ = now;
  // The fix: missing since the start, or older than stale_fix_s.
  const bool fresh = fix_ && now - fix_->t_unix_s <= o_.stale_fix_s;
  if (fresh) {
    set_alarm(Alarm::stale_fix, false, now, "", &out);
  } else if (fix_) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "last fix %.0f s old, holding route", now - fix_->t_unix_s);
    set_alarm(Alarm::stale_fix, true, now, buf, &out);
  } else if (now - *start_unix_s_ >= o_.stale_fix_s) {
    set_alarm(Alarm::stale_fix, true, now, "no fix received", &out);
  }
  if (o_.ais_lost_s > 0.0) {
    const double since = now - last_ais_unix_s_.value_or(*start_unix_s_);
    if (since > o_.ais_lost_s) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "no AIS sentence for %.0f s", since);
      set_alarm(Alarm::ais_lost, true, now, buf, &out);
    } else {
      set_alarm(Alarm::ais_lost, false, now, "", &out);
    }
  }
  if (job_ && job_->outcome.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    Outcome o = job_->outcome.get();
    job_.reset();
    finish_plan(std::move(o), now, &out);
  }
  if (fresh && !goal_reached_ && !job_) {
    if ((fix_->p_W - scenario_.goal.p_W).norm() <= scenario_.goal.radius_m) {
      goal_reached_ = true;
      for (std::string& s : io::format_txt(o_.talker, kTextRoute, "goal reached"))
        out.sentences.push_back(std::move(s));
    } else if (!planner_) {
      if (!last_plan_unix_s_ || now - *last_plan_unix_s_ >= o_.replan_s) run_plan(now, false, &out);
    } else if (now - *last_plan_unix_s_ >= o_.replan_s) {
      run_plan(now, false, &out);
      (void)new_risk();
      last_fix_used_unix_s_ = fix_->t_unix_s;
    } else if (ais_since_check_ || !last_fix_used_unix_s_ ||
               fix_->t_unix_s > *last_fix_used_unix_s_) {
      // A risk check on every new fix and after every AIS sentence.
      last_fix_used_unix_s_ = fix_->t_unix_s;
      ais_since_check_ = false;
      if (new_risk()) run_plan(now, true, &out);
    }
  }
  if (route_ && fix_ && (!last_output_unix_s_ || now - *last_output_unix_s_ >= o_.output_s)) {
    last_output_unix_s_ = now;
    steering(fresh, &out);
  }
  for (auto& [a, sent] : active_) {
    if (now - sent >= o_.alarm_repeat_s) {
      sent = now;
      out.sentences.push_back(io::format_alr(o_.talker, time_of_day(now), static_cast<int>(a), true,
                                             false, to_string(a)));
    }
  }
  if (o_.status_s > 0.0 && (!last_status_unix_s_ || now - *last_status_unix_s_ >= o_.status_s)) {
    last_status_unix_s_ = now;
    for (std::string& s : io::format_txt(o_.talker, kTextStatus, status_text()))
      out.sentences.push_back(std::move(s));
  }
  counts_.sentences_written += static_cast<long>(out.sentences.size());
  return out;
}

HelmOutput Helm::finish(double now_unix_s) {
  HelmOutput out = wait_for_plan(now_unix_s);
  counts_.sentences_written -= static_cast<long>(out.sentences.size());  // counted once, below
  for (std::string& s : io::format_txt(o_.talker, kTextStatus, "end: " + status_text()))
    out.sentences.push_back(std::move(s));
  counts_.sentences_written += static_cast<long>(out.sentences.size());
  return out;
}

std::string Helm::status_text() const {
  std::ostringstream o;
  const HelmCounts& c = counts_;
  o << "lines " << c.lines << ", own ship " << c.own_ship << " (fixes " << c.fixes << "), AIS "
    << c.ais << "; dropped: bad checksum " << c.bad_checksum << ", malformed " << c.malformed
    << ", unknown " << c.unknown << ", AIS beyond limits " << c.ais_dropped << "; plans " << c.plans
    << " (risk " << c.risk_replans << ", failed " << c.failed_plans << "), routes "
    << c.route_changes << ", alarms " << c.alarms_raised;
  const ReplanTimes& rt = c.replan_times;
  if (rt.count > 0) {
    o << "; replan time (ms) p50 " << std::lround(1e3 * rt.quantile_s(0.5)) << ", p99 "
      << std::lround(1e3 * rt.quantile_s(0.99)) << ", max " << std::lround(1e3 * rt.max_s);
  }
  return o.str();
}

}  // namespace dqsd::helm
