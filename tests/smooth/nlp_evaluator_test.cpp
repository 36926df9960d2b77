// The smoothing NLP's exact derivatives (Jet2 through the templated model) against finite
// differences, on random points of random problems: gradient, Jacobian, Hessian of the Lagrangian.
#include "nlp_evaluator.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "dqsd/ship/ship.hpp"
#include "jet.hpp"
#include "random_problem.hpp"
#include "test_tier.hpp"

namespace dqsd::smooth {
namespace {

// Central differences with one Richardson step: error O(e⁴). Steps by variable kind (x, y, ψ, v,
// r, δ, δc), and for h.
double step_for(int index) {
  if (index == NlpEvaluator::h_index()) return 1e-3;
  // A knot's x, y, ψ, v, r, δ, u and the order after it.
  static const double steps[kKnotSize] = {0.1, 0.1, 1e-4, 1e-3, 2e-6, 1e-4, 1e-3, 1e-4};
  return steps[(index - 1) % kKnotSize];
}

double derivative(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x,
                  int i) {
  const auto d = [&](double e) {
    const double x0 = x[static_cast<std::size_t>(i)];
    x[static_cast<std::size_t>(i)] = x0 + e;
    const double a = f(x);
    x[static_cast<std::size_t>(i)] = x0 - e;
    const double b = f(x);
    x[static_cast<std::size_t>(i)] = x0;
    return (a - b) / (2.0 * e);
  };
  const double e = step_for(i);
  return (4.0 * d(0.5 * e) - d(e)) / 3.0;
}

constexpr double kRelTol = 1e-6;

void expect_close(double exact, double fd, double scale, const std::string& what) {
  EXPECT_NEAR(exact, fd, kRelTol * std::max({1.0, std::abs(fd), scale})) << what;
}

std::vector<double> random_point(const NlpEvaluator& nlp, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x = nlp.starting_point();
  x[0] += 5.0 * u(rng);
  for (std::size_t i = 1; i < x.size(); ++i) {
    static const double spread[kKnotSize] = {50.0, 50.0, 0.2, 0.2, 0.002, 0.1, 0.3, 0.1};
    x[i] += spread[(i - 1) % kKnotSize] * u(rng);
  }
  return x;
}

class NlpDerivatives : public ::testing::TestWithParam<motion::YawTerms> {};

// Kijima's second-order terms use β|β| and r'|r'|, whose second derivatives jump at 0, and the
// QSD switches radii at its body axes (eq. 3), where (|x|/R)^k's second derivative jumps. Finite
// differences of the gradient are meaningless where the stencil straddles such a kink; this is the
// change of the exact Hessian entry across the stencil (a jump shows up as a large change).
double hessian_jumps(const NlpEvaluator& nlp, std::vector<double> x, double sigma,
                     const std::vector<double>& lambda, int a, int b, int along) {
  const auto entry = [&](double shift) {
    std::vector<double> y = x;
    y[static_cast<std::size_t>(along)] += shift;
    std::vector<double> hv(static_cast<std::size_t>(nlp.hessian_nonzeros()));
    nlp.hessian_values(y.data(), sigma, lambda.data(), hv.data());
    double v = 0.0;
    for (std::size_t e = 0; e < hv.size(); ++e) {
      if (nlp.hessian_rows()[e] == a && nlp.hessian_cols()[e] == b) v += hv[e];
    }
    return v;
  };
  return std::abs(entry(step_for(along)) - entry(-step_for(along)));
}

TEST_P(NlpDerivatives, MatchFiniteDifferences) {
  const ship::Ship ship = ship::preset("esso-osaka");
  int hessian_entries = 0, kinks = 0;
  for (const motion::SurgeMode surge : {motion::SurgeMode::held, motion::SurgeMode::free}) {
    SCOPED_TRACE(surge == motion::SurgeMode::free ? "surge free" : "surge held");
    const motion::SwayYawModel model(ship, 7.0, GetParam(), surge);
    // Four random problems; two in the fast tier (the sanitizers: 2 minutes for four there).
    const unsigned problems = dqsd::testing::fast_tier() ? 2 : 4;
    for (unsigned seed = 1; seed <= problems; ++seed) {
      const SmoothingProblem P = testing::random_problem(model, ship.particulars, 3, 2, seed);
      const NlpEvaluator nlp(P);
      std::mt19937 rng(seed);
      for (int point = 0; point < 3; ++point) {
        const std::vector<double> x = random_point(nlp, rng);
        const int n = nlp.variables(), m = nlp.constraints();
        // Gradient of the objective.
        std::vector<double> grad(static_cast<std::size_t>(n));
        nlp.objective_gradient(x.data(), grad.data());
        const auto f = [&nlp](const std::vector<double>& y) { return nlp.objective(y.data()); };
        for (int i = 0; i < n; ++i)
          expect_close(grad[static_cast<std::size_t>(i)], derivative(f, x, i), 0.0,
                       "df/dx" + std::to_string(i));
        // Jacobian, entry by entry (dense copy of the sparse one).
        std::vector<double> jv(static_cast<std::size_t>(nlp.jacobian_nonzeros()));
        nlp.jacobian_values(x.data(), jv.data());
        std::vector<double> J(static_cast<std::size_t>(n * m), 0.0);
        for (std::size_t e = 0; e < jv.size(); ++e) {
          J[static_cast<std::size_t>(nlp.jacobian_rows()[e] * n + nlp.jacobian_cols()[e])] += jv[e];
        }
        for (int r = 0; r < m; ++r) {
          const auto g = [&nlp, r, m](const std::vector<double>& y) {
            std::vector<double> out(static_cast<std::size_t>(m));
            nlp.constraint_values(y.data(), out.data());
            return out[static_cast<std::size_t>(r)];
          };
          for (int i = 0; i < n; ++i) {
            expect_close(J[static_cast<std::size_t>(r * n + i)], derivative(g, x, i), 0.0,
                         "dg" + std::to_string(r) + "/dx" + std::to_string(i));
          }
        }
        // Hessian of the Lagrangian: finite differences of its exact gradient.
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<double> lambda(static_cast<std::size_t>(m));
        for (auto& l : lambda) l = u(rng);
        const double sigma = 0.7;
        std::vector<double> hv(static_cast<std::size_t>(nlp.hessian_nonzeros()));
        nlp.hessian_values(x.data(), sigma, lambda.data(), hv.data());
        std::vector<double> H(static_cast<std::size_t>(n * n), 0.0);
        for (std::size_t e = 0; e < hv.size(); ++e) {
          EXPECT_GE(nlp.hessian_rows()[e], nlp.hessian_cols()[e]);  // lower triangle
          H[static_cast<std::size_t>(nlp.hessian_rows()[e] * n + nlp.hessian_cols()[e])] += hv[e];
        }
        // ∂(∇L)_a/∂x_b for b <= a; by symmetry, differentiate along whichever variable has the
        // larger step (the yaw rate's small step would let rounding dominate).
        const auto lagrangian_gradient = [&](int a, const std::vector<double>& y) {
          std::vector<double> gf(static_cast<std::size_t>(n)), jy(jv.size());
          nlp.objective_gradient(y.data(), gf.data());
          nlp.jacobian_values(y.data(), jy.data());
          double s = sigma * gf[static_cast<std::size_t>(a)];
          for (std::size_t e = 0; e < jy.size(); ++e) {
            if (nlp.jacobian_cols()[e] == a)
              s += lambda[static_cast<std::size_t>(nlp.jacobian_rows()[e])] * jy[e];
          }
          return s;
        };
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b <= a; ++b) {
            const bool along_b = step_for(b) >= step_for(a);
            const int row = along_b ? a : b, col = along_b ? b : a;
            const auto grad_row = [&lagrangian_gradient, row](const std::vector<double>& y) {
              return lagrangian_gradient(row, y);
            };
            const double exact = H[static_cast<std::size_t>(a * n + b)],
                         fd = derivative(grad_row, x, col);
            ++hessian_entries;
            if (std::abs(exact - fd) > kRelTol * std::max(1.0, std::abs(fd)) &&
                hessian_jumps(nlp, x, sigma, lambda, a, b, col) > std::abs(exact - fd)) {
              ++kinks;  // the stencil straddles one of those kinks: FD invalid there
              continue;
            }
            expect_close(exact, fd, 0.0, "H(" + std::to_string(a) + "," + std::to_string(b) + ")");
          }
        }
      }
    }
  }
  // Kinks are rare: almost every entry is compared.
  EXPECT_LE(kinks, hessian_entries / 100)
      << kinks << " of " << hessian_entries << " Hessian entries at a kink";
}

