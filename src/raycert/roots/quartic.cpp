#include "raycert/roots/quartic.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>
#include <utility>

#include "raycert/roots/cubic.h"
#include "raycert/roots/quadratic.h"

namespace raycert::roots {
namespace {

// The largest real root of φ³ + g·φ² + h·φ + k (g, h, k of moderate size: the quartic is
// scaled), by Viète's or Cardano's formula for that root alone, then Newton while |f|
// decreases.
double largest_cubic_root(double g, double h, double k) {
  const double Q = (g * g - 3 * h) / 9, R = (2 * g * g * g - 9 * g * h + 27 * k) / 54;
  const double Q3 = Q * Q * Q, R2 = R * R, g3 = g / 3;
  double x;
  if (R2 < Q3) {
    // roots −2√Q·cos((θ + 2πj)/3) − g/3; the largest is j = 1 (the cosine in [−1, −½])
    const double th = std::acos(std::clamp(R / std::sqrt(Q3), -1.0, 1.0));
    x = -2 * std::sqrt(Q) * std::cos((th + 2 * std::numbers::pi) / 3) - g3;
  } else {
    const double S = -std::copysign(std::cbrt(std::abs(R) + std::sqrt(R2 - Q3)), R);
    const double T = S + (S != 0 ? Q / S : 0.0);
    x = T - g3;
    // R² = Q³: the other root −T/2 − g/3 is double (Cardano's one real root is then the
    // simple one); near that, in rounding, it may be the largest real root (a biquadratic
    // with a double complex pair, the torus along its axis), so it is taken when larger
    if (R2 - Q3 <= 0x1p-24 * R2 && -T / 2 - g3 > x) x = -T / 2 - g3;
  }
  auto f = [&](double y) { return ((y + g) * y + h) * y + k; };
  double fx = f(x);
  for (int it = 0; it < 4 && fx != 0; ++it) {
    const double df = (3 * x + 2 * g) * x + h;
    if (df == 0) break;
    const double y = x - fx / df, fy = f(y);
    if (!(std::abs(fy) < std::abs(fx))) break;
    x = y;
    fx = fy;
  }
  return x;
}

struct Factors {
  double a1, b1, a2, b2;
};

// Residuals of (x² + α₁x + β₁)(x² + α₂x + β₂) against x⁴ + a·x³ + b·x² + c·x + d.
void residual(const Factors& f, double a, double b, double c, double d, double F[4]) {
  F[0] = f.a1 + f.a2 - a;
  F[1] = f.b1 + f.b2 + f.a1 * f.a2 - b;
  F[2] = f.a1 * f.b2 + f.a2 * f.b1 - c;
  F[3] = f.b1 * f.b2 - d;
}
// The size of a residual: the sum of the coefficients' relative errors (absolute where the
// coefficient is 0), so that a small coefficient (a root near 0) weighs as much as a big one.
double size(const double F[4], double a, double b, double c, double d) {
  auto rel = [](double f, double x) { return x != 0 ? std::abs(f / x) : std::abs(f); };
  return rel(F[0], a) + rel(F[1], b) + rel(F[2], c) + rel(F[3], d);
}

// One Newton–Raphson step on the factor coefficients, J·δ = −F with J the Jacobian
// (columns α₁, β₁, α₂, β₂). δα₂ = −F₀ − δα₁ from the first row leaves, for (δα₁, δβ₁, δβ₂),
//   [α₂−α₁ 1 1; β₂−β₁ α₂ α₁; 0 β₂ β₁]·(x, y, w) = (R₂, R₃, R₄),
//   R₂ = −F₁ + α₁F₀, R₃ = −F₂ + β₁F₀, R₄ = −F₃,
// solved by Cramer's rule; its determinant (α₂−α₁)(α₂β₁ − α₁β₂) + (β₂−β₁)² is the resultant
// of the two quadratic factors (zero when they share a root). False if it is 0.
bool newton_step(Factors& f, const double F[4]) {
  const double da = f.a2 - f.a1, db = f.b2 - f.b1, m = f.a2 * f.b1 - f.a1 * f.b2;
  const double det = da * m + db * db;
  if (det == 0 || !std::isfinite(det)) return false;
  const double R2 = -F[1] + f.a1 * F[0], R3 = -F[2] + f.b1 * F[0], R4 = -F[3];
  const double x = (R2 * m + R3 * db - R4 * da) / det;
  const double y = (da * (R3 * f.b1 - f.a1 * R4) - R2 * db * f.b1 + db * R4) / det;
  const double w = (da * (f.a2 * R4 - R3 * f.b2) - db * R4 + R2 * db * f.b2) / det;
  const double z = -F[0] - x;
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(w))) return false;
  f.a1 += x;
  f.b1 += y;
  f.a2 += z;
  f.b2 += w;
  return true;
}

