// The torus's and the algebraic surface's equations along a ray, written once for every
// number type N of the tiers: double (fast), RunErr (robust: a double with a running error
// bound), certified's Bounded, and exact's mpq_class. N needs +, −, * and constant<N>(x).
// Coefficients are ascending: c[k] multiplies s^k.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "raycert/core/dd.h"
#include "raycert/core/fp_constants.h"
#include "raycert/shapes/algebraic.h"
#include "raycert/shapes/revolution.h"
#include "raycert/shapes/torus.h"

namespace raycert {

// A double with a bound on its distance from the exact value it stands for (Higham,
// Accuracy and Stability of Numerical Algorithms, 2nd ed., §3.3, running error analysis):
// |x − v| ≤ e. Each operation adds u·|result|; the bound's own roundings (a few
// non-negative terms) are covered by the factor 1 + 8u, underflow by 2^-1070 per step.
struct RunErr {
  double v = 0, e = 0;
};
namespace detail {
inline constexpr double run_u = fp::unit_roundoff;
inline double run_bound(double b, double v) { return (b + run_u * std::abs(v)) * (1 + 8 * run_u) + 0x1p-1070; }
}  // namespace detail
[[nodiscard]] inline RunErr operator+(const RunErr& a, const RunErr& b) {
  const DD s = two_sum(a.v, b.v);  // s.lo = 0: the sum is exact
  return {s.hi, (a.e == 0 && b.e == 0 && s.lo == 0) ? 0.0 : detail::run_bound(a.e + b.e, s.hi)};
}
[[nodiscard]] inline RunErr operator-(const RunErr& a) { return {-a.v, a.e}; }
[[nodiscard]] inline RunErr operator-(const RunErr& a, const RunErr& b) { return a + (-b); }
[[nodiscard]] inline RunErr operator*(const RunErr& a, const RunErr& b) {
  const double v = a.v * b.v;
  if (a.e == 0 && b.e == 0 && (v == 0 ? (a.v == 0 || b.v == 0) : std::fma(a.v, b.v, -v) == 0 && std::abs(v) >= 0x1p-969))
    return {v, 0.0};
  return {v, detail::run_bound(std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e, v)};
}

template <class N>
struct Constant;
template <>
struct Constant<double> {
  static double of(double x) { return x; }
};
template <>
struct Constant<RunErr> {
  static RunErr of(double x) { return {x, 0.0}; }
};
template <>
struct Constant<Bounded> {
  static Bounded of(double x) { return Bounded::exact(x); }
};
template <class N>
[[nodiscard]] N constant(double x) {
  return Constant<N>::of(x);
}

// T(o + s·d) for the torus: c[0..4] (torus.h for the formulas).
template <class N>
void torus_along(const Torus& s, const N (&o)[3], const N (&d)[3], N (&c)[5]) {
  const N a2 = constant<N>(s.major) * constant<N>(s.major);
  const N b2 = constant<N>(s.minor) * constant<N>(s.minor);
  const N G = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const N od = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const N H = od + od;
  const N K = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) - (a2 + b2);
  const N four_a2 = constant<N>(4) * a2;
  c[4] = G * G;
  const N GH = G * H;
  c[3] = GH + GH;
  const N GK = G * K;
  c[2] = H * H + (GK + GK) + four_a2 * (d[2] * d[2]);
  const N HK = H * K;
  const N zz = o[2] * d[2];
  c[1] = (HK + HK) + constant<N>(2) * four_a2 * zz;
  c[0] = K * K + four_a2 * (o[2] * o[2] - b2);
}

