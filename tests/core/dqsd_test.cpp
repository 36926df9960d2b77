// DQSD(t), eq. (6), and the input signals of the paper's Section 4.
#include "dqsd/core/dqsd.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dqsd/core/signals.hpp"
#include "dqsd/domain/polygon.hpp"
#include "dqsd/units.hpp"

namespace dqsd {
namespace {

constexpr double kKnot = dqsd::units::kKnot_mps;
constexpr double kDeg = dqsd::units::kDegree_rad;

const DqsdModel& tanker_model() {
  static const DqsdModel model{ShipSubmodel(ship::preset("esso-osaka"))};
  return model;
}

TEST(Dqsd, TheDomainIsTheQsdOfCTimesQWithShapeK) {
  DqsdInputs in;
  in.speed_mps = 15 * kKnot;
  in.rudder_order_rad = 20 * kDeg;
  in.navigator = {-0.2, -0.2, -0.2};
  in.conditions = {0, 1, 1, 1};
  const DqsdParameters p = tanker_model().evaluate(in);
  EXPECT_NEAR(p.k, 1.198738, 1e-6);
  EXPECT_NEAR(p.C, 1.385611, 1e-6);
  const domain::Qsd q = p.domain();
  EXPECT_NEAR(q.radii().fore_m, p.C * p.ship.Q.fore_m, 1e-9);
  EXPECT_NEAR(q.radii().port_m, p.C * p.ship.Q.port_m, 1e-9);
  EXPECT_DOUBLE_EQ(q.k(), p.k);
}

TEST(Dqsd, EveryDomainPolygonIsConvexAndContainsTheOwnHull) {
  const ship::Particulars& ship = tanker_model().ship_submodel().ship().particulars;
  const domain::Polygon hull = domain::hull_rectangle(ship.length_m, ship.beam_m);
  for (double kn : {5.0, 15.0, 25.0}) {
    for (double deg : {0.0, 10.0, 35.0}) {
      for (double xi : {0.0, -0.2, -1.0}) {
        for (const Circumstances omega : {Circumstances{1, 0, 0, 0}, Circumstances{0, 1, 1, 1},
                                          Circumstances{0.5, 0.5, 0.5, 0.5}}) {
          DqsdInputs in{kn * kKnot, deg * kDeg, {xi, xi, xi}, omega};
          const domain::Qsd q = tanker_model().evaluate(in).domain();
          for (int n : {16, 64}) {
            const domain::Polygon poly = q.boundary_polygon(n);
            EXPECT_TRUE(domain::is_convex(poly));
            for (const auto& corner : hull) EXPECT_TRUE(domain::contains(poly, corner));
          }
        }
      }
    }
  }
}

TEST(Dqsd, Section4SignalsAtTimeZero) {
  const InputSignal signal = paper_section4_signal();
  const DqsdInputs in = signal(0.0);
  EXPECT_NEAR(in.speed_mps, 15 * kKnot, 1e-12);
  EXPECT_NEAR(in.rudder_order_rad, 0.0, 1e-12);
  EXPECT_NEAR(in.navigator.skill, -0.5, 1e-12);
  const DqsdParameters p = tanker_model().evaluate(in);
  EXPECT_NEAR(p.C, 1.0, 1e-12);  // Ω = (0.5, 0.5, 0.5, 0.5)
  EXPECT_NEAR(p.k, tanker_model().human_submodel().k({-0.5, -0.5, -0.5}), 1e-12);
  // t = 2.5 s: sin(0.2π t) = 1, so V = 25 kn; δ₀ = 35 sin(0.25π) deg.
  const DqsdInputs later = signal(2.5);
  EXPECT_NEAR(later.speed_mps, 25 * kKnot, 1e-9);
  EXPECT_NEAR(later.rudder_order_rad, 35 * std::sqrt(0.5) * kDeg, 1e-9);
}

TEST(Dqsd, Section4SignalsGiveFiniteDomainsOverTime) {
  const InputSignal signal = paper_section4_signal();
  for (double t = 0.0; t <= 20.0; t += 0.1) {
    const DqsdParameters p = tanker_model().evaluate(signal(t));
    EXPECT_GE(p.k, 1.0);
    EXPECT_LE(p.k, 1.8816);
    EXPECT_GE(p.C, 0.6);
    EXPECT_LE(p.C, 1.4);
    EXPECT_GT(p.radii().fore_m, p.radii().aft_m);  // the fore sector is the largest (Fig. 5)
  }
}

}  // namespace
}  // namespace dqsd
