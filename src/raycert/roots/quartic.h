// The real roots of a quartic  A·x⁴ + B·x³ + C·x² + D·x + E = 0,  the torus's equation
// along a ray (seed §9: (x² + y² + z² − a² − b²)² − 4a²(b² − z²) with x, y, z linear in t).
//
// Starting points: the method of A. G. Orellana and C. De Michele, "Algorithm 1010:
// Boosting efficiency in solving quartic equations with no compromise in accuracy",
// ACM TOMS 46(2), 2020 — written here from the paper's mathematics, not from its code
// (which carries a non-commercial licence). On the monic x⁴ + a·x³ + b·x² + c·x + d:
//   * the quartic is the quadratic form Xᵀ·M·X, X = (x², x, 1), with
//       M = [[1, a/2, φ/2], [a/2, b − φ, c/2], [φ/2, c/2, d]]   for any φ;
//   * det M = 0 is the resolvent cubic  φ³ − b·φ² + (ac − 4d)·φ + (4bd − c² − a²d) = 0;
//     for a root φ₀ the LDLᵀ decomposition M = L·diag(1, d₂, 0)·Lᵀ,
//       l₁ = a/2, l₃ = φ₀/2, d₂ = b − φ₀ − l₁², l₂ = (c/2 − l₁l₃)/d₂,
//     gives x⁴ + … = (x² + l₁x + l₃)² + d₂(x + l₂)² — with d₂ ≤ 0 a difference of squares:
//       (x² + α₁x + β₁)(x² + α₂x + β₂),  α₁,₂ = l₁ ± γ,  β₁,₂ = l₃ ± γ·l₂,  γ = √(−d₂);
//     γ·l₂ = −(c/2 − l₁l₃)/γ, or, from the vanishing last pivot d − l₃² − d₂·l₂² = 0,
//     γ·l₂ = ±√(l₃² − d) — the first keeps the x¹ coefficient exact, the second the x⁰
//     one; we take the one with the smaller residual in the other coefficient.
//   * φ₀: the paper takes the dominant root of the (depressed) resolvent, computed fast
//     and then refined by Newton–Raphson; we take the largest real root (Viète/Cardano,
//     cubic.h, then Newton on the resolvent), for which d₂ ≤ 0 holds in exact arithmetic
//     (the classical choice in Ferrari's method), so γ is real.
//   * the factor coefficients (α₁, β₁, α₂, β₂) are refined by Newton–Raphson on the
//     four equations α₁+α₂ = a, β₁+β₂+α₁α₂ = b, α₁β₂+α₂β₁ = c, β₁β₂ = d — the step that
//     gives the method its accuracy. The Jacobian in closed form: δα₂ = −F₀ − δα₁ from the
//     first row, Cramer's rule on the remaining 3×3, whose determinant
//     (α₂−α₁)(α₂β₁ − α₁β₂) + (β₂−β₁)² is the resultant of the two factors. Steps go on
//     while the residual, the sum of the four coefficients' relative errors, decreases
//     (at most 8); then the smaller β is recomputed as d/(the larger), without cancellation;
//   * the two quadratics x² + αx + β by the cancellation-free pair q = −(α/2 + sign(α)√Δ),
//     x = q and x = β/q, Δ = α²/4 − β by Kahan's discriminant (quadratic.h).
//   Before all this x = 2^k·y scales the monic quartic so that |a|, |b|^(1/2), |c|^(1/3),
//   |d|^(1/4) ≤ 1 (exact), so nothing overflows once B/A, …, E/A are finite.
//
// The certified answer (solve_quartic). The short way first: four Algorithm 1010 roots,
// each bracketed by certified opposite signs at x ± δ (disjoint brackets), are all the
// roots; two are when the certified discriminant is negative; none when Δ > 0 and P > 0 or
// D > 0 (quartic_discriminant_signs). Otherwise: the critical points are the roots of the cubic
// p' (cubic.h, with the bound u·|3B| for the rounded 3B); between them p is monotone and
// holds a root exactly when the certified signs at the ends differ; each root is polished
// by Newton on the original quartic (compensated residual) from the Algorithm 1010 start
// inside its bracket, and reported with the final bracket as its bound; near multiple
// roots, clusters with a count (polynomial.h, "Results"). Roots in increasing order,
// only those in [tmin, tmax].
//
// Ferrari's textbook method (ferrari_quartic) is here for comparison only: depressed
// quartic y⁴ + p·y² + q·y + r (x = y − a/4), resolvent 8m³ + 8p·m² + (2p² − 8r)·m − q² = 0,
// then y² ∓ √(2m)·y + p/2 + m ± q/(2√(2m)) = 0, with no refinement.
#pragma once

#include <limits>

#include "raycert/roots/polynomial.h"

namespace raycert::roots {

// All four roots, complex ones as conjugate pairs; the first nreal have im = 0.
struct QuarticComplexRoots {
  int nreal = 0;
  int n = 0;  // 4, or fewer when A = 0
  double re[4] = {}, im[4] = {};
};

// Algorithm 1010 (Orellana–De Michele) as above, unverified; A = 0 falls back to the cubic's
// closed form.
[[nodiscard]] QuarticComplexRoots quartic_1010(double A, double B, double C, double D, double E);

// Ferrari's textbook solution, for comparison only.
[[nodiscard]] QuarticComplexRoots ferrari_quartic(double A, double B, double C, double D, double E);

// The certified real roots of A·x⁴ + B·x³ + C·x² + D·x + E in [tmin, tmax].
[[nodiscard]] PolyRoots<8> solve_quartic(double A, double B, double C, double D, double E,
                                         double tmin = -std::numeric_limits<double>::infinity(),
                                         double tmax = std::numeric_limits<double>::infinity());

// The certified signs (0: undecided, or p's coefficients not exact or not 0 or in
// [2^-120, 2^8]) of the discriminant Δ
// (16 terms, degree 6) and of P = 8ac − 3b², D = 64a³e − 16a²c² + 16ab²c − 16a²bd − 3b⁴ for
// a·x⁴ + b·x³ + c·x² + d·x + e. E. L. Rees, "Graphical discussion of the roots of a quartic
// equation", Amer. Math. Monthly 29 (1922): Δ < 0, two distinct real roots and a complex
// pair; Δ > 0, four distinct real roots if P < 0 and D < 0, none if P > 0 or D > 0.
struct QuarticSigns {
  int delta = 0, P = 0, D = 0;
};
[[nodiscard]] QuarticSigns quartic_discriminant_signs(const Poly& p);

// The same on a Poly of degree 4 with coefficient bounds (the polynomial solver's step).
[[nodiscard]] RootItems quartic_items(const Poly& p, double lo, double hi, bool coarse = false);

}  // namespace raycert::roots
