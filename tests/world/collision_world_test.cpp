// Contract: the FCL collision world agrees with the exact brute-force geometry on the shipped maps.
#include "dqsd/world/collision_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "dqsd/io/scenario_file.hpp"
#include "dqsd/units.hpp"
#include "dqsd/world/exact_geometry.hpp"

namespace dqsd::world {
namespace {

domain::Polygon place(const domain::Polygon& hull_B, const Eigen::Vector2d& p, double psi) {
  domain::Polygon out;
  for (const auto& q : hull_B) {
    out.emplace_back(p.x() + std::cos(psi) * q.x() - std::sin(psi) * q.y(),
                     p.y() + std::sin(psi) * q.x() + std::cos(psi) * q.y());
  }
  return out;
}

struct Reference {
  bool contact = false;
  double distance = std::numeric_limits<double>::infinity();
};

Reference brute_force(const Map& map, const domain::Polygon& hull_W) {
  Reference r;
  for (const auto& area : map.polygons) {
    const double d = distance(hull_W, area);
    r.distance = std::min(r.distance, d);
    if (overlaps(hull_W, area)) r.contact = true;
  }
  return r;
}

void run_contract(const std::string& scenario, int random_poses, int grazing_poses) {
  const Scenario sc = io::read_scenario(std::string(DQSD_MAPS) + "/" + scenario);
  const auto& part = sc.own.ship.particulars;
  const domain::Polygon hull_B = domain::hull_rectangle(part.length_m, part.beam_m);
  const CollisionWorld cw(sc.map, hull_B);
  double lo_n = INFINITY, hi_n = -INFINITY, lo_e = INFINITY, hi_e = -INFINITY;
  for (const auto& a : sc.map.polygons) {
    for (const auto& p : a.outer) {
      lo_n = std::min(lo_n, p.x());
      hi_n = std::max(hi_n, p.x());
      lo_e = std::min(lo_e, p.y());
      hi_e = std::max(hi_e, p.y());
    }
  }
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> un(lo_n, hi_n), ue(lo_e, hi_e),
      ua(-dqsd::units::kPi, dqsd::units::kPi), u01(0.0, 1.0);
  int contacts = 0;
  const auto check = [&](const Eigen::Vector2d& p, double psi, const char* what) {
    const domain::Polygon hull_W = place(hull_B, p, psi);
    const Reference ref = brute_force(sc.map, hull_W);
    const bool fcl_contact = cw.hull_contact(p, psi).has_value();
    ASSERT_EQ(fcl_contact, ref.contact)
        << what << " at " << p.transpose() << " psi " << psi << " exact distance " << ref.distance;
    contacts += ref.contact;
    if (!ref.contact) {
      EXPECT_NEAR(cw.clearance_m(p, psi), ref.distance, 1e-3 + 1e-6 * ref.distance) << what;
    }
  };
  for (int i = 0; i < random_poses; ++i) check({un(rng), ue(rng)}, ua(rng), "random pose");
  // Grazing poses: the hull's bow corner placed just outside or just inside an edge of an area
  // (±0.05 m along the edge normal), including edges of holes and of non-convex coastlines.
  std::uniform_int_distribution<std::size_t> pick_area(0, sc.map.polygons.size() - 1);
  for (int i = 0; i < grazing_poses; ++i) {
    const MapPolygon& area = sc.map.polygons[pick_area(rng)];
    const domain::Polygon& ring = (!area.holes.empty() && i % 3 == 0) ? area.holes[0] : area.outer;
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, ring.size() - 1)(rng);
    const Eigen::Vector2d a = ring[k], b = ring[(k + 1) % ring.size()];
    const Eigen::Vector2d on_edge = a + (0.2 + 0.6 * u01(rng)) * (b - a);
    Eigen::Vector2d normal(-(b - a).y(), (b - a).x());  // left of the edge
    normal.normalize();
    // Land lies left of a counter-clockwise outer edge and right of a clockwise hole edge.
    const double into_land = &ring == &area.outer ? 1.0 : -1.0;
    const double offset = (i % 2 == 0 ? 0.05 : -0.05) * into_land;
    const Eigen::Vector2d corner = on_edge + offset * normal;  // + : into land
    // Bow starboard corner (L/2, B/2) at `corner`, the hull pointing away from the land.
    const Eigen::Vector2d away = -into_land * normal;
    const double psi = std::atan2(away.y(), away.x()) + 0.3;
    const Eigen::Vector2d c(std::cos(psi), std::sin(psi));
    const Eigen::Vector2d corner_B = hull_B[0];
    const Eigen::Vector2d p = corner - Eigen::Vector2d(c.x() * corner_B.x() - c.y() * corner_B.y(),
                                                       c.y() * corner_B.x() + c.x() * corner_B.y());
    check(p, psi, "grazing pose");
  }
  EXPECT_GT(contacts, 0) << "the sample must include contacts";
}

TEST(CollisionWorldContract, ArchipelagoWithAnAtollHole) {
  run_contract("archipelago.yaml", 4000, 1000);
}
TEST(CollisionWorldContract, StraitWithNonConvexCoasts) {
  run_contract("strait-crossing.yaml", 3000, 1000);
}
TEST(CollisionWorldContract, LargeMap) {
  run_contract("large.yaml", 1500, 500);
}

TEST(CollisionWorld, EmptyMapIsOpenSea) {
  const CollisionWorld cw(Map{}, domain::hull_rectangle(100, 20));
  EXPECT_EQ(cw.hull_contact({0, 0}, 0.0), std::nullopt);
  EXPECT_TRUE(std::isinf(cw.clearance_m({0, 0}, 0.0)));
}

}  // namespace
}  // namespace dqsd::world