// A(o + s·d) for the algebraic surface: c[0..degree], each power (o_a + d_a·s)^n expanded
// (Pascal's rule: (o + d·s)^n = o·(o + d·s)^(n−1) + d·s·(o + d·s)^(n−1)), each term's
// product multiplied out. `terms` may be the surface's or a derivative's (gradient below).
template <class N>
void algebraic_along(const std::vector<AlgebraicTerm>& terms, int degree, const N (&o)[3], const N (&d)[3],
                     std::vector<N>& c) {
  int emax[3] = {0, 0, 0};
  for (const AlgebraicTerm& t : terms) {
    if (t.a == 0) continue;
    emax[0] = std::max(emax[0], t.i);
    emax[1] = std::max(emax[1], t.j);
    emax[2] = std::max(emax[2], t.k);
  }
  // pw[a][n]: the n + 1 coefficients of (o_a + d_a·s)^n
  std::vector<std::vector<N>> pw[3];
  for (int a = 0; a < 3; ++a) {
    pw[a].resize(std::size_t(emax[a] + 1));
    pw[a][0] = {constant<N>(1)};
    for (int n = 1; n <= emax[a]; ++n) {
      const std::vector<N>& p = pw[a][std::size_t(n - 1)];
      std::vector<N>& q = pw[a][std::size_t(n)];
      q.assign(std::size_t(n + 1), constant<N>(0));
      for (int k = 0; k < n; ++k) {
        q[std::size_t(k)] = q[std::size_t(k)] + o[a] * p[std::size_t(k)];
        q[std::size_t(k + 1)] = q[std::size_t(k + 1)] + d[a] * p[std::size_t(k)];
      }
    }
  }
  c.assign(std::size_t(degree + 1), constant<N>(0));
  std::vector<N> xy;
  for (const AlgebraicTerm& t : terms) {
    if (t.a == 0) continue;
    const std::vector<N>& px = pw[0][std::size_t(t.i)];
    const std::vector<N>& py = pw[1][std::size_t(t.j)];
    const std::vector<N>& pz = pw[2][std::size_t(t.k)];
    xy.assign(px.size() + py.size() - 1, constant<N>(0));
    for (std::size_t i = 0; i < px.size(); ++i)
      for (std::size_t j = 0; j < py.size(); ++j) xy[i + j] = xy[i + j] + px[i] * py[j];
    const N a = constant<N>(t.a);
    for (std::size_t i = 0; i < xy.size(); ++i) {
      const N ax = a * xy[i];
      for (std::size_t k = 0; k < pz.size(); ++k) c[i + k] = c[i + k] + ax * pz[k];
    }
  }
}

// ∂A/∂x, ∂A/∂y, ∂A/∂z as term lists (exponent times coefficient: exact in double for
// exponents ≤ 16 unless the product overflows).
[[nodiscard]] inline std::vector<AlgebraicTerm> algebraic_partial(const std::vector<AlgebraicTerm>& terms, int axis) {
  std::vector<AlgebraicTerm> p;
  for (const AlgebraicTerm& t : terms) {
    const int e = axis == 0 ? t.i : (axis == 1 ? t.j : t.k);
    if (e == 0 || t.a == 0) continue;
    AlgebraicTerm q = t;
    (axis == 0 ? q.i : (axis == 1 ? q.j : q.k)) -= 1;
    q.a = t.a * e;
    p.push_back(q);
  }
  return p;
}

// A and ∇A at a point, in double (the normals of the floating tiers).
[[nodiscard]] inline double algebraic_value(const std::vector<AlgebraicTerm>& terms, const double (&x)[3]) {
  double v = 0;
  for (const AlgebraicTerm& t : terms)
    if (t.a != 0) v += t.a * std::pow(x[0], t.i) * std::pow(x[1], t.j) * std::pow(x[2], t.k);
  return v;
}
inline void algebraic_gradient(const std::vector<AlgebraicTerm>& terms, const double (&x)[3], double (&g)[3]) {
  g[0] = g[1] = g[2] = 0;
  for (const AlgebraicTerm& t : terms) {
    if (t.a == 0) continue;
    const double px = std::pow(x[0], t.i), py = std::pow(x[1], t.j), pz = std::pow(x[2], t.k);
    if (t.i > 0) g[0] += t.a * t.i * std::pow(x[0], t.i - 1) * py * pz;
    if (t.j > 0) g[1] += t.a * t.j * px * std::pow(x[1], t.j - 1) * pz;
    if (t.k > 0) g[2] += t.a * t.k * px * py * std::pow(x[2], t.k - 1);
  }
}

// Piece k of a surface of revolution in power form: r(s) = Σ r[i]·s^i, z(s) likewise
// (revolution.h), from its Bézier control points.
template <class N>
void bezier_power(const SurfaceOfRevolution& s, int k, int axis, N (&out)[4]) {
  const N p0 = constant<N>(s.control(k, 0)[std::size_t(axis)]), p1 = constant<N>(s.control(k, 1)[std::size_t(axis)]),
          p2 = constant<N>(s.control(k, 2)[std::size_t(axis)]), p3 = constant<N>(s.control(k, 3)[std::size_t(axis)]);
  const N three = constant<N>(3);
  out[0] = p0;
  out[1] = three * (p1 - p0);
  out[2] = three * ((p0 - p1) - (p1 - p2));
  out[3] = (p3 - p0) - three * (p2 - p1);
}

