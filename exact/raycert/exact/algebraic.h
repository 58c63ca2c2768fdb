// Internal to exact/ (not installed): real algebraic numbers for the primitives whose
// equation along the ray has degree above 2 (the torus, algebraic surfaces). A root θ is
// held as a square-free polynomial with rational coefficients and a rational interval
// isolating it; the numbers the exact tier computes from it (t = θ, the point's
// coordinates o + d·θ, the normal's components) are polynomials in θ with rational
// coefficients (QuadNum with its `root` set, qfield.h).
//
// Every operation is exact:
//   * sign g(θ): the Taylor expansion of g at the interval's midpoint m bounds g over the
//     interval, |g(x) − g(m)| ≤ Σ_{k≥1} |g_k(m)|·w^k (w the half width); while that does
//     not exclude 0 the interval is bisected by the sign of P at m (P(m) = 0: θ = m, a
//     rational); g(θ) = 0 is recognised exactly, without bisecting for ever, by
//     G = gcd(P, g): θ is a root of g iff G changes sign over the interval (G divides P,
//     whose only root there is θ, simple);
//   * θ against a rational or a quadratic-field number x: x outside the interval decides;
//     inside, sign P(x) (exact in Q(√d)) against sign P(lo);
//   * two roots: intervals refined until disjoint; equal iff gcd(P_a, P_b) changes sign
//     over the intervals' intersection (the same argument);
//   * an affine c0 + c1·θ is itself the root of P((y − c0)/c1) in c0 + c1·[lo, hi], so two
//     points' coordinates on different rays compare like two roots.
// Refinement uses Newton's iteration in MPFR from the interval's midpoint, kept only when
// a sign change of P certifies the narrowed interval, else one bisection step.
// The real roots themselves come from CGAL's Algebraic_kernel_d_1 (algebraic_roots.cpp).
#pragma once

#include <gmpxx.h>
#include <mpfr.h>

#include <memory>
#include <optional>
#include <vector>

#include "raycert/exact/qfield.h"

namespace raycert::exact {

// Σ_k c[k]·x^k, ascending; trailing zeros trimmed by trim().
using QPoly = std::vector<mpq_class>;

struct RealRoot {
  QPoly poly;        // square-free, degree ≥ 1
  mpq_class lo, hi;  // lo < θ < hi, θ the only root of poly in [lo, hi]
  int sign_lo = 0;   // sign poly(lo) ≠ 0 (and sign poly(hi) = −sign_lo)
};

void trim(QPoly& p);
[[nodiscard]] int degree(const QPoly& p);  // −1 for the zero polynomial
[[nodiscard]] mpq_class eval(const QPoly& p, const mpq_class& x);
[[nodiscard]] QuadNum eval(const QPoly& p, const QuadNum& x);  // x rational or quadratic (no root)
[[nodiscard]] QPoly derivative(const QPoly& p);
[[nodiscard]] QPoly gcd(QPoly a, QPoly b);  // monic, or {} when both are 0
[[nodiscard]] QPoly add(const QPoly& a, const QPoly& b);
[[nodiscard]] QPoly mul(const QPoly& a, const QPoly& b);
[[nodiscard]] QPoly scale(const QPoly& a, const mpq_class& s);

// The real root of `poly` (square-free) in (lo, hi), where poly(lo)·poly(hi) < 0.
[[nodiscard]] std::shared_ptr<const RealRoot> make_root(QPoly poly, mpq_class lo, mpq_class hi);

// A root narrowed so that hi − lo ≤ 2^-bits·max(|lo|, |hi|, 2^-bits) (a rational root found
// on the way is returned in `exact`).
void refine(RealRoot& r, long bits, std::optional<mpq_class>* exact = nullptr);

// sign g(θ), exact.
[[nodiscard]] int sign_at(const QPoly& g, const RealRoot& r);
// sign(θ − x) for x rational or quadratic-field (no root).
[[nodiscard]] int compare_root(const RealRoot& r, const QuadNum& x);
// sign(θ_a − θ_b).
[[nodiscard]] int compare_roots(const RealRoot& a, const RealRoot& b);

// The number g(θ) in QuadNum form (a rational when g is constant).
[[nodiscard]] QuadNum on_root(const std::shared_ptr<const RealRoot>& r, QPoly g);

// x (with its root set) at the precision of `out`, rounded to nearest at each step from
// θ refined to that precision (for normals and [u,v]: 256 bits, not a correct rounding).
void approximate(mpfr_t out, const QuadNum& x);

// The real roots of p in [lo, hi] (lo empty: −∞, hi empty: +∞), increasing, each with its exact
// multiplicity: isolated by CGAL's Algebraic_kernel_d_1 (algebraic_roots.cpp), a rational
// root as a rational, an irrational one as a root of its square-free factor. zero: p ≡ 0.
struct ExactRoots {
  std::vector<QuadNum> t;
  std::vector<int> mult;
  bool zero = false;
};
[[nodiscard]] ExactRoots real_roots_in(QPoly p, const std::optional<mpq_class>& lo, const std::optional<mpq_class>& hi);

// The characteristic polynomial of multiplication by g in Q[x]/(P) (P of degree n ≥ 1): a
// monic polynomial of degree n whose roots are g(θ_i) over the roots θ_i of P, so g(θ) is
// one of its real roots (Faddeev–LeVerrier, exact in rationals).
[[nodiscard]] QPoly characteristic(const QPoly& g, const QPoly& P);

// The real roots of a polynomial as rational isolating intervals (algebraic_roots.cpp,
// CGAL): disjoint, increasing; lo = hi for a rational root.
struct IsolatedRoot {
  mpq_class lo, hi;
};
[[nodiscard]] std::vector<IsolatedRoot> isolate_real_roots(const QPoly& p);

// x = g(θ) (x.root set, any degree) as a root of its own: the root of the square-free part
// of characteristic(g, P) whose isolating interval holds it; a rational where it is one.
// Two such numbers on different roots then compare as two roots (compare_roots).
[[nodiscard]] QuadNum as_own_root(const QuadNum& x);

// QuadNum's operations where x or y has a root (qfield.cpp dispatches here).
[[nodiscard]] int sign_algebraic(const QuadNum& x);
[[nodiscard]] int compare_algebraic(const QuadNum& a, const QuadNum& b);
[[nodiscard]] double nearest_double_algebraic(const QuadNum& x);

}  // namespace raycert::exact
