// The real roots of a cubic  a·t³ + b·t² + c·t + d = 0  with doubles, each with a derived
// bound, never missing one (the critical points of the surfaces of revolution's profile
// curves, seed §16, and of the torus quartic, §9).
//
// 1. Critical points: p'(t) = 3a·t² + 2b·t + c by the robust quadratic solver
//    (quadratic.h) with the coefficient bound u·|3a| for the rounded 3a; each critical
//    point comes as an interval (a near-double critical point as a cluster), checked by
//    certified signs (opposite signs of p' at the ends of each of two intervals; for a
//    cluster or no root, the vertex certified inside an interval at whose ends p' has the
//    sign of its leading coefficient), so that nothing rests on the solver's first-order
//    bound; where a check fails, the roots of p' come from the generic recursion.
// 2. Between consecutive critical points p is monotone: one root exactly when the
//    certified signs of p at the two ends differ (polynomial.h: plain, then compensated
//    Horner, each with its rigorous error bound).
// 3. Starting points from the closed form on the monic cubic t³ + B·t² + C·t + D, after
//    scaling t = 2^k·s so that |B|, |C|^(1/2), |D|^(1/3) ≤ 1 (powers of two: exact; no
//    overflow in B³, 27·D whenever b/a, c/a, d/a are finite — else no starting points):
//      Q = (B² − 3C)/9,  R = (2B³ − 9BC + 27D)/54;
//      R² < Q³: three real roots −2√Q·cos((θ + 2πk)/3) − B/3, θ = arccos(R/√Q³) (Viète);
//      else one: S = −sign(R)·∛(|R| + √(R² − Q³)),  t = S + Q/S − B/3 (Cardano).
//    These are only starting points: the answer does not depend on their accuracy.
// 4. Newton polishing on the original cubic with the compensated residual, inside a
//    bracket whose ends have certified opposite signs; the reported bound is the final
//    bracket, [t − err, t + err] ⊇ [x0, x1] with sign p(x0) = −sign p(x1) certified, and
//    uniqueness from monotonicity. This is the a-posteriori bound: the bracket narrows
//    until the signs at its ends are no longer certified, i.e. to about
//    (u·|p| + γ_6²·p̃(|t|))/|p'(t)| on each side — typically one ulp.
// 5. Double roots: where p is within its evaluation bound of 0 around a critical point
//    the result is a cluster of at most 2 (or 3) roots (polynomial.h, "Results").
// The short way, tried first: when the closed form gives three real roots and each is
// bracketed by certified opposite signs at t ± δ (disjoint brackets), those are all the
// roots; when it gives one and the certified discriminant is negative, that one is. Steps
// 1–2 are then skipped.
//
// Range: as polynomial.h (coefficients scaled by a power of two, guarantees for every
// finite input, tight while p̃(|t|) < 2^1000).
#pragma once

#include <limits>

#include "raycert/roots/polynomial.h"

namespace raycert::roots {

// The real roots of a·t³ + b·t² + c·t + d in [tmin, tmax] (a = 0: the quadratic).
[[nodiscard]] PolyRoots<6> solve_cubic(double a, double b, double c, double d,
                                       double tmin = -std::numeric_limits<double>::infinity(),
                                       double tmax = std::numeric_limits<double>::infinity());

// Step 3 alone, unverified (starting points, the benchmark): the number of real roots
// found (1 or 3, any order, 0..2 when a = 0) and the roots in t.
[[nodiscard]] int cubic_closed_form(double a, double b, double c, double d, double t[3]);

// The sign of the discriminant Δ = 18abcd − 4b³d + b²c² − 4ac³ − 27a²d² (Δ > 0: three
// distinct real roots, Δ < 0: one real and a complex pair), certified (polynomial.h,
// certified_sum_sign); 0 when undecided, or when p's coefficients are not exact or not 0 or in
// [2^-120, 2^8] (no product under- or overflows).
[[nodiscard]] int cubic_discriminant_sign(const Poly& p);

// The cubic solver on a Poly of degree 3 with coefficient bounds (the quartic's p').
[[nodiscard]] RootItems cubic_items(const Poly& p, double lo, double hi, bool coarse = false);

}  // namespace raycert::roots