// x² + α·x + β = 0 without cancellation; appends to out (real first is the caller's sort).
void quadratic_pair(double al, double be, QuarticComplexRoots& out, double* re, double* im, int& n) {
  const double h = al / 2;
  const double D = kahan_discriminant(1, h, be);  // h² − β within 2 ulp
  if (D >= 0) {
    const double q = -(h + std::copysign(std::sqrt(D), h));
    re[n] = q;
    im[n++] = 0;
    re[n] = q != 0 ? be / q : 0.0;
    im[n++] = 0;
    out.nreal += 2;
  } else {
    const double s = std::sqrt(-D);
    re[n] = -h;
    im[n++] = s;
    re[n] = -h;
    im[n++] = -s;
  }
}

// Puts the real roots first.
void order(QuarticComplexRoots& r, const double* re, const double* im, int n) {
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (im[i] == 0) {
      r.re[k] = re[i];
      r.im[k++] = 0;
    }
  for (int i = 0; i < n; ++i)
    if (im[i] != 0) {
      r.re[k] = re[i];
      r.im[k++] = im[i];
    }
  r.n = n;
}

QuarticComplexRoots from_cubic(double B, double C, double D, double E) {
  QuarticComplexRoots r;
  double t[3];
  r.n = r.nreal = cubic_closed_form(B, C, D, E, t);
  for (int i = 0; i < r.n; ++i) r.re[i] = t[i];
  return r;
}

}  // namespace

