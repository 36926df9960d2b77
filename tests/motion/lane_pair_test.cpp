// LanePair (lane_pair.hpp): the double pair is one vector, other scalars go lane by lane. The
// sway-yaw model is written once with pairs, so its double path (vectors) must give the bits of
// its generic path (the same expression, one scalar operation at a time), checked here with a
// scalar type that wraps a double and is therefore taken through the generic templates.
#include "dqsd/motion/lane_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "dqsd/motion/sway_yaw_model.hpp"
#include "dqsd/ship/ship.hpp"

namespace dqsd::motion {
namespace {

/// A double that is not a double: the templates see a user scalar, as they see the smoother's jets.
struct Scalar {
  double v = 0.0;
  Scalar() = default;
  Scalar(double x) : v(x) {}  // NOLINT: constants mix with scalars, as with the jets
  friend Scalar operator+(const Scalar& a, const Scalar& b) { return a.v + b.v; }
  friend Scalar operator-(const Scalar& a, const Scalar& b) { return a.v - b.v; }
  friend Scalar operator*(const Scalar& a, const Scalar& b) { return a.v * b.v; }
  friend Scalar operator/(const Scalar& a, const Scalar& b) { return a.v / b.v; }
  friend Scalar abs(const Scalar& a) { return std::abs(a.v); }
  friend Scalar sqrt(const Scalar& a) { return std::sqrt(a.v); }
};

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(LanePair, EachOperationGivesTheScalarBitsInBothLanes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-1e3, 1e3), positive(1e-6, 1e6);
  for (int i = 0; i < 1000; ++i) {
    const double a = any(rng), b = any(rng), c = any(rng), d = any(rng), s = any(rng);
    const double p = positive(rng), q = positive(rng);
    const LanePair<double> x(a, b), y(c, d);
    const LanePair<double> sum = x + y, diff = x - y, prod = x * y, left = s * x, right = x * s;
    const LanePair<double> roots = sqrt(LanePair<double>(p, q));
    EXPECT_TRUE(same_bits(first(sum), a + c) && same_bits(second(sum), b + d));
    EXPECT_TRUE(same_bits(first(diff), a - c) && same_bits(second(diff), b - d));
    EXPECT_TRUE(same_bits(first(prod), a * c) && same_bits(second(prod), b * d));
    EXPECT_TRUE(same_bits(first(left), s * a) && same_bits(second(left), s * b));
    EXPECT_TRUE(same_bits(first(right), a * s) && same_bits(second(right), b * s));
    EXPECT_TRUE(same_bits(first(roots), std::sqrt(p)) && same_bits(second(roots), std::sqrt(q)));
  }
}

// The free (surge) model and the held model with and without Kijima's terms, with and without the
// rudder's damping share, over states from a straight course to a hard turn at low speed.
TEST(LanePair, TheModelsVectorPathGivesTheBitsOfItsScalarPath) {
  const ship::Particulars p = ship::preset("esso-osaka").particulars;
  const ship::Ship hull = ship::make_ship(p, ship::DerivativeMethod::kijima1990);
  const ship::Ship shared =
      ship::make_ship(p, ship::DerivativeMethod::kijima1990, ship::RudderShare::with_rudder);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u_of(0.5, 9.0), v_of(-1.5, 1.5), r_of(-0.02, 0.02),
      delta_of(-0.6, 0.6);
  int compared = 0;
  for (const ship::Ship* ship : {&hull, &shared}) {
    for (const SurgeMode surge : {SurgeMode::held, SurgeMode::free}) {
      for (const YawTerms terms : {YawTerms::linear, YawTerms::with_nonlinear}) {
        const SwayYawModel m(*ship, 8.0, terms, surge);
        for (int i = 0; i < 200; ++i) {
          const double u = u_of(rng), v = v_of(rng), r = r_of(rng), delta = delta_of(rng);
          double du = 0.0, dv = 0.0, dr = 0.0;
          Scalar su, sv, sr;
          if (surge == SurgeMode::free) {
            m.free_rates(u, v, r, delta, &du, &dv, &dr);
            m.free_rates(Scalar(u), Scalar(v), Scalar(r), Scalar(delta), &su, &sv, &sr);
          } else {
            m.accelerations(v, r, delta, &dv, &dr);
            m.accelerations(Scalar(v), Scalar(r), Scalar(delta), &sv, &sr);
          }
          ASSERT_TRUE(same_bits(du, su.v) && same_bits(dv, sv.v) && same_bits(dr, sr.v))
              << "u " << u << " v " << v << " r " << r << " delta " << delta << ": " << du << " "
              << su.v << ", " << dv << " " << sv.v << ", " << dr << " " << sr.v;
          ASSERT_TRUE(std::isfinite(dv) && std::isfinite(dr) && std::isfinite(du));
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 2 * 2 * 200);
}

}  // namespace
}  // namespace dqsd::motion
