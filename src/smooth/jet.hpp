#pragma once
// A second-order forward-mode scalar: value, gradient and Hessian with respect to N inputs.
// The NLP's models are written once, templated on the scalar (STYLE.md §7); with double they give
// values, with Jet2<N> exact first and second derivatives (the chain rule applied operation by
// operation, Griewank & Walther 2008, "Evaluating Derivatives", ch. 13 on univariate Taylor
// propagation; here in its simplest dense form). The Hessian is symmetric and kept as its lower
// triangle, row by row: entry (i, j), j <= i, at i (i + 1) / 2 + j.
#include <array>
#include <cmath>
#include <cstddef>

namespace dqsd::smooth {

template <int N>
struct Jet2 {
  static constexpr int kTri = N * (N + 1) / 2;
  double v = 0.0;
  std::array<double, N> g{};
  std::array<double, kTri> h{};

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  /// Input i of the N, at value x.
  static Jet2 variable(double x, int i) {
    Jet2 j(x);
    j.g[static_cast<std::size_t>(i)] = 1.0;
    return j;
  }
  double hessian(int i, int j) const {
    return i >= j ? h[static_cast<std::size_t>(i * (i + 1) / 2 + j)]
                  : h[static_cast<std::size_t>(j * (j + 1) / 2 + i)];
  }
};

namespace detail {
/// out = f(a) for a scalar function with f' = d1 and f'' = d2 at a.v.
template <int N>
Jet2<N> chain(const Jet2<N>& a, double f, double d1, double d2) {
  Jet2<N> o(f);
  for (int i = 0; i < N; ++i) o.g[i] = d1 * a.g[i];
  std::size_t k = 0;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= i; ++j, ++k) o.h[k] = d1 * a.h[k] + d2 * a.g[i] * a.g[j];
  }
  return o;
}
}  // namespace detail

template <int N>
Jet2<N> operator+(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> o(a.v + b.v);
  for (int i = 0; i < N; ++i) o.g[i] = a.g[i] + b.g[i];
  for (int k = 0; k < Jet2<N>::kTri; ++k) o.h[k] = a.h[k] + b.h[k];
  return o;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> o(a.v - b.v);
  for (int i = 0; i < N; ++i) o.g[i] = a.g[i] - b.g[i];
  for (int k = 0; k < Jet2<N>::kTri; ++k) o.h[k] = a.h[k] - b.h[k];
  return o;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a) {
  return Jet2<N>(0.0) - a;
}
template <int N>
Jet2<N> operator*(double s, const Jet2<N>& a) {
  Jet2<N> o(s * a.v);
  for (int i = 0; i < N; ++i) o.g[i] = s * a.g[i];
  for (int k = 0; k < Jet2<N>::kTri; ++k) o.h[k] = s * a.h[k];
  return o;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, double s) {
  return s * a;
}
template <int N>
Jet2<N> operator+(const Jet2<N>& a, double s) {
  Jet2<N> o = a;
  o.v += s;
  return o;
}
template <int N>
Jet2<N> operator+(double s, const Jet2<N>& a) {
  return a + s;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, double s) {
  return a + (-s);
}
template <int N>
Jet2<N> operator-(double s, const Jet2<N>& a) {
  return (-1.0 * a) + s;
}
/// (ab)'' = a b'' + b a'' + a' b'ᵀ + b' a'ᵀ.
template <int N>
Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> o(a.v * b.v);
  for (int i = 0; i < N; ++i) o.g[i] = a.v * b.g[i] + b.v * a.g[i];
  // The value-scaled Hessians first, over the whole triangle (contiguous, so it vectorises), then
  // the outer products row by row.
  for (int k = 0; k < Jet2<N>::kTri; ++k) o.h[k] = a.v * b.h[k] + b.v * a.h[k];
  std::size_t k = 0;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= i; ++j, ++k) o.h[k] += a.g[i] * b.g[j] + b.g[i] * a.g[j];
  }
  return o;
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, double s) {
  return (1.0 / s) * a;
}
template <int N>
Jet2<N> inverse(const Jet2<N>& a) {
  const double i = 1.0 / a.v;
  return detail::chain(a, i, -i * i, 2.0 * i * i * i);
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  return a * inverse(b);
}
template <int N>
Jet2<N> operator/(double s, const Jet2<N>& b) {
  return s * inverse(b);
}
template <int N>
Jet2<N>& operator+=(Jet2<N>& a, const Jet2<N>& b) {
  return a = a + b;
}

