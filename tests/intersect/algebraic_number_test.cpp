// The exact tier's real algebraic numbers (exact/raycert/exact/algebraic.h): roots with
// exact multiplicities from CGAL, exact signs and comparisons (rational, quadratic, and
// polynomials in two different roots, equal ones included), the characteristic polynomial,
// and correct rounding against 256-bit MPFR.
#include <gtest/gtest.h>
#include <mpfr.h>

#include "raycert/exact/algebraic.h"
#include "raycert/exact/qfield.h"

namespace raycert::exact {
namespace {

// the root of p in (lo, hi)
QuadNum root(QPoly p, double lo, double hi) { return on_root(make_root(std::move(p), lo, hi), QPoly{0, 1}); }
QuadNum poly_in(const QuadNum& theta, QPoly g) { return on_root(theta.root, std::move(g)); }

TEST(AlgebraicNumber, RootsWithExactMultiplicities) {
  // (x − 1)²(x² − 2) = x⁴ − 2x³ − x² + 4x − 2 on [0, 10]: 1 twice, √2 once (−√2 outside)
  const ExactRoots r = real_roots_in({-2, 4, -1, -2, 1}, 0, mpq_class(10));
  ASSERT_EQ(r.t.size(), 2u);
  EXPECT_TRUE(r.t[0].is_rational());
  EXPECT_EQ(r.t[0].p, 1);
  EXPECT_EQ(r.mult[0], 2);
  EXPECT_EQ(r.mult[1], 1);
  EXPECT_EQ(compare(r.t[1], QuadNum(0, 1, 2)), 0) << "√2 as a root equals √2 in Q(√2)";
  EXPECT_TRUE(real_roots_in({}, 0, std::nullopt).zero);
}

TEST(AlgebraicNumber, CharacteristicPolynomial) {
  // multiplication by x² in Q[x]/(x² − 2): (y − 2)²
  EXPECT_EQ(characteristic({0, 0, 1}, {-2, 0, 1}), (QPoly{4, -4, 1}));
  // by x in Q[x]/(x³ − 2): y³ − 2
  EXPECT_EQ(characteristic({0, 1}, {-2, 0, 0, 1}), (QPoly{-2, 0, 0, 1}));
}

TEST(AlgebraicNumber, PolynomialsInDifferentRootsCompareExactly) {
  const QuadNum s2 = root({-2, 0, 1}, 1, 2);   // √2
  const QuadNum s8 = root({-8, 0, 1}, 2, 3);   // √8 = 2√2
  const QuadNum c2 = root({-2, 0, 0, 1}, 1, 2);  // ∛2
  // θ³ for θ = √2 is 2√2: equal to √8, a different root of a different polynomial
  const QuadNum cube = poly_in(s2, {0, 0, 0, 1});
  EXPECT_EQ(compare(cube, s8), 0);
  EXPECT_EQ(compare(s8, cube), 0);
  EXPECT_EQ(compare(cube, QuadNum(0, 2, 2)), 0);  // 2√2 in Q(√2)
  // ∛2² + ∛2 = 2.8473221… against √8 = 2.8284271… and rationals either side
  const QuadNum w = poly_in(c2, {0, 1, 1});
  EXPECT_GT(compare(w, cube), 0);
  EXPECT_LT(compare(cube, w), 0);
  EXPECT_GT(compare(w, QuadNum(mpq_class(28473, 10000))), 0);
  EXPECT_LT(compare(w, QuadNum(mpq_class(28474, 10000))), 0);
  // a polynomial in θ that is exactly 0: θ² − 2 at θ = √2
  EXPECT_EQ(sign(poly_in(s2, {-2, 0, 1})), 0);
}

TEST(AlgebraicNumber, RoundingMatchesMpfr) {
  const QuadNum c2 = root({-2, 0, 0, 1}, 1, 2);
  const QuadNum w = poly_in(c2, {mpq_class(1, 3), 1, 1});  // ∛2² + ∛2 + 1/3
  mpfr_t a, b;
  mpfr_inits2(300, a, b, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_ui(a, 2, MPFR_RNDN);
  mpfr_cbrt(a, a, MPFR_RNDN);
  mpfr_sqr(b, a, MPFR_RNDN);
  mpfr_add(a, a, b, MPFR_RNDN);
  mpfr_set_ui(b, 1, MPFR_RNDN);
  mpfr_div_ui(b, b, 3, MPFR_RNDN);
  mpfr_add(a, a, b, MPFR_RNDN);
  const double expect = mpfr_get_d(a, MPFR_RNDN);
  mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
  EXPECT_EQ(nearest_double(w), expect);
  EXPECT_EQ(nearest_double(root({-2, 0, 1}, 1, 2)), 1.4142135623730951);
}

}  // namespace
}  // namespace raycert::exact
