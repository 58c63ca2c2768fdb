// The certified quartic (Algorithm 1010 starts, polished and bracketed): every reported
// interval holds exactly the reported roots (or at most a cluster's count), every real
// root is inside one (exact Sturm counts on the double-coefficient quartic); the polished
// roots are within 2 ulp of the correctly rounded exact roots on well-conditioned
// quartics; the raw Algorithm 1010 and Ferrari figures are printed beside them.
#include <gtest/gtest.h>

#include "../support/random.h"
#include "raycert/roots/quartic.h"
#include "root_cases.h"

namespace raycert {
namespace {

using test::ExactPoly;

roots::PolyRoots<8> solve(const std::vector<double>& p, double tmin = -INFINITY, double tmax = INFINITY) {
  return roots::solve_quartic(p[4], p[3], p[2], p[1], p[0], tmin, tmax);
}

roots::PolyRoots<8> checked(const std::vector<double>& p, double tmin = -INFINITY, double tmax = INFINITY) {
  const auto r = solve(p, tmin, tmax);
  const ExactPoly ex(p);
  const auto c = test::check_roots(ex, r, tmin, tmax);
  EXPECT_TRUE(c.ok) << c.why << "\n coefficients (ascending) " << test::hex(p);
  return r;
}

std::vector<double> real_parts(const roots::QuarticComplexRoots& s) {
  return std::vector<double>(s.re, s.re + s.nreal);
}

// The paper's test set: roots uniform in [−1, 1] (real) or pairs re ± i·im with re, im
// uniform in [−1, 1]; 4, 2 or 0 real roots; kind 3: coefficients uniform in [−1, 1].
// sep > 0: only quartics whose roots (complex ones included) are at least sep apart, the
// well-conditioned ones.
std::vector<double> random_quartic(test::Rng& rng, int kind, double sep = 0) {
  auto U = [&] { return rng.uniform(-1, 1); };
  if (kind == 3) return {U(), U(), U(), U(), U()};
  for (;;) {
    std::vector<double> re;
    std::vector<std::pair<double, double>> cp;
    std::vector<std::pair<double, double>> z;  // all four roots as (re, im)
    const int nr = kind == 0 ? 4 : kind == 1 ? 2 : 0;
    for (int k = 0; k < nr; ++k) {
      re.push_back(U());
      z.push_back({re.back(), 0});
    }
    for (int k = 0; k < (4 - nr) / 2; ++k) {
      const double a = U(), b = U();
      cp.push_back({a, b});
      z.push_back({a, b});
      z.push_back({a, -b});
    }
    double m = INFINITY;
    for (std::size_t i = 0; i < z.size(); ++i)
      for (std::size_t j = i + 1; j < z.size(); ++j)
        m = std::min(m, std::hypot(z[i].first - z[j].first, z[i].second - z[j].second));
    if (m >= sep) return test::poly_from_roots(re, cp);
  }
}

struct AccuracyRun {
  test::Accuracy certified, raw1010, ferrari;
  long decided = 0, cases = 0;
};

// Solves each quartic three ways; the truth is the correctly rounded exact root isolated by
// the certified solver's (exactly checked) interval.
void run_accuracy(std::uint64_t seed, int n, double sep, AccuracyRun& run) {
  test::Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const auto p = random_quartic(rng, i % 4, sep);
    const auto r = checked(p);
    ASSERT_FALSE(::testing::Test::HasFailure()) << "seed " << seed << " case " << i;
    ++run.cases;
    run.decided += !r.uncertain;
    const ExactPoly ex(p);
    std::vector<double> exact;
    for (int k = 0; k < r.n; ++k) {
      if (r.cluster[k]) continue;
      const auto t = ex.nearest_root(r.lo[k], r.hi[k], r.t[k]);
      ASSERT_TRUE(t.has_value());
      exact.push_back(*t);
      run.certified.add(r.t[k], *t);
    }
    test::tally_against(run.raw1010, exact, real_parts(roots::quartic_1010(p[4], p[3], p[2], p[1], p[0])));
    test::tally_against(run.ferrari, exact, real_parts(roots::ferrari_quartic(p[4], p[3], p[2], p[1], p[0])));
  }
}

TEST(Quartic, RandomCoefficientsLogUniform) {
  test::Rng rng(401);
  long clusters = 0, roots = 0;
  for (int i = 0; i < 4000; ++i) {
    std::vector<double> p(5);
    for (auto& c : p) c = rng.log_uniform(-4, 4);
    const auto r = checked(p);
    if (HasFailure()) FAIL() << "seed 401 case " << i;
    for (int k = 0; k < r.n; ++k) clusters += r.cluster[k], ++roots;
  }
  EXPECT_GT(roots, 3000);
  EXPECT_LT(clusters, roots / 100 + 1) << "random quartics are decided";
}

TEST(Quartic, AccuracyWithin2UlpOnRandomRoots) {
  AccuracyRun run;
  run_accuracy(402, 8000, 0, run);
  run.certified.print("quartic certified");
  run.raw1010.print("quartic Algorithm 1010 (raw)");
  run.ferrari.print("quartic Ferrari (textbook)");
  RecordProperty("certified_within_2ulp", std::to_string(run.certified.fraction()));
  RecordProperty("raw1010_within_2ulp", std::to_string(run.raw1010.fraction()));
  RecordProperty("ferrari_within_2ulp", std::to_string(run.ferrari.fraction()));
  // close random roots are ill-conditioned: only the polished roots reach 2 ulp on all
  EXPECT_GE(run.certified.fraction(), 0.99);
  EXPECT_GE(run.raw1010.fraction(), 0.6);
  EXPECT_GE(run.raw1010.fraction(), run.ferrari.fraction()) << "Algorithm 1010 beats the textbook";
  EXPECT_GE(run.decided, run.cases * 99 / 100);
}

TEST(Quartic, AccuracyWithin2UlpOnWellConditionedQuartics) {
  AccuracyRun run;
  run_accuracy(405, 8000, 0.3, run);
  run.certified.print("well-cond. certified");
  run.raw1010.print("well-cond. Alg. 1010 (raw)");
  run.ferrari.print("well-cond. Ferrari");
  RecordProperty("certified_within_2ulp", std::to_string(run.certified.fraction()));
  RecordProperty("raw1010_within_2ulp", std::to_string(run.raw1010.fraction()));
  EXPECT_GE(run.certified.fraction(), 0.99);
  EXPECT_GE(run.raw1010.fraction(), 0.93);
  EXPECT_LE(run.raw1010.worst, 256u) << "a backward-stable solver on well-separated roots";
  EXPECT_EQ(run.decided, run.cases);
}

TEST(Quartic, DoubleRootsExact) {
  // exact coefficients with exact multiple roots
  for (const auto& p : {test::poly_from_roots({1, 1, 2, 3}, {}), test::poly_from_roots({2, 2, -2, -2}, {}),
                        test::poly_from_roots({0.5, 0.5, 0.5, 0.5}, {}), test::poly_from_roots({3, 3}, {{1, 1}}),
                        test::poly_from_roots({0, 0, 1, -1}, {}), test::poly_from_roots({0, 0, 0, 0}, {})}) {
    const auto r = checked(p);
    int total = 0;
    for (int k = 0; k < r.n; ++k) total += r.mult[k];
    EXPECT_GE(total, p == test::poly_from_roots({3, 3}, {{1, 1}}) ? 2 : 4) << test::hex(p);
  }
  const auto q = solve(test::poly_from_roots({0, 0, 0, 0}, {}));
  ASSERT_EQ(q.n, 1);
  EXPECT_EQ(q.mult[0], 4);
  EXPECT_EQ(q.err[0], 0);
}

TEST(Quartic, NearlyDoubleAndFourCloseRoots) {
  test::Rng rng(403);
  for (int i = 0; i < 3000; ++i) {
    const double r = rng.log_uniform(-2, 2), s = rng.log_uniform(-2, 2);
    const double sep = std::ldexp(1.0, -rng.integer(10, 40));
    std::vector<double> p;
    switch (i % 4) {
      case 0: p = test::poly_from_roots({r, r * (1 + sep), s, -s}, {}); break;
      case 1: p = test::poly_from_roots({r, r * (1 + sep), s, s * (1 + sep)}, {}); break;
      case 2: p = test::poly_from_roots({r, r * (1 + sep), r * (1 + 2 * sep), r * (1 + 3 * sep)}, {}); break;
      default: p = test::poly_from_roots({r, r * (1 + sep)}, {{s, std::abs(s) * sep}}); break;
    }
    (void)checked(p);
    ASSERT_FALSE(HasFailure()) << "seed 403 case " << i;
  }
}

TEST(Quartic, WildMagnitudesTinyLeadAndZeros) {
  (void)checked(test::poly_from_roots({1e-8, 1e-3, 1e3, 1e8}, {}));
  (void)checked(test::poly_from_roots({-1e-8, 1e8}, {{1, 1e-4}}));
  (void)checked(test::poly_from_roots({1e-8, -2e-8, 1e8, 3e7}, {}));
  (void)checked({1, -2, 0.5, 3, 1e-25});  // leading coefficient tiny
  (void)checked({1e-300, 2e-300, -3e-300, 1e-301, 5e-300});
  (void)checked({1e300, 2e300, -3e300, 1e299, 5e300});
  const auto z = checked({0, 0, -1, 0, 1});  // t²(t² − 1)
  ASSERT_EQ(z.n, 3);
  EXPECT_EQ(z.t[1], 0);
  EXPECT_EQ(z.mult[1], 2);
  const auto w = checked(test::poly_from_roots({1e-8, 1, 1e4, 1e8}, {}));
  ASSERT_EQ(w.n, 4);
  EXPECT_FALSE(w.uncertain);
}

TEST(Quartic, TorusGrazingRays) {
  test::Rng rng(404);
  long clusters = 0, roots = 0;
  // exactly tangent to the top of the tube along x (exact data): double roots at t = 3, 7
  {
    const auto p = test::torus_quartic({-5, 0, 0.5}, {1, 0, 0}, 2, 0.5);
    const auto r = checked(p);
    ASSERT_EQ(r.n, 2);
    for (int k = 0; k < 2; ++k) {
      EXPECT_TRUE(r.cluster[k]);
      EXPECT_EQ(r.mult[k], 2);
      EXPECT_NEAR(r.t[k], k == 0 ? 3 : 7, 1e-12);
    }
  }
  for (int i = 0; i < 4000; ++i) {
    const double R = rng.uniform(1, 4), r = rng.uniform(0.1, 0.9) * R;
    // a ray through a tangent point of the torus along a tangent direction, moved off the
    // surface by ±2^-k of the tube radius along the normal
    const double u = rng.uniform(0, 6.283185307179586), v = rng.uniform(0, 6.283185307179586);
    const Vec3d n{std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), std::sin(v)};
    const Vec3d c{R * std::cos(u), R * std::sin(u), 0};
    const double off = (rng.integer(0, 1) ? 1 : -1) * std::ldexp(r, -rng.integer(10, 45));
    const Vec3d hit = c + (r + off) * n;
    Vec3d t1{-std::sin(u), std::cos(u), 0};
    const Vec3d t2 = cross(n, t1);
    const double a = rng.uniform(0, 6.283185307179586);
    const Vec3d d = std::cos(a) * t1 + std::sin(a) * t2;
    const Vec3d o = hit + (-rng.uniform(2, 10)) * d;
    const auto p = test::torus_quartic(o, d, R, r);
    const auto res = checked(p, 0, INFINITY);
    ASSERT_FALSE(HasFailure()) << "seed 404 case " << i;
    for (int k = 0; k < res.n; ++k) clusters += res.cluster[k], ++roots;
  }
  std::printf("[torus grazing] %ld root intervals, %ld clusters\n", roots, clusters);
  EXPECT_GT(roots, 4000);
  // exactly tangent, exact data: the line z = r along x at height y0 touches the top circle
  // of the tube where x² + y0² = R² — two exact double roots (dyadic data, exact coefficients)
  long tangent_clusters = 0;
  for (int i = 0; i < 500; ++i) {
    const double R = rng.integer(8, 64) / 16.0, r = rng.integer(1, 7) / 16.0 * R;
    const double y0 = rng.integer(-15, 15) / 16.0 * R, L = rng.integer(80, 200) / 16.0;
    const auto p = test::torus_quartic({-L, y0, r}, {1, 0, 0}, R, r);
    const auto res = checked(p, 0, INFINITY);
    ASSERT_FALSE(HasFailure()) << "tangent case " << i;
    for (int k = 0; k < res.n; ++k) tangent_clusters += res.cluster[k] && res.mult[k] == 2;
  }
  std::printf("[torus tangent] %ld clusters of 2 on 500 exactly tangent rays\n", tangent_clusters);
  EXPECT_GE(tangent_clusters, 500) << "each exact double root reported as a cluster of 2";
}

