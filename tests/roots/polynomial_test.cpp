// All real roots of a degree-d polynomial, never missing one: every reported interval holds
// exactly the reported roots (or at most a cluster's count), every real root in the range
// is inside one (exact Sturm counts on the double-coefficient polynomial), the polished
// simple roots are within 2 ulp of the correctly rounded exact roots.
#include <gtest/gtest.h>

#include "../support/random.h"
#include "raycert/roots/polynomial.h"
#include "root_cases.h"

namespace raycert {
namespace {

using test::ExactPoly;

roots::PolyRoots<2 * roots::max_degree> checked(const std::vector<double>& p, double tmin = -INFINITY,
                                                double tmax = INFINITY) {
  const auto r = roots::real_roots(p.data(), int(p.size()) - 1, tmin, tmax);
  const ExactPoly ex(p);
  const auto c = test::check_roots(ex, r, tmin, tmax);
  EXPECT_TRUE(c.ok) << c.why << "\n degree " << p.size() - 1 << " coefficients (ascending) " << test::hex(p);
  return r;
}

std::vector<double> random_roots_poly(test::Rng& rng, int d, bool log_magnitudes) {
  std::vector<double> re;
  std::vector<std::pair<double, double>> cp;
  int left = d;
  while (left > 0) {
    const double x = log_magnitudes ? rng.log_uniform(-3, 3) : rng.uniform(-1, 1);
    if (left >= 2 && rng.integer(0, 2) == 0) {
      cp.push_back({x, log_magnitudes ? std::abs(rng.log_uniform(-3, 3)) : rng.uniform(0.01, 1)});
      left -= 2;
    } else {
      re.push_back(x);
      --left;
    }
  }
  return test::poly_from_roots(re, cp, log_magnitudes ? rng.log_uniform(-2, 2) : 1);
}

TEST(Polynomial, RandomRootsDegree5To12) {
  test::Rng rng(501);
  test::Accuracy acc;
  long clusters = 0, intervals = 0;
  for (int i = 0; i < 1600; ++i) {
    const int d = 5 + i % 8;
    const auto p = random_roots_poly(rng, d, i % 2 == 1);
    const auto r = checked(p);
    ASSERT_FALSE(HasFailure()) << "seed 501 case " << i;
    const ExactPoly ex(p);
    for (int k = 0; k < r.n; ++k) {
      ++intervals;
      if (r.cluster[k]) {
        ++clusters;
        continue;
      }
      const auto t = ex.nearest_root(r.lo[k], r.hi[k], r.t[k]);
      ASSERT_TRUE(t.has_value());
      acc.add(r.t[k], *t);
    }
  }
  acc.print("degree 5..12 certified");
  std::printf("[polynomial] %ld intervals, %ld clusters\n", intervals, clusters);
  EXPECT_GE(acc.fraction(), 0.99);
  EXPECT_LT(clusters, intervals / 50);
}

TEST(Polynomial, RandomCoefficientsDegree8) {
  test::Rng rng(502);
  for (int i = 0; i < 1000; ++i) {
    std::vector<double> p(9);
    for (auto& c : p) c = rng.log_uniform(-4, 4);
    (void)checked(p);
    ASSERT_FALSE(HasFailure()) << "seed 502 case " << i;
  }
}

TEST(Polynomial, WilkinsonTwelveExact) {
  std::vector<double> roots12;
  for (int k = 1; k <= 12; ++k) roots12.push_back(k);
  const auto p = test::poly_from_roots(roots12, {});  // integer coefficients < 2^53: exact
  const auto r = checked(p);
  ASSERT_EQ(r.n, 12);
  for (int k = 0; k < 12; ++k) {
    EXPECT_FALSE(r.cluster[k]);
    EXPECT_EQ(r.t[k], k + 1) << "correctly rounded";
    EXPECT_LT(r.err[k], 1e-10);
  }
}

TEST(Polynomial, MultipleAndClusteredRoots) {
  // exact multiple roots: (t − 1)³(t − 2)²(t + 1), t⁵(t − 3)
  {
    const auto r = checked(test::poly_from_roots({1, 1, 1, 2, 2, -1}, {}));
    int total = 0;
    for (int k = 0; k < r.n; ++k) total += r.mult[k];
    EXPECT_GE(total, 6);
    EXPECT_TRUE(r.uncertain);
  }
  {
    const auto r = checked(test::poly_from_roots({0, 0, 0, 0, 0, 3}, {}));
    ASSERT_EQ(r.n, 2);
    EXPECT_EQ(r.mult[0], 5);
    EXPECT_FALSE(r.cluster[0]);
  }
  // four roots 2^-30 apart beside well separated ones; a near-double pair at 2^-40
  test::Rng rng(503);
  for (int i = 0; i < 300; ++i) {
    const double c = rng.log_uniform(-2, 2), s = std::ldexp(1.0, -rng.integer(20, 45));
    (void)checked(test::poly_from_roots({c, c * (1 + s), c * (1 + 2 * s), c * (1 + 3 * s), -3, 5, 0.25}, {{1, 2}}));
    (void)checked(test::poly_from_roots({c, c * (1 + s), 7, -0.5, 2}, {{c, std::abs(c) * s}}));
    ASSERT_FALSE(HasFailure()) << "seed 503 case " << i;
  }
}

TEST(Polynomial, RangesAndWildMagnitudes) {
  test::Rng rng(504);
  for (int i = 0; i < 400; ++i) {
    const auto p = random_roots_poly(rng, 8, true);
    double a = rng.log_uniform(-3, 3), b = rng.log_uniform(-3, 3);
    if (a > b) std::swap(a, b);
    (void)checked(p, a, b);
    (void)checked(p, 0, INFINITY);
    ASSERT_FALSE(HasFailure()) << "seed 504 case " << i;
  }
  (void)checked(test::poly_from_roots({1e-8, -1e-6, 1e-3, 1, 1e3, 1e6, 1e8}, {}));
  std::vector<double> tiny_lead = test::poly_from_roots({1, 2, 3, 4, 5}, {});
  tiny_lead.push_back(1e-18);  // a sixth root near −1e18
  (void)checked(tiny_lead);
}

TEST(Polynomial, DegreeSixteenAndRefusals) {
  test::Rng rng(505);
  for (int i = 0; i < 50; ++i) (void)checked(random_roots_poly(rng, 16, false));
  const double a[3] = {1, 2, 1};
  EXPECT_TRUE(roots::real_roots(a, 17).gave_up) << "beyond max_degree";
  const double z[3] = {0, 0, 0};
  EXPECT_TRUE(roots::real_roots(z, 2).gave_up) << "p ≡ 0";
  const double nan[3] = {1, NAN, 1};
  EXPECT_TRUE(roots::real_roots(nan, 2).gave_up);
  const double c[1] = {3};
  EXPECT_EQ(roots::real_roots(c, 0).n, 0);
}

TEST(Polynomial, RootsNextToAnExactZeroRoot) {
  // t·(t + ε) with ε at and near the bottom of the subnormals: the root −ε may not be
  // separable from the exact root 0; either way both are covered and counted
  for (double eps : {0x1p-1074, -0x1p-1074, 0x1p-1070, 1e-320, -1e-310, 1e-300}) {
    (void)checked({0, eps, 1});
    (void)checked({0, 0, eps, 1});
    (void)checked({0, eps, 1}, 0, 1);
    (void)checked({0, eps, 1}, -1, 0);
  }
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// The certified evaluation: |v − p(x)| ≤ b exactly, for random x near and far from roots.
TEST(Polynomial, EvaluationBoundHoldsExactly) {
  test::Rng rng(506);
  long tight = 0, n = 0;
  for (int i = 0; i < 3000; ++i) {
    const int d = 1 + i % 12;
    std::vector<double> c(std::size_t(d) + 1);
    for (auto& x : c) x = rng.log_uniform(-6, 6);
    roots::Poly p;
    p.d = d;
    for (int k = 0; k <= d; ++k) p.a[k] = c[std::size_t(k)];
    const test::QPoly q(c.begin(), c.end());
    for (int j = 0; j < 8; ++j) {
      double x = rng.log_uniform(-3, 3);
      if (j >= 4) {  // near a root: from the solver, then nudged by a few ulps
        const auto r = roots::real_roots(c.data(), d);
        if (r.n == 0) continue;
        x = r.t[rng.integer(0, r.n - 1)];
        for (int s = rng.integer(-3, 3); s != 0; s += s > 0 ? -1 : 1) x = std::nextafter(x, s > 0 ? INFINITY : -INFINITY);
      }
      const roots::PolyEval e = roots::evaluate(p, x);
      const mpq_class err = abs(mpq_class(e.v) - test::eval(q, mpq_class(x)));
      ASSERT_LE(err, mpq_class(e.b)) << "degree " << d << " x " << std::hexfloat << x << " " << test::hex(c);
      ++n;
      tight += err * 64 >= mpq_class(e.b) || e.b < 1e-300;
    }
  }
  EXPECT_GT(n, 15000);
  std::printf("[evaluate] %ld evaluations, %ld with the error above 1/64 of the bound\n", n, tight);
}

// With coefficient bounds: |v − P(x)| ≤ b for a polynomial P at the corners of the bounds.
TEST(Polynomial, EvaluationBoundCoversCoefficientErrors) {
  test::Rng rng(509);
  for (int i = 0; i < 3000; ++i) {
    const int d = 1 + i % 12;
    roots::Poly p;
    p.d = d;
    test::QPoly q;
    for (int k = 0; k <= d; ++k) {
      p.a[k] = rng.log_uniform(-4, 4);
      p.e[k] = std::abs(p.a[k]) * std::ldexp(1.0, -rng.integer(1, 60));
      q.push_back(mpq_class(p.a[k]) + (rng.integer(0, 1) ? 1 : -1) * mpq_class(p.e[k]));
    }
    for (int j = 0; j < 4; ++j) {
      const double x = rng.log_uniform(-3, 3);
      const roots::PolyEval e = roots::evaluate(p, x);
      ASSERT_LE(abs(mpq_class(e.v) - test::eval(q, mpq_class(x))), mpq_class(e.b)) << "degree " << d << " x " << x;
      const roots::PolyEval c = roots::evaluate_accurate(p, x);
      ASSERT_LE(abs(mpq_class(c.v) - test::eval(q, mpq_class(x))), mpq_class(c.b)) << "degree " << d << " x " << x;
    }
  }
}

// sign_over: a certified sign over [lo, hi] means no root there and that sign at lo.
TEST(Polynomial, SignOverIntervalIsCertified) {
  test::Rng rng(507);
  long decided = 0, undecided_with_root = 0, n = 0;
  for (int i = 0; i < 3000; ++i) {
    const int d = 2 + i % 8;
    const auto c = random_roots_poly(rng, d, false);
    roots::Poly p;
    p.d = d;
    for (int k = 0; k <= d; ++k) p.a[k] = c[std::size_t(k)];
    const ExactPoly ex(c);
    const auto r = roots::real_roots(c.data(), d);
    for (int j = 0; j < 6; ++j) {
      // an interval around a root or a random point, of width 2^-50 .. 2^0
      double m = rng.uniform(-1.2, 1.2);
      if (r.n > 0 && j % 2 == 0) m = r.t[rng.integer(0, r.n - 1)] + rng.uniform(-1, 1) * std::ldexp(1.0, -rng.integer(0, 50));
      const double w = std::ldexp(1.0, -rng.integer(0, 50));
      const double lo = m - w * rng.uniform(0, 1), hi = m + w * rng.uniform(0, 1);
      const int s = roots::sign_over(p, lo, hi);
      const int roots_in = ex.count(lo, hi);
      ++n;
      if (s != 0) {
        ++decided;
        ASSERT_EQ(roots_in, 0) << "sign " << s << " over [" << std::hexfloat << lo << ", " << hi << "] " << test::hex(c);
        ASSERT_EQ(ex.sign_at(lo), s);
        ASSERT_EQ(ex.sign_at(hi), s);
      } else {
        undecided_with_root += roots_in > 0;
      }
    }
  }
  std::printf("[sign_over] %ld intervals, %ld decided, %ld undecided holding a root\n", n, decided, undecided_with_root);
  EXPECT_GT(decided, n / 3);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// Raw 64-bit patterns as coefficients of degrees 5..10, every exponent: the exact checks for
// every finite input, a refusal only where a root may lie beyond the doubles.
TEST(Polynomial, RawBitPatternCoefficients) {
  test::Rng rng(508);
  long gave_up = 0, n = 0;
  for (int i = 0; i < 200; ++i) {
    const int d = 5 + i % 6;
    std::vector<double> p(std::size_t(d) + 1);
    for (auto& c : p) {
      std::uint64_t b = rng.g();
      if (i % 2 == 0) b = (b & 0x800fffffffffffffULL) | (std::uint64_t(rng.integer(700, 1350)) << 52);
      c = std::bit_cast<double>(b);
      if (!std::isfinite(c)) c = 1;
    }
    ++n;
    const auto r = roots::real_roots(p.data(), d);
    const ExactPoly ex(p);
    if (r.gave_up) {
      const mpq_class big(0x1p1020);
      EXPECT_GT(ex.count(std::nullopt, mpq_class(-big)) + ex.count(big, std::nullopt), 0) << test::hex(p);
      ++gave_up;
      continue;
    }
    const auto c = test::check_roots(ex, r, -INFINITY, INFINITY);
    ASSERT_TRUE(c.ok) << c.why << " seed 508 case " << i << " " << test::hex(p);
  }
  EXPECT_LT(gave_up, n / 3);
}

}  // namespace
}  // namespace raycert
