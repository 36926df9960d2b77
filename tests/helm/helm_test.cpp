// The helm loop (helm/helm.hpp) without sockets: a recorded head-on stream, a fix that goes stale
// or never comes, AIS that stops, a goal that cannot be reached, bad lines counted.
#include "dqsd/helm/helm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dqsd/helm/nmea_ship.hpp"
#include "dqsd/io/iso8601.hpp"
#include "dqsd/io/nmea.hpp"
#include "dqsd/io/scenario_file.hpp"
#include "dqsd/units.hpp"

namespace {

using dqsd::helm::Alarm;
using dqsd::helm::Helm;
using dqsd::helm::HelmOptions;
using dqsd::io::parse_nmea;

const std::string kData = std::string(DQSD_TEST_DATA) + "/helm";
const double kT0 = *dqsd::io::parse_iso8601_utc("2026-12-17T08:00:00Z");  // the recording's start
constexpr double kKnot = dqsd::units::kKnot_mps;
constexpr double kNm = dqsd::units::kNauticalMile_m;

dqsd::smooth::Problem head_on_scenario() {
  dqsd::smooth::Problem sc = dqsd::io::read_scenario(kData + "/head-on.yaml");
  sc.planner.iterations = 200;  // repeatable plans
  return sc;
}

/// Everything the helm wrote, with the helm-clock time of the step that wrote it.
struct Written {
  std::vector<std::pair<double, std::string>> sentences;
  std::vector<std::string> rtz;
  void add(double t, const dqsd::helm::HelmOutput& o) {
    for (const std::string& s : o.sentences) sentences.emplace_back(t, s);
    if (o.rtz) rtz.push_back(*o.rtz);
  }
  /// The sentences of one formatter, as parsed fields with their time.
  std::vector<std::pair<double, std::vector<std::string>>> of(const std::string& formatter) const {
    std::vector<std::pair<double, std::vector<std::string>>> v;
    for (const auto& [t, s] : sentences) {
      const auto p = parse_nmea(s);
      if (p.status == dqsd::io::NmeaStatus::ok && p.sentence.formatter == formatter)
        v.emplace_back(t, p.sentence.fields);
    }
    return v;
  }
};

/// Feeds lines as `dqsd helm --fast` does: the clock is the latest sentence time.
void run_lines(Helm& h, const std::vector<std::string>& lines, Written* w) {
  std::optional<double> now;
  for (const std::string& l : lines) {
    h.feed(l, now.value_or(0.0));
    now = h.sentence_time_unix_s();
    if (now) w->add(*now, h.step(*now));
  }
  if (now) w->add(*now, h.finish(*now));
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

/// Own-ship sentences for second t of a made-up passage: due north at 12 kn from 1.2 N 103.8 E.
std::vector<std::string> own_ship_at(int t, bool valid) {
  const double lat = 1.2 + 12.0 * kKnot * t / 110574.0;
  return {dqsd::io::format_rmc("GP", kT0 + t, valid, lat, 103.8, 12.0, 0.0),
          dqsd::io::format_hdt("HE", 0.0)};
}

double relative_deg(const std::string& heading_field) {
  double d = std::stod(heading_field);  // the course of the recording is 000
  if (d > 180.0) d -= 360.0;
  return d;
}

TEST(Helm, HeadOnStreamAltersToStarboardInTime) {
  HelmOptions o;
  o.replan_s = 300.0;  // so that the replan the risk asks for is not the periodic one
  Helm h(head_on_scenario(), o);
  Written w;
  run_lines(h, read_lines(kData + "/head-on.nmea"), &w);

  // Every line written is a sentence with a good checksum.
  ASSERT_GT(w.sentences.size(), 9000u);
  for (const auto& [t, s] : w.sentences)
    ASSERT_EQ(parse_nmea(s).status, dqsd::io::NmeaStatus::ok) << s;
  // The faults in the recording, counted (make_head_on.py): one bad checksum, one line that is no
  // sentence, two sentences the helm does not use; 175 AIS positions and 5 two-part statics.
  EXPECT_EQ(h.counts().bad_checksum, 1);
  EXPECT_EQ(h.counts().malformed, 1);
  EXPECT_EQ(h.counts().unknown, 2);
  EXPECT_EQ(h.counts().ais, 185);
  EXPECT_EQ(h.counts().fixes, 1801 + 181);
  EXPECT_EQ(h.ais_counts().decoded, 180);

  // The tanker is first heard at t = 60 s, 7.6 nm ahead, its straight-line CPA 100 m: a new risk,
  // and the helm replans at once, not at its next period (300 s).
  EXPECT_GE(h.counts().risk_replans, 1);
  double route2_t = -1.0;
  for (const auto& [t, f] : w.of("TXT")) {
    if (route2_t < 0.0 && f[2] == "02" && f[3].rfind("route 2:", 0) == 0) route2_t = t - kT0;
  }
  EXPECT_DOUBLE_EQ(route2_t, 60.0);
  EXPECT_GE(w.rtz.size(), 2u);
  // Every plan after the first is a replan whose time is kept (the status text reports them).
  EXPECT_EQ(h.counts().replan_times.count, h.counts().plans - 1);
  EXPECT_NE(h.status_text().find("replan time (ms) p50 "), std::string::npos) << h.status_text();

  // The heading to steer (APB field 13) alters to starboard of the 000° course before the CPA
  // (t = 1200 s), at a range where the rules expect it: with at least the scenario's
  // late_action_tcpa_s (480 s) to the CPA, i.e. 3.2 nm at the closing speed of 24 kn; and it
  // never goes to port of the course before the CPA.
  const auto range_nm = [](double t) { return (8.0 * kNm - 24.0 * kKnot * t) / kNm; };
  std::optional<double> first_starboard;
  for (const auto& [t_unix, f] : w.of("APB")) {
    const double t = t_unix - kT0;
    if (t >= 1200.0) break;
    const double rel = relative_deg(f[12]);
    EXPECT_GT(rel, -5.0) << "port at t = " << t;
    if (!first_starboard && rel >= 10.0) first_starboard = t;
  }
  ASSERT_TRUE(first_starboard.has_value());
  EXPECT_GE(*first_starboard, 60.0);  // not before the tanker was heard
  EXPECT_GE(range_nm(*first_starboard), 480.0 * 24.0 * kKnot / kNm);
  // Every APB's heading to steer is the line-of-sight law on its leg: the leg's course plus
  // atan(-e / 2 L), the XTE e (nm, L or R) as written.
  for (const auto& [t, f] : w.of("APB")) {
    const double e = std::stod(f[2]) * kNm * (f[3] == "L" ? 1.0 : -1.0);
    const double chi = std::stod(f[7]) + dqsd::units::to_deg(std::atan2(-e, 2.0 * 304.8));
    const double diff = std::remainder(chi - std::stod(f[12]), 360.0);
    ASSERT_NEAR(diff, 0.0, 0.2) << "t = " << t - kT0;
  }
}

// The replan-time histogram against the times sorted by hand: 1 ... 100 ms give p50 = 50 ms and
// p99 = 99 ms (nearest rank); a time beyond the last bin counts there and is the maximum.
TEST(ReplanTimes, QuantilesAreTheNearestRankOfTheTimes) {
  dqsd::helm::ReplanTimes rt;
  EXPECT_EQ(rt.quantile_s(0.5), 0.0);
  for (int ms = 100; ms >= 1; --ms) rt.add(1e-3 * ms);
  EXPECT_NEAR(rt.quantile_s(0.5), 0.050, 1e-12);
  EXPECT_NEAR(rt.quantile_s(0.99), 0.099, 1e-12);
  EXPECT_NEAR(rt.quantile_s(1.0), 0.100, 1e-12);
  rt.add(3.5);
  EXPECT_EQ(rt.count, 101);
  EXPECT_DOUBLE_EQ(rt.max_s, 3.5);
  EXPECT_DOUBLE_EQ(rt.quantile_s(1.0), 3.5);
  EXPECT_NEAR(rt.quantile_s(0.5), 0.051, 1e-12);  // rank 51 of 101
}

TEST(Helm, StaleFixHoldsTheRouteAndRaisesAnAlarm) {
  HelmOptions o;
  o.stale_fix_s = 10.0;
  o.replan_s = 15.0;
  o.ais_lost_s = 0.0;
  Helm h(head_on_scenario(), o);
  Written w;
  std::vector<std::string> lines;
  for (int t = 0; t <= 20; ++t)
    for (auto& s : own_ship_at(t, true)) lines.push_back(s);
  for (int t = 21; t <= 60; ++t)  // the receiver has lost its fix: RMC status V
    for (auto& s : own_ship_at(t, false)) lines.push_back(s);
  run_lines(h, lines, &w);
  ASSERT_TRUE(h.route().has_value());
  const int route = h.route()->number;
  const long plans = h.counts().plans;
  EXPECT_EQ(plans, 3);  // at t = 0, 15 and 30 s; none while the fix is stale
  EXPECT_TRUE(h.alarm_active(Alarm::stale_fix));
  // The alarm: ALR 003 active and unacknowledged once the fix (t = 20 s) was 10 s old.
  std::optional<double> raised;
  for (const auto& [t, f] : w.of("ALR"))
    if (!raised && f[1] == "003" && f[2] == "A") raised = t - kT0;
  ASSERT_TRUE(raised.has_value());
  EXPECT_GT(*raised, 30.0);
  EXPECT_LE(*raised, 31.0);
  // Held: no plan while stale, and the APBs say V (do not steer on them) from then on.
  for (const auto& [t, f] : w.of("APB")) EXPECT_EQ(f[0], (t - kT0 > 30.0) ? "V" : "A") << t - kT0;

  // The fix comes back: the alarm clears, the helm plans again.
  lines.clear();
  for (int t = 61; t <= 90; ++t)
    for (auto& s : own_ship_at(t, true)) lines.push_back(s);
  Written w2;
  run_lines(h, lines, &w2);
  EXPECT_FALSE(h.alarm_active(Alarm::stale_fix));
  bool cleared = false;
  for (const auto& [t, f] : w2.of("ALR")) cleared = cleared || (f[1] == "003" && f[2] == "V");
  EXPECT_TRUE(cleared);
  EXPECT_GT(h.counts().plans, plans);
  EXPECT_GE(h.route()->number, route);
  EXPECT_EQ(w2.of("APB").back().second[0], "A");
}

TEST(Helm, NoFixAtAllIsAnAlarmNotACrash) {
  HelmOptions o;
  o.stale_fix_s = 5.0;
  o.ais_lost_s = 0.0;
  Helm h(head_on_scenario(), o);
  Written w;
  std::vector<std::string> lines;
  for (int t = 0; t <= 20; ++t)
    for (auto& s : own_ship_at(t, false)) lines.push_back(s);
  run_lines(h, lines, &w);
  EXPECT_TRUE(h.alarm_active(Alarm::stale_fix));
  EXPECT_FALSE(h.route().has_value());
  EXPECT_EQ(h.counts().plans, 0);
  EXPECT_TRUE(w.of("APB").empty());
  bool said = false;
  for (const auto& [t, f] : w.of("TXT"))
    said = said || f[3].find("no fix received") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(Helm, AisThatStopsIsAnAlarm) {
  HelmOptions o;
  o.ais_lost_s = 30.0;
  Helm h(head_on_scenario(), o);
  Written w;
  std::vector<std::string> lines;
  for (int t = 0; t <= 40; ++t)
    for (auto& s : own_ship_at(t, true)) lines.push_back(s);
  run_lines(h, lines, &w);
  EXPECT_TRUE(h.alarm_active(Alarm::ais_lost));
  bool alr = false;
  for (const auto& [t, f] : w.of("ALR")) alr = alr || (f[1] == "004" && f[2] == "A");
  EXPECT_TRUE(alr);
  EXPECT_FALSE(h.alarm_active(Alarm::stale_fix));
}

TEST(Helm, AnUnreachableGoalIsAnAlarm) {
  // The goal lies in water enclosed by land (tests/data/closed-bay.yaml).
  dqsd::smooth::Problem sc =
      dqsd::io::read_scenario(std::string(DQSD_TEST_DATA) + "/closed-bay.yaml");
  sc.planner.iterations = 200;
  HelmOptions o;
  o.ais_lost_s = 0.0;
  Helm h(sc, o);
  Written w;
  run_lines(h,
            {dqsd::io::format_rmc("GP", kT0, true, 1.1914754, 103.9, 10.0, 0.0),
             dqsd::io::format_rmc("GP", kT0 + 1, true, 1.1915, 103.9, 10.0, 0.0)},
            &w);
  EXPECT_TRUE(h.alarm_active(Alarm::goal_unreachable));
  EXPECT_FALSE(h.route().has_value());
  bool alr = false;
  for (const auto& [t, f] : w.of("ALR")) alr = alr || (f[1] == "002" && f[2] == "A");
  EXPECT_TRUE(alr);
}

TEST(Helm, CorruptAndUnknownLinesAreCountedAndDropped) {
  HelmOptions o;
  Helm h(head_on_scenario(), o);
  h.feed("$GPHDT,74.20,T*35", 0.0);  // the checksum is 34
  h.feed("$GPHDT,74.20,T", 0.0);     // no checksum
  h.feed("\x01\x02 binary noise", 0.0);
  h.feed(dqsd::io::nmea_sentence("GPGSV", {"1", "1", "01", "05", "40", "083", "46"}), 0.0);
  h.feed("$GPHDT,abc,T*" + std::string("00"), 0.0);
  h.feed(dqsd::io::nmea_sentence("GPHDT", {"abc", "T"}), 0.0);
  h.feed("# a comment in a recording", 0.0);
  h.feed("", 0.0);
  EXPECT_EQ(h.counts().lines, 6);
  EXPECT_EQ(h.counts().bad_checksum, 2);  // 74.20 with 35, and abc with 00
  EXPECT_EQ(h.counts().malformed, 3);     // no checksum; noise; a heading of "abc"
  EXPECT_EQ(h.counts().unknown, 1);       // GSV
  EXPECT_EQ(
      h.counts().unknown + h.counts().malformed + h.counts().bad_checksum + h.counts().own_ship, 6);
  EXPECT_NE(h.status_text().find("bad checksum 2"), std::string::npos);
}

TEST(Helm, BadOptionsNameTheOption) {
  HelmOptions o;
  o.replan_s = 0.0;
  EXPECT_THROW(
      {
        try {
          Helm h(head_on_scenario(), o);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("replan_s = 0"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  HelmOptions t;
  t.talker = "ecdis";
  EXPECT_THROW(Helm(head_on_scenario(), t), std::invalid_argument);
}

}  // namespace

namespace {

// The whole loop in one process, without sockets: the helm steers the simulated ship
// (helm/nmea_ship.hpp) through the APBs it writes, and hears it and its traffic through the RMC,
// HDT, ROT and AIS sentences the ship writes (the AIS encoded apart from the decoder).
TEST(HelmLoop, HeadOnPassageSteeredOverNmea) {
  dqsd::smooth::Problem sc =
      dqsd::io::read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml");
  sc.planner.iterations = 200;
  dqsd::smooth::Problem helm_view = sc;
  helm_view.targets.clear();  // the helm knows the traffic only by AIS
  HelmOptions ho;
  ho.ais_lost_s = 0.0;
  Helm helm(helm_view, ho);
  dqsd::helm::NmeaShipOptions so;
  so.start_unix_s = kT0;
  dqsd::helm::NmeaShip ship(sc, so);
  long helm_lines = 0;
  while (!ship.finished()) {
    for (const std::string& l : ship.advance(1.0)) {
      helm.feed(l, ship.time_unix_s());
      const auto now = helm.sentence_time_unix_s();
      if (!now) continue;
      for (const std::string& s : helm.step(*now).sentences) {
        ++helm_lines;
        ship.feed(s);
      }
    }
  }
  const dqsd::helm::NmeaShipResult& r = ship.result();
  std::printf(
      "loop: %s at t = %.0f s, least distance %.0f m, XTE max %.0f m rms %.0f m, %ld APBs, "
      "%ld plans (%ld for a risk)\n",
      dqsd::helm::to_string(r.status), r.t_s, r.least_distance_m.value_or(-1.0), r.xte_max_m,
      r.xte_rms_m, r.apb, helm.counts().plans, helm.counts().risk_replans);
  EXPECT_EQ(r.status, dqsd::helm::NmeaShipStatus::reached_goal) << dqsd::helm::to_string(r.status);
  ASSERT_TRUE(r.least_distance_m.has_value());
  EXPECT_GE(*r.least_distance_m, 0.5 * kNm);  // issue #31's floor for the loop
  EXPECT_EQ(r.bad, 0);
  EXPECT_GT(r.apb, 1000);
  EXPECT_GT(r.xte, 1000);  // the cross-track error is reported, and kept small
  EXPECT_LT(r.xte_rms_m, 0.1 * kNm);
  EXPECT_EQ(helm.counts().bad_checksum + helm.counts().malformed + helm.counts().unknown, 0);
  EXPECT_GE(helm.counts().risk_replans, 1);
  EXPECT_GT(helm.ais_counts().by_type.at(1), 0);
  EXPECT_GT(helm.ais_counts().by_type.at(5), 0);
  EXPECT_GT(helm_lines, 0);
}

}  // namespace

namespace {

TEST(HelmLoop, TheShipNeverTrustsTheWire) {
  dqsd::smooth::Problem sc = head_on_scenario();
  dqsd::helm::NmeaShipOptions so;
  so.start_unix_s = kT0;
  dqsd::helm::NmeaShip ship(sc, so);
  ship.advance(10.0);
  // An APB whose heading to steer is no number, one with status V, an XTE of "far": counted,
  // never steered on, never thrown.
  ship.feed(dqsd::io::nmea_sentence("ECAPB", {"A", "A", "0.1", "L", "N", "V", "V", "30.0", "T",
                                              "W1", "30.0", "T", "abc", "T", "A"}));
  ship.feed(dqsd::io::nmea_sentence("ECAPB", {"V", "A", "0.1", "L", "N", "V", "V", "30.0", "T",
                                              "W1", "30.0", "T", "90.0", "T", "N"}));
  ship.feed(dqsd::io::nmea_sentence("ECXTE", {"A", "A", "far", "L", "N", "A"}));
  ship.feed("$ECAPB,A,A*00");
  EXPECT_EQ(ship.result().bad, 3);
  EXPECT_EQ(ship.result().apb, 0);
  EXPECT_EQ(ship.result().apb_invalid, 1);
  EXPECT_EQ(ship.result().xte, 0);
  // The heading ordered is still the start's: after a minute she is on 000° within a degree.
  ship.advance(60.0);
  const dqsd::motion::ShipState& s = ship.result().own_track.back();
  EXPECT_NEAR(std::remainder(s.psi_rad, 2 * dqsd::units::kPi), 0.0, dqsd::units::deg(1.0));
}

TEST(Helm, RandomBytesAreDroppedAndCounted) {
  // Lines of random printable and control characters, some with a '$' and a '*' in them: every
  // one lands in a count, none stops the helm (run under the sanitizers in CI).
  HelmOptions o;
  Helm h(head_on_scenario(), o);
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> ch(1, 126), len(1, 90);
  long fed = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string l;
    if (i % 3 == 0) l = "$GP";
    for (int k = len(rng); k > 0; --k) l.push_back(static_cast<char>(ch(rng)));
    if (i % 5 == 0) l += "*" + std::string(1, "0123456789ABCDEF"[i % 16]) + "7";
    h.feed(l, kT0);
    std::string_view trimmed(l);
    while (!trimmed.empty() &&
           (trimmed.back() == '\r' || trimmed.back() == '\n' || trimmed.back() == ' '))
      trimmed.remove_suffix(1);
    if (!trimmed.empty() && trimmed.front() != '#') ++fed;
    h.step(kT0 + i);
  }
  const auto& c = h.counts();
  EXPECT_EQ(c.lines, fed);
  EXPECT_EQ(c.bad_checksum + c.malformed + c.unknown + c.own_ship + c.ais, c.lines);
  EXPECT_GT(c.malformed, 2000);
}

}  // namespace

namespace {

TEST(Helm, PlansInTheBackgroundGiveTheRoutesOfPlansInStep) {
  // The same recording, planned in step and in a thread of its own (waited for after each step,
  // so that the run is repeatable): the same routes, the same plans.
  const std::vector<std::string> lines = read_lines(kData + "/head-on.nmea");
  HelmOptions o;
  o.replan_s = 60.0;
  Helm in_step(head_on_scenario(), o);
  Written a;
  run_lines(in_step, lines, &a);
  o.background_plans = true;
  Helm behind(head_on_scenario(), o);
  Written b;
  std::optional<double> now;
  for (const std::string& l : lines) {
    behind.feed(l, now.value_or(0.0));
    now = behind.sentence_time_unix_s();
    if (!now) continue;
    b.add(*now, behind.step(*now));
    if (behind.planning()) b.add(*now, behind.wait_for_plan(*now));
  }
  b.add(*now, behind.finish(*now));
  EXPECT_EQ(behind.counts().plans, in_step.counts().plans);
  EXPECT_EQ(behind.counts().risk_replans, in_step.counts().risk_replans);
  EXPECT_EQ(behind.counts().route_changes, in_step.counts().route_changes);
  ASSERT_EQ(b.rtz.size(), a.rtz.size());
  for (std::size_t i = 0; i < a.rtz.size(); ++i) EXPECT_EQ(b.rtz[i], a.rtz[i]) << "route " << i + 1;
  EXPECT_FALSE(behind.planning());
}

}  // namespace
