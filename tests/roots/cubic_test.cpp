// The certified cubic: every reported interval holds exactly the reported roots (or at
// most a cluster's count), every real root is inside one (exact Sturm counts on the
// double-coefficient cubic), and the polished roots are within 2 ulp of the correctly
// rounded exact roots on well-conditioned cubics.
#include <gtest/gtest.h>

#include "../support/random.h"
#include "raycert/roots/cubic.h"
#include "root_cases.h"

namespace raycert {
namespace {

using test::ExactPoly;

roots::PolyRoots<6> solve(const std::vector<double>& p, double tmin = -INFINITY, double tmax = INFINITY) {
  return roots::solve_cubic(p[3], p[2], p[1], p[0], tmin, tmax);
}

// Solves, checks exactly; returns the result.
roots::PolyRoots<6> checked(const std::vector<double>& p, double tmin = -INFINITY, double tmax = INFINITY) {
  const auto r = solve(p, tmin, tmax);
  const ExactPoly ex(p);
  const auto c = test::check_roots(ex, r, tmin, tmax);
  EXPECT_TRUE(c.ok) << c.why << "\n coefficients (ascending) " << test::hex(p);
  return r;
}

TEST(Cubic, RandomCoefficientsLogUniform) {
  test::Rng rng(301);
  long clusters = 0, roots = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::vector<double> p{rng.log_uniform(-4, 4), rng.log_uniform(-4, 4), rng.log_uniform(-4, 4),
                                rng.log_uniform(-4, 4)};
    const auto r = checked(p);
    if (HasFailure()) FAIL() << "seed 301 case " << i;
    for (int k = 0; k < r.n; ++k) clusters += r.cluster[k], ++roots;
  }
  EXPECT_GT(roots, 4000);
  EXPECT_LT(clusters, roots / 100) << "random cubics are decided";
}

TEST(Cubic, AccuracyOnRandomRoots) {
  test::Rng rng(302);
  test::Accuracy acc;
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> p;
    if (i % 2) p = test::poly_from_roots({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}, {});
    else p = test::poly_from_roots({rng.log_uniform(-3, 3)}, {{rng.uniform(-2, 2), rng.log_uniform(-2, 1)}});
    const auto r = checked(p);
    ASSERT_FALSE(HasFailure()) << "seed 302 case " << i;
    const ExactPoly ex(p);
    const auto exact = test::exact_simple_roots(ex, r);
    for (int k = 0, j = 0; k < r.n; ++k)
      if (!r.cluster[k] && j < int(exact.size())) acc.add(r.t[k], exact[std::size_t(j++)]);
  }
  acc.print("cubic (certified)");
  RecordProperty("within_2ulp", std::to_string(acc.fraction()));
  EXPECT_GE(acc.fraction(), 0.99);
}

TEST(Cubic, DoubleAndTripleRoots) {
  // exact coefficients: (t − 3)²(t + 5), (t − 1)³, t²·(t − 2)
  for (const auto& p : {test::poly_from_roots({3, 3, -5}, {}), test::poly_from_roots({1, 1, 1}, {}),
                        test::poly_from_roots({0, 0, 2}, {})}) {
    const auto r = checked(p);
    int total = 0;
    for (int k = 0; k < r.n; ++k) total += r.mult[k];
    EXPECT_EQ(total, 3) << test::hex(p);
  }
  const auto triple = solve(test::poly_from_roots({1, 1, 1}, {}));
  ASSERT_EQ(triple.n, 1);
  EXPECT_EQ(triple.mult[0], 3);
  EXPECT_TRUE(triple.cluster[0]);
  const auto zeros = solve(test::poly_from_roots({0, 0, 2}, {}));
  ASSERT_EQ(zeros.n, 2);
  EXPECT_EQ(zeros.t[0], 0);
  EXPECT_EQ(zeros.err[0], 0);
  EXPECT_EQ(zeros.mult[0], 2);
  EXPECT_FALSE(zeros.cluster[0]) << "t² divides exactly: a double root, not a cluster";
  EXPECT_EQ(zeros.t[1], 2);
}

TEST(Cubic, NearlyDoubleRoots) {
  test::Rng rng(303);
  for (int i = 0; i < 2000; ++i) {
    const double r = rng.log_uniform(-2, 2), s = rng.log_uniform(-2, 2);
    const double sep = std::ldexp(1.0, -rng.integer(20, 40));
    (void)checked(test::poly_from_roots({r, r * (1 + sep), s}, {}));
    ASSERT_FALSE(HasFailure()) << "seed 303 case " << i;
  }
}

TEST(Cubic, WildMagnitudesTinyLeadAndScale) {
  (void)checked(test::poly_from_roots({1e-8, 1, 1e8}, {}));
  (void)checked(test::poly_from_roots({-1e-8, 3e-5, 7e7}, {}));
  // leading coefficient tiny: a root near 1e20
  (void)checked({-1, 0.5, 2, 1e-20});
  // coefficients near overflow and underflow
  (void)checked({1e300, -3e300, 1e300, 2e299});
  (void)checked({1e-300, -3e-300, 1e-300, 2e-301});
  const auto big = solve({-6e300, 11e300, -6e300, 1e300});  // (t−1)(t−2)(t−3)·1e300
  EXPECT_EQ(big.n, 3);
}

TEST(Cubic, RangeClipsAndCounts) {
  const auto p = test::poly_from_roots({-2, 0.5, 4}, {});
  const auto r = checked(p, 0, 3);
  ASSERT_EQ(r.n, 1);
  EXPECT_NEAR(r.t[0], 0.5, 1e-15);
  EXPECT_EQ(checked(p, 5, 9).n, 0);
  EXPECT_EQ(checked(p, -2, 4).n, 3) << "roots on the range ends are found";
}

TEST(Cubic, ClosedFormIsOnlyAStart) {
  // the closed form is inaccurate on a near-triple root; the certified answer is not
  const auto p = test::poly_from_roots({1, 1 + 0x1p-20, 1 + 0x1p-19}, {});
  (void)checked(p);
  double t[3];
  EXPECT_GE(roots::cubic_closed_form(p[3], p[2], p[1], p[0], t), 1);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

TEST(Cubic, DiscriminantSignMatchesExactRootCount) {
  test::Rng rng(304);
  long decided = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::vector<double> p{rng.log_uniform(-2, 2), rng.log_uniform(-2, 2), rng.log_uniform(-2, 2),
                                rng.log_uniform(-2, 2)};
    roots::Poly q;
    q.d = 3;
    for (int k = 0; k < 4; ++k) q.a[k] = p[std::size_t(k)];
    const int s = roots::cubic_discriminant_sign(q);
    const int real = ExactPoly(p).count(std::nullopt, std::nullopt);
    if (s != 0) ++decided;
    if (s > 0) {
      ASSERT_EQ(real, 3) << test::hex(p);
    }
    if (s < 0) {
      ASSERT_EQ(real, 1) << test::hex(p);
    }
  }
  EXPECT_GT(decided, 2900);
  roots::Poly q;
  q.d = 3;
  const auto t = test::poly_from_roots({2, 2, -1}, {});
  for (int k = 0; k < 4; ++k) q.a[k] = t[std::size_t(k)];
  EXPECT_EQ(roots::cubic_discriminant_sign(q), 0) << "a double root";
}

}  // namespace
}  // namespace raycert
