// The evaluation against a labelled corpus (issue #28, item 5): hand-built encounters, each a short
// scenario and an own route, with the verdict and the faults an officer of the watch would give,
// written from the rule text by an author who did not read the evaluation
// (tests/data/colregs_corpus/README.md). Every case is sailed with the corpus's motion model and
// evaluated; the situation, the verdict and the set of faults must agree with the labels.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dqsd/colregs/evaluation.hpp"

namespace dqsd::colregs {
namespace {

constexpr double NM = units::kNauticalMile_m;
constexpr double KN = units::kKnot_mps;
// The corpus's motion model (its README): turns at 0.5°/s, speed changes at 0.05 kn/s, 1 s steps.
constexpr double kTurnRate_radps = units::deg(0.5);
constexpr double kSpeedRate_mps2 = 0.05 * KN;
constexpr double kStep_s = 1.0;
constexpr double kSample_s = 5.0;  // the evaluation gets a state every 5 s, as a planned route

const char* const kCorpus = DQSD_TEST_DATA "/colregs_corpus/cases.yaml";
/// Rule 19's cases (restricted visibility), by a labeller of their own (the corpus README).
const char* const kFogCorpus = DQSD_TEST_DATA "/colregs_corpus/restricted_visibility.yaml";
/// Hard cases near the thresholds (a ship abeam at 1 nm, turning back toward the passage plan near
/// a stand-on ship, the route's first order), by a third labeller (the corpus README).
const char* const kHardCorpus = DQSD_TEST_DATA "/colregs_corpus/hard_cases.yaml";
/// What the own ship owes a ship she stands on for while and after giving way to another, and speed
/// regained after a hard turn, by a fourth labeller (the corpus README).
const char* const kMultiCorpus = DQSD_TEST_DATA "/colregs_corpus/multi_ship.yaml";
/// Rule 9 in narrow channels (a chart with channels, ships that can navigate only inside them), by
/// a fifth labeller (the corpus README).
const char* const kChannelCorpus = DQSD_TEST_DATA "/colregs_corpus/narrow_channel.yaml";
/// Rule 10 in traffic separation schemes (lanes, separation and inshore zones; the route's own
/// conduct labelled as `route`), by a sixth labeller (the corpus README).
const char* const kSchemeCorpus = DQSD_TEST_DATA "/colregs_corpus/traffic_separation.yaml";

struct Order {
  double t_s = 0.0, course_rad = 0.0, speed_mps = 0.0;
  int turn = 0;  // +1 starboard, -1 port, 0 the shorter way
};

Eigen::Vector2d point_nm(const YAML::Node& n) {
  return {n[0].as<double>() * NM, n[1].as<double>() * NM};
}

/// The own route of a case: the orders sailed with the motion model, a state every kSample_s.
Track sail(const YAML::Node& own, double duration_s) {
  std::vector<Order> orders;
  for (const YAML::Node& o : own["orders"]) {
    Order x;
    x.t_s = o["t_s"].as<double>();
    x.course_rad = units::deg(o["course_deg"].as<double>());
    x.speed_mps = o["speed_kn"].as<double>() * KN;
    if (o["turn"]) x.turn = o["turn"].as<std::string>() == "starboard" ? 1 : -1;
    orders.push_back(x);
  }
  Track out;
  motion::ShipState s;
  const Eigen::Vector2d p0 = point_nm(own["start_nm"]);
  s.x_W_m = p0.x();
  s.y_W_m = p0.y();
  s.psi_rad = orders.front().course_rad;
  s.u_mps = orders.front().speed_mps;
  Order active = orders.front();
  std::size_t next = 1;
  double to_turn = 0.0;  // the signed heading change still to make
  const long steps = std::lround(duration_s / kStep_s);
  const long every = std::lround(kSample_s / kStep_s);
  for (long i = 0; i <= steps; ++i) {
    s.t_s = static_cast<double>(i) * kStep_s;
    while (next < orders.size() && orders[next].t_s <= s.t_s + 1e-9) {
      active = orders[next++];
      const double d = wrap(active.course_rad - s.psi_rad);
      to_turn = active.turn > 0 && d < 0.0   ? d + 2.0 * units::kPi
                : active.turn < 0 && d > 0.0 ? d - 2.0 * units::kPi
                                             : d;
    }
    if (i % every == 0) out.push_back(s);
    // Euler step: position along the heading, then the heading and speed toward the order.
    s.x_W_m += kStep_s * s.u_mps * std::cos(s.psi_rad);
    s.y_W_m += kStep_s * s.u_mps * std::sin(s.psi_rad);
    const double dpsi = std::clamp(to_turn, -kTurnRate_radps * kStep_s, kTurnRate_radps * kStep_s);
    s.psi_rad = wrap(s.psi_rad + dpsi);
    to_turn -= dpsi;
    const double du = std::clamp(active.speed_mps - s.u_mps, -kSpeedRate_mps2 * kStep_s,
                                 kSpeedRate_mps2 * kStep_s);
    s.u_mps += du;
  }
  return out;
}

world::TargetShip target_of(const YAML::Node& t) {
  world::TargetShip x;
  x.id = t["id"].as<std::string>();
  x.start_W = point_nm(t["start_nm"]);
  x.course_rad = units::deg(t["course_deg"] ? t["course_deg"].as<double>() : 0.0);
  x.speed_mps = t["speed_kn"].as<double>() * KN;
  if (t["waypoints_nm"]) {
    x.waypoints_W.push_back(x.start_W);
    for (const YAML::Node& w : t["waypoints_nm"]) x.waypoints_W.push_back(point_nm(w));
  }
  x.length_m = t["length_m"] ? t["length_m"].as<double>() : 200.0;
  x.beam_m = 32.0;
  x.only_in_channel = t["only_in_channel"] && t["only_in_channel"].as<bool>();
  return x;
}

world::RouteingArea area_of(const YAML::Node& c, world::RouteingKind kind) {
  world::RouteingArea a;
  a.id = c["id"].as<std::string>();
  a.kind = kind;
  for (const YAML::Node& p : c["polygon_nm"]) a.outer.push_back(point_nm(p));
  if (domain::signed_area(a.outer) < 0.0) std::reverse(a.outer.begin(), a.outer.end());
  return a;
}

/// A case's `chart: channels:` as two-way fairways (or one-way along orientation_deg); its
/// `lanes:` (with direction_deg), `separation_zones:` and `inshore_zones:` as a scheme's parts.
void read_chart(const YAML::Node& chart, world::Scenario* sc) {
  if (!chart) return;
  for (const YAML::Node& c : chart["lanes"]) {
    world::RouteingArea a = area_of(c, world::RouteingKind::tss_lane);
    a.orientation_rad = units::deg(c["direction_deg"].as<double>());
    sc->map.routeing.push_back(std::move(a));
  }
  for (const YAML::Node& c : chart["separation_zones"])
    sc->map.routeing.push_back(area_of(c, world::RouteingKind::separation_zone));
  for (const YAML::Node& c : chart["inshore_zones"])
    sc->map.routeing.push_back(area_of(c, world::RouteingKind::inshore_zone));
  if (!chart["channels"]) return;
  for (const YAML::Node& c : chart["channels"]) {
    world::RouteingArea a;
    a.id = c["id"].as<std::string>();
    a.kind = world::RouteingKind::fairway;
    for (const YAML::Node& p : c["polygon_nm"]) a.outer.push_back(point_nm(p));
    if (domain::signed_area(a.outer) < 0.0) std::reverse(a.outer.begin(), a.outer.end());
    if (c["orientation_deg"])
      a.orientation_rad = units::deg(c["orientation_deg"].as<double>());
    else
      a.two_way = true;
    sc->map.routeing.push_back(std::move(a));
  }
}

/// The corpus's fault names for the evaluation's checks (evaluation.hpp).
std::string fault_of(const std::string& check, world::OwnRole role) {
  static const std::map<std::string, std::string> give_way = {
      {"turned_to_port", "port_turn"},
      {"not_well_clear", "not_well_clear"},
      {"late_action", "late_action"},
      {"action_not_apparent", "not_substantial"},
      {"small_alterations", "not_substantial"},
      {"resumed_before_clear", "resumed_before_clear"},
      {"crossed_ahead", "crossed_ahead"},
      {"starboard_to_starboard", "starboard_to_starboard"},
      {"port_side_of_channel", "port_side_of_channel"},
      {"impeded_channel_ship", "impeded_channel_ship"},
      {"overtook_without_room", "overtook_without_room"},
  };
  static const std::map<std::string, std::string> avoid = {
      // rule 19(d)
      {"turned_to_port", "port_turn"},
      {"turned_toward", "turned_toward"},
      {"not_well_clear", "not_well_clear"},
      {"late_action", "late_action"},
      {"action_not_apparent", "not_substantial"},
      {"small_alterations", "not_substantial"},
      {"resumed_before_clear", "resumed_before_clear"},
  };
  static const std::map<std::string, std::string> stand_on = {
      {"turned_to_port", "port_turn"},
      {"early_action", "stand_on_early_action"},
      {"not_well_clear", "not_well_clear"},
      {"close_quarters", "stand_on_no_action"},
      {"action_not_apparent", "not_substantial"},
      {"port_side_of_channel", "port_side_of_channel"},
      {"impeded_channel_ship", "impeded_channel_ship"},
      {"overtook_without_room", "overtook_without_room"},
  };
  const auto& m = role == world::OwnRole::stand_on ? stand_on
                  : role == world::OwnRole::avoid  ? avoid
                                                   : give_way;
  const auto it = m.find(check);
  return it == m.end() ? "unmapped:" + check : it->second;
}

struct Outcome {
  int judged = 0, agreed = 0;
  std::vector<std::string> disagreements;
  std::map<std::string, int> verdicts, faults;  // labelled counts
  std::map<std::string, int> route_verdicts;    // labelled counts of the route-level verdicts
};

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return "[" + out + "]";
}

Outcome judge_corpus(const char* file = kCorpus) {
  Outcome r;
  const YAML::Node root = YAML::LoadFile(file);
  for (const YAML::Node& c : root["cases"]) {
    const std::string id = c["id"].as<std::string>();
    world::Scenario sc;
    // `visibility: restricted`: the whole case in fog (ω₁ = 0.1, below the rule 19 threshold).
    if (c["visibility"] && c["visibility"].as<std::string>() == "restricted")
      sc.conditions.base.visibility = 0.1;
    for (const YAML::Node& t : c["targets"]) sc.targets.push_back(target_of(t));
    read_chart(c["chart"], &sc);
    if (c["own"]["only_in_channel"])
      sc.own.only_in_channel = c["own"]["only_in_channel"].as<bool>();
    if (c["own"]["length_m"]) sc.own.ship.particulars.length_m = c["own"]["length_m"].as<double>();
    const Track route = sail(c["own"], c["duration_s"].as<double>());
    const Evaluation ev = evaluate(sc, ColregsOptions{}, route);  // the defaults
    if (const YAML::Node want = c["expected"]["route"]) {
      // Rule 10 on the route itself (traffic_separation.hpp): the same fault names.
      ++r.judged;
      const std::string verdict = want["verdict"].as<std::string>();
      ++r.route_verdicts[verdict];
      std::set<std::string> labelled, found;
      for (const YAML::Node& f : want["faults"]) labelled.insert(f.as<std::string>());
      for (const auto& f : labelled) ++r.faults[f];
      for (const TrafficSeparationFault& f : ev.traffic_separation) found.insert(f.check);
      if (found == labelled && (verdict == "violation") == !found.empty()) {
        ++r.agreed;
      } else {
        std::ostringstream d;
        d << id << "/route: found " << join(found) << "; labelled " << join(labelled) << " ("
          << verdict << ")";
        for (const TrafficSeparationFault& f : ev.traffic_separation)
          d << "\n    " << f.check << " in " << f.area_id << " at t = " << f.t_s
            << " s: " << f.detail;
        for (const ExcusedInterval& x : ev.rule_10a)
          d << "\n    rule 10(a) for " << x.target << ": " << x.from_s << "-" << x.to_s << " s";
        r.disagreements.push_back(d.str());
      }
    }
    for (const TargetEvaluation& te : ev.targets) {
      const YAML::Node want = c["expected"][te.target];
      if (!want) {
        r.disagreements.push_back(id + "/" + te.target + ": no label");
        continue;
      }
      ++r.judged;
      const std::string verdict = want["verdict"].as<std::string>();
      const std::string situation = want["situation"].as<std::string>();
      std::set<std::string> labelled;
      for (const YAML::Node& f : want["faults"]) labelled.insert(f.as<std::string>());
      ++r.verdicts[verdict];
      for (const auto& f : labelled) ++r.faults[f];
      const world::OwnRole role = world::role_of(te.encounter.situation);
      std::set<std::string> found;
      for (const Check& k : te.reasons) found.insert(fault_of(k.check, role));
      const std::string got = verdict == "not_applicable" ? "n/a" : verdict;
      std::string why;
      if (to_string(te.verdict) != got)
        why += " verdict " + std::string(to_string(te.verdict)) + " (labelled " + verdict + ")";
      if (verdict != "not_applicable" && situation != world::to_string(te.encounter.situation))
        why += " situation " + std::string(world::to_string(te.encounter.situation)) +
               " (labelled " + situation + ")";
      // The faults found are exactly the faults labelled: none missed, none added.
      for (const auto& f : labelled)
        if (!found.count(f)) why += " missed " + f;
      for (const auto& f : found)
        if (!labelled.count(f)) why += " extra " + f;
      if (why.empty()) {
        ++r.agreed;
      } else {
        std::ostringstream d;
        d << id << "/" << te.target << ":" << why << "; found " << join(found) << "; labelled "
          << join(labelled);
        for (const Check& k : te.reasons) d << "\n    " << k.check << ": " << k.detail;
        r.disagreements.push_back(d.str());
      }
    }
  }
  return r;
}

/// Every labelled encounter agrees but the listed ones, each of which must disagree (so that the
/// list cannot outlive its reason; the reasons are in docs/colregs.md).
void expect_all_agree_but(const Outcome& r, const std::set<std::string>& known) {
  std::string all;
  std::set<std::string> seen;
  for (const auto& d : r.disagreements) {
    const std::string key = d.substr(0, d.find(':'));
    if (known.count(key)) {
      seen.insert(key);
      continue;
    }
    all += "\n  " + d;
  }
  EXPECT_TRUE(all.empty()) << r.agreed << " of " << r.judged
                           << " encounters agree; unexpected disagreements:" << all;
  for (const auto& k : known)
    EXPECT_TRUE(seen.count(k)) << k << " now agrees: drop it from the list";
  ::testing::Test::RecordProperty("agreed", r.agreed);
  ::testing::Test::RecordProperty("judged", r.judged);
}

/// Every labelled encounter agrees; the disagreements listed with the evaluation's reasons.
void expect_all_agree(const Outcome& r) {
  expect_all_agree_but(r, {});
}

TEST(ColregsCorpus, HoldsAtLeastFortyCasesWithTheIssuesFaults) {
  const YAML::Node root = YAML::LoadFile(kCorpus);
  EXPECT_GE(root["cases"].size(), 40u);
  Outcome r = judge_corpus();
  EXPECT_GE(r.verdicts["compliant"], 15);
  EXPECT_GE(r.verdicts["violation"], 15);
  // The faults issue #28 asks the corpus to hold, each labelled at least once.
  for (const char* f : {"port_turn", "stand_on_early_action", "resumed_before_clear",
                        "not_substantial", "not_well_clear", "crossed_ahead", "stand_on_no_action"})
    EXPECT_GE(r.faults[f], 1) << f;
}

TEST(ColregsCorpus, EveryEncounterIsJudgedAsTheWatchOfficerLabelledIt) {
  const Outcome r = judge_corpus();
  expect_all_agree(r);
}

TEST(ColregsCorpus, RestrictedVisibilityEncountersAreJudgedAsLabelled) {
  const YAML::Node root = YAML::LoadFile(kFogCorpus);
  EXPECT_GE(root["cases"].size(), 14u);
  Outcome r = judge_corpus(kFogCorpus);
  for (const char* f : {"port_turn", "turned_toward", "not_well_clear", "not_substantial"})
    EXPECT_GE(r.faults[f], 1) << f;
  EXPECT_GE(r.verdicts["compliant"], 4);
  expect_all_agree(r);
}

/// A labelled file of at least `cases` cases with at least 8 compliant and 6 violating encounters,
/// judged in full as labelled.
void expect_file_agrees(const char* file, std::size_t cases) {
  const YAML::Node root = YAML::LoadFile(file);
  EXPECT_GE(root["cases"].size(), cases);
  Outcome r = judge_corpus(file);
  EXPECT_GE(r.verdicts["compliant"], 8);
  EXPECT_GE(r.verdicts["violation"], 6);
  expect_all_agree(r);
}

TEST(ColregsCorpus, HardEncountersAreJudgedAsLabelled) {
  expect_file_agrees(kHardCorpus, 12);
}

TEST(ColregsCorpus, NarrowChannelEncountersAreJudgedAsLabelled) {
  const YAML::Node root = YAML::LoadFile(kChannelCorpus);
  EXPECT_GE(root["cases"].size(), 24u);
  Outcome r = judge_corpus(kChannelCorpus);
  for (const char* f : {"port_side_of_channel", "impeded_channel_ship", "overtook_without_room"})
    EXPECT_GE(r.faults[f], 1) << f;
  EXPECT_GE(r.verdicts["compliant"], 8);
  // Labelled head_on and compliant with a straight-line CPA of 1.10 nm at the start; by the
  // corpus's own risk reading (under 1.0 nm) there is no encounter, and the evaluation says n/a
  // (no fault either way).
  expect_all_agree_but(r, {"ch_meet_both_starboard_sides_1p6/B"});
}

TEST(ColregsCorpus, MultiShipEncountersAreJudgedAsLabelled) {
  expect_file_agrees(kMultiCorpus, 12);
}

TEST(ColregsCorpus, TrafficSeparationSchemesAreJudgedAsLabelled) {
  const YAML::Node root = YAML::LoadFile(kSchemeCorpus);
  EXPECT_GE(root["cases"].size(), 36u);
  Outcome r = judge_corpus(kSchemeCorpus);
  for (const char* f : {"wrong_way_in_lane", "side_join_angle", "crossing_angle",
                        "in_separation_zone", "inshore_zone", "near_scheme"})
    EXPECT_GE(r.faults[f], 1) << f;
  EXPECT_GE(r.route_verdicts["compliant"], 10);
  EXPECT_GE(r.route_verdicts["violation"], 10);
  expect_all_agree(r);
}

}  // namespace
}  // namespace dqsd::colregs
