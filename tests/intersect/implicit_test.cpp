// The implicit surface: the formula parser against hand-written C++ (an independent
// oracle), its errors, and the four tiers against known roots, against the sphere and torus
// primitives (bit for bit in certified), on close and double roots, hostile formulas, and
// every fuzz set (certified equals exact; robust within its bound).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "raycert/core/error.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/trace.h"
#include "raycert/intersect/implicit.h"
#include "raycert/intersect/implicit_stats.h"
#include "raycert/scene/scene_io.h"
#include "raycert/sets/families.h"
#include "raycert/sets/implicit_sets.h"

namespace raycert {
namespace {

double ev(const std::string& f, double x, double y, double z, const std::map<std::string, double>& p = {}) {
  const Expr e = parse_expr(f, p);
  std::vector<double> scratch;
  return eval(e, x, y, z, scratch);
}

std::string error_of(const std::string& f, const std::map<std::string, double>& p = {}) {
  try {
    (void)parse_expr(f, p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImplicitExpr, EvaluatesAsWrittenInCpp) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-2, 2);
  const std::map<std::string, double> p{{"a", 0.5}, {"c", 0.3}};
  for (int i = 0; i < 200; ++i) {
    const double x = u(g), y = u(g), z = u(g), a = 0.5, c = 0.3;
    SCOPED_TRACE(i);
    EXPECT_EQ(ev("(c - cos(a*x))*cos(z) + (y + a*sin(a*x))*sin(z) + cos(a*(x + z))", x, y, z, p),
              (c - std::cos(a * x)) * std::cos(z) + (y + a * std::sin(a * x)) * std::sin(z) + std::cos(a * (x + z)));
    EXPECT_EQ(ev("x - y - z", x, y, z), (x - y) - z);  // left-associative
    EXPECT_EQ(ev("x / y / z", x, y, z), (x / y) / z);
    EXPECT_EQ(ev("-x^2", x, y, z), -(x * x));  // ^ binds tighter than unary minus
    EXPECT_EQ(ev("x^3", x, y, z), (x * x) * x);
    EXPECT_EQ(ev("x^-2", x, y, z), 1 / (x * x));
    EXPECT_EQ(ev("abs(x)^0.5", x, y, z), std::pow(std::fabs(x), 0.5));
    EXPECT_EQ(ev("exp(x) + log(abs(y)) + sqrt(abs(z)) + tan(x/4)", x, y, z),
              std::exp(x) + std::log(std::fabs(y)) + std::sqrt(std::fabs(z)) + std::tan(x / 4));
    EXPECT_EQ(ev("2*x + +y - - z", x, y, z), (2 * x + y) + z);
  }
  EXPECT_EQ(ev("2^3^2", 0, 0, 0), 512);  // right-associative
  EXPECT_EQ(ev("1.5e2 + .25 + 3.", 0, 0, 0), 153.25);
}

TEST(ImplicitExpr, PolynomialDegree) {
  EXPECT_EQ(parse_expr("x^2 + y^2 + z^2 - 1", {}).poly_degree, 2);
  EXPECT_EQ(parse_expr("(x^2 + y^2 + z^2 + 0.75)^2 - 4*(x^2 + y^2)", {}).poly_degree, 4);
  EXPECT_EQ(parse_expr("x*y*z/3", {}).poly_degree, 3);
  EXPECT_EQ(parse_expr("x/y", {}).poly_degree, -1);
  EXPECT_EQ(parse_expr("sin(1)*x", {}).poly_degree, -1);  // sin(1) is not rational
  EXPECT_EQ(parse_expr("x^-1", {}).poly_degree, -1);
  EXPECT_EQ(parse_expr("x^17", {}).poly_degree, -1);  // above the algebraic machinery's 16
}

TEST(ImplicitExpr, ErrorsNameTheColumn) {
  const std::map<std::string, double> p{{"a", 1}};
  EXPECT_NE(error_of("x + (y", p).find("column 7: expected ')' to close the '(' at column 5"), std::string::npos);
  EXPECT_NE(error_of("x +", p).find("column 4: expected a number"), std::string::npos);
  EXPECT_NE(error_of("2x", p).find("column 2: expected an operator"), std::string::npos);
  EXPECT_NE(error_of("sinh(x)", p).find("column 1: unknown name 'sinh'"), std::string::npos);
  EXPECT_NE(error_of("sin x", p).find("expected '(' after the function sin"), std::string::npos);
  EXPECT_NE(error_of("x ^ ^ 2", p).find("column 5"), std::string::npos);
  EXPECT_NE(error_of("1e999 * x", p).find("out of the double range"), std::string::npos);
  EXPECT_NE(error_of("", p).find("expected a formula"), std::string::npos);
  EXPECT_NE(error_of("x $ y", p).find("column 3"), std::string::npos);
  EXPECT_NE(error_of("x", {{"sin", 1}}).find("hide the function"), std::string::npos);
  EXPECT_NE(error_of("x", {{"y", 1}}).find("hide the variable"), std::string::npos);
}

TEST(ImplicitExpr, HostileFormulasAreErrorsNotCrashes) {
  // deep nesting of each recursive rule
  EXPECT_NE(error_of(std::string(100000, '(') + "x" + std::string(100000, ')')).find("nested deeper than 200"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(100000, '-') + "x").find("nested deeper than 200"), std::string::npos);
  std::string pw = "x";
  for (int i = 0; i < 5000; ++i) pw += "^x";
  EXPECT_NE(error_of(pw).find("nested deeper than 200"), std::string::npos);
  std::string fn;
  for (int i = 0; i < 5000; ++i) fn += "sin(";
  EXPECT_NE(error_of(fn + "x" + std::string(5000, ')')).find("nested deeper"), std::string::npos);
  // 10^6 characters
  std::string longest = "x";
  while (longest.size() < 1000000) longest += "+x";
  EXPECT_NE(error_of(longest).find("characters long"), std::string::npos);
  // long but under the size limit: the node limit
  std::string many = "x";
  for (int i = 0; i < 20000; ++i) many += "+1";
  EXPECT_NE(error_of(many).find("more than 10000"), std::string::npos);
  // a bad box
  EXPECT_THROW((void)make_implicit("x", {}, {0, 0, 0}, {-1, 1, 1}), InputError);
  EXPECT_THROW((void)make_implicit("x", {}, {0, 0, 0}, {INFINITY, 1, 1}), InputError);
}

Object implicit(const std::string& f, double h = 4, std::map<std::string, double> p = {}) {
  return make_object("f", make_implicit(f, std::move(p), {-h, -h, -h}, {h, h, h}));
}

constexpr Tier all_tiers[] = {Tier::fast, Tier::robust, Tier::certified, Tier::exact};

TEST(Implicit, KnownRootsInEveryTier) {
  // the plane x = 1/2 written with a transcendental function: sin(x − 1/2) = 0 (and x = 1/2 + π, …)
  const Object o = implicit("sin(x - 0.5)", 2);
  const Ray r{{-3, 0.25, 0.125}, {1, 0, 0}};  // enters the box at t = 1
  for (Tier t : all_tiers) {
    SCOPED_TRACE(tier_name(t));
    const auto h = intersect(o, r, Query{Mode::first, out::t | out::point | out::normal}, t);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 3.5, 1e-12);
    EXPECT_NEAR(h->normal.x, 1, 1e-12);
    if (t == Tier::certified || t == Tier::exact) {
      EXPECT_EQ(h->t, 3.5);
      EXPECT_EQ(h->point, (Vec3d{0.5, 0.25, 0.125}));
      EXPECT_FALSE(h->undecided);
    }
    if (t == Tier::robust) EXPECT_LE(std::fabs(h->t - 3.5), h->t_err);
  }
  // the box clips: the ray starts inside beyond the root, so it misses
  const Ray past{{1, 0, 0}, {1, 0, 0}};
  for (Tier t : all_tiers) EXPECT_FALSE(intersect(o, past, Query{}, t)) << tier_name(t);
}

TEST(Implicit, SphereAndTorusAsFormulasEqualTheirPrimitivesInCertified) {
  const Object sphere = make_object("s", make_sphere({0, 0, 0}, 1));
  const Object as_poly = implicit("x^2 + y^2 + z^2 - 1", 2);
  const Object as_sqrt = implicit("sqrt(x^2 + y^2 + z^2) - 1", 2);  // not a polynomial: the MPFI path
  const Object torus = make_object("t", make_torus(3.75, 1.25));
  const Object torus_f = implicit("(x^2 + y^2 + z^2 - 15.625)^2 - 56.25*(1.5625 - z^2)", 6);
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0, torus_hits = 0;
  const Query q{Mode::first, out::t | out::point};
  for (int i = 0; i < 150; ++i) {
    const Vec3d from{3 * u(g), -3.5, 3 * u(g)}, to{0.8 * u(g), 0.8 * u(g), 0.8 * u(g)};
    const Ray r{from, to - from};
    SCOPED_TRACE(i);
    const auto a = intersect(sphere, r, q, Tier::certified);
    const auto b = intersect(as_poly, r, q, Tier::certified);
    const auto c = intersect(as_sqrt, r, q, Tier::certified);
    ASSERT_EQ(a.has_value(), b.has_value());
    ASSERT_EQ(a.has_value(), c.has_value());
    if (a) {
      ++hits;
      EXPECT_EQ(a->t, b->t);
      EXPECT_EQ(a->t, c->t);
      EXPECT_EQ(a->point, c->point);
    }
    const Vec3d tfrom{8 * u(g), -9, 2 * u(g)}, tto{5 * u(g), 5 * u(g), 1.2 * u(g)};
    const Ray rt{tfrom, tto - tfrom};
    const auto ta = intersect(torus, rt, q, Tier::certified);
    const auto tb = intersect(torus_f, rt, q, Tier::certified);
    ASSERT_EQ(ta.has_value(), tb.has_value());
    if (ta) {
      ++torus_hits;
      EXPECT_EQ(ta->t, tb->t);
      EXPECT_EQ(ta->point, tb->point);
    }
  }
  EXPECT_GT(hits, 20);  // the comparison ran on hits, not only misses
  EXPECT_GT(torus_hits, 20);
}

TEST(Implicit, TwoRootsCloserThan1e9BothFound) {
  // planes x = 1/3 and x = 1/3 + 2^-33 as one transcendental formula
  const double u = 1.0 / 3, w = u + 0x1p-33;
  const Object o = implicit("sin(x - u)*sin(x - w)", 1, {{"u", u}, {"w", w}});
  const Ray r{{-2, 0.1, -0.2}, {1, 0.01, 0.02}};
  for (Tier t : {Tier::robust, Tier::certified, Tier::exact}) {
    SCOPED_TRACE(tier_name(t));
    const Crossings x = crossings(o, r, Query{Mode::all, out::t}, t);
    ASSERT_EQ(x.events.size(), 2u);
    const double d = x.events[1].hit.t - x.events[0].hit.t;
    EXPECT_GT(d, 0);
    EXPECT_LT(d, 1e-9);
    EXPECT_FALSE(x.events[0].hit.undecided);
    EXPECT_NEAR(x.events[0].hit.t, u + 2, 1e-12);
  }
  const auto e = crossings(o, r, Query{Mode::all, out::t}, Tier::exact);
  const auto c = crossings(o, r, Query{Mode::all, out::t}, Tier::certified);
  EXPECT_EQ(e.events[0].hit.t, c.events[0].hit.t);
  EXPECT_EQ(e.events[1].hit.t, c.events[1].hit.t);
  // sampling misses the pair (no sign change between samples): fast's failure, measured
  EXPECT_TRUE(crossings(o, r, Query{Mode::all, out::t}, Tier::fast).events.empty());
}

TEST(Implicit, DoubleRootReportedWithItsMultiplicityOrUndecided) {
  const Ray tangent{{1, -4, 0}, {0, 1, 0}};  // touches the unit sphere at (1, 0, 0), t = 4
  // a polynomial formula: exact decides the double root (tangent), certified the same
  const Object poly = implicit("x^2 + y^2 + z^2 - 1", 2);
  for (Tier t : {Tier::certified, Tier::exact}) {
    const auto h = intersect(poly, tangent, Query{}, t);
    ASSERT_TRUE(h) << tier_name(t);
    EXPECT_EQ(h->t, 4);
    EXPECT_TRUE(h->tangent);
    EXPECT_FALSE(h->undecided);
    const Crossings x = crossings(poly, tangent, Query{Mode::all, out::t}, t);
    ASSERT_EQ(x.events.size(), 1u);
    EXPECT_EQ(x.events[0].kind, EventKind::touch);
  }
  // robust cannot resolve a tangency: an undecided hit whose enclosure holds t = 4
  const auto rb = intersect(poly, tangent, Query{}, Tier::robust);
  ASSERT_TRUE(rb);
  EXPECT_TRUE(rb->undecided);
  EXPECT_LE(std::fabs(rb->t - 4), rb->t_err);
  // the same sphere through sqrt: not decidable in finite precision, so exact and certified
  // answer undecided with an enclosure of the double root (never a NaN, never a guess)
  const Object root = implicit("sqrt(x^2 + y^2 + z^2) - 1", 2);
  for (Tier t : {Tier::robust, Tier::certified, Tier::exact}) {
    const auto h = intersect(root, tangent, Query{}, t);
    ASSERT_TRUE(h) << tier_name(t);
    EXPECT_TRUE(h->undecided) << tier_name(t);
    EXPECT_TRUE(std::isfinite(h->t) && std::isfinite(h->t_err));
    EXPECT_LE(std::fabs(h->t - 4), h->t_err) << tier_name(t);
  }
}

TEST(Implicit, HostileFormulasGiveNaNFreeAnswers) {
  const Ray r{{-3, 0.25, 0.5}, {1, 0.1, 0}};
  const Query q{Mode::first, out::t | out::point | out::normal};
  // undefined everywhere: fast misses (NaN has no sign); the interval tiers miss, or, where
  // the interval extension cannot see that F is undefined (1/(x − x): x − x on an interval
  // is not {0}), answer undecided: never a decided root, never a NaN
  for (const char* f : {"1/(x - x)", "log(-1 - x^2)", "sqrt(-1 - abs(y))"}) {
    const Object o = implicit(f, 2);
    EXPECT_FALSE(intersect(o, r, q, Tier::fast)) << f;
    for (Tier t : {Tier::robust, Tier::certified, Tier::exact}) {
      const auto h = intersect(o, r, q, t);
      if (h) {
        EXPECT_TRUE(h->undecided) << f << " " << tier_name(t);
        EXPECT_TRUE(std::isfinite(h->t) && std::isfinite(h->t_err)) << f << " " << tier_name(t);
      }
    }
  }
  // undefined on part of the box: the root where F is defined is found, nothing else
  const Object half = implicit("log(x) - 0.5", 2);  // x = e^0.5 ≈ 1.6487
  for (Tier t : all_tiers) {
    const auto h = intersect(half, r, q, t);
    ASSERT_TRUE(h) << tier_name(t);
    EXPECT_NEAR(h->t, std::exp(0.5) + 3, 1e-9) << tier_name(t);
  }
  // F ≡ 0 along the ray (transcendental): no root can be isolated; robust and certified
  // end undecided (the work limit, or an unresolved region), finite, quickly
  const Object zero = implicit("sin(x) - sin(x)", 2);
  for (Tier t : {Tier::robust, Tier::certified}) {
    const auto h = intersect(zero, r, q, t);
    ASSERT_TRUE(h) << tier_name(t);
    EXPECT_TRUE(h->undecided);
    EXPECT_TRUE(std::isfinite(h->t));
  }
  // poles inside the box: tan(x) − 1 on [−2, 2] jumps from +∞ to −∞ at x = ∓π/2 (no root
  // there), with its root at x = π/4 between. Interval Newton proves nothing across a pole
  // (F is not continuous there), so each pole is an undecided region, not a root; the root
  // between is isolated, and certified's events equal exact's.
  const Object pole = implicit("tan(x) - 1", 2);
  const Ray along{{-3, 0, 0}, {1, 0, 0}};
  const double t_pole = 3 - std::acos(0.0), t_root = 3 + std::atan(1.0);
  for (Tier t : {Tier::robust, Tier::certified, Tier::exact}) {
    SCOPED_TRACE(tier_name(t));
    const auto h = intersect(pole, along, q, t);
    ASSERT_TRUE(h);
    EXPECT_TRUE(h->undecided);
    EXPECT_LE(std::fabs(h->t - t_pole), h->t_err + 1e-15);
    const Crossings x = crossings(pole, along, Query{Mode::all, out::t}, t);
    ASSERT_EQ(x.events.size(), 3u);
    EXPECT_TRUE(x.events[0].hit.undecided);
    EXPECT_FALSE(x.events[1].hit.undecided);
    EXPECT_NEAR(x.events[1].hit.t, t_root, 1e-12);
    EXPECT_TRUE(x.events[2].hit.undecided);
    EXPECT_LE(std::fabs(x.events[2].hit.t - (t_pole + 2 * std::acos(0.0))), x.events[2].hit.t_err + 1e-15);
  }
  EXPECT_EQ(crossings(pole, along, Query{Mode::all, out::t}, Tier::certified).events[1].hit.t,
            crossings(pole, along, Query{Mode::all, out::t}, Tier::exact).events[1].hit.t);
}

TEST(Implicit, WorkLimitEndsTheSearchUndecided) {
  // F ≡ 0 along the ray: bisection would never end; the work limit does
  const Implicit s = make_implicit("sin(x) - sin(x)", {}, {-2, -2, -2}, {2, 2, 2});
  const Ray r{{-3, 0, 0}, {1, 0, 0}};
  const auto c = implicit_detail::clip(s, r);
  const auto found = implicit_detail::search(s, r, c, Mode::all);
  ASSERT_FALSE(found.items.empty());
  EXPECT_FALSE(found.items.front().isolated);
  EXPECT_LE(found.work, implicit_work_limit + 200);
}

TEST(Implicit, GradientNormal) {
  const Object o = implicit("x^2 + y^2 + z^2 - 1", 2);
  const Ray r{{-3, 0.5, 0.25}, {1, 0, 0}};
  for (Tier t : all_tiers) {
    const auto h = intersect(o, r, Query{Mode::first, out::t | out::point | out::normal}, t);
    ASSERT_TRUE(h);
    ASSERT_TRUE(h->has & out::normal);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(h->normal[k], h->point[k], 1e-12) << tier_name(t);
  }
}

// Every fuzz set of the implicit families, short: certified equals exact ray by ray (t, the
// point, hit or miss, undecided or not), robust's t within its bound where both decided.
TEST(Implicit, EveryFuzzSetCertifiedEqualsExact) {
  const Query q{Mode::first, out::t | out::point};
  long hits = 0, undecided = 0, rays = 0;
  for (const auto& fam : sets::families()) {
    bool is_implicit = false;
    for (auto k : sets::all_implicit_kinds) is_implicit = is_implicit || fam.name == sets::implicit_kind_name(k);
    if (!is_implicit) continue;
    for (const auto& gen : fam.generators) {
      const sets::ObjectSet set = gen.make(5, 24);
      for (const auto& it : set.items) {
        const Object& o = set.objects[it.object];
        const Ray& r = it.ray;
        try {
          validate(r);
        } catch (const InputError&) {
          continue;  // raw-bits: NaN or ∞ components, refused before any tier
        }
        SCOPED_TRACE(fam.name + " / " + gen.name + ": " + object_json(o));
        ++rays;
        const auto e = intersect(o, r, q, Tier::exact);
        const auto c = intersect(o, r, q, Tier::certified);
        ASSERT_EQ(e.has_value(), c.has_value());
        if (!e) continue;
        ++hits;
        EXPECT_EQ(e->undecided, c->undecided);
        if (e->undecided) {
          ++undecided;
          continue;
        }
        EXPECT_EQ(e->t, c->t);
        EXPECT_EQ(e->point, c->point);
        const auto b = intersect(o, r, q, Tier::robust);
        if (b && !b->undecided) {
          const double ulp = std::nextafter(std::fabs(e->t), INFINITY) - std::fabs(e->t);
          // robust misses no root: its first decided item is exact's first root
          EXPECT_LE(std::fabs(b->t - e->t), b->t_err + ulp);
        }
      }
    }
  }
  EXPECT_GT(rays, 200);
  EXPECT_GT(hits, 50);
  std::printf("implicit fuzz sets: %ld rays, %ld hits, %ld undecided\n", rays, hits, undecided);
}

// certified narrows an isolated root on double-double balls (core/ball.h); MPFI is the
// exception. On the ordinary (uniform) rays of every implicit family the balls decide
// nearly every one; the answers themselves are checked against exact above.
TEST(Implicit, CertifiedNarrowsOnDoubleDoubleBalls) {
  const Query q{Mode::first, out::t | out::point};
  const ImplicitNarrowings before = implicit_narrowings();
  for (const auto& fam : sets::families()) {
    bool is_implicit = false;
    for (auto k : sets::all_implicit_kinds) is_implicit = is_implicit || fam.name == sets::implicit_kind_name(k);
    if (!is_implicit) continue;
    for (const auto& gen : fam.generators) {
      if (gen.name != "uniform") continue;
      const sets::ObjectSet set = gen.make(7, 60);
      for (const auto& it : set.items) (void)intersect(set.objects[it.object], it.ray, q, Tier::certified);
    }
  }
  const ImplicitNarrowings after = implicit_narrowings();
  const long balls = after.on_balls - before.on_balls, mpfi = after.in_mpfi - before.in_mpfi;
  std::printf("certified narrowings: %ld on balls, %ld in MPFI\n", balls, mpfi);
  EXPECT_GT(balls, 100);
  EXPECT_LE(mpfi * 50, balls + mpfi);  // at most 2% in MPFI
}

}  // namespace
}  // namespace raycert
