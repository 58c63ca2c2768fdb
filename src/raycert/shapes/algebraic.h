// Algebraic surface (SEED-NOTES §9): A(x, y, z) = Σ a_ijk·x^i·y^j·z^k = 0 of degree
// d = max(i + j + k), a surface (in CSG the side A ≤ 0 is the inside). Along the ray
// A*(t) = A(P0 + t·p1) is a polynomial of degree at most d, computed by exact substitution:
// each (o_x + d_x·t)^i expanded by the binomial theorem, the products multiplied out. As for
// the torus, the floating tiers first move the origin to the ray's point nearest the
// object-space origin (t = t0 + s), so that a far-away origin brings no coefficients of its
// own size into the polynomial (exact needs no such move). Where A*(t) ≡ 0 the ray
// lies in the surface: the hit is at tmin, degenerate. normal ∇A at the hit (not flipped).
// Degree 1..16 (roots::max_degree).
// Its tiers: intersect/algebraic.h; its exact twin: exact/raycert/exact/polynomial_surface_exact.cpp.
#pragma once

#include <string>
#include <vector>

namespace raycert {

struct AlgebraicTerm {
  int i = 0, j = 0, k = 0;
  double a = 0;
};

struct Algebraic {
  std::vector<AlgebraicTerm> terms;
  int degree = 0;  // max(i + j + k) over the terms with a ≠ 0
};

inline constexpr int max_algebraic_degree = 16;

// Throws InputError naming `field` (and the term's index): a negative exponent, a
// coefficient that is not finite, the same (i, j, k) twice, a degree above 16, or no
// non-zero term of degree ≥ 1.
[[nodiscard]] Algebraic make_algebraic(std::vector<AlgebraicTerm> terms, const std::string& field = "algebraic");

}  // namespace raycert
