#include "raycert/roots/quadratic.h"

#include "raycert/core/fp_constants.h"

#include <algorithm>
#include <utility>

namespace raycert::roots {
namespace {
constexpr double u = fp::unit_roundoff;
constexpr double margin = 1 + 0x1p-40;
}  // namespace

double kahan_discriminant(double A, double B, double C) {
  const double p = B * B, q = A * C;
  const double d = p - q;
  if (3 * std::abs(d) >= p + q) return d;  // no damaging cancellation
  const double dp = std::fma(B, B, -p), dq = std::fma(A, C, -q);
  return d + (dp - dq);
}

QuadraticRoots solve(double A, double B, double C, double eA, double eB, double eC) {
  QuadraticRoots r;
  // Scale all three by one power of two so the largest is near 1: the roots do not change,
  // B² and A·C neither overflow nor underflow; a coefficient pushed into the subnormal
  // range is rounded there, which its bound absorbs (2^-1074).
  if (!std::isfinite(A) || !std::isfinite(B) || !std::isfinite(C) || !std::isfinite(eA) || !std::isfinite(eB) ||
      !std::isfinite(eC))
    return r;  // no bound: no roots reported
  const double m = std::max({std::abs(A), std::abs(B), std::abs(C)});
  if (!(m > 0) || !std::isfinite(m)) {
    if (m == 0) r.linear = true;
    return r;
  }
  const int k = std::ilogb(m);
  auto scale = [k](double& x, double& e) {
    const double y = std::ldexp(x, -k);
    e = std::ldexp(e, -k) + (std::abs(y) < 0x1p-1022 ? 0x1p-1074 : 0.0);
    x = y;
  };
  scale(A, eA);
  scale(B, eB);
  scale(C, eC);
  if (A == 0) {
    r.linear = true;
    if (B == 0) return r;
    const double t = -C / (2 * B);
    r.n = 1;
    r.t[0] = t;
    // t = −C/(2B): relative errors of C and B, one division
    r.err[0] = std::abs(t) * ((C != 0 ? eC / std::abs(C) : 0) + eB / std::abs(B) + u) * margin +
               (C == 0 ? eC / (2 * std::abs(B)) : 0);
    if (eA > 0) {
      // A* may be a tiny non-zero: then one root runs off to infinity and the other is
      // C*/q* with |q* + 2B*| ≤ |A*·C*|/|B*|, i.e. −C*/(2B*)·1/(1 − ε), ε ≤ eA·|C*|/(2B*²);
      // for ε ≤ 1/4 that moves it by at most 2ε relative
      const double bl = std::abs(B) - eB;
      const double eps = bl > 0 ? eA * (std::abs(C) + eC) / (2 * bl * bl) * margin : INFINITY;
      r.err[0] = eps <= 0.25 ? r.err[0] + (std::abs(t) + r.err[0]) * 2 * eps * margin : INFINITY;
    }
    return r;
  }
  const double D = kahan_discriminant(A, B, C);
  const double eD = (4 * u * std::abs(D) + 2 * std::abs(B) * eB + eB * eB + std::abs(A) * eC + std::abs(C) * eA +
                     eA * eC) * margin;
  return solve_with_discriminant(A, B, C, D, eA, eB, eC, eD);
}

}  // namespace raycert::roots
