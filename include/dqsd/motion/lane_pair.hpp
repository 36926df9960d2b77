#pragma once
// Two numbers that go through the same arithmetic, lane by lane: the sway force and the yaw
// moment of eq. (8) are such a pair, as are the two square roots of the surge model. For double
// the pair is one 16-byte vector (GCC's vector extension; one SSE2 instruction does both lanes on
// x86-64), for other scalars (the smoother's jets) two of them. IEEE 754 rounds each lane of a
// vector operation as it rounds the scalar one, so an expression written with pairs gives, lane by
// lane, the bits of the same expression written twice with scalars (test: LanePair in
// tests/motion).
#include <cmath>

namespace dqsd::motion {

/// (first, second) for any scalar T with + - * and sqrt.
template <class T>
struct LanePair {
  T first, second;
};

/// The double pair: one vector register.
template <>
struct LanePair<double> {
  using Vector = double __attribute__((vector_size(16)));
  Vector v;

  LanePair() : v{0.0, 0.0} {}
  LanePair(double a, double b) : v{a, b} {}
  explicit LanePair(Vector w) : v(w) {}
};

template <class T>
const T& first(const LanePair<T>& p) {
  return p.first;
}
template <class T>
const T& second(const LanePair<T>& p) {
  return p.second;
}
inline double first(const LanePair<double>& p) {
  return p.v[0];
}
inline double second(const LanePair<double>& p) {
  return p.v[1];
}

// Generic lanes: each operation applied to both.
template <class T>
LanePair<T> operator+(const LanePair<T>& a, const LanePair<T>& b) {
  return {a.first + b.first, a.second + b.second};
}
template <class T>
LanePair<T> operator-(const LanePair<T>& a, const LanePair<T>& b) {
  return {a.first - b.first, a.second - b.second};
}
template <class T>
LanePair<T> operator*(const LanePair<T>& a, const LanePair<T>& b) {
  return {a.first * b.first, a.second * b.second};
}
/// A pair of variables plus or minus a pair of constants.
template <class T>
LanePair<T> operator+(const LanePair<T>& a, const LanePair<double>& c) {
  return {a.first + first(c), a.second + second(c)};
}
template <class T>
LanePair<T> operator-(const LanePair<T>& a, const LanePair<double>& c) {
  return {a.first - first(c), a.second - second(c)};
}
/// A pair of constants times a scalar (the constants' products with one variable).
template <class T>
LanePair<T> operator*(const LanePair<double>& c, const T& x) {
  return {first(c) * x, second(c) * x};
}
template <class T>
LanePair<T> operator*(const T& x, const LanePair<T>& a) {
  return {x * a.first, x * a.second};
}
template <class T>
LanePair<T> operator*(const LanePair<T>& a, const T& x) {
  return {a.first * x, a.second * x};
}
template <class T>
LanePair<T> operator*(const LanePair<T>& a, const LanePair<double>& c) {
  return {a.first * first(c), a.second * second(c)};
}
template <class T>
LanePair<T> sqrt(const LanePair<T>& a) {
  using std::sqrt;
  return {sqrt(a.first), sqrt(a.second)};
}

// Double lanes: vector operations (more specialised, so chosen over the templates).
inline LanePair<double> operator+(const LanePair<double>& a, const LanePair<double>& b) {
  return LanePair<double>(a.v + b.v);
}
inline LanePair<double> operator-(const LanePair<double>& a, const LanePair<double>& b) {
  return LanePair<double>(a.v - b.v);
}
inline LanePair<double> operator*(const LanePair<double>& a, const LanePair<double>& b) {
  return LanePair<double>(a.v * b.v);
}
inline LanePair<double> operator*(const LanePair<double>& a, double x) {
  return LanePair<double>(a.v * x);
}
inline LanePair<double> operator*(double x, const LanePair<double>& a) {
  return LanePair<double>(x * a.v);
}
inline LanePair<double> sqrt(const LanePair<double>& a) {
#if defined(__SSE2__)
  return LanePair<double>(__builtin_ia32_sqrtpd(a.v));
#else
  return {std::sqrt(a.v[0]), std::sqrt(a.v[1])};
#endif
}

}  // namespace dqsd::motion
