// A target's domain: Wang's radii (eq. 4-5) without a ship, the target's ship submodel at δ₀ = 0
// with one, k from the human submodel, the zoom applied per query and the bound on its reach.
#include "dqsd/world/target_domain.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "dqsd/core/circumstance_submodel.hpp"
#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/ship/ship.hpp"

namespace dqsd::world {
namespace {

constexpr double kKnot = units::kKnot_mps;

TargetShip target(double speed_kn) {
  TargetShip t;
  t.id = "t";
  t.length_m = 180.0;
  t.beam_m = 30.0;
  t.speed_mps = speed_kn * kKnot;
  t.navigator = {-0.2, -0.1, 0.0};
  return t;
}

void expect_radii_eq(const domain::Radii& a, const domain::Radii& b) {
  EXPECT_DOUBLE_EQ(a.fore_m, b.fore_m);
  EXPECT_DOUBLE_EQ(a.aft_m, b.aft_m);
  EXPECT_DOUBLE_EQ(a.starb_m, b.starb_m);
  EXPECT_DOUBLE_EQ(a.port_m, b.port_m);
}

TEST(TargetDomain, WithoutAShipWangsRadiiAndTheNavigatorsK) {
  const HumanSubmodel human;
  const CircumstanceSubmodel circumstances;
  const TargetShip t = target(12.0);
  const TargetDomain d(t, nullptr, human, circumstances.max_C());
  const domain::Radii wang = domain::wang_radii(180.0, 12.0);
  expect_radii_eq(d.unzoomed_radii(), wang);
  EXPECT_DOUBLE_EQ(d.k(), human.k(t.navigator));
  EXPECT_DOUBLE_EQ(
      d.reach_bound_m(),
      circumstances.max_C() * std::max({wang.fore_m, wang.aft_m, wang.starb_m, wang.port_m}));
  // The zoom scales every radius (eq. 3) and keeps k.
  const domain::Qsd z = d.at_zoom(0.8);
  expect_radii_eq(z.radii(), wang.scaled(0.8));
  EXPECT_DOUBLE_EQ(z.k(), d.k());
  // A target at rest is taken at the lowest domain speed (eq. 5 is singular at V = 0).
  expect_radii_eq(TargetDomain(target(0.0), nullptr, human, 1.0).unzoomed_radii(),
                  domain::wang_radii(180.0, kMinDomainSpeed_mps / kKnot));
}

TEST(TargetDomain, WithAShipItsSubmodelAtZeroRudder) {
  TargetShip t = target(10.0);
  t.ship = ship::preset("esso-osaka");
  const ShipSubmodel model(*t.ship);
  const TargetDomain d(t, &model, HumanSubmodel(), 1.4);
  expect_radii_eq(d.unzoomed_radii(), model.evaluate(10.0 * kKnot, 0.0).Q);
  // Its own manoeuvrability, not Wang's length-and-speed radii.
  EXPECT_NE(d.unzoomed_radii().fore_m, domain::wang_radii(180.0, 10.0).fore_m);
}

}  // namespace
}  // namespace dqsd::world
