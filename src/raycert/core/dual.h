// Forward-mode automatic differentiation: a value and N partial derivatives, on any number
// type T (double, Interval, MPFI), by the chain rule through each operation. On intervals
// the derivatives enclose the true ones over the whole argument set (the same rules,
// evaluated in interval arithmetic), which is what interval Newton needs.
//   (a·b)' = a'b + ab'   (a/b)' = (a' − (a/b)·b')/b   sin' = cos   cos' = −sin
//   tan' = 1 + tan²   exp' = exp   log' = 1/x   sqrt' = 1/(2√x)   |x|' = sign(x)
//   (x^n)' = n·x^(n−1)   (a^b)' = a^b·(b'·log a + b·a'/a)
#pragma once

#include <array>
#include <cmath>

namespace raycert {

// x^n by repeated squaring (n may be negative: 1/x^|n|).
template <class T>
[[nodiscard]] T ipow_by_squaring(const T& x, int n) {
  const bool inv = n < 0;
  unsigned m = inv ? unsigned(-(long long)n) : unsigned(n);
  T result(1.0), base = x;
  bool first = true;
  while (m != 0) {
    if (m & 1u) {
      result = first ? base : result * base;
      first = false;
    }
    m >>= 1u;
    if (m != 0) base = base * base;
  }
  return inv ? T(1.0) / result : result;
}
[[nodiscard]] inline double ipow(double x, int n) { return ipow_by_squaring(x, n); }

inline double sign_of(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }


template <class T, int N>
struct Dual {
  T v;
  std::array<T, N> d;
  Dual() : v(0.0) { d.fill(T(0.0)); }
  Dual(double c) : v(c) { d.fill(T(0.0)); }  // NOLINT(google-explicit-constructor): a constant
  Dual(T value, std::array<T, N> der) : v(std::move(value)), d(std::move(der)) {}
  // the variable number k (∂/∂k = 1)
  static Dual variable(T value, int k) {
    Dual r;
    r.v = std::move(value);
    r.d[std::size_t(k)] = T(1.0);
    return r;
  }
};

namespace detail {
// r.d = f' · a.d
template <class T, int N>
Dual<T, N> chain(T value, const T& fprime, const Dual<T, N>& a) {
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = fprime * a.d[k];
  return {std::move(value), std::move(d)};
}
}  // namespace detail

template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& a, const Dual<T, N>& b) {
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = a.d[k] + b.d[k];
  return {a.v + b.v, std::move(d)};
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a, const Dual<T, N>& b) {
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = a.d[k] - b.d[k];
  return {a.v - b.v, std::move(d)};
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& a) {
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = -a.d[k];
  return {-a.v, std::move(d)};
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, const Dual<T, N>& b) {
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = a.d[k] * b.v + a.v * b.d[k];
  return {a.v * b.v, std::move(d)};
}
template <class T, int N>
Dual<T, N> operator/(const Dual<T, N>& a, const Dual<T, N>& b) {
  T q = a.v / b.v;
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = (a.d[k] - q * b.d[k]) / b.v;
  return {std::move(q), std::move(d)};
}
template <class T, int N>
Dual<T, N> sin(const Dual<T, N>& a) {
  using std::cos, std::sin;
  return detail::chain(T(sin(a.v)), T(cos(a.v)), a);
}
template <class T, int N>
Dual<T, N> cos(const Dual<T, N>& a) {
  using std::cos, std::sin;
  return detail::chain(T(cos(a.v)), T(-sin(a.v)), a);
}
template <class T, int N>
Dual<T, N> tan(const Dual<T, N>& a) {
  using std::tan;
  T t = tan(a.v);
  return detail::chain(t, T(T(1.0) + t * t), a);
}
template <class T, int N>
Dual<T, N> exp(const Dual<T, N>& a) {
  using std::exp;
  T e = exp(a.v);
  return detail::chain(e, e, a);
}
template <class T, int N>
Dual<T, N> log(const Dual<T, N>& a) {
  using std::log;
  return detail::chain(T(log(a.v)), T(T(1.0) / a.v), a);
}
template <class T, int N>
Dual<T, N> sqrt(const Dual<T, N>& a) {
  using std::sqrt;
  T r = sqrt(a.v);
  return detail::chain(r, T(T(0.5) / r), a);
}
// |x|' = sign(x); on intervals sign_of encloses it ([−1, 1] where x may be 0).
template <class T, int N>
Dual<T, N> abs(const Dual<T, N>& a) {
  using std::abs;
  return detail::chain(T(abs(a.v)), sign_of(a.v), a);
}
template <class T, int N>
Dual<T, N> ipow(const Dual<T, N>& a, int n) {
  if (n == 0) return Dual<T, N>(1.0);
  return detail::chain(T(ipow(a.v, n)), T(T(double(n)) * ipow(a.v, n - 1)), a);
}
template <class T, int N>
Dual<T, N> pow(const Dual<T, N>& a, const Dual<T, N>& b) {
  using std::log, std::pow;
  T p = pow(a.v, b.v);
  T la = log(a.v);
  std::array<T, N> d;
  for (std::size_t k = 0; k < std::size_t(N); ++k) d[k] = p * (b.d[k] * la + b.v * a.d[k] / a.v);
  return {std::move(p), std::move(d)};
}

}  // namespace raycert
