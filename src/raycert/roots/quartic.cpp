#include "raycert/roots/quartic.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

#include "raycert/roots/cubic.h"
#include "raycert/roots/quadratic.h"

namespace raycert::roots {
namespace {

// The largest real root of φ³ + g·φ² + h·φ + k, Newton-refined while |f| decreases.
double largest_cubic_root(double g, double h, double k) {
  double r[3];
  const int n = cubic_closed_form(1, g, h, k, r);
  double x = r[0];
  for (int i = 1; i < n; ++i) x = std::max(x, r[i]);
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

// One Newton–Raphson step on the factor coefficients: J·δ = −F, Gaussian elimination with
// partial pivoting on the 4×4 Jacobian (columns α₁, β₁, α₂, β₂). False if J is singular.
bool newton_step(Factors& f, const double F[4]) {
  double M[4][5] = {{1, 0, 1, 0, -F[0]},
                    {f.a2, 1, f.a1, 1, -F[1]},
                    {f.b2, f.a2, f.b1, f.a1, -F[2]},
                    {0, f.b2, 0, f.b1, -F[3]}};
  for (int c = 0; c < 4; ++c) {
    int piv = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(M[r][c]) > std::abs(M[piv][c])) piv = r;
    if (M[piv][c] == 0) return false;
    if (piv != c)
      for (int j = 0; j < 5; ++j) std::swap(M[c][j], M[piv][j]);
    for (int r = c + 1; r < 4; ++r) {
      const double m = M[r][c] / M[c][c];
      for (int j = c; j < 5; ++j) M[r][j] -= m * M[c][j];
    }
  }
  double x[4];
  for (int r = 3; r >= 0; --r) {
    double s = M[r][4];
    for (int j = r + 1; j < 4; ++j) s -= M[r][j] * x[j];
    x[r] = s / M[r][r];
  }
  if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]) && std::isfinite(x[3]))) return false;
  f.a1 += x[0];
  f.b1 += x[1];
  f.a2 += x[2];
  f.b2 += x[3];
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
  double m[4] = {B / A, C / A, D / A, E / A};
  // x = 2^k·y: |a|, |b|^(1/2), |c|^(1/3), |d|^(1/4) of the y-quartic at most about 1
  int k = INT_MIN;
  for (int i = 1; i <= 4; ++i)
    if (m[i - 1] != 0 && std::isfinite(m[i - 1])) k = std::max(k, (std::ilogb(m[i - 1]) + i) / i);
  if (k == INT_MIN) k = 0;
  const double a = std::ldexp(m[0], -k), b = std::ldexp(m[1], -2 * k), c = std::ldexp(m[2], -3 * k),
               d = std::ldexp(m[3], -4 * k);
  // the resolvent's largest root and the LDLᵀ pivots
  const double phi = largest_cubic_root(-b, a * c - 4 * d, 4 * b * d - c * c - a * a * d);
  const double l1 = a / 2, l3 = phi / 2;
  const double d2 = b - phi - l1 * l1;
  const double del = c / 2 - l1 * l3;
  const double g = std::sqrt(std::max(-d2, 0.0));
  double F[4];
  // γ·l₂ from the x¹ equation (γ > 0) or from the vanishing last pivot
  Factors fa{NAN, NAN, NAN, NAN}, fb;
  if (g > 0) {
    const double gl = -del / g;
    fa = {l1 + g, l3 + gl, l1 - g, l3 - gl};
  }
  {
    const double gl = std::copysign(std::sqrt(std::max(l3 * l3 - d, 0.0)), -del);
    fb = {l1 + g, l3 + gl, l1 - g, l3 - gl};
  }
  double ea = INFINITY, eb;
  if (g > 0) {
    residual(fa, a, b, c, d, F);
    ea = size(F, a, b, c, d);
  }
  residual(fb, a, b, c, d, F);
  eb = size(F, a, b, c, d);
  Factors f = (ea < eb) ? fa : fb;
  double e = std::min(ea, eb);
  // Newton–Raphson on (α₁, β₁, α₂, β₂) until the residual stops decreasing
  for (int it = 0; it < 8 && e > 0; ++it) {
    residual(f, a, b, c, d, F);
    Factors t = f;
    if (!newton_step(t, F)) break;
    residual(t, a, b, c, d, F);
    const double et = size(F, a, b, c, d);
    if (!(et < e)) break;
    f = t;
    e = et;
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
    re[i] = std::ldexp(re[i], k);
    im[i] = std::ldexp(im[i], k);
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

RootItems quartic_items(const Poly& p, double lo, double hi) {
  const RootItems crit = cubic_items(derivative(p), lo, hi);
  const QuarticComplexRoots s = quartic_1010(p.a[4], p.a[3], p.a[2], p.a[1], p.a[0]);
  return isolate(p, crit, lo, hi, s.re, s.nreal);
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
