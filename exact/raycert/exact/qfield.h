// Numbers of a quadratic field, p + q·√d with rationals p, q and d ≥ 0: the exact roots
// t = (−b ± √Δ)/a of the quadrics and every coordinate P0_i + t·p1_i of their points; or
// (`root` set) a polynomial with rational coefficients in one real algebraic number θ
// (algebraic.h): the roots of the torus and the algebraic surfaces, their points and normals.
// Comparisons are exact, also between numbers with different d (roots of different
// shapes), by the sign rules below; rounding to double is correct (nearest, ties to
// even) through rounding.h's enclosure recipe.
#pragma once

#include <gmpxx.h>

#include <memory>
#include <utility>
#include <vector>

namespace raycert::exact {

struct RealRoot;  // algebraic.h

struct QuadNum {
  mpq_class p = 0, q = 0, d = 0;  // p + q·√d, d ≥ 0
  // when set: the number Σ_k c[k]·θ^k, θ = *root, degree ≥ 1 (p, q, d unused)
  std::shared_ptr<const RealRoot> root;
  std::vector<mpq_class> c;

  QuadNum() = default;
  // a rational (q = 0), implicitly: every rational is one of these numbers
  QuadNum(mpq_class p_) : p(std::move(p_)) {}  // NOLINT(google-explicit-constructor)
  QuadNum(mpq_class p_, mpq_class q_, mpq_class d_) : p(std::move(p_)), q(std::move(q_)), d(std::move(d_)) {}
  static QuadNum rational(const mpq_class& x) { return QuadNum(x); }
  [[nodiscard]] bool is_rational() const { return !root && (sgn(q) == 0 || sgn(d) == 0); }
};

// sign(p + q·√d): exact.
[[nodiscard]] int sign(const QuadNum& x);
// sign(a − b): exact, for any radicands.
[[nodiscard]] int compare(const QuadNum& a, const QuadNum& b);
[[nodiscard]] int compare(const QuadNum& a, const mpq_class& b);

// Exact comparisons as operators (a rational converts).
[[nodiscard]] inline bool operator==(const QuadNum& a, const QuadNum& b) { return compare(a, b) == 0; }
[[nodiscard]] inline bool operator<(const QuadNum& a, const QuadNum& b) { return compare(a, b) < 0; }
[[nodiscard]] inline bool operator<=(const QuadNum& a, const QuadNum& b) { return compare(a, b) <= 0; }
[[nodiscard]] inline bool operator>(const QuadNum& a, const QuadNum& b) { return compare(a, b) > 0; }
[[nodiscard]] inline bool operator>=(const QuadNum& a, const QuadNum& b) { return compare(a, b) >= 0; }

// a + b·x and a·x for rationals a, b.
[[nodiscard]] QuadNum affine(const mpq_class& a, const mpq_class& b, const QuadNum& x);

// The double nearest x (ties to even).
[[nodiscard]] double nearest_double(const QuadNum& x);

}  // namespace raycert::exact
