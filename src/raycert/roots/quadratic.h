// The robust quadratic solver every quadric shares: the real roots of
//   A·t² + 2B·t + C = 0
// from coefficients known to within absolute bounds eA, eB, eC, each root with a bound
// on its distance from the root of the exact-coefficient equation.
//
// The discriminant D = B² − A·C by Kahan's FMA scheme (W. Kahan, "On the cost of
// floating-point computation without extra-precise arithmetic", 2004; within 2 ulp of
// B² − A·C for the given doubles: S. Boldo, "Kahan's algorithm for a correct
// discriminant computation at last formally proven", IEEE TC 58(2), 2009), so
//   |D̂ − D*| ≤ eD = 4u·|D̂| + 2|B|·eB + eB² + |A|·eC + |C|·eA + eA·eC   (2 ulp ≤ 4u·|D̂|).
// s = √max(D̂, 0), and the roots without cancellation (Ray Tracing Gems ch. 7):
//   q = −(B + sign(B)·s),  t1 = q/A,  t2 = C/q.
// With S* = √D* the exact one, |s − S*| ≤ eS = eD/s (for s > 0; below √eD as eD < D̂ there) plus s's own
// rounding; q's relative error is then ρq ≤ (eB + eS)/|q| + 2u (a sum of two terms of
// one sign), and
//   |t1 − t1*| ≤ |t1|·(eA/|A| + ρq + u)·(1 + 2^-40),  |t2 − t2*| ≤ |t2|·(eC/|C| + ρq + u)·(1 + 2^-40)
// to first order in the relative errors (their products are below 2^-40 of the sum in
// the range where the bound is finite, which the margin absorbs). When D̂ lies within eD
// of 0 the ray is within the bound of tangency: the roots are reported as one double
// root −B/A with the bound (√(D̂ + eD) + eB)/(|A| − eA) + …, and `near_tangent` set.
// A = 0 (the computed value) is the linear case t = −C/(2B); when A's bound eA is not 0 the
// true A may be a tiny non-zero, whose second root lies near infinity: the bound then adds
// 2ε·|t| with ε = eA·|C|/(2B²) (no bound when ε > 1/4).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace raycert::roots {

struct QuadraticRoots {
  int n = 0;             // 0, 1 or 2 real roots
  double t[2] = {0, 0};  // in increasing order
  double err[2] = {0, 0};
  bool near_tangent = false;  // |D| within its bound of 0 (a double root reported)
  bool linear = false;        // A = 0
};

[[nodiscard]] QuadraticRoots solve(double A, double B, double C, double eA = 0, double eB = 0, double eC = 0);

// The same with the discriminant D ≈ B² − A·C and its bound eD supplied by the caller
// (the sphere's perpendicular-distance form). No scaling: the caller keeps B², A·C in range.
// (defined below: inline, so that the roots stay in registers in the hot paths)

// Kahan's discriminant B² − A·C for doubles, within 2 ulp.
[[nodiscard]] double kahan_discriminant(double A, double B, double C);

namespace detail {
inline constexpr double u = 0x1p-53;
inline constexpr double margin = 1 + 0x1p-40;
}  // namespace detail

[[nodiscard]] inline QuadraticRoots solve_with_discriminant(double A, double B, double C, double D, double eA,
                                                            double eB, double eC, double eD) {
  QuadraticRoots r;
  if (!std::isfinite(D) || !std::isfinite(eD)) return r;  // no bound: no roots reported
  if (A == 0) return solve(A, B, C, eA, eB, eC);
  if (D + eD < 0) return r;  // decided: no real root
  const double aA = std::abs(A);
  if (!(aA > eA)) {  // the leading coefficient may vanish: no bound
    r.n = 0;
    return r;
  }
  if (D - eD <= 0) {  // within the bound of tangency: one double root
    r.near_tangent = true;
    r.n = 1;
    r.t[0] = -B / A;
    // the exact roots are (−B* ± √D*)/A* with 0 ≤ D* ≤ D̂ + eD
    r.err[0] = ((std::sqrt(std::max(D, 0.0) + eD) * (1 + detail::u) + eB) / (aA - eA) +
                std::abs(r.t[0]) * (eA / (aA - eA) + 2 * detail::u)) * detail::margin;
    return r;
  }
  // |√D* − √D̂| = |D* − D̂|/(√D* + √D̂) ≤ eD/√D̂; and here eD < D̂, so that is below √eD too
  const double s = std::sqrt(D);
  const double eS = eD / s * (1 + 2 * detail::u) + detail::u * s;
  const double q = -(B + std::copysign(s, B));
  const double rq = (eB + eS) / std::abs(q) + 2 * detail::u;
  double t1 = q / A, t2 = C / q;
  double e1 = std::abs(t1) * (eA / aA + rq + detail::u) * detail::margin;
  double e2 = C != 0 ? std::abs(t2) * (eC / std::abs(C) + rq + detail::u) * detail::margin : eC / std::abs(q) * detail::margin;
  if (t1 > t2) {
    std::swap(t1, t2);
    std::swap(e1, e2);
  }
  r.n = 2;
  r.t[0] = t1;
  r.t[1] = t2;
  r.err[0] = e1;
  r.err[1] = e2;
  return r;
}

}  // namespace raycert::roots
