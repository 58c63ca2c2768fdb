// The floating-point constants the tiers share, each named once with its derivation.
// (Margins local to one derivation, such as the slab test's 1 ± 6u, stay beside it and
// are written in terms of unit_roundoff.)
#pragma once

#include <cmath>

namespace raycert::fp {

// 2^e for an integer e, exactly (constexpr: the constants below are computed, not typed).
[[nodiscard]] constexpr double pow2(int e) {
  double r = 1;
  for (; e > 0; --e) r *= 2;
  for (; e < 0; ++e) r /= 2;
  return r;
}

// Unit roundoff of binary64, round to nearest: fl(x ∘ y) = (x ∘ y)(1 + δ), |δ| ≤ u, away
// from overflow and underflow (Higham, Accuracy and Stability of Numerical Algorithms,
// 2nd ed., §2.2).
inline constexpr double unit_roundoff = pow2(-53);

// TwoProduct by std::fma, p + e = a·b with p = fl(a·b), is exact when e is representable:
// it is a multiple of 2^(ea + eb − 104) (the exponents of a and b), so it is exact unless
// it falls below the subnormal granularity 2^-1074, i.e. |p| below about 2^(−1074 + 106).
// With a margin for the neighbouring terms of an expansion: |p| ≥ 2^-960. Above, |p| ≤
// 2^1000 leaves room (2^23) for the sums of an expansion before anything overflows.
// Outside [2^-960, 2^1000] (and for non-zero factors) a shape's exact sign test cannot be
// trusted and the shape is refused (docs/guarantees.md, "Shapes the constructors refuse").
inline constexpr double two_product_min = pow2(-960);
inline constexpr double two_product_max = pow2(1000);
[[nodiscard]] inline bool two_product_exact(double p) {
  const double a = std::abs(p);
  return a >= two_product_min && a <= two_product_max;
}
// Bounded's shortcuts (dd.h): a product or quotient of exact doubles that is itself exact
// keeps error 0 while |r| < 2^1020 (one binade below overflow, so that negating, doubling
// or adding two such values cannot overflow).
inline constexpr double exact_shortcut_max = pow2(1020);

// The certified range. A double-double filter evaluates polynomials of degree d in the
// inputs; inputs with |x| ∈ [2^(−h/d), 2^(h/d)] ∪ {0}, h = 750, keep every product within
// [2^-750, 2^750], and with the low parts (2^-106 below their leading parts) and the error
// terms every quantity stays inside [2^-900, 2^900], where Bounded's error model holds
// (no underflow, no overflow). Outside, the filter says "undecided" and exact decides.
// Degree 3 (planes, patches, polyhedra, quadrics): 2^±250; degree 5 (the polygon's
// point-in-polygon test on the projected hit): 2^±150.
inline constexpr int certified_headroom = 750;
template <int Degree>
inline constexpr double certified_max = pow2(certified_headroom / Degree);
template <int Degree>
inline constexpr double certified_min = pow2(-certified_headroom / Degree);
template <int Degree>
[[nodiscard]] inline bool in_certified_range(double x) {
  const double a = std::abs(x);
  return a == 0 || (a >= certified_min<Degree> && a <= certified_max<Degree>);
}
static_assert(certified_max<3> == 0x1p250 && certified_min<3> == 0x1p-250);
static_assert(certified_max<5> == 0x1p150 && certified_min<5> == 0x1p-150);

}  // namespace raycert::fp
