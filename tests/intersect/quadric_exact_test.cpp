// The exact tier of the quadrics: quadratic-field numbers against an independent
// 2000-bit MPFR evaluation, exact tangency, and the general quadric against the sphere.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/exact/quadric_exact.h"

namespace raycert {
namespace {

using exact::QuadNum;

// p + q·√d at 2000 bits, rounded to nearest double (correct unless within 2^-1900 of a tie).
double reference(const QuadNum& x) {
  mpfr_t s, t;
  mpfr_inits2(2000, s, t, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(s, x.d.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(s, s, MPFR_RNDN);
  mpfr_set_q(t, x.q.get_mpq_t(), MPFR_RNDN);
  mpfr_mul(s, s, t, MPFR_RNDN);
  mpfr_set_q(t, x.p.get_mpq_t(), MPFR_RNDN);
  mpfr_add(s, s, t, MPFR_RNDN);
  const double r = mpfr_get_d(s, MPFR_RNDN);
  mpfr_clears(s, t, static_cast<mpfr_ptr>(nullptr));
  return r;
}

mpq_class q_of(double x) { return mpq_class(x); }

TEST(QuadNum, CompareAndRoundAgreeWithHighPrecision) {
  test::Rng rng(61);
  for (int i = 0; i < 3000; ++i) {
    const QuadNum a{q_of(rng.uniform(-10, 10)), q_of(rng.uniform(-3, 3)), q_of(rng.uniform(0, 50))};
    QuadNum b{q_of(rng.uniform(-10, 10)), q_of(rng.uniform(-3, 3)), q_of(rng.uniform(0, 50))};
    if (i % 3 == 0) b.d = a.d;
    const double ra = reference(a), rb = reference(b);
    EXPECT_EQ(exact::nearest_double(a), ra);
    if (ra != rb) EXPECT_EQ(exact::compare(a, b), ra < rb ? -1 : 1);
    EXPECT_EQ(exact::compare(a, a), 0);
  }
  // equal values with different radicands: 2·√2 = √8, 3 − √2 = 3 − (1/2)·√8
  EXPECT_EQ(exact::compare(QuadNum{0, 2, 2}, QuadNum{0, 1, 8}), 0);
  EXPECT_EQ(exact::compare(QuadNum{3, -1, 2}, QuadNum{3, mpq_class(-1, 2), 8}), 0);
  EXPECT_EQ(exact::compare(QuadNum{0, 1, 2}, mpq_class(99, 70)), -1) << "√2 < 99/70";
  EXPECT_EQ(exact::compare(QuadNum{0, 1, 2}, mpq_class(140, 99)), 1) << "√2 > 140/99";
  EXPECT_EQ(exact::compare(QuadNum{0, 1, 2}, mpq_class(1414214, 1000000)), -1);
  EXPECT_EQ(exact::sign(QuadNum{mpq_class(-3), 1, 9}), 0) << "−3 + √9";
}

TEST(QuadNum, RoundingTerminatesOnExactDoublesAndTies) {
  // √(9/4) = 3/2 exactly (a rational root), and 1 + 2^-53 (a tie) written irrationally
  // would need √ of a square: solve_quadratic detects squares and returns rationals
  const auto roots = exact::solve_quadratic(1, 0, mpq_class(-9, 4));
  ASSERT_EQ(roots.t.size(), 2u);
  EXPECT_TRUE(roots.t[0].is_rational());
  EXPECT_EQ(exact::nearest_double(roots.t[1]), 1.5);
  // (t − m)² = 0 with m the midpoint 1 + 2^-53: a double root exactly on a tie → to even
  const mpq_class m = mpq_class(1) + mpq_class(1, mpz_class(1) << 53);
  const auto tie = exact::solve_quadratic(1, -m, m * m);
  ASSERT_TRUE(tie.double_root);
  EXPECT_EQ(exact::nearest_double(tie.t[0]), 1.0);
}

TEST(SphereExact, ExactTangentsAndRaysBesideThem) {
  test::Rng rng(62);
  for (int i = 0; i < 500; ++i) {
    // integer sphere, a ray along +x at height exactly R: tangent at (cx, cy + R, cz)
    const Vec3d c{double(rng.integer(-50, 50)), double(rng.integer(-50, 50)), double(rng.integer(-50, 50))};
    const double R = rng.integer(1, 40);
    const Sphere s = make_sphere(c, R);
    const Ray tangent{{c.x - 100, c.y + R, c.z}, {double(rng.integer(1, 8)), 0, 0}};
    const auto h = exact::intersect_exact(s, tangent, Query{Mode::first, out::t | out::point | out::normal});
    ASSERT_TRUE(h);
    EXPECT_TRUE(h->hit.tangent);
    EXPECT_EQ(h->hit.t, 100 / tangent.dir.x);
    EXPECT_EQ(h->hit.point.y, c.y + R);
    EXPECT_EQ(h->hit.normal.y, 1.0);
    const auto x = exact::crossings(s, exact::exact_ray(tangent), Query{});
    ASSERT_EQ(x.events.size(), 1u);
    EXPECT_EQ(x.events[0].kind, EventKind::touch);
    // k ulp above: a miss; k ulp below: two roots, entering first
    const int k = rng.integer(1, 4);
    Ray above = tangent, below = tangent;
    for (int j = 0; j < k; ++j) {
      above.origin.y = std::nextafter(above.origin.y, INFINITY);
      below.origin.y = std::nextafter(below.origin.y, -INFINITY);
    }
    EXPECT_FALSE(exact::intersect_exact(s, above, Query{}));
    const auto hb = exact::intersect_exact(s, below, Query{});
    ASSERT_TRUE(hb);
    EXPECT_FALSE(hb->hit.tangent);
    EXPECT_LE(hb->hit.t, 100 / tangent.dir.x);
    std::vector<QuadNum> ts;
    const auto xb = exact::crossings(s, exact::exact_ray(below), Query{}, &ts);
    ASSERT_EQ(xb.events.size(), 2u);
    EXPECT_EQ(xb.events[0].kind, EventKind::enter);
    EXPECT_EQ(xb.events[1].kind, EventKind::leave);
    EXPECT_LE(xb.events[0].hit.t, xb.events[1].hit.t) << "the two roots may round to one double";
    EXPECT_LT(exact::compare(ts[0], ts[1]), 0) << "but they are two, in order";
  }
}

TEST(QuadricExact, GeneralQuadricEqualsSphereAndHighPrecisionRoots) {
  test::Rng rng(63);
  for (int i = 0; i < 2000; ++i) {
    const Vec3d c{rng.integer(-8, 8) * 0.5, rng.integer(-8, 8) * 0.5, rng.integer(-8, 8) * 0.5};
    const double R = rng.integer(1, 16) * 0.25;
    const Sphere s = make_sphere(c, R);
    // the same sphere as x·Q·xᵀ: a = e = h = 1, d = −cx, g = −cy, i = −cz, j = |c|² − R² (exact: dyadic)
    const Quadric q = make_quadric({1, 0, 0, -c.x, 1, 0, -c.y, 1, -c.z, dot(c, c) - R * R});
    const Vec3d o = rng.in_box(-10, 10);
    const Ray r{o, c + rng.in_box(-R, R) - o};
    const Query all{Mode::first, out::t | out::point | out::normal};
    const auto a = exact::intersect_exact(s, r, all);
    const auto b = exact::intersect_exact(q, r, all);
    ASSERT_TRUE(test::same_hit(a ? std::optional<Hit>(a->hit) : std::nullopt, b ? std::optional<Hit>(b->hit) : std::nullopt,
                               all.outputs));
    if (!a) continue;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a->hit.normal[k], b->hit.normal[k]);
    // the root against an independent high-precision solve of the same coefficients
    mpq_class A = 0, B = 0, C = 0;
    for (int k = 0; k < 3; ++k) {
      const mpq_class f = mpq_class(o[k]) - mpq_class(c[k]);
      A += mpq_class(r.dir[k]) * mpq_class(r.dir[k]);
      B += f * mpq_class(r.dir[k]);
      C += f * f;
    }
    C -= mpq_class(R) * mpq_class(R);
    const mpq_class disc = B * B - A * C;
    const bool inside = sgn(C) < 0;  // the origin inside: the first hit is the larger root
    const QuadNum root{-B / A, (inside ? 1 : -1) / A, disc};
    EXPECT_EQ(a->hit.t, reference(root));
  }
}

TEST(QuadricBadInput, ClearErrors) {
  EXPECT_THROW((void)make_quadric({0, 0, 0, 0, 0, 0, 0, 0, 0, 0}), InputError);
  EXPECT_THROW((void)make_quadric({1, 0, 0, 0, 1, 0, 0, NAN, 0, -1}), InputError);
  EXPECT_THROW((void)make_sphere({0, 0, 0}, 0), InputError);
  EXPECT_THROW((void)make_sphere({0, 0, 0}, -1), InputError);
  EXPECT_THROW((void)make_sphere({0, INFINITY, 0}, 1), InputError);
  EXPECT_THROW((void)make_sphere({0, 0, 0}, 1, {0, 0, 1}, {0, 0.5, 1e-300}), InputError) << "not orthogonal";
  EXPECT_NO_THROW((void)make_sphere({0, 0, 0}, 1, {0, 0, 2}, {3, 1, 0}));
}

}  // namespace
}  // namespace raycert