QuarticComplexRoots quartic_1010(double A, double B, double C, double D, double E) {
  if (A == 0) return from_cubic(B, C, D, E);
  const double inv = 1 / A;
  const double m[4] = {B * inv, C * inv, D * inv, E * inv};
  // x = 2^k·y: |a|, |b|^(1/2), |c|^(1/3), |d|^(1/4) of the y-quartic at most about 1
  int k = INT_MIN;
  for (int i = 1; i <= 4; ++i)
    if (m[i - 1] != 0 && std::isfinite(m[i - 1])) k = std::max(k, (detail::exponent(m[i - 1]) + i) / i);
  if (k == INT_MIN) k = 0;
  const double a = detail::scale2(m[0], -k), b = detail::scale2(m[1], -2 * k), c = detail::scale2(m[2], -3 * k),
               d = detail::scale2(m[3], -4 * k);
  // the resolvent's largest root and the LDLᵀ pivots
  const double phi = largest_cubic_root(-b, a * c - 4 * d, 4 * b * d - c * c - a * a * d);
  const double l1 = a / 2, l3 = phi / 2;
  const double d2 = b - phi - l1 * l1;
  const double del = c / 2 - l1 * l3;
  const double g = std::sqrt(std::max(-d2, 0.0));
  double F[4];
  // γ·l₂ from the x¹ equation (γ > 0) or from the vanishing last pivot
  Factors fa{NAN, NAN, NAN, NAN}, fb;
  // −(c/2 − l₁l₃)/γ is 0/0 when d₂ vanishes within its rounding (a biquadratic, or c ≈ 0 by
  // cancellation: the torus's quartic along a ray through the plane of its axis, where the
  // noise in c made the relative residual prefer a double factor that is not one)
  const bool g_reliable = -d2 > 16 * 0x1p-53 * (std::abs(b) + std::abs(phi) + l1 * l1);
  if (g > 0 && g_reliable) {
    const double gl = -del / g;
    fa = {l1 + g, l3 + gl, l1 - g, l3 - gl};
  }
  {
    const double gl = std::copysign(std::sqrt(std::max(l3 * l3 - d, 0.0)), -del);
    fb = {l1 + g, l3 + gl, l1 - g, l3 - gl};
  }
  double ea = INFINITY, eb;
  if (g > 0 && g_reliable) {
    residual(fa, a, b, c, d, F);
    ea = size(F, a, b, c, d);
  }
  residual(fb, a, b, c, d, F);
  eb = size(F, a, b, c, d);
  Factors f = (ea < eb) ? fa : fb;
  double e = std::min(ea, eb);
  // Newton–Raphson on (α₁, β₁, α₂, β₂) until the residual stops decreasing
  residual(f, a, b, c, d, F);
  for (int it = 0; it < 8 && e > 0; ++it) {
    Factors t = f;
    if (!newton_step(t, F)) break;
    double Ft[4];
    residual(t, a, b, c, d, Ft);
    const double et = size(Ft, a, b, c, d);
    if (!(et < e)) break;
    f = t;
    e = et;
    for (int i = 0; i < 4; ++i) F[i] = Ft[i];
  }
  // β₁β₂ = d: the smaller β from the larger one (no cancellation in a small β)
  if (std::abs(f.b1) > std::abs(f.b2)) {
    if (f.b1 != 0) f.b2 = d / f.b1;
  } else if (f.b2 != 0) {
    f.b1 = d / f.b2;
  }
  QuarticComplexRoots r;
  double re[4], im[4];
  int n = 0;
  quadratic_pair(f.a1, f.b1, r, re, im, n);
  quadratic_pair(f.a2, f.b2, r, re, im, n);
  for (int i = 0; i < 4; ++i) {
    re[i] = detail::scale2(re[i], k);
    im[i] = detail::scale2(im[i], k);
  }
  order(r, re, im, n);
  return r;
}

QuarticComplexRoots ferrari_quartic(double A, double B, double C, double D, double E) {
  if (A == 0) return from_cubic(B, C, D, E);
  const double a = B / A, b = C / A, c = D / A, d = E / A;
  const double a2 = a * a;
  const double p = b - 3 * a2 / 8, q = c - a * b / 2 + a2 * a / 8, r = d - a * c / 4 + a2 * b / 16 - 3 * a2 * a2 / 256;
  double re[4], im[4];
  int n = 0;
  auto textbook = [&](double bb, double cc) {  // y² + bb·y + cc = 0, (−bb ± √Δ)/2
    const double disc = bb * bb - 4 * cc;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      re[n] = (-bb - s) / 2;
      im[n++] = 0;
      re[n] = (-bb + s) / 2;
      im[n++] = 0;
    } else {
      const double s = std::sqrt(-disc);
      re[n] = -bb / 2;
      im[n++] = s / 2;
      re[n] = -bb / 2;
      im[n++] = -s / 2;
    }
  };
  if (q == 0) {  // biquadratic: z = y², z² + p·z + r = 0
    const double disc = p * p - 4 * r;
    double z[2], zi[2];
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      z[0] = (-p - s) / 2;
      z[1] = (-p + s) / 2;
      zi[0] = zi[1] = 0;
    } else {
      z[0] = z[1] = -p / 2;
      zi[0] = std::sqrt(-disc) / 2;
      zi[1] = -zi[0];
    }
    for (int i = 0; i < 2; ++i) {
      // √(z) for complex z = z + i·zi, principal branch
      const double mod = std::hypot(z[i], zi[i]);
      const double sr = std::sqrt((mod + z[i]) / 2), si = std::copysign(std::sqrt((mod - z[i]) / 2), zi[i]);
      re[n] = sr;
      im[n++] = si;
      re[n] = -sr;
      im[n++] = -si;
    }
  } else {
    double m3[3];
    const int nm = cubic_closed_form(1, p, p * p / 4 - r, -q * q / 8, m3);
    double mm = m3[0];
    for (int i = 1; i < nm; ++i) mm = std::max(mm, m3[i]);
    const double s = std::sqrt(2 * mm);
    textbook(-s, p / 2 + mm + q / (2 * s));
    textbook(s, p / 2 + mm - q / (2 * s));
  }
  QuarticComplexRoots out;
  for (int i = 0; i < n; ++i) {
    re[i] -= a / 4;
    if (im[i] == 0) ++out.nreal;
  }
  order(out, re, im, n);
  return out;
}

