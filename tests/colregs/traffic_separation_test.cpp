// Rule 10 on a sailed route (colregs/traffic_separation.hpp), on a hand-made scheme in local metres
// (x north, y east): a northbound lane east of a separation zone and a southbound lane west of it,
// 20 km long. Each expected fault is worked out in the comment from the geometry, the speed and the
// documented thresholds, not by the code under test. The labelled corpus
// (tests/data/colregs_corpus/traffic_separation.yaml, corpus_test.cpp) is the independent check.
#include "dqsd/colregs/traffic_separation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dqsd::colregs {
namespace {

using Vec = Eigen::Vector2d;
using world::RouteingKind;

domain::Polygon rect(double x0, double x1, double y0, double y1) {  // north [x0,x1], east [y0,y1]
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

world::RouteingArea area(const char* id, RouteingKind kind, domain::Polygon outer,
                         std::optional<double> orientation_deg = std::nullopt) {
  world::RouteingArea a;
  a.id = id;
  a.kind = kind;
  a.outer = std::move(outer);
  if (orientation_deg) a.orientation_rad = units::deg(*orientation_deg);
  return a;
}

/// Lanes 2 km wide, the zone 1 km, from x = 0 to 20 km.
world::Map scheme() {
  world::Map m;
  m.routeing.push_back(area("north", RouteingKind::tss_lane, rect(0, 20000, 500, 2500), 0.0));
  m.routeing.push_back(area("zone", RouteingKind::separation_zone, rect(0, 20000, -500, 500)));
  m.routeing.push_back(area("south", RouteingKind::tss_lane, rect(0, 20000, -2500, -500), 180.0));
  return m;
}

/// The polyline sailed at `speed` with the heading of each leg (turns taken at once), a state
/// every 2 s.
Track sail(const std::vector<Vec>& points, double speed = 6.0) {
  Track t;
  double time = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec d = points[i + 1] - points[i];
    const double psi = std::atan2(d.y(), d.x());
    const int n = static_cast<int>(std::ceil(d.norm() / (2.0 * speed)));
    for (int k = 0; k < n; ++k) {
      motion::ShipState s;
      const Vec p = points[i] + d * (static_cast<double>(k) / n);
      s.x_W_m = p.x();
      s.y_W_m = p.y();
      s.psi_rad = psi;
      s.u_mps = speed;
      s.t_s = time;
      t.push_back(s);
      time += d.norm() / n / speed;
    }
  }
  motion::ShipState last = t.back();
  last.x_W_m = points.back().x();
  last.y_W_m = points.back().y();
  last.t_s = time;
  t.push_back(last);
  return t;
}

std::vector<std::string> checks(const std::vector<TrafficSeparationFault>& f) {
  std::vector<std::string> out;
  for (const auto& x : f) out.push_back(x.check + "@" + x.area_id);
  return out;
}

using Names = std::vector<std::string>;

TEST(TrafficSeparation, FollowingTheLaneAndCrossingAtRightAnglesAreLawful) {
  // Up the middle of the northbound lane, in at its southern end and out at its northern one.
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), sail({Vec(-3000, 1500), Vec(23000, 1500)}), {})),
      Names{});
  // Across the whole scheme from east to west, at 270° (right angles to both lanes and the zone).
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), sail({Vec(10000, 6000), Vec(10000, -6000)}), {})),
      Names{});
}

TEST(TrafficSeparation, AgainstTheFlowAndAlongTheZoneAreFaults) {
  // Southbound up the northbound lane: 20 km at 6 m/s, 55 min against the flow.
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), sail({Vec(23000, 1500), Vec(-3000, 1500)}), {})),
      Names{"wrong_way_in_lane@north"});
  // Along the separation zone's middle: a transit in at one end and out at the other.
  EXPECT_EQ(checks(judge_traffic_separation(scheme(), sail({Vec(-3000, 0), Vec(23000, 0)}), {})),
            Names{"in_separation_zone@zone"});
}

TEST(TrafficSeparation, AnObliqueCrossingAndASteepJoinAreFaults) {
  // Across the scheme at 45° (heading 315°): each lane in through one side and out through the
  // other, 2 000 m / sin 45° = 2 828 m in 7.9 min, all of it 45° off the right angle. The zone
  // between is crossed (side to side), so not a stay in it.
  const Track oblique = sail({Vec(5000, 4500), Vec(14000, -4500)});
  EXPECT_EQ(checks(judge_traffic_separation(scheme(), oblique, {})),
            (Names{"crossing_angle@north", "crossing_angle@south"}));
  // Joining the northbound lane from its east side at 90° (heading 270°), then turning north in
  // it: the join is 90° to its direction (more than 45°); the turn itself takes no time.
  const Track steep = sail({Vec(5000, 4000), Vec(5000, 2000), Vec(20000 + 3000, 2000)});
  EXPECT_EQ(checks(judge_traffic_separation(scheme(), steep, {})), Names{"side_join_angle@north"});
  // The same at 20° (heading 340°) is lawful: along the flow within 25°. The approach runs 12.2
  // min (1 500 m / sin 20° at 6 m/s) within 1 nm of the lane's side on a heading 20° off its axis,
  // closing it to join: that is using the scheme, not 10(h)'s running beside it.
  const double dy = 2500.0, dx = dy / std::tan(units::deg(20.0));
  const Track gentle = sail({Vec(5000, 1500 + dy), Vec(5000 + dx, 1500), Vec(23000, 1500)});
  EXPECT_EQ(checks(judge_traffic_separation(scheme(), gentle, {})), Names{});
}

TEST(TrafficSeparation, RunningBesideTheSchemeIsAFaultWithinTheMargin) {
  // Northbound 1 000 m east of the lane's east side (2 500 m): within 1 nm for the 20 km abreast
  // of it (55 min). At 3 000 m off: outside the margin.
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), sail({Vec(-3000, 3500), Vec(23000, 3500)}), {})),
      Names{"near_scheme@north"});
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), sail({Vec(-3000, 5500), Vec(23000, 5500)}), {})),
      Names{});
  // Beyond the scheme's northern end, along its extension: not abreast of it.
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), sail({Vec(21000, 3500), Vec(40000, 3500)}), {})),
      Names{});
}

TEST(TrafficSeparation, Rule10aExcusesAnAlterationButNotHeadingAgainstTheFlow) {
  // In the northbound lane, a 45° alteration to starboard (heading 045°) for 1 400 m (3.9 min,
  // over the 3 min): a fault on its own, none while a give-way encounter is open.
  const Track altered =
      sail({Vec(-3000, 1000), Vec(5000, 1000), Vec(6000, 2000), Vec(23000, 2000)});
  EXPECT_EQ(checks(judge_traffic_separation(scheme(), altered, {})),
            Names{"wrong_way_in_lane@north"});
  const double turn_s = 8000.0 / 6.0;
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), altered, {{turn_s - 60.0, turn_s + 600.0, "B"}})),
      Names{});
  // Heading 160° in the lane for 1 700 m (4.7 min): against the flow, excused or not.
  const Track back = sail({Vec(-3000, 1000), Vec(10000, 1000), Vec(8400, 1600), Vec(23000, 2000)});
  const double back_s = 13000.0 / 6.0;
  EXPECT_EQ(
      checks(judge_traffic_separation(scheme(), back, {{back_s - 60.0, back_s + 900.0, "B"}})),
      Names{"wrong_way_in_lane@north"});
}

}  // namespace
}  // namespace dqsd::colregs
