// World queries: intrusion degrees against closed forms, conditions, traffic.
#include "dqsd/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace dqsd::world {
namespace {

constexpr double kKnot = dqsd::units::kKnot_mps;

Scenario open_sea_with(std::vector<TargetShip> targets) {
  Scenario s;
  s.name = "unit";
  s.own.ship = ship::preset("esso-osaka");
  s.own.speed_mps = 12 * kKnot;
  s.own.navigator.entries.push_back({0.0, NavigatorState{}});
  s.goal = {{10000, 0}, 500};
  s.targets = std::move(targets);
  return s;
}

TargetShip small_target(const std::string& id, Eigen::Vector2d p, double course) {
  TargetShip t;
  t.id = id;
  t.start_W = p;
  t.course_rad = course;
  t.speed_mps = 0.0;
  t.length_m = 10.0;
  t.beam_m = 2.0;
  return t;
}

TEST(World, TargetDeadAheadAtHalfTheForeRadiusHasDegreeOneHalf) {
  // A target hull whose nearest point is at x = R_fore / 2 on the own ship's centre line: the
  // gauge there is 1/2 (eq. 2 on the x axis), so its intrusion degree is 1/2.
  const World probe(open_sea_with({}));
  OwnPose pose;
  pose.speed_mps = 12 * kKnot;
  const double R = probe.own_domain(pose).radii().fore_m;
  const World w(open_sea_with({small_target("ahead", {0.5 * R + 5.0, 0.0}, 0.0)}));
  const ClearanceReport r = w.query(pose);
  double degree = -1.0;
  for (const auto& i : r.intrusions) {
    if (i.kind == IntrusionKind::target_in_own_domain) degree = i.degree;
  }
  EXPECT_NEAR(degree, 0.5, 1e-6);
  EXPECT_FALSE(r.hull_contact);
  EXPECT_NEAR(r.min_clearance_m, 0.5 * R - 152.4, 1e-6);  // hull bow at x = L/2
}

TEST(World, TargetAbeamToPortUsesThePortRadius) {
  const World probe(open_sea_with({}));
  OwnPose pose;
  pose.speed_mps = 12 * kKnot;
  const double R = probe.own_domain(pose).radii().port_m;
  // The target's hull is 10 m x 2 m, heading north: its starboard side is at y = -(0.8 R - 1).
  const World w(open_sea_with({small_target("port", {0.0, -0.8 * R - 1.0}, 0.0)}));
  for (const auto& i : w.query(pose).intrusions) {
    if (i.kind == IntrusionKind::target_in_own_domain) {
      EXPECT_NEAR(i.degree, 0.2, 1e-6);
    }
  }
}

TEST(World, HullContactWithATarget) {
  const World w(open_sea_with({small_target("touch", {150.0, 0.0}, 0.0)}));
  OwnPose pose;
  pose.speed_mps = 5.0;
  std::string id;
  EXPECT_FALSE(w.hull_clear(pose, &id));
  EXPECT_EQ(id, "touch");
  EXPECT_TRUE(w.query(pose).hull_contact);
}

TEST(World, OwnHullInTheTargetsDomain) {
  TargetShip t = small_target("big", {3000.0, 0.0}, dqsd::units::kPi);  // head-on, 3 km ahead
  t.length_m = 200;
  t.beam_m = 30;
  t.speed_mps = 12 * kKnot;
  const World w(open_sea_with({t}));
  const domain::Qsd theirs = w.target_domain(0, 0.0);
  OwnPose pose;
  pose.speed_mps = 12 * kKnot;
  // Our bow is at 3000 - 152.4 m from them, on their centre line ahead: degree 1 - d / R_fore.
  const double expected = 1.0 - (3000.0 - 152.4) / theirs.radii().fore_m;
  for (const auto& i : w.query(pose).intrusions) {
    if (i.kind == IntrusionKind::own_in_target_domain) {
      EXPECT_NEAR(i.degree, std::max(0.0, expected), 1e-6);
    }
  }
}

TEST(World, TrafficAlongWaypointsAndOnAConstantCourse) {
  TargetShip t = small_target("wp", {0, 0}, 0.0);
  t.speed_mps = 10.0;
  t.waypoints_W = {{0, 0}, {1000, 0}, {1000, 1000}};
  EXPECT_NEAR(t.at(50).p_W.x(), 500.0, 1e-9);
  EXPECT_NEAR(t.at(150).p_W.y(), 500.0, 1e-9);
  EXPECT_NEAR(t.at(150).psi_rad, dqsd::units::kPi / 2, 1e-12);
  EXPECT_NEAR(t.at(300).p_W.y(), 2000.0, 1e-9);  // keeps the last leg's course
  TargetShip c = small_target("c", {0, 0}, dqsd::units::kPi / 2);
  c.speed_mps = 2.0;
  EXPECT_NEAR(c.at(100).p_W.y(), 200.0, 1e-9);
}

TEST(World, ConditionsScaleTheOwnDomain) {
  Scenario s = open_sea_with({});
  s.conditions.zones.push_back(
      {"fog", {{-1000, -1000}, {1000, -1000}, {1000, 1000}, {-1000, 1000}}, {}});
  s.conditions.zones.back().values.visibility = 0.0;
  const World w(s);
  OwnPose in, out;
  in.speed_mps = out.speed_mps = 12 * kKnot;
  out.p_W = {5000, 0};
  EXPECT_GT(w.own_domain(in).C, w.own_domain(out).C);
  EXPECT_NEAR(w.own_domain(out).C, 0.614389, 1e-6);  // Ω = (1, 0, 0, 0)
}

}  // namespace
}  // namespace dqsd::world