// The ray's rz curve a·r² + b·z² + c·z + d = 0 (revolution.h) and e, f: from o and d.
template <class N>
struct RayConic {
  N a, b, c, d, e, f;
};
template <class N>
RayConic<N> ray_conic(const N (&o)[3], const N (&d)[3]) {
  RayConic<N> q;
  q.e = o[0] * d[0] + o[1] * d[1];
  q.f = o[0] * o[0] + o[1] * o[1];
  q.b = d[0] * d[0] + d[1] * d[1];
  q.a = -(d[2] * d[2]);
  const N z1e = d[2] * q.e, z0b = o[2] * q.b;
  q.c = constant<N>(2) * (z1e - z0b);
  q.d = o[2] * (z0b - constant<N>(2) * z1e) + q.f * (d[2] * d[2]);
  return q;
}

// K*(s) = a·r(s)² + b·z(s)² + c·z(s) + d for piece k: c7[0..6].
template <class N>
void revolution_along(const SurfaceOfRevolution& s, int k, const RayConic<N>& q, N (&c7)[7]) {
  N r[4], z[4];
  bezier_power(s, k, 0, r);
  bezier_power(s, k, 1, z);
  for (N& x : c7) x = constant<N>(0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) c7[i + j] = c7[i + j] + (q.a * r[i] * r[j] + q.b * z[i] * z[j]);
  for (int i = 0; i < 4; ++i) c7[i] = c7[i] + q.c * z[i];
  c7[0] = c7[0] + q.d;
}

// The profile's point and tangent at s on piece k, in double.
inline void profile_at(const SurfaceOfRevolution& s, int k, double t, double& r, double& z, double& dr, double& dz) {
  double R[4], Z[4];
  bezier_power(s, k, 0, R);
  bezier_power(s, k, 1, Z);
  r = ((R[3] * t + R[2]) * t + R[1]) * t + R[0];
  z = ((Z[3] * t + Z[2]) * t + Z[1]) * t + Z[0];
  dr = (3 * R[3] * t + 2 * R[2]) * t + R[1];
  dz = (3 * Z[3] * t + 2 * Z[2]) * t + Z[1];
}

// The surface's unit normal at the point p of piece k at s (revolution.h), and its [u,v].
inline void revolution_normal(const SurfaceOfRevolution& s, int k, double t, const double (&p)[3], double (&n)[3]) {
  double r, z, dr, dz;
  profile_at(s, k, t, r, z, dr, dz);
  const double rho = std::hypot(p[0], p[1]);
  if (rho > 0) {
    n[0] = dz * p[0] / rho;
    n[1] = dz * p[1] / rho;
    n[2] = -dr;
  } else {
    n[0] = n[1] = 0;
    n[2] = dr > 0 ? -1.0 : 1.0;
  }
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& x : n) x = l > 0 ? x / l : 0.0;
}
inline void revolution_uv(const SurfaceOfRevolution& s, int k, double t, const double (&p)[3], double& u, double& v) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  double f = std::atan2(p[1], p[0]) / two_pi;
  if (f < 0) f += 1;
  u = f >= 1 ? 0.0 : f;
  v = (k + t) / s.pieces();
}

// The torus's outward gradient ∇T/4 at a point, and its [u,v] (torus.h).
inline void torus_gradient(const Torus& s, const double (&x)[3], double (&g)[3]) {
  const double a2 = s.major * s.major;
  const double k = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - (a2 + s.minor * s.minor);
  g[0] = k * x[0];
  g[1] = k * x[1];
  g[2] = (k + 2 * a2) * x[2];
}
inline void torus_uv(const Torus& s, const double (&x)[3], double& u, double& v) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  auto wrap = [](double a) {  // an angle in (−π, π] as a fraction of a turn in [0, 1)
    double f = a / two_pi;
    if (f < 0) f += 1;
    return f >= 1 ? 0.0 : f;
  };
  u = wrap(std::atan2(x[1], x[0]));
  v = wrap(std::atan2(x[2], std::hypot(x[0], x[1]) - s.major));
}

}  // namespace raycert
