// The classic domains: published dimensions and the shared Domain contract.
#include "dqsd/domain/classic_domains.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dqsd/domain/qsd.hpp"
#include "dqsd/domain/wang_qsd.hpp"
#include "dqsd/units.hpp"
#include "expect_error.hpp"

namespace dqsd::domain {
namespace {

constexpr double kL = 200.0;
constexpr double kNm = dqsd::units::kNauticalMile_m;

TEST(FujiiTanaka1971, EllipseOf8LBy3Point2LInOpenSea) {
  const auto d = fujii_tanaka_1971(kL);
  EXPECT_TRUE(d->contains({8.0 * kL - 1.0, 0.0}));
  EXPECT_FALSE(d->contains({8.0 * kL + 1.0, 0.0}));
  EXPECT_TRUE(d->contains({0.0, -3.2 * kL + 1.0}));
  EXPECT_FALSE(d->contains({0.0, 3.2 * kL + 1.0}));
  EXPECT_NEAR(d->area_m2(), dqsd::units::kPi * 8.0 * kL * 3.2 * kL, 1e-6);
  const auto narrow = fujii_tanaka_1971(kL, Waters::restricted);
  EXPECT_FALSE(narrow->contains({6.0 * kL + 1.0, 0.0}));
  EXPECT_TRUE(narrow->contains({0.0, 1.6 * kL - 1.0}));
}

TEST(Goodwin1975, SectorRadiiByRelativeBearing) {
  const auto d = goodwin_1975();
  const auto at = [](double bearing_deg, double r) {
    const double b = dqsd::units::deg(bearing_deg);
    return Eigen::Vector2d(r * std::cos(b), r * std::sin(b));  // clockwise from ahead
  };
  EXPECT_TRUE(d->contains(at(45.0, 0.84 * kNm)));  // starboard bow
  EXPECT_FALSE(d->contains(at(45.0, 0.86 * kNm)));
  EXPECT_TRUE(d->contains(at(180.0, 0.44 * kNm)));  // astern
  EXPECT_FALSE(d->contains(at(180.0, 0.46 * kNm)));
  EXPECT_TRUE(d->contains(at(300.0, 0.69 * kNm)));  // port bow
  EXPECT_FALSE(d->contains(at(300.0, 0.71 * kNm)));
  EXPECT_FALSE(d->is_convex());
}

TEST(Coldwell1983, HeadOnAndOvertakingEllipses) {
  const auto head_on = coldwell_1983_head_on(kL);
  EXPECT_NEAR(head_on->area_m2(), dqsd::units::kPi * 6.1 * kL * 3.9 * kL, 1e-6);
  const auto overtaking = coldwell_1983_overtaking(kL);
  EXPECT_NEAR(overtaking->area_m2(), dqsd::units::kPi * 6.0 * kL * 1.75 * kL, 1e-6);
  // An offset ellipse: the ship 1 L to port of the centre, so 4.9 L clear to starboard.
  const auto offset = coldwell_1983_head_on(kL, 1.0 * kL);
  EXPECT_TRUE(offset->contains({0.0, 4.9 * kL - 1.0}));
  EXPECT_FALSE(offset->contains({0.0, 4.9 * kL + 1.0}));
  EXPECT_FALSE(offset->contains({0.0, -2.9 * kL - 1.0}));
  EXPECT_ERROR(coldwell_1983_head_on(kL, 4.0 * kL), std::invalid_argument, "inside its ellipse",
               "800");  // ship outside
}

TEST(KijimaFurukawa, BlockingAreaIsTheQsdOfEq4WithK2) {
  const auto d = kijima_furukawa_blocking(kL, 12.0);
  const Radii r = wang_radii(kL, 12.0);
  EXPECT_TRUE(d->contains({r.fore_m - 0.01, 0.0}));
  EXPECT_FALSE(d->contains({r.fore_m + 0.01, 0.0}));
  EXPECT_FALSE(d->contains({0.0, -r.port_m - 0.01}));
  EXPECT_NEAR(d->area_m2(), dqsd::units::kPi / 4.0 * (r.fore_m + r.aft_m) * (r.starb_m + r.port_m),
              1e-6);
}

// The contract every domain honours, so that a planner can swap them.
std::vector<std::shared_ptr<Domain>> all_domains() {
  std::vector<std::shared_ptr<Domain>> d;
  d.push_back(fujii_tanaka_1971(kL));
  d.push_back(fujii_tanaka_1971(kL, Waters::restricted));
  d.push_back(goodwin_1975());
  d.push_back(coldwell_1983_head_on(kL, 0.5 * kL));
  d.push_back(coldwell_1983_overtaking(kL));
  d.push_back(davis_1980(0.7 * kNm, Eigen::Vector2d(-0.2 * kNm, -0.1 * kNm)));
  d.push_back(kijima_furukawa_blocking(kL, 15.0));
  d.push_back(std::make_shared<Qsd>(Radii{900, 500, 400, 300}, 1.5));
  return d;
}

TEST(DomainContract, IntrusionDegreeOneAtTheShipAndMonotoneAlongRays) {
  for (const auto& d : all_domains()) {
    EXPECT_NEAR(d->intrusion_degree({0.0, 0.0}), 1.0, 1e-12) << d->name();
    for (int a = 0; a < 64; ++a) {
      const Eigen::Vector2d dir(std::cos(a * dqsd::units::kPi / 32 + 0.01),
                                std::sin(a * dqsd::units::kPi / 32 + 0.01));
      double last = 1.0;
      bool left = false;
      for (double s = 0.0; s < 5000.0; s += 5.0) {
        const double degree = d->intrusion_degree(s * dir);
        EXPECT_LE(degree, last + 1e-12) << d->name();
        // contains() and intrusion agree: once outside along a ray, never inside again.
        if (!d->contains(s * dir)) left = true;
        if (left) {
          EXPECT_FALSE(d->contains(s * dir)) << d->name();
        }
        last = degree;
      }
      EXPECT_TRUE(left) << d->name();
    }
  }
}

TEST(DomainContract, PolygonAreaApproachesTheExactArea) {
  for (const auto& d : all_domains()) {
    const double polygon = signed_area(d->boundary_polygon(4096));
    EXPECT_NEAR(polygon / d->area_m2(), 1.0, 2e-3) << d->name();
    if (d->is_convex()) {
      EXPECT_TRUE(is_convex(d->boundary_polygon(90))) << d->name();
    }
  }
}

TEST(DomainContract, EveryDomainContainsTheHullOfItsShip) {
  const Polygon hull = hull_rectangle(kL, 0.16 * kL);
  for (const auto& d : all_domains()) {
    for (const auto& corner : hull) EXPECT_TRUE(d->contains(corner)) << d->name();
  }
}

}  // namespace
}  // namespace dqsd::domain
