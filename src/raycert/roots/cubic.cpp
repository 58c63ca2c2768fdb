#include "raycert/roots/cubic.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>

#include "raycert/roots/quadratic.h"

namespace raycert::roots {
namespace {

// The exponent k with 2^k ≥ roughly max(|B|, |C|^(1/2), |D|^(1/3)) (zeros ignored).
int scale_exponent(const double* c, int n) {
  int k = INT_MIN;
  for (int i = 1; i <= n; ++i)
    if (c[i - 1] != 0 && std::isfinite(c[i - 1])) k = std::max(k, (detail::exponent(c[i - 1]) + i) / i);
  return k == INT_MIN ? 0 : k;
}

}  // namespace

int cubic_closed_form(double a, double b, double c, double d, double t[3]) {
  if (a == 0) {
    const QuadraticRoots q = solve(b, c / 2, d);
    for (int k = 0; k < q.n; ++k) t[k] = q.t[k];
    return q.n;
  }
  const double inv = 1 / a;
  double m[3] = {b * inv, c * inv, d * inv};
  const int k = scale_exponent(m, 3);
  const double B = detail::scale2(m[0], -k), C = detail::scale2(m[1], -2 * k), D = detail::scale2(m[2], -3 * k);
  const double Q = (B * B - 3 * C) / 9, R = (2 * B * B * B - 9 * B * C + 27 * D) / 54;
  const double Q3 = Q * Q * Q, R2 = R * R, B3 = B / 3;
  int n;
  if (R2 < Q3) {
    const double th = std::acos(std::clamp(R / std::sqrt(Q3), -1.0, 1.0));
    const double s = -2 * std::sqrt(Q);
    constexpr double tau = 2 * std::numbers::pi;
    t[0] = s * std::cos(th / 3) - B3;
    t[1] = s * std::cos((th + tau) / 3) - B3;
    t[2] = s * std::cos((th - tau) / 3) - B3;
    n = 3;
  } else {
    const double S = -std::copysign(std::cbrt(std::abs(R) + std::sqrt(R2 - Q3)), R);
    t[0] = S + (S != 0 ? Q / S : 0.0) - B3;
    n = 1;
  }
  for (int i = 0; i < n; ++i) t[i] = detail::scale2(t[i], k);
  return n;
}

int cubic_discriminant_sign(const Poly& p) {
  for (int i = 0; i <= 3; ++i)
    if (p.e[i] != 0 || !in_sum_range(p.a[i])) return 0;  // exact coefficients, no under/overflow
  const double a = p.a[3], b = p.a[2], c = p.a[1], d = p.a[0];
  const double t[5] = {18 * a * b * c * d, -4 * b * b * b * d, b * b * c * c, -4 * a * c * c * c, -27 * a * a * d * d};
  return certified_sum_sign(t, 5);
}

RootItems cubic_items(const Poly& p, double lo, double hi, bool coarse) {
  double h[3];
  const int nh = cubic_closed_form(p.a[3], p.a[2], p.a[1], p.a[0], h);
  // the short way: three bracketed roots are all of them; one, when Δ < 0 says it is the
  // only real root
  RootItems out;
  if (nh == 3 && bracket_all_roots(p, h, 3, lo, hi, coarse, out)) return out;
  if (nh == 1 && cubic_discriminant_sign(p) < 0 && bracket_all_roots(p, h, 1, lo, hi, coarse, out)) return out;
  // else the critical points from the quadratic p', then isolation with closed-form starts
  const RootItems crit = quadratic_items(derivative(p), lo, hi);
  return isolate(p, crit, lo, hi, h, nh, coarse);
}

PolyRoots<6> solve_cubic(double a, double b, double c, double d, double tmin, double tmax) {
  Poly p;
  p.d = 3;
  p.a[0] = d;
  p.a[1] = c;
  p.a[2] = b;
  p.a[3] = a;
  return to_poly_roots<6>(solve_front(p, tmin, tmax));
}

}  // namespace raycert::roots
