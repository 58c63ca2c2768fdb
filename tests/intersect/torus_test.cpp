// Torus: the typed test over the four tiers (four_tiers.h) on rays through points of its
// outer half (the convex hull's boundary, whose tangent planes support it), and the hard
// cases with answers worked out by hand beforehand: tangents to the outer and inner
// equators and to the top circle (a fourth-order contact), the axis, the hole, a spindle
// torus, an origin 2^50 away, tori scaled by 2^±13; then every ray of the fuzz sets
// (polynomial_sets.h): certified equals exact, robust within its bound.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <vector>

#include "../support/compare.h"
#include "four_tiers.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/polynomial_sets.h"

namespace raycert {
namespace {

// a = 15/4, b = 5/4: the tube's circle has the dyadic points (r − a, z) = (5/4)(cos, sin)
// for the 3-4-5 angles, so the outer half carries dyadic points with dyadic normals.
constexpr double A = 3.75, B = 1.25;

std::vector<test::SurfacePoint> outer_points(double s) {
  std::vector<test::SurfacePoint> pts;
  const double rz[][2] = {{1.25, 0}, {0.75, 1}, {0.75, -1}, {1, 0.75}, {1, -0.75}, {0, 1.25}, {0, -1.25}};
  for (const auto& q : rz) {
    const double r = A + q[0];
    // horizontal unit directions: the axes, and (3, 4)/5 where r·(3, 4)/5 is dyadic
    std::vector<Vec3d> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    if (r == 5 || r == 3.75) dirs.insert(dirs.end(), {{0.6, 0.8, 0}, {-0.8, 0.6, 0}});
    for (const Vec3d& e : dirs) {
      const Vec3d p{r * e.x, r * e.y, q[1]};
      const Vec3d n{q[0] * e.x, q[0] * e.y, q[1]};
      pts.push_back({s * p, n});
    }
  }
  return pts;
}

template <class T>
class TorusTiers : public ::testing::Test {};
TYPED_TEST_SUITE(TorusTiers, test::FourTiers);

TYPED_TEST(TorusTiers, KnownHitsAndMisses) {
  test::expect_known_rays<TypeParam>(make_torus(A, B), outer_points(1), test::AllEvents{2, EventKind::enter, true}, 9101);
}

TYPED_TEST(TorusTiers, KnownHitsAndMissesScaledBy2ToThePlusMinus13) {
  for (const double s : {0x1p-13, 0x1p13}) {
    SCOPED_TRACE(s);
    test::expect_known_rays<TypeParam>(make_torus(A * s, B * s), outer_points(s),
                                       test::AllEvents{2, EventKind::enter, true}, 9102, 60);
  }
}

// --- hard cases with known answers -----------------------------------------------------
const Query first_t{Mode::first, out::t | out::point}, all_t{Mode::all, out::t};

struct Expected {
  std::vector<double> t;  // every event, increasing
  std::vector<EventKind> kind;
};

// exact and certified give exactly these events and this first hit (tangent where a kind is
// touch); robust, where it hits, lies within its bound of the first event.
void expect_events(const Object& o, const Ray& r, const Expected& e, bool first_tangent = false) {
  for (const Tier tier : {Tier::exact, Tier::certified}) {
    SCOPED_TRACE(tier_name(tier));
    certified::Stats st;
    const Crossings x = crossings(o, r, all_t, tier, &st);
    ASSERT_EQ(x.events.size(), e.t.size()) << test::describe(r);
    for (std::size_t k = 0; k < e.t.size(); ++k) {
      EXPECT_EQ(x.events[k].hit.t, e.t[k]) << k << " " << test::describe(r);
      EXPECT_EQ(int(x.events[k].kind), int(e.kind[k])) << k << " " << test::describe(r);
    }
    const auto h = intersect(o, r, first_t, tier, &st);
    ASSERT_EQ(bool(h), !e.t.empty()) << test::describe(r);
    if (h) {
      EXPECT_EQ(h->t, e.t[0]) << test::describe(r);
      EXPECT_EQ(h->tangent, first_tangent) << test::describe(r);
    }
  }
  const auto rb = intersect(o, r, first_t, Tier::robust);
  if (rb && !e.t.empty()) EXPECT_LE(std::abs(rb->t - e.t[0]), rb->t_err) << test::describe(r);
}

// c0 + c1·√c2 rounded to nearest through 256-bit MPFR (enough for these well-separated values)
double nearest(double c0, double c1, double c2) {
  mpfr_t x;
  mpfr_init2(x, 256);
  mpfr_set_d(x, c2, MPFR_RNDN);
  mpfr_sqrt(x, x, MPFR_RNDN);
  mpfr_mul_d(x, x, c1, MPFR_RNDN);
  mpfr_add_d(x, x, c0, MPFR_RNDN);
  const double r = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return r;
}

TEST(TorusHardCases, TangentsToTheEquatorsAndTheTopCircle) {
  const Object o = make_object("t", make_torus(A, B));
  // outer equator at (3, 4, 0) along (−4, 3, 0): a touch at t = 2
  expect_events(o, Ray{{11, -2, 0}, {-4, 3, 0}}, {{2}, {EventKind::touch}}, true);
  // the same with a vertical component (−4, 3, 5/2): still in the tangent plane
  expect_events(o, Ray{{11, -2, -5}, {-4, 3, 2.5}}, {{2}, {EventKind::touch}}, true);
  // the top circle at (9/4, 3, 5/4) along the circle (−3, 9/4, 0): a fourth-order contact
  expect_events(o, Ray{{8.25, -1.5, 1.25}, {-3, 2.25, 0}}, {{2}, {EventKind::touch}}, true);
  // the inner equator at (3/2, 2, 0) along (−4, 3, 0): inside the tube on both sides, so
  // enter at 2 − √(3/4), touch at 2 (from inside), leave at 2 + √(3/4)
  expect_events(o, Ray{{9.5, -4, 0}, {-4, 3, 0}},
                {{nearest(2, -1, 0.75), 2, nearest(2, 1, 0.75)}, {EventKind::enter, EventKind::touch, EventKind::leave}});
  // the inner equator vertically at (5/2, 0, 0): a touch from outside at t = 10
  expect_events(o, Ray{{2.5, 0, 10}, {0, 0, -1}}, {{10}, {EventKind::touch}}, true);
  // one ulp inside that (towards the axis): through the hole, a miss
  expect_events(o, Ray{{std::nextafter(2.5, 0.0), 0, 10}, {0, 0, -1}}, {{}, {}});
}

TEST(TorusHardCases, AxisHoleFarOriginAndSpindle) {
  const Object o = make_object("t", make_torus(A, B));
  // down the axis: through the hole (the quartic has a double complex pair)
  expect_events(o, Ray{{0, 0, 10}, {0, 0, -1}}, {{}, {}});
  // along x through the centre: the tube at ±5 and ±5/2
  const std::vector<EventKind> twice = {EventKind::enter, EventKind::leave, EventKind::enter, EventKind::leave};
  expect_events(o, Ray{{-10, 0, 0}, {1, 0, 0}}, {{5, 7.5, 12.5, 15}, twice});
  // from 2^50 away: t = 2^50 ∓ 5, 2^50 ∓ 5/2, all exact doubles
  const double F = 0x1p50;
  expect_events(o, Ray{{F, 0, 0}, {-1, 0, 0}}, {{F - 5, F - 2.5, F + 2.5, F + 5}, twice});
  // the spindle torus a = 5/4, b = 15/4 (self-intersecting): along x, the tube at ±5
  // and the lens |x| ≤ 5/2 (where the two tube circles overlap) outside the solid T ≤ 0
  const Torus spindle = make_torus(B, A);
  EXPECT_TRUE(spindle.self_intersecting());
  EXPECT_FALSE(make_torus(A, B).self_intersecting());
  expect_events(make_object("s", spindle), Ray{{-10, 0, 0}, {1, 0, 0}}, {{5, 7.5, 12.5, 15}, twice});
}

TEST(TorusHardCases, TheFourthOrderContactIsDecidedWithoutTheExactTier) {
  // The tangent to the top circle touches at the ray's point nearest the centre (P·p1 = 0),
  // which is where every tier moves the origin: the contact is s = 0 of the quartic in s,
  // whose coefficients c0..c3 come out exactly 0 in double-double, so the filter decides it.
  const Object o = make_object("t", make_torus(A, B));
  certified::Stats st;
  const auto h = intersect(o, Ray{{8.25, -1.5, 1.25}, {-3, 2.25, 0}}, first_t, Tier::certified, &st);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, 2);
  EXPECT_TRUE(h->tangent);
  EXPECT_EQ(st.rays, 1);
  EXPECT_EQ(st.fallbacks, 0);
  // 1–4 ulp above or below it (a miss, or a near-quadruple root): certified equals exact
  for (int k = -4; k <= 4; ++k) {
    Ray r{{8.25, -1.5, 1.25}, {-3, 2.25, 0}};
    for (int j = 0; j < std::abs(k); ++j) r.origin.z = std::nextafter(r.origin.z, k > 0 ? INFINITY : -INFINITY);
    const auto e = intersect(o, r, first_t, Tier::exact), c = intersect(o, r, first_t, Tier::certified);
    EXPECT_TRUE(test::same_hit(c, e, first_t.outputs)) << k;
    EXPECT_EQ(bool(e), k <= 0) << k;  // below the top: through the tube
  }
}

// --- every ray of the fuzz sets --------------------------------------------------------
void expect_sets_agree(sets::PolyKind k) {
  long compared = 0, robust_checked = 0;
  certified::Stats st;
  for (const auto& g : sets::poly_sets()) {
    if (!g.applies(k)) continue;
    SCOPED_TRACE(g.name);
    const sets::ObjectSet s = g.make(k, 77, 120);
    for (const auto& item : s.items) {
      const Object& o = s.objects[item.object];
      const Ray& r = item.ray;
      const Query q{Mode::first, out::t | out::point};
      const auto e = intersect(o, r, q, Tier::exact);
      const auto c = intersect(o, r, q, Tier::certified, &st);
      ASSERT_TRUE(test::same_hit(c, e, q.outputs)) << test::describe(r);
      const Crossings xe = crossings(o, r, all_t, Tier::exact), xc = crossings(o, r, all_t, Tier::certified, &st);
      ASSERT_EQ(xe.events.size(), xc.events.size()) << test::describe(r);
      EXPECT_EQ(xe.inside_at_tmin, xc.inside_at_tmin) << test::describe(r);
      for (std::size_t j = 0; j < xe.events.size(); ++j) {
        EXPECT_EQ(xe.events[j].hit.t, xc.events[j].hit.t) << test::describe(r);
        EXPECT_EQ(int(xe.events[j].kind), int(xc.events[j].kind)) << test::describe(r);
      }
      ++compared;
      // robust, where both hit the same root, within its bound (exact's t is within half an ulp)
      const auto rb = intersect(o, r, q, Tier::robust);
      if (rb && e && !e->tangent && std::abs(rb->t - e->t) < 0.5 * std::abs(e->t) + 1) {
        EXPECT_LE(std::abs(rb->t - e->t), rb->t_err + 0.5 * (std::nextafter(std::abs(e->t), INFINITY) - std::abs(e->t)))
            << test::describe(r);
        ++robust_checked;
      }
    }
  }
  EXPECT_GE(compared, 240);
  EXPECT_GT(robust_checked, 50);
}

TEST(TorusSets, CertifiedEqualsExactRobustWithinItsBound) {
  for (const sets::PolyKind k : {sets::PolyKind::torus, sets::PolyKind::torus_small, sets::PolyKind::torus_large,
                                 sets::PolyKind::torus_far, sets::PolyKind::spindle_torus}) {
    SCOPED_TRACE(sets::poly_kind_name(k));
    expect_sets_agree(k);
  }
}

TEST(TorusSets, CertifiedRarelyFallsBackOnUniformRays) {
  const sets::ObjectSet s = sets::poly_sets().front().make(sets::PolyKind::torus, 5, 4000);
  certified::Stats st;
  for (const auto& item : s.items) (void)intersect(s.objects[item.object], item.ray, first_t, Tier::certified, &st);
  RecordProperty("fallbacks_per_4000", std::to_string(st.fallbacks));
  EXPECT_EQ(st.rays, 4000);
  EXPECT_LT(st.fallbacks, 20);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// Rays a few ulp beside a tangent (two roots 10^-8 apart, or none): the filter's brackets
// from the double-double coefficients separate many without the exact tier, and it always
// answers as exact does. (Resolving the remaining clusters in double-double — two roots by
// bisection, or none by convexity — was tried and decided 2 more rays in 6000 tangent ones:
// what falls back is the exactly tangent rays, which no finite precision decides.)
TEST(TorusHardCases, NearTangentsAreOftenDecidedInDoubleDouble) {
  const Object o = make_object("t", make_torus(3.75, 1.25));
  const Query q{Mode::first, out::t | out::point};
  long near = 0, decided = 0;
  for (int dir = 0; dir < 8; ++dir)
    for (int k = -4; k <= 4; ++k) {
      if (k == 0) continue;
      // the outer equator at (3, 4, 0) in the tangent direction (−4, 3, w), not at the ray's
      // nearest point to the centre once w ≠ 0; the origin moved k ulp along x
      const double w = 0.25 * (dir + 1);
      Ray r{{3 + 8, 4 - 6, -2 * w}, {-4, 3, w}};
      for (int j = 0; j < std::abs(k); ++j) r.origin.x = std::nextafter(r.origin.x, k > 0 ? INFINITY : -INFINITY);
      certified::Stats st;
      const auto c = intersect(o, r, q, Tier::certified, &st);
      const auto e = intersect(o, r, q, Tier::exact);
      ASSERT_TRUE(test::same_hit(c, e, q.outputs)) << test::describe(r);
      EXPECT_EQ(bool(e), k < 0) << test::describe(r);  // moved towards the centre: two close roots
      ++near;
      decided += st.fallbacks == 0;
    }
  RecordProperty("decided_of_64", std::to_string(decided));
  std::printf("near-tangent rays decided without exact: %ld of %ld\n", decided, near);
  EXPECT_GT(decided, near / 4);
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// A ray from 2^996 away: exact's normal comes from the gradient polynomial in the root, whose
// coefficients are about 2^3000 and cancel to the unit normal's size — it must still be the
// unit normal at the point (before, 256-bit Horner gave NaN), and [u,v] the point's angles.
TEST(TorusHardCases, NormalAndUvFromAFarAwayOriginAreThePointsOwn) {
  const Object o = make_object("t", make_torus(3.75, 1.25));
  const Ray r{{0x1.9af93c3571ce8p+1, 0x1.7e43c8800759cp+996, -0.0}, {-0x1.23d605bcca0e5p+2, -0x1p+1000, 0x1.263fad7981eccp-2}};
  const auto h = intersect(o, r, Query{Mode::first, out::t | out::point | out::normal | out::uv}, Tier::exact);
  ASSERT_TRUE(h);
  const double x[3] = {h->point.x, h->point.y, h->point.z};
  double g[3], u, v;
  torus_gradient(make_torus(3.75, 1.25), x, g);
  torus_uv(make_torus(3.75, 1.25), x, u, v);
  const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  EXPECT_NEAR(h->normal.x, g[0] / l, 1e-9);
  EXPECT_NEAR(h->normal.y, g[1] / l, 1e-9);
  EXPECT_NEAR(h->normal.z, g[2] / l, 1e-9);
  EXPECT_NEAR(h->u, u, 1e-9);
  EXPECT_NEAR(h->v, v, 1e-9);
}

}  // namespace
}  // namespace raycert