namespace dqsd::world {
namespace {

// Replanning's world: new traffic on the kept chart geometry answers every query as a world
// built from scratch for the same scenario does, and a different chart or ship is refused.
TEST(World, NewTrafficOnTheKeptGeometryAnswersAsAFreshWorld) {
  Scenario s = open_sea_with({small_target("a", {3000, 200}, 0.0)});
  s.map.polygons.push_back(
      {"rock", AreaKind::land, {{5000, 400}, {5200, 400}, {5200, 600}, {5000, 600}}, {}});
  const World base(s, 5.0);
  Scenario moved = s;
  moved.targets = {small_target("b", {3500, -150}, 1.0), small_target("c", {6000, 300}, 2.0)};
  const World shared(moved, base);
  const World fresh(moved, 5.0);
  EXPECT_EQ(&shared.collision(), &base.collision());  // the geometry is the same object
  EXPECT_DOUBLE_EQ(shared.hull_margin_m(), 5.0);
  for (double x = 0.0; x <= 7000.0; x += 250.0) {
    for (double y : {-400.0, 0.0, 350.0}) {
      OwnPose pose;
      pose.p_W = {x, y};
      pose.psi_rad = 0.3;
      pose.speed_mps = s.own.speed_mps;
      pose.t_s = 60.0;
      const ClearanceReport a = shared.query(pose), b = fresh.query(pose);
      EXPECT_EQ(a.hull_contact, b.hull_contact);
      EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
      EXPECT_EQ(a.intrusions.size(), b.intrusions.size());
      EXPECT_EQ(a.sum_of_degrees(), b.sum_of_degrees());
      EXPECT_EQ(shared.hull_clear(pose), fresh.hull_clear(pose));
    }
  }
  Scenario other_chart = moved;
  other_chart.map.polygons.clear();
  EXPECT_ERROR(World(other_chart, base), std::invalid_argument, "the map differs");
  Scenario other_ship = moved;
  other_ship.own.ship.particulars.length_m += 1.0;
  EXPECT_ERROR(World(other_ship, base), std::invalid_argument, "the own ship differs");
}

}  // namespace
}  // namespace dqsd::world