TEST(Quartic, RangeAndOrder) {
  const auto p = test::poly_from_roots({-3, -1, 2, 5}, {});
  const auto all = checked(p);
  ASSERT_EQ(all.n, 4);
  const double want[4] = {-3, -1, 2, 5};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(all.t[k], want[k], 1e-14);
  const auto some = checked(p, 0, 10);
  ASSERT_EQ(some.n, 2);
  EXPECT_NEAR(some.t[0], 2, 1e-14);
  EXPECT_EQ(checked(p, 6, 7).n, 0);
  EXPECT_EQ(checked(test::poly_from_roots({}, {{1, 1}, {-2, 0.5}})).n, 0) << "no real roots";
}

TEST(Quartic, RawSolversOnEasyCases) {
  const auto s = roots::quartic_1010(1, -10, 35, -50, 24);  // roots 1, 2, 3, 4
  ASSERT_EQ(s.nreal, 4);
  std::vector<double> v(s.re, s.re + 4);
  std::sort(v.begin(), v.end());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(v[std::size_t(k)], k + 1, 1e-14);
  const auto f = roots::ferrari_quartic(1, -10, 35, -50, 24);
  EXPECT_EQ(f.nreal, 4);
  const auto c = roots::quartic_1010(1, 0, 0, 0, 1);  // x⁴ + 1: no real roots
  EXPECT_EQ(c.nreal, 0);
  EXPECT_EQ(c.n, 4);
  // a double complex pair, (x² + 15/16)²: the resolvent's largest root is double (the torus
  // a = 1, b = 1/4 along its axis); Cardano's one real root alone gave four real roots ±0.968
  for (const double w : {0.9375, 1.0, 2.25}) {
    const auto p = roots::quartic_1010(1, 0, 2 * w, 0, w * w);
    EXPECT_EQ(p.nreal, 0) << w;
    for (int k = 0; k < p.n; ++k) EXPECT_NEAR(std::abs(p.im[k]), std::sqrt(w), 1e-7) << w;
  }
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// Raw 64-bit patterns as coefficients (NaN, ±Inf, subnormals, ±0, every exponent): no hang,
// a refusal for non-finite input, and the exact checks for every finite one.
TEST(Quartic, RawBitPatternCoefficients) {
  test::Rng rng(406);
  long finite = 0, refused = 0, gave_up = 0;
  for (int i = 0; i < 1500; ++i) {
    std::vector<double> p(5);
    for (auto& c : p) {
      std::uint64_t b = rng.g();
      if (i % 3 == 0) b = (b & 0x800fffffffffffffULL) | (std::uint64_t(rng.integer(900, 1150)) << 52);  // near 1
      c = std::bit_cast<double>(b);
    }
    if (i % 50 == 7) p[std::size_t(rng.integer(0, 4))] = (i % 100 == 7) ? NAN : -INFINITY;
    bool all_finite = true;
    for (double c : p) all_finite &= std::isfinite(c);
    if (!all_finite) {
      const auto r = solve(p);
      EXPECT_TRUE(r.gave_up);
      ++refused;
      continue;
    }
    ++finite;
    const auto r = solve(p);
    const ExactPoly ex(p);
    if (r.gave_up) {
      // allowed only where a root may lie beyond the doubles (the root bound overflows)
      const mpq_class big(0x1p1020);
      EXPECT_GT(ex.count(std::nullopt, mpq_class(-big)) + ex.count(big, std::nullopt), 0) << test::hex(p);
      ++gave_up;
      continue;
    }
    const auto c = test::check_roots(ex, r, -INFINITY, INFINITY);
    ASSERT_TRUE(c.ok) << c.why << " seed 406 case " << i << " " << test::hex(p);
  }
  EXPECT_GT(finite, 500);
  EXPECT_GT(refused, 10);
  EXPECT_LT(gave_up, finite / 4);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// The certified discriminant signs agree with the exact count of real roots (Rees).
TEST(Quartic, DiscriminantSignsMatchExactRootCounts) {
  test::Rng rng(407);
  long decided = 0, n = 0;
  int seen[3] = {0, 0, 0};  // 0, 2, 4 real roots decided
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> p = i % 2 ? random_quartic(rng, i % 4) : std::vector<double>(5);
    if (i % 2 == 0)
      for (auto& c : p) c = rng.log_uniform(-2, 2);
    roots::Poly q;
    q.d = 4;
    for (int k = 0; k < 5; ++k) q.a[k] = p[std::size_t(k)];
    const auto g = roots::quartic_discriminant_signs(q);
    const ExactPoly ex(p);
    const int real = ex.count(std::nullopt, std::nullopt);  // with multiplicity
    ++n;
    if (g.delta < 0) {
      ++decided;
      ++seen[1];
      ASSERT_EQ(real, 2) << test::hex(p);
    } else if (g.delta > 0 && g.P < 0 && g.D < 0) {
      ++decided;
      ++seen[2];
      ASSERT_EQ(real, 4) << test::hex(p);
    } else if (g.delta > 0 && (g.P > 0 || g.D > 0)) {
      ++decided;
      ++seen[0];
      ASSERT_EQ(real, 0) << test::hex(p);
    }
  }
  EXPECT_GT(decided, n * 9 / 10);
  EXPECT_GT(seen[0], 100);
  EXPECT_GT(seen[1], 100);
  EXPECT_GT(seen[2], 100);
  // exact double roots: Δ = 0 exactly, never a sign
  roots::Poly q;
  q.d = 4;
  const auto dbl = test::poly_from_roots({1, 1, 2, 3}, {});
  for (int k = 0; k < 5; ++k) q.a[k] = dbl[std::size_t(k)];
  EXPECT_EQ(roots::quartic_discriminant_signs(q).delta, 0);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// With coefficient bounds the discriminant short way is off: the general path (critical
// points from the cubic p', isolation) on the paper's set, checked against the nominal
// polynomial (which lies within the bounds).
TEST(Quartic, CoefficientBoundsTakeTheGeneralPath) {
  test::Rng rng(408);
  test::Accuracy acc;
  for (int i = 0; i < 3000; ++i) {
    const auto p = random_quartic(rng, i % 4);
    double e[5];
    for (int k = 0; k < 5; ++k) e[k] = std::abs(p[std::size_t(k)]) * 0x1p-80;
    const auto r = roots::real_roots(p.data(), 4, -INFINITY, INFINITY, e);
    const ExactPoly ex(p);
    const auto c = test::check_roots(ex, r, -INFINITY, INFINITY);
    ASSERT_TRUE(c.ok) << c.why << " seed 408 case " << i << " " << test::hex(p);
    for (int k = 0; k < r.n; ++k)
      if (!r.cluster[k]) acc.add(r.t[k], *ex.nearest_root(r.lo[k], r.hi[k], r.t[k]));
  }
  acc.print("quartic, bounded coefficients");
  EXPECT_GE(acc.fraction(), 0.99);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// Regression (found by RawBitPatternCoefficients): scaling by 2^-957 flushed a0 = −0x1.9p-269
// to 0, which was then taken for an exact zero root, reported as t = 0 with err = 0; the
// true root is about 9e-370, between 0 and the smallest subnormal.
TEST(Quartic, FlushedCoefficientIsNoExactZeroRoot) {
  const std::vector<double> p{-0x1.9171bcfac748fp-269, 0x1.797d9b9fd8f2ep+957, -0x1.43cda25b3d95cp+259,
                              -0x1.2a9a8cdfdfccp-14, -0x1.d7291feb30a86p+36};
  const auto r = checked(p);
  for (int k = 0; k < r.n; ++k) EXPECT_FALSE(r.t[k] == 0 && r.err[k] == 0 && !r.cluster[k]);
}

}  // namespace
}  // namespace raycert