INSTANTIATE_TEST_SUITE_P(Models, NlpDerivatives,
                         ::testing::Values(motion::YawTerms::linear,
                                           motion::YawTerms::with_nonlinear));

// The jet's own arithmetic against closed forms: f = x² y + sin(x) / y at (1.3, 0.7).
TEST(Jet2, ClosedFormDerivatives) {
  using J = Jet2<2>;
  const J x = J::variable(1.3, 0), y = J::variable(0.7, 1);
  const J f = x * x * y + sin(x) / y;
  const double X = 1.3, Y = 0.7;
  EXPECT_NEAR(f.v, X * X * Y + std::sin(X) / Y, 1e-14);
  EXPECT_NEAR(f.g[0], 2 * X * Y + std::cos(X) / Y, 1e-14);
  EXPECT_NEAR(f.g[1], X * X - std::sin(X) / (Y * Y), 1e-14);
  EXPECT_NEAR(f.hessian(0, 0), 2 * Y - std::sin(X) / Y, 1e-13);
  EXPECT_NEAR(f.hessian(1, 0), 2 * X - std::cos(X) / (Y * Y), 1e-13);
  EXPECT_NEAR(f.hessian(0, 1), f.hessian(1, 0), 0.0);
  EXPECT_NEAR(f.hessian(1, 1), 2 * std::sin(X) / (Y * Y * Y), 1e-13);
  const J p = pow(x, 2.5), s = sqrt(y), a = abs(-1.0 * x), c = cos(y);
  EXPECT_NEAR(p.hessian(0, 0), 2.5 * 1.5 * std::pow(X, 0.5), 1e-13);
  EXPECT_NEAR(s.hessian(1, 1), -0.25 * std::pow(Y, -1.5), 1e-13);
  EXPECT_NEAR(a.g[0], 1.0, 0.0);
  EXPECT_NEAR(c.hessian(1, 1), -std::cos(Y), 1e-14);
}

}  // namespace
}  // namespace dqsd::smooth