QuarticSigns quartic_discriminant_signs(const Poly& p) {
  QuarticSigns r;
  for (int i = 0; i <= 4; ++i)
    if (p.e[i] != 0 || !in_sum_range(p.a[i])) return r;  // exact coefficients, no under/overflow
  const double a = p.a[4], b = p.a[3], c = p.a[2], d = p.a[1], e = p.a[0];
  const double t[16] = {256 * a * a * a * e * e * e,  -192 * a * a * b * d * e * e, -128 * a * a * c * c * e * e,
                        144 * a * a * c * d * d * e,  -27 * a * a * d * d * d * d,  144 * a * b * b * c * e * e,
                        -6 * a * b * b * d * d * e,   -80 * a * b * c * c * d * e,  18 * a * b * c * d * d * d,
                        16 * a * c * c * c * c * e,   -4 * a * c * c * c * d * d,   -27 * b * b * b * b * e * e,
                        18 * b * b * b * c * d * e,   -4 * b * b * b * d * d * d,   -4 * b * b * c * c * c * e,
                        b * b * c * c * d * d};
  r.delta = certified_sum_sign(t, 16);
  const double tp[2] = {8 * a * c, -3 * b * b};
  r.P = certified_sum_sign(tp, 2);
  const double td[5] = {64 * a * a * a * e, -16 * a * a * c * c, 16 * a * b * b * c, -16 * a * a * b * d,
                        -3 * b * b * b * b};
  r.D = certified_sum_sign(td, 5);
  return r;
}

RootItems quartic_items(const Poly& p, double lo, double hi, bool coarse) {
  const QuarticComplexRoots s = quartic_1010(p.a[4], p.a[3], p.a[2], p.a[1], p.a[0]);
  // the short way: the number of real roots from the signs (Rees) — Δ > 0 with P > 0 or
  // D > 0: none; Δ < 0: two — or four bracketed roots, which are all of them
  RootItems out;
  if (s.nreal == 4 && bracket_all_roots(p, s.re, 4, lo, hi, coarse, out)) return out;
  if (s.nreal <= 2) {
    const QuarticSigns g = quartic_discriminant_signs(p);
    if (s.nreal == 0 && g.delta > 0 && (g.P > 0 || g.D > 0)) return out;
    if (s.nreal == 2 && g.delta < 0 && bracket_all_roots(p, s.re, 2, lo, hi, coarse, out)) return out;
  }
  // else the critical points from the cubic p', then isolation with the Algorithm 1010 starts
  const RootItems crit = cubic_items(derivative(p), lo, hi, true);
  return isolate(p, crit, lo, hi, s.re, s.nreal, coarse);
}

PolyRoots<8> solve_quartic(double A, double B, double C, double D, double E, double tmin, double tmax) {
  Poly p;
  p.d = 4;
  p.a[0] = E;
  p.a[1] = D;
  p.a[2] = C;
  p.a[3] = B;
  p.a[4] = A;
  return to_poly_roots<8>(solve_front(p, tmin, tmax));
}

}  // namespace raycert::roots