template <int N>
Jet2<N> sin(const Jet2<N>& a) {
  const double s = std::sin(a.v);
  return detail::chain(a, s, std::cos(a.v), -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& a) {
  const double c = std::cos(a.v);
  return detail::chain(a, c, -std::sin(a.v), -c);
}
template <int N>
Jet2<N> exp(const Jet2<N>& a) {
  const double e = std::exp(a.v);
  return detail::chain(a, e, e, e);
}
template <int N>
Jet2<N> sqrt(const Jet2<N>& a) {
  const double s = std::sqrt(a.v);
  return detail::chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}
/// |a|: exact away from 0 (the one-sided derivative at 0 is taken as +1).
template <int N>
Jet2<N> abs(const Jet2<N>& a) {
  return detail::chain(a, std::abs(a.v), a.v >= 0.0 ? 1.0 : -1.0, 0.0);
}
/// a^p for a > 0.
template <int N>
Jet2<N> pow(const Jet2<N>& a, double p) {
  const double f = std::pow(a.v, p);
  return detail::chain(a, f, p * f / a.v, p * (p - 1.0) * f / (a.v * a.v));
}

/// A jet over inputs 0..M-1 as a jet over inputs Offset..Offset+M-1 of N (the others constant).
template <int N, int Offset, int M>
Jet2<N> embed(const Jet2<M>& a) {
  static_assert(Offset + M <= N, "embedding out of range");
  Jet2<N> o(a.v);
  for (int i = 0; i < M; ++i)
    o.g[static_cast<std::size_t>(i + Offset)] = a.g[static_cast<std::size_t>(i)];
  std::size_t k = 0;
  for (int i = 0; i < M; ++i) {
    const int I = i + Offset;
    for (int j = 0; j <= i; ++j, ++k)
      o.h[static_cast<std::size_t>(I * (I + 1) / 2 + j + Offset)] = a.h[k];
  }
  return o;
}

/// f(u(z)) from f's jet over M inner variables (at u's values) and u's jets over N inputs:
///   ∇f = Σ_a f_a ∇u_a,   ∇²f = Σ_a f_a ∇²u_a + Σ_ab f_ab ∇u_a ∇u_bᵀ   (the chain rule).
template <int N, int M>
Jet2<N> compose(const Jet2<M>& f, const Jet2<N>* u) {
  Jet2<N> o(f.v);
  for (int a = 0; a < M; ++a) {
    const double fa = f.g[static_cast<std::size_t>(a)];
    for (int i = 0; i < N; ++i)
      o.g[static_cast<std::size_t>(i)] += fa * u[a].g[static_cast<std::size_t>(i)];
    for (int k = 0; k < Jet2<N>::kTri; ++k)
      o.h[static_cast<std::size_t>(k)] += fa * u[a].h[static_cast<std::size_t>(k)];
  }
  for (int a = 0; a < M; ++a) {
    for (int b = 0; b < M; ++b) {
      const double fab = f.hessian(a, b);
      if (fab == 0.0) continue;
      std::size_t k = 0;
      for (int i = 0; i < N; ++i) {
        for (int j = 0; j <= i; ++j, ++k) {
          o.h[k] += fab * u[a].g[static_cast<std::size_t>(i)] * u[b].g[static_cast<std::size_t>(j)];
        }
      }
    }
  }
  return o;
}

/// The smoother's lift: dynamics jets over (ψ, v, r, δ, u, δc, h) into jets over (x, y, ψ, ..., h).
inline Jet2<9> lift(const Jet2<7>& a) {
  return embed<9, 2>(a);
}
inline double lift(double a) {
  return a;
}

/// g(a) for a scalar function given by its value and first two derivatives at a's value: the
/// chain rule for jets, the value itself for doubles.
template <int N>
Jet2<N> apply(const Jet2<N>& a, double f, double d1, double d2) {
  return detail::chain(a, f, d1, d2);
}
inline double apply(double /*a*/, double f, double /*d1*/, double /*d2*/) {
  return f;
}

template <int N>
double value_of(const Jet2<N>& a) {
  return a.v;
}
inline double value_of(double a) {
  return a;
}

}  // namespace dqsd::smooth
