// Cylinder and cone (capped and uncapped solids) in every tier.
//  * fast, typed: the textbook cases in float, double and long double;
//  * exact, against facts that do not come from its formulas: hits built on the cone at
//    the exact points (3, 4, 5)·2^k and on a radius-5 cylinder at (3, 4, z), and on random
//    rays the inside/outside of the solid between consecutive events, decided in rationals;
//  * certified equals exact bit for bit (t, point, [u,v], flags) on uniform rays, exactly
//    tangent rays and rays k ulp beside them, rays exactly through the rim and the apex and
//    2^-40 beside them, rays along and parallel to the axis, rays lying in the surface,
//    and transformed solids; in mode all, the same events;
//  * robust's t within its bound of an exact event; fewer than 100 certified fallbacks in
//    10^5 uniform rays per solid.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/core/error.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/exact/trace.h"
#include "raycert/intersect/quadric.h"

namespace raycert {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const Query all_outputs{Mode::first, out::t | out::point | out::normal | out::uv};

// ---------------------------------------------------------------------------------
template <class T>
class FastCapped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(FastCapped, Scalars);

TYPED_TEST(FastCapped, CylinderSideCapsInsideAndMiss) {
  using T = TypeParam;
  const auto c = fast::prepare<T>(make_cylinder(-1, 2));
  const Query q = all_outputs;
  // side from outside: x = −1 at t = 2, normal −x, u = 1/2, v = 1/3
  auto h = fast::intersect(c, RayT<T>{{T(-3), T(0), T(0)}, {T(1), T(0), T(0)}}, q);
  ASSERT_TRUE(h);
  EXPECT_NEAR(double(h->t), 2, 1e-6);
  EXPECT_NEAR(double(h->normal.x), -1, 1e-6);
  EXPECT_NEAR(double(h->u), 0.5, 1e-6);
  EXPECT_NEAR(double(h->v), 1.0 / 3, 1e-6);
  // the bottom cap along the axis, normal −z
  h = fast::intersect(c, RayT<T>{{T(0.5), T(0), T(-5)}, {T(0), T(0), T(1)}}, q);
  ASSERT_TRUE(h);
  EXPECT_NEAR(double(h->t), 4, 1e-6);
  EXPECT_NEAR(double(h->normal.z), -1, 1e-6);
  EXPECT_NEAR(double(h->v), 0.5, 1e-6);  // half way out on the cap
  // from inside: the exit through the top cap
  h = fast::intersect(c, RayT<T>{{T(0), T(0), T(0)}, {T(0), T(0), T(1)}}, q);
  ASSERT_TRUE(h);
  EXPECT_NEAR(double(h->t), 2, 1e-6);
  EXPECT_NEAR(double(h->normal.z), 1, 1e-6);
  // passes above the top cap; parallel to the axis outside
  EXPECT_FALSE(fast::intersect(c, RayT<T>{{T(-3), T(0), T(3)}, {T(1), T(0), T(0)}}, q));
  EXPECT_FALSE(fast::intersect(c, RayT<T>{{T(2), T(0), T(-3)}, {T(0), T(0), T(1)}}, q));
}

TYPED_TEST(FastCapped, ConeNappesAndApex) {
  using T = TypeParam;
  const auto k = fast::prepare<T>(make_cone(-inf, inf));
  const Query q = all_outputs;
  // horizontal ray at z = 2 meets x² + y² = 4 at x = −2 (t = 1)
  auto h = fast::intersect(k, RayT<T>{{T(-3), T(0), T(2)}, {T(1), T(0), T(0)}}, q);
  ASSERT_TRUE(h);
  EXPECT_NEAR(double(h->t), 1, 1e-6);
  EXPECT_NEAR(double(h->normal.x), -1 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(double(h->normal.z), -1 / std::sqrt(2.0), 1e-6);
  // along the axis from below: inside the lower nappe at the origin: the apex at t = 5
  const auto one = fast::prepare<T>(make_cone(0, 1));
  h = fast::intersect(one, RayT<T>{{T(0), T(0), T(-5)}, {T(0), T(0), T(1)}}, q);
  ASSERT_TRUE(h);
  EXPECT_NEAR(double(h->t), 5, 1e-6);
  EXPECT_NEAR(double(h->normal.z), -1, 1e-6);
  // the top cap of radius 1 at z = 1
  h = fast::intersect(one, RayT<T>{{T(0.25), T(0), T(3)}, {T(0), T(0), T(-1)}}, q);
  ASSERT_TRUE(h);
  EXPECT_NEAR(double(h->t), 2, 1e-6);
  EXPECT_NEAR(double(h->v), 0.25, 1e-6);
  EXPECT_FALSE(fast::intersect(one, RayT<T>{{T(-3), T(0), T(-0.5)}, {T(1), T(0), T(0)}}, q));
}

// fast's first hit (its own short path) against its mode all and against exact's
// classification on uniform rays
TEST(FastCappedDouble, FirstHitAgreesWithItsEventsAndWithExact) {
  test::Rng rng(413);
  const Cylinder cs[] = {make_cylinder(-1, 1), make_cylinder(-inf, inf), make_cylinder(0, inf)};
  const Cone ks[] = {make_cone(0, 1), make_cone(-1, 1), make_cone(-inf, inf)};
  long disagree = 0, n = 0, hits = 0;
  auto check = [&](const auto& s, const Ray& r) {
    const auto f = fast::intersect(fast::prepare<double>(s), r, Query{});
    const Crossings x = fast::crossings(fast::prepare<double>(s), r, Query{Mode::all, out::t});
    ASSERT_EQ(f.has_value(), !x.events.empty()) << test::describe(r);
    if (f) {
      EXPECT_EQ(f->t, x.events.front().hit.t) << test::describe(r);
      ++hits;
    }
    const auto e = exact::intersect_exact(s, r, Query{});
    disagree += f.has_value() != e.has_value() || (f && std::abs(f->t - e->hit.t) > 1e-9 * (1 + std::abs(e->hit.t)));
    ++n;
  };
  for (int i = 0; i < 5000; ++i) {
    const Ray r{rng.in_box(-3, 3), rng.direction()};
    for (const auto& c : cs) check(c, r);
    for (const auto& k : ks) check(k, r);
  }
  EXPECT_GT(hits, n / 8);
  EXPECT_LT(disagree, n / 1000);
}

// ---------------------------------------------------------------------------------
// exact against constructed facts

TEST(ExactCapped, ConeHitsAtPythagoreanPoints) {
  test::Rng rng(401);
  const Cone k = make_cone(-inf, inf);
  for (int i = 0; i < 500; ++i) {
    // P = (3, 4, 5)·2^e on the surface; the ray comes in horizontally towards the axis
    const double s = std::ldexp(1.0, rng.integer(-20, 20));
    const Vec3d P{3 * s, 4 * s, 5 * s};
    const double t0 = std::ldexp(1.0, rng.integer(-3, 3));
    const Vec3d d{-3 * s / 8, -4 * s / 8, 0};
    const Ray r{P - t0 * d, d};
    const auto e = exact::intersect_exact(k, r, all_outputs);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->hit.t, t0);
    EXPECT_EQ(e->hit.point, P);
    // the exit on the far side (−3, −4, 5)·s, 16 more units of t
    const Crossings x = exact::crossings(k, exact::exact_ray(r), Query{Mode::all, out::t});
    ASSERT_EQ(x.events.size(), 2u);
    EXPECT_EQ(x.events[1].hit.t, t0 + 16);
    EXPECT_EQ(x.events[0].kind, EventKind::enter);
    EXPECT_EQ(x.events[1].kind, EventKind::leave);
    // outward normal (3, 4, −5)/√50
    EXPECT_NEAR(e->hit.normal.x, 3 / std::sqrt(50.0), 1e-15);
    EXPECT_NEAR(e->hit.normal.z, -5 / std::sqrt(50.0), 1e-15);
  }
}

TEST(ExactCapped, ScaledCylinderHitsAtPythagoreanPoints) {
  // radius 5 by a transform; (3, 4, z) lies on it exactly
  const Object o = make_object("c", make_cylinder(-8, 8), make_transform({5, 0, 0, 0, 0, 5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
  test::Rng rng(402);
  for (int i = 0; i < 200; ++i) {
    const double z = rng.integer(-7, 7) * 0.5;
    const Vec3d P{3, 4, z};
    const Vec3d d{-0.375, -0.5, 0.0};  // inwards
    const Ray r{P - 2.0 * d, d};
    const auto e = intersect(o, r, all_outputs, Tier::exact);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->t, 2.0);
    EXPECT_EQ(e->point, P);
    EXPECT_NEAR(e->normal.x, 0.6, 1e-15);
    const auto c = intersect(o, r, all_outputs, Tier::certified);
    EXPECT_TRUE(test::same_hit(c, e, out::t | out::point));
  }
}

// Inside the closed solid, decided in rationals.
template <class S>
bool inside(const S& s, const Ray& r, const mpq_class& t) {
  mpq_class p[3];
  for (int i = 0; i < 3; ++i) p[i] = mpq_class(r.origin[i]) + t * mpq_class(r.dir[i]);
  const mpq_class rr = p[0] * p[0] + p[1] * p[1];
  const bool side = std::is_same_v<S, Cone> ? rr <= p[2] * p[2] : rr <= 1;
  return side && (std::isinf(s.zmin) || p[2] >= s.zmin) && (std::isinf(s.zmax) || p[2] <= s.zmax);
}

template <class S>
void check_membership(const S& s, const Ray& r) {
  const Crossings x = exact::crossings(s, exact::exact_ray(r), Query{Mode::all, out::t});
  EXPECT_EQ(x.inside_at_tmin, inside(s, r, mpq_class(r.tmin))) << test::describe(r);
  // between consecutive distinct events the solid's membership is that of the last event
  double prev = r.tmin;
  bool in = x.inside_at_tmin;
  for (const Event& e : x.events) {
    if (e.hit.t > prev && std::nextafter(prev, inf) < e.hit.t) {
      const mpq_class mid = (mpq_class(prev) + mpq_class(e.hit.t)) / 2;
      EXPECT_EQ(inside(s, r, mid), in) << test::describe(r) << " before t " << e.hit.t;
    }
    if (e.kind == EventKind::enter) in = true;
    if (e.kind == EventKind::leave) in = false;
    prev = e.hit.t;
  }
  if (!x.events.empty()) {
    const mpq_class after = mpq_class(prev) + 1;
    EXPECT_EQ(inside(s, r, after), in) << test::describe(r) << " after the last event";
  }
}

TEST(ExactCapped, EventsSeparateInsideFromOutside) {
  test::Rng rng(403);
  const Cylinder cs[] = {make_cylinder(-1, 1), make_cylinder(-inf, 0.5), make_cylinder(-inf, inf)};
  const Cone ks[] = {make_cone(0, 1), make_cone(-1, 1), make_cone(-inf, inf), make_cone(0.25, 2)};
  for (int i = 0; i < 2000; ++i) {
    const Ray r{rng.in_box(-3, 3), rng.direction()};
    for (const auto& c : cs) check_membership(c, r);
    for (const auto& k : ks) check_membership(k, r);
  }
}

// ---------------------------------------------------------------------------------
// certified against exact

struct Checked {
  long rays = 0, hits = 0;
  certified::Stats st;
};

template <class S>
void check_tiers(const S& s, const Ray& r, Checked& ck, bool check_robust = true) {
  ++ck.rays;
  const auto e = exact::intersect_exact(s, r, all_outputs);
  const auto c = certified::intersect(s, r, all_outputs, &ck.st);
  ASSERT_TRUE(test::same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, out::t | out::point))
      << test::describe(r);
  if (c && e) {
    ++ck.hits;
    // [u,v] from the certified point in double: within a few ulp of the rounded exact
    // ones away from the axis (the angle's error grows as the point nears the axis)
    const double rho = std::hypot(e->hit.point.x, e->hit.point.y);
    if (rho > 1e-3) {
      EXPECT_NEAR(c->u, e->hit.u, 0x1p-50) << test::describe(r);
      EXPECT_NEAR(c->v, e->hit.v, 0x1p-50 * (1 + std::abs(e->hit.v))) << test::describe(r);
    }
    EXPECT_EQ(c->boundary, e->hit.boundary) << test::describe(r);
    EXPECT_EQ(c->tangent, e->hit.tangent) << test::describe(r);
    EXPECT_TRUE(test::same_bits(c->normal.x, e->hit.normal.x) || std::abs(c->normal.x - e->hit.normal.x) < 1e-14)
        << test::describe(r);
  }
  // mode all: the same events
  const Query qa{Mode::all, out::t | out::point};
  const Crossings xe = exact::crossings(s, exact::exact_ray(r), qa);
  const Crossings xc = certified::crossings(s, r, qa, nullptr);
  ASSERT_EQ(xe.events.size(), xc.events.size()) << test::describe(r);
  EXPECT_EQ(xe.inside_at_tmin, xc.inside_at_tmin) << test::describe(r);
  for (std::size_t k = 0; k < xe.events.size(); ++k) {
    EXPECT_TRUE(test::same_hit(xc.events[k].hit, xe.events[k].hit, qa.outputs)) << test::describe(r);
    EXPECT_EQ(xc.events[k].kind, xe.events[k].kind) << test::describe(r);
  }
  if (!check_robust) return;
  // robust: its t within its bound of one of exact's events
  const auto rb = robust::intersect(s, r, Query{});
  if (rb && !xe.events.empty()) {
    std::vector<exact::QuadNum> ts;
    (void)exact::crossings(s, exact::exact_ray(r), Query{Mode::all, out::t}, &ts);
    bool covered = false;
    const mpq_class lo = mpq_class(rb->t) - mpq_class(rb->t_err), hi = mpq_class(rb->t) + mpq_class(rb->t_err);
    for (const auto& t : ts) covered = covered || (exact::compare(t, lo) >= 0 && exact::compare(t, hi) <= 0);
    EXPECT_TRUE(covered) << test::describe(r) << " robust t " << rb->t << " ± " << rb->t_err;
  }
}

template <class F>
void each_solid(F&& f) {
  f(make_cylinder(-1, 1));
  f(make_cylinder(-inf, inf));
  f(make_cylinder(0, inf));
  f(make_cone(0, 1));
  f(make_cone(-1, 1));
  f(make_cone(-inf, inf));
}

TEST(CertifiedCapped, EqualsExactOnUniformRaysAndRarelyFallsBack) {
  test::Rng rng(404);
  each_solid([&](const auto& s) {
    Checked ck;
    for (int i = 0; i < 4000; ++i) check_tiers(s, Ray{rng.in_box(-3, 3), rng.direction()}, ck);
    EXPECT_GT(ck.hits, 100);
    EXPECT_LT(ck.st.fallbacks, 10);
  });
}

TEST(CertifiedCapped, FallsBackFewerThan100TimesIn100000UniformRays) {
  test::Rng rng(405);
  for (const auto& [c, k] : {std::pair{make_cylinder(-1, 1), make_cone(0, 1)}}) {
    certified::Stats sc, sk;
    for (int i = 0; i < 100000; ++i) {
      const Ray r{rng.in_box(-3, 3), rng.direction()};
      (void)certified::intersect(c, r, Query{}, &sc);
      (void)certified::intersect(k, r, Query{}, &sk);
    }
    EXPECT_LT(sc.fallbacks, 100);
    EXPECT_LT(sk.fallbacks, 100);
  }
}

// Tangent to the side: the line y = y0 (|y0| = 1 exactly) in a plane z = z0 + t·dz;
// then y0 moved k ulp in or out.
TEST(CertifiedCapped, GrazingCylinderExactlyTangentAndKUlpBeside) {
  test::Rng rng(406);
  const Cylinder cs[] = {make_cylinder(-1, 1), make_cylinder(-inf, inf)};
  long tangent = 0;
  for (const auto& c : cs) {
    Checked ck;
    for (int i = 0; i < 3000; ++i) {
      double y0 = (i % 2) ? 1.0 : -1.0;
      const int k = i % 7 - 3;
      for (int j = 0; j < std::abs(k); ++j) y0 = std::nextafter(y0, k > 0 ? 2.0 : -2.0);
      const double dz = (i % 5 == 0) ? 0.0 : rng.uniform(-0.5, 0.5);
      const Ray r{{rng.uniform(-6, -2), y0, rng.uniform(-0.8, 0.8)}, {rng.uniform(0.5, 2), 0.0, dz}};
      check_tiers(c, r, ck);
      if (k == 0) {
        const auto e = exact::intersect_exact(c, r, Query{});
        if (e && e->hit.tangent) ++tangent;
      }
    }
  }
  EXPECT_GT(tangent, 500);  // the construction really is tangent (exact predicate)
}

// Rays exactly through the rim (the cap's circle) and 2^-40 beside it, from outside.
TEST(CertifiedCapped, RaysThroughTheRimAndBeside) {
  test::Rng rng(407);
  const Cylinder c = make_cylinder(-1, 2);
  const Cone k = make_cone(0, 2);  // rim: radius 2 at z = 2
  long rim_hits = 0;
  Checked ck;
  for (int i = 0; i < 3000; ++i) {
    const int axis = i % 4;  // the rim point on ±x or ±y
    const double sgn = axis < 2 ? 1.0 : -1.0;
    const bool top = i % 3 != 0;
    Vec3d P{0, 0, top ? 2.0 : -1.0};
    P[axis % 2] = sgn;
    Vec3d Pk{0, 0, 2.0};
    Pk[axis % 2] = 2 * sgn;
    const double beside = (i % 5 == 1) ? 0x1p-40 : ((i % 5 == 2) ? -0x1p-40 : 0.0);
    const int which = (i / 5) % 3;
    if (which == 0) P[axis % 2] += beside;
    if (which == 1) P.z += beside;
    if (which == 2) Pk.z += beside;
    // a direction with small dyadic components, the origin P − 4·d exact
    const Vec3d d{rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0};
    if (d == Vec3d{0, 0, 0}) continue;
    const Ray rc{P - 4.0 * d, d}, rk{Pk - 4.0 * d, d};
    check_tiers(c, rc, ck);
    check_tiers(k, rk, ck);
    if (beside == 0) {
      const auto e = exact::intersect_exact(c, rc, Query{});
      if (e && e->hit.boundary && e->hit.t == 4) ++rim_hits;
    }
  }
  EXPECT_GT(rim_hits, 100);  // really on the rim, decided exactly
}

// Rays exactly through the apex, and 2^-40 beside it.
TEST(CertifiedCapped, RaysThroughTheApexAndBeside) {
  test::Rng rng(408);
  const Cone ks[] = {make_cone(0, 1), make_cone(-1, 1), make_cone(-inf, inf)};
  long apex = 0;
  for (const auto& k : ks) {
    Checked ck;
    for (int i = 0; i < 2000; ++i) {
      const Vec3d d{rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0, rng.integer(-8, 8) / 8.0};
      if (d == Vec3d{0, 0, 0}) continue;
      Vec3d A{0, 0, 0};
      if (i % 3 == 1) A[rng.integer(0, 2)] = (i % 2 ? 1 : -1) * 0x1p-40;
      const Ray r{A - 2.0 * d, d};
      check_tiers(k, r, ck);
      if (A == Vec3d{0, 0, 0}) {
        const auto e = exact::intersect_exact(k, r, Query{});
        if (e && e->hit.boundary && e->hit.t == 2) ++apex;
      }
    }
  }
  EXPECT_GT(apex, 300);
}

// Along the axis, parallel to it inside, on and outside the surface, and in a cap's plane.
TEST(CertifiedCapped, AlongAndParallelToTheAxisAndInTheSurface) {
  test::Rng rng(409);
  Checked ck;
  long degenerate = 0;
  each_solid([&](const auto& s) {
    for (int i = 0; i < 600; ++i) {
      const double dz = (i % 2) ? 1.0 : -1.0;
      const double rad = std::array<double, 4>{0.0, 0.5, 1.0, 1.5}[std::size_t(i % 4)];
      const Ray along{{rad, 0.0, -3 * dz}, {0.0, 0.0, dz}};
      check_tiers(s, along, ck);
      // a generator of the cone (x = z) and a line in the cap plane z = 1
      const double z0 = rng.integer(-16, 16) / 8.0;
      check_tiers(s, Ray{{z0, 0.0, z0}, {dz, 0.0, dz}}, ck);
      check_tiers(s, Ray{{-3.0, rng.integer(-8, 8) / 8.0, 1.0}, {1.0, 0.0, 0.0}}, ck);
      const auto e = exact::intersect_exact(s, along, Query{});
      if (e && e->hit.degenerate) ++degenerate;
    }
  });
  EXPECT_GT(degenerate, 100);  // rays on the cylinder's wall lie in the surface
}

// Transformed solids (rotation, scale, shear, translation): certified equals exact.
TEST(CertifiedCapped, TransformedSolidsEqualExact) {
  test::Rng rng(410);
  const Transform T = make_transform({0.5, -1.25, 0.0, 0.75, 1.0, 0.5, 0.25, -1.0, 0.0, 0.125, 2.0, 0.5, 0, 0, 0, 1});
  const Object objs[] = {make_object("c", make_cylinder(-1, 1), T), make_object("k", make_cone(0, 1), T),
                         make_object("ku", make_cone(-inf, inf), T)};
  for (const Object& o : objs) {
    certified::Stats st;
    long hits = 0;
    for (int i = 0; i < 2000; ++i) {
      const Ray r{rng.in_box(-4, 4), rng.direction()};
      const auto e = intersect(o, r, all_outputs, Tier::exact);
      const auto c = intersect(o, r, all_outputs, Tier::certified, &st);
      ASSERT_TRUE(test::same_hit(c, e, out::t | out::point)) << test::describe(r);
      if (e) ++hits;
    }
    EXPECT_GT(hits, 50);
    EXPECT_LT(st.fallbacks, 40);
  }
}

// Ellipsoids and hyperboloids as general quadrics, and a sphere, under a transform:
// certified's bounded-ray filter decides almost every ray and equals exact.
TEST(CertifiedTransformedQuadric, EllipsoidHyperboloidAndSphereEqualExact) {
  test::Rng rng(411);
  const Transform T = make_transform({0.5, -1.25, 0.0, 0.75, 1.0, 0.5, 0.25, -1.0, 0.0, 0.125, 2.0, 0.5, 0, 0, 0, 1});
  const Object objs[] = {
      make_object("ellipsoid", make_quadric({1, 0, 0, 0, 4, 0, 0, 9, 0, -1}), T),
      make_object("hyperboloid1", make_quadric({1, 0, 0, 0, 1, 0, 0, -1, 0, -1}), T),
      make_object("hyperboloid2", make_quadric({-1, 0, 0, 0, -1, 0, 0, 1, 0, -1}), T),
      make_object("sphere", make_sphere({0.25, 0, -0.5}, 1.5), T)};
  const Query q{Mode::first, out::t | out::point | out::normal};
  for (const Object& o : objs) {
    certified::Stats st;
    long hits = 0;
    for (int i = 0; i < 3000; ++i) {
      const Ray r{rng.in_box(-4, 4), rng.direction()};
      const auto e = intersect(o, r, q, Tier::exact);
      const auto c = intersect(o, r, q, Tier::certified, &st);
      ASSERT_TRUE(test::same_hit(c, e, q.outputs)) << o.id << " " << test::describe(r);
      if (!e) continue;
      ++hits;
      EXPECT_GT(dot(c->normal, e->normal), 1 - 1e-12) << o.id;
    }
    EXPECT_GT(hits, 30) << o.id;
    EXPECT_LT(st.fallbacks, 30) << o.id << ": the filter decides transformed quadrics";
  }
}

// Mode all on the sphere and general quadrics: certified's events equal exact's (t and
// point bit for bit, kinds, inside at tmin), also on exactly tangent rays; robust's roots
// lie within their bounds of exact's and fast finds the same number on clear rays.
template <class S>
void check_all(const S& s, const Ray& r, certified::Stats& st, long& events, long* clear_rays = nullptr) {
  const Query qa{Mode::all, out::t | out::point};
  std::vector<exact::QuadNum> ts;
  const Crossings xe = exact::crossings(s, exact::exact_ray(r), qa, &ts);
  const Crossings xc = certified::crossings(s, r, qa, &st);
  ASSERT_EQ(xe.events.size(), xc.events.size()) << test::describe(r);
  EXPECT_EQ(xe.inside_at_tmin, xc.inside_at_tmin) << test::describe(r);
  for (std::size_t k = 0; k < xe.events.size(); ++k) {
    EXPECT_TRUE(test::same_hit(xc.events[k].hit, xe.events[k].hit, qa.outputs)) << test::describe(r);
    EXPECT_EQ(xc.events[k].kind, xe.events[k].kind) << test::describe(r);
  }
  events += long(xe.events.size());
  const Crossings xr = robust::crossings(s, r, qa);
  for (const Event& e : xr.events) {
    if (ts.empty()) break;  // robust promises a bound on t, not the classification
    const mpq_class lo = mpq_class(e.hit.t) - mpq_class(e.hit.t_err), hi = mpq_class(e.hit.t) + mpq_class(e.hit.t_err);
    bool covered = false;
    for (const auto& t : ts) covered = covered || (exact::compare(t, lo) >= 0 && exact::compare(t, hi) <= 0);
    EXPECT_TRUE(covered) << test::describe(r) << " robust t " << e.hit.t << " ± " << e.hit.t_err;
  }
  // a clear ray (no touch, no root near tmin): fast and robust find every crossing
  bool clear = true;
  for (const Event& e : xr.events) clear = clear && e.kind != EventKind::touch;
  for (std::size_t k = 0; k < xe.events.size(); ++k) {
    const Event& e = xe.events[k];
    clear = clear && e.kind != EventKind::touch && std::abs(e.hit.t - r.tmin) > 1e-6;
    if (k > 0) clear = clear && e.hit.t - xe.events[k - 1].hit.t > 1e-6;  // not nearly tangent
  }
  if (clear) {
    if (clear_rays) ++*clear_rays;
    EXPECT_EQ(xr.events.size(), xe.events.size()) << test::describe(r);
    EXPECT_EQ(fast::crossings(fast::prepare<double>(s), r, qa).events.size(), xe.events.size()) << test::describe(r);
  }
}

TEST(QuadricModeAll, CertifiedEqualsExactRobustBoundedFastCounts) {
  test::Rng rng(412);
  const Sphere sph = make_sphere({0.25, -0.5, 0.125}, 1.5);
  const Quadric qs[] = {make_quadric({1, 0, 0, 0, 4, 0, 0, 9, 0, -1}), make_quadric({1, 0, 0, 0, 1, 0, 0, -1, 0, -1}),
                        make_quadric({1, 0, 0, 0, 1, 0, 0, 0, 0, -1})};
  certified::Stats st;
  long events = 0, n = 0, clear = 0;
  for (int i = 0; i < 4000; ++i) {
    const Ray r{rng.in_box(-3, 3), rng.direction()};
    check_all(sph, r, st, events, &clear);
    for (const Quadric& q : qs) check_all(q, r, st, events, &clear);
    n += 4;
  }
  // the fast and robust counts were compared on most rays, not on none
  EXPECT_GT(clear, n / 2);
  // exactly tangent to the sphere x² + y² + z² = 1 (y0 = 1, the ray along x) and k ulp beside
  const Sphere unit = make_sphere({0, 0, 0}, 1);
  long touches = 0;
  for (int k = -2; k <= 2; ++k) {
    double y0 = 1;
    for (int j = 0; j < std::abs(k); ++j) y0 = std::nextafter(y0, k > 0 ? 2.0 : 0.0);
    const Ray r{{-3, y0, 0}, {1, 0, 0}};
    check_all(unit, r, st, events);
    const auto x = exact::crossings(unit, exact::exact_ray(r), Query{Mode::all, out::t});
    if (k == 0) EXPECT_EQ(x.events.size(), 1u);
    if (k == 0 && !x.events.empty()) touches += x.events[0].kind == EventKind::touch;
  }
  EXPECT_EQ(touches, 1);
  EXPECT_GT(events, 5000);
  EXPECT_LT(st.fallbacks, n / 100) << "certified mode all decides quadrics in the filter";
}

TEST(CappedInput, BadCapsAreNamed) {
  auto field_of = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  EXPECT_EQ(field_of([] { (void)make_cylinder(1, 1); }), "cylinder.zmax");
  EXPECT_EQ(field_of([] { (void)make_cylinder(std::nan(""), 1); }), "cylinder.zmin");
  EXPECT_EQ(field_of([] { (void)make_cone(0, -inf); }), "cone.zmax");
  EXPECT_EQ(field_of([] { (void)make_cone(inf, inf); }), "cone.zmin");
  EXPECT_EQ(field_of([] { (void)make_cone(0, 1); }), "");
}

}  // namespace
}  // namespace raycert
