// Quadric and sphere in fast and robust: typed fast tests, the seed's counts for the
// geometric sphere, and robust's bound checked exactly against the exact roots on
// uniform, tangent, far-and-small and near-surface rays.
#include <gtest/gtest.h>

#include "four_tiers.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "../support/compare.h"
#include "../support/random.h"
#include "raycert/core/counting.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/quadric_exact.h"
#include "raycert/intersect/quadric.h"
#include "raycert/intersect/sphere.h"

namespace raycert {
namespace {

template <class T>
class FastQuadric : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(FastQuadric, Scalars);

TYPED_TEST(FastQuadric, SphereAndQuadricHitTheUnitSphere) {
  using T = TypeParam;
  const auto s = fast::prepare<T>(make_sphere({0, 0, 0}, 1));
  const auto qd = fast::prepare<T>(make_quadric({1, 0, 0, 0, 1, 0, 0, 1, 0, -1}));
  const RayT<T> r{{T(0), T(0), T(5)}, {T(0), T(0), T(-2)}};
  const Query all{Mode::first, out::t | out::point | out::normal};
  for (const auto& h : {fast::intersect(s, r, all), fast::intersect(qd, r, all), fast::intersect_geometric(s, RayT<T>{r.origin, {T(0), T(0), T(-1)}}, all)}) {
    ASSERT_TRUE(h);
    EXPECT_NEAR(double(h->point.z), 1.0, 1e-6);
    EXPECT_NEAR(double(h->normal.z), 1.0, 1e-6);
  }
  EXPECT_NEAR(double(fast::intersect(s, r, all)->t), 2.0, 1e-6);
  // from inside: the exit
  const RayT<T> in{{T(0), T(0), T(0)}, {T(1), T(0), T(0)}};
  EXPECT_NEAR(double(fast::intersect(s, in, all)->t), 1.0, 1e-6);
  EXPECT_FALSE(fast::intersect(s, RayT<T>{{T(0), T(2), T(5)}, {T(0), T(0), T(-1)}}, all));
}

// Seed §12: a miss costs 9± and one comparison; we count 7* where the seed writes 6*
// (v·p1 and v·v are 3* each and t0² one more; the seed's figure could not be reproduced
// with this formula); a hit adds 2± and one square root. Range comparisons apart.
TEST(OperationCounts, GeometricSphere) {
  using C = Counted<double>;
  const auto s = fast::prepare<C>(make_sphere({1, 2, 3}, 2));
  op_counts = {};
  const RayT<C> miss{{C(-10), C(5), C(3)}, {C(1), C(0), C(0)}};
  EXPECT_FALSE(fast::intersect_geometric(s, miss, Query{}));
  EXPECT_EQ(op_counts.add, 9);
  EXPECT_EQ(op_counts.mul, 7);
  EXPECT_EQ(op_counts.cmp, 1);
  EXPECT_EQ(op_counts.sqrt, 0);
  op_counts = {};
  const RayT<C> hit{{C(-10), C(2), C(3)}, {C(1), C(0), C(0)}};
  EXPECT_TRUE(fast::intersect_geometric(s, hit, Query{}));
  EXPECT_EQ(op_counts.add, 9 + 2);
  EXPECT_EQ(op_counts.mul, 7);
  EXPECT_EQ(op_counts.cmp, 1);
  EXPECT_EQ(op_counts.sqrt, 1);
}

struct BoundStats {
  long checked = 0;
  std::vector<double> err_ulp, bound_ulp;
};

// robust's t within its bound of the exact first root (when both hit); classification
// checked where the exact answer is not within the bound of a decision.
template <class S>
void check_robust(const S& s, const Ray& r, BoundStats& st) {
  const auto rb = robust::intersect(s, r, Query{});
  const auto ex = exact::intersect_exact(s, exact::exact_ray(r), Query{});
  if (!rb || !ex) return;
  const mpq_class lo = mpq_class(rb->t) - mpq_class(rb->t_err), hi = mpq_class(rb->t) + mpq_class(rb->t_err);
  ASSERT_TRUE(exact::compare(ex->t, lo) >= 0 && exact::compare(ex->t, hi) <= 0)
      << test::describe(r) << " t " << rb->t << " err " << rb->t_err << " exact " << ex->hit.t;
  const double ulp = std::abs(std::nextafter(rb->t, INFINITY) - rb->t);
  st.err_ulp.push_back(double(ulp_distance(rb->t, ex->hit.t)));
  st.bound_ulp.push_back(rb->t_err / ulp);
  ++st.checked;
}

double p99(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, std::size_t(0.99 * double(v.size())))];
}

TEST(RobustSphere, BoundHoldsAndIsNotLooseOnUniformRays) {
  test::Rng rng(81);
  BoundStats st;
  for (int i = 0; i < 30000; ++i) {
    const Sphere s = make_sphere(rng.in_box(-2, 2), rng.uniform(0.1, 2));
    const Vec3d o = rng.in_box(-6, 6);
    check_robust(s, Ray{o, s.center + rng.in_box(-2, 2) - o}, st);
  }
  ASSERT_GT(st.checked, 8000);
  RecordProperty("p99_error_ulp", std::to_string(p99(st.err_ulp)));
  RecordProperty("p99_bound_ulp", std::to_string(p99(st.bound_ulp)));
  EXPECT_LE(p99(st.bound_ulp), std::max(8.0, 16 * p99(st.err_ulp)));
}

TEST(RobustSphere, TangentFarSmallAndNearSurfaceRays) {
  test::Rng rng(82);
  BoundStats st;
  for (int i = 0; i < 3000; ++i) {
    // exactly tangent (integer sphere, ray at height R) and k ulp beside it
    const Vec3d c{double(rng.integer(-50, 50)), double(rng.integer(-50, 50)), double(rng.integer(-50, 50))};
    const double R = rng.integer(1, 40);
    Ray r{{c.x - 100, c.y + R, c.z}, {1, 0, 0}};
    for (int k = 0; k < rng.integer(0, 3); ++k) r.origin.y = std::nextafter(r.origin.y, -INFINITY);
    check_robust(make_sphere(c, R), r, st);
    // a sphere of radius 1e-6 seen from 1e6 away
    const Sphere small = make_sphere(rng.in_box(-1, 1), 1e-6);
    const Vec3d dir = rng.direction();
    const Vec3d o = small.center + (-1e6 / std::sqrt(dot(dir, dir))) * dir;
    check_robust(small, Ray{o, small.center + (1e-6 * rng.uniform(-0.9, 0.9)) * Vec3d{1, 0, 0} - o}, st);
    // an origin 0.5 above a sphere of radius 6.4e6 (the Earth), looking down or along
    const Sphere earth = make_sphere({0, 0, 0}, 6.4e6);
    check_robust(earth, Ray{{0, 0, 6.4e6 + 0.5}, {rng.uniform(-1, 1), rng.uniform(-1, 1), -rng.uniform(0.001, 1)}}, st);
  }
  EXPECT_GT(st.checked, 5000);
}

TEST(RobustQuadric, BoundHoldsOnEllipsoidsAndHyperboloids) {
  test::Rng rng(83);
  BoundStats st;
  for (int i = 0; i < 20000; ++i) {
    // x²/a + y²/b ± z²/c − 1 = 0 (a hyperboloid when the sign is −), shifted
    const double a = rng.uniform(0.5, 4), b = rng.uniform(0.5, 4), c = rng.uniform(0.5, 4);
    const double sg = i % 2 ? 1 : -1;
    const Quadric q = make_quadric({1 / a, 0, 0, 0, 1 / b, 0, 0, sg / c, 0, -1});
    const Vec3d o = rng.in_box(-8, 8);
    check_robust(q, Ray{o, rng.in_box(-1, 1) - o}, st);
  }
  ASSERT_GT(st.checked, 5000);
  RecordProperty("p99_bound_ulp", std::to_string(p99(st.bound_ulp)));
  EXPECT_LE(p99(st.bound_ulp), std::max(8.0, 16 * p99(st.err_ulp)));
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

template <class S>
void expect_certified_equals_exact(const S& s, const Ray& r, certified::Stats* st) {
  const Query all{Mode::first, out::t | out::point};
  const auto c = certified::intersect(s, r, all, st);
  const auto e = exact::intersect_exact(s, r, all);
  ASSERT_TRUE(test::same_hit(c, e ? std::optional<Hit>(e->hit) : std::nullopt, all.outputs)) << test::describe(r);
  if (c && e) EXPECT_EQ(c->tangent, e->hit.tangent) << test::describe(r);
}

TEST(CertifiedQuadric, EqualsExactOnUniformRaysAndRarelyFallsBack) {
  test::Rng rng(91);
  certified::Stats st_s, st_q;
  for (int i = 0; i < 100000; ++i) {
    const Sphere s = make_sphere(rng.in_box(-2, 2), rng.uniform(0.1, 2));
    const Vec3d o = rng.in_box(-6, 6);
    const Ray r{o, s.center + rng.in_box(-2, 2) - o};
    if (i % 20 == 0) expect_certified_equals_exact(s, r, &st_s);
    else (void)certified::intersect(s, r, Query{}, &st_s);
  }
  for (int i = 0; i < 20000; ++i) {
    const double a = rng.uniform(0.5, 4), b = rng.uniform(0.5, 4), c = rng.uniform(0.5, 4);
    const Quadric q = make_quadric({1 / a, 0, 0, 0, 1 / b, 0, 0, (i % 2 ? 1 : -1) / c, 0, -1});
    const Vec3d o = rng.in_box(-8, 8);
    expect_certified_equals_exact(q, Ray{o, rng.in_box(-1, 1) - o}, &st_q);
  }
  RecordProperty("sphere_fallbacks_per_1e5", std::to_string(st_s.fallbacks));
  RecordProperty("quadric_fallbacks_per_2e4", std::to_string(st_q.fallbacks));
  EXPECT_LT(st_s.fallbacks, 100);
  EXPECT_LT(st_q.fallbacks, 20);
}

TEST(CertifiedQuadric, EqualsExactOnTangentFarSmallAndNearSurfaceRays) {
  test::Rng rng(92);
  certified::Stats st;
  long tangent_decided = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3d c{double(rng.integer(-50, 50)), double(rng.integer(-50, 50)), double(rng.integer(-50, 50))};
    const double R = rng.integer(1, 40);
    const Sphere s = make_sphere(c, R);
    Ray r{{c.x - 100, c.y + R, c.z}, {double(rng.integer(1, 4)), 0, 0}};
    const int k = rng.integer(-3, 3);  // k ulp beside the exact tangent
    for (int j = 0; j < std::abs(k); ++j) r.origin.y = std::nextafter(r.origin.y, k > 0 ? INFINITY : -INFINITY);
    const auto before = st.fallbacks;
    expect_certified_equals_exact(s, r, &st);
    tangent_decided += k == 0 && st.fallbacks == before;
    // a general quadric version of the same sphere
    const Quadric q = make_quadric({1, 0, 0, -c.x, 1, 0, -c.y, 1, -c.z, dot(c, c) - R * R});
    expect_certified_equals_exact(q, r, &st);
    const Sphere small = make_sphere(rng.in_box(-1, 1), 1e-6);
    const Vec3d dir = rng.direction();
    const Vec3d o = small.center + (-1e6 / std::sqrt(dot(dir, dir))) * dir;
    expect_certified_equals_exact(small, Ray{o, small.center + (1e-6 * rng.uniform(-1.2, 1.2)) * Vec3d{1, 0, 0} - o}, &st);
    const Sphere earth = make_sphere({0, 0, 0}, 6.4e6);
    expect_certified_equals_exact(earth, Ray{{0, 0, 6.4e6 + 0.5}, {rng.uniform(-1, 1), rng.uniform(-1, 1), -rng.uniform(1e-9, 1)}}, &st);
  }
  RecordProperty("fallbacks", std::to_string(st.fallbacks));
  EXPECT_GT(tangent_decided, 100) << "exact tangents with exact data are decided by the filter";
}

}  // namespace
}  // namespace raycert

#include "raycert/exact/trace.h"

namespace raycert {
namespace {

// A sphere under an integer shear with det 1 (so M⁻¹ is an integer matrix too) against the
// same surface written as a general quadric in world space, Q' = M⁻ᵀ·Q·M⁻¹: two exact
// paths (the mapped ray with quadratic-field roots, and the world quadric) must agree bit
// for bit on t, the point and the normal; certified equals exact; fast and robust are close.
TEST(TransformedQuadric, ShearedSphereEqualsItsWorldQuadric) {
  test::Rng rng(93);
  long hits = 0;
  for (int k = 0; k < 20; ++k) {
    // M = [[1, a, 0, tx], [0, 1, b, ty], [0, 0, 1, tz]]: det 1, M⁻¹ integer
    const double a = rng.integer(-2, 2), b = rng.integer(-2, 2);
    const Vec3d tr{double(rng.integer(-3, 3)), double(rng.integer(-3, 3)), double(rng.integer(-3, 3))};
    const Transform T = make_transform({1, a, 0, tr.x, 0, 1, b, tr.y, 0, 0, 1, tr.z, 0, 0, 0, 1});
    const double R = rng.integer(1, 3);
    const Object sph = make_object("s", make_sphere({0, 0, 0}, R), T);
    // Q = diag(1, 1, 1, −R²); M⁻¹ as a 4×4 (rows 0–2 from T.inv, exact here), Q' = M⁻ᵀ Q M⁻¹
    double Mi[4][4] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) Mi[i][j] = T.ai(i, j);
    Mi[3][3] = 1;
    const double Qd[4] = {1, 1, 1, -R * R};
    double Qw[4][4];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        Qw[i][j] = 0;
        for (int m = 0; m < 4; ++m) Qw[i][j] += Mi[m][i] * Qd[m] * Mi[m][j];
      }
    const Object quad = make_object(
        "q", make_quadric({Qw[0][0], Qw[0][1], Qw[0][2], Qw[0][3], Qw[1][1], Qw[1][2], Qw[1][3], Qw[2][2], Qw[2][3], Qw[3][3]}));
    for (int i = 0; i < 200; ++i) {
      const Vec3d o = rng.in_box(-10, 10);
      const Vec3d target = tr + rng.in_box(-R, R);
      const Ray r{o, target - o};
      const Query all{Mode::first, out::t | out::point | out::normal};
      const auto es = intersect(sph, r, all, Tier::exact);
      const auto eq = intersect(quad, r, all, Tier::exact);
      ASSERT_TRUE(test::same_hit(es, eq, all.outputs)) << test::describe(r);
      const auto cs = intersect(sph, r, all, Tier::certified);
      ASSERT_TRUE(test::same_hit(cs, es, all.outputs)) << test::describe(r);
      if (!es) continue;
      ++hits;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(es->normal[c], eq->normal[c]) << "normal " << test::describe(r);
      for (Tier t : {Tier::fast, Tier::robust}) {
        const auto h = intersect(sph, r, all, t);
        if (!h) continue;  // grazing rays may be missed
        EXPECT_NEAR(h->t, es->t, 1e-9 * (1 + std::abs(es->t)));
        EXPECT_GT(dot(h->normal, es->normal), 1 - 1e-9);
      }
    }
  }
  EXPECT_GT(hits, 1000);
}

// Scene-level: the first of several quadrics and planes, ties by the exact t.
TEST(TransformedQuadric, SceneFirstHitAcrossQuadricsAndPlanes) {
  Scene s;
  s.objects.push_back(make_object("big", make_sphere({0, 0, 0}, 2)));
  s.objects.push_back(make_object("floor", make_plane({0, 0, 1}, 2)));  // z = −2, tangent to big
  s.objects.push_back(make_object("cyl", make_quadric({1, 0, 0, 0, 1, 0, 0, 0, 0, -1})));  // x² + y² = 1
  const Ray down{{0, 0, 10}, {0, 0, -1}};
  for (Tier t : all_tiers) {
    const auto h = trace_first(s, down, Query{}, t);
    ASSERT_TRUE(h) << tier_name(t);
    EXPECT_EQ(h->object, 0u) << tier_name(t);
    EXPECT_EQ(h->hit.t, 8.0) << tier_name(t);
  }
  // along the floor's tangent point from the side: sphere and plane touch at (0,0,−2)
  const Ray side{{-5, 0, -2}, {1, 0, 0}};
  for (Tier t : {Tier::certified, Tier::exact}) {
    const auto h = trace_first(s, side, Query{}, t);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->object, 1u) << "the ray lies in the floor: hit at tmin";
  }
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// Sphere [u,v] (SEED-NOTES §13) in every tier against exact's 256-bit MPFR values; the
// poles and the seam exactly (u = 0 there).
TEST(SphereUV, EveryTierNearExactAndExactAtPolesAndSeam) {
  test::Rng rng(94);
  const Query uvq{Mode::first, out::t | out::uv};
  long n = 0;
  for (int i = 0; i < 3000; ++i) {
    const Sphere s = make_sphere(rng.in_box(-2, 2), rng.uniform(0.5, 2), {0, 0, 1}, {1, 0, 0});
    const Object o = make_object("s", s);
    const Vec3d org = s.center + Vec3d{rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6)};
    const Ray r{org, s.center + (0.7 * s.radius) * rng.direction() - org};
    const auto e = intersect(o, r, uvq, Tier::exact);
    if (!e) continue;
    ASSERT_TRUE(e->has & out::uv);
    EXPECT_GE(e->u, 0);
    EXPECT_LE(e->u, 1);
    EXPECT_GE(e->v, 0);
    EXPECT_LE(e->v, 1);
    if (std::abs(e->u) < 1e-6 || std::abs(e->u - 1) < 1e-6 || e->v < 1e-6 || e->v > 1 - 1e-6) continue;  // seam, poles
    for (Tier t : {Tier::fast, Tier::robust, Tier::certified}) {
      const auto h = intersect(o, r, uvq, t);
      ASSERT_TRUE(h) << tier_name(t);
      EXPECT_NEAR(h->u, e->u, 1e-9) << tier_name(t);
      EXPECT_NEAR(h->v, e->v, 1e-9) << tier_name(t);
    }
    ++n;
  }
  EXPECT_GT(n, 1000);
  // exactly at the poles and on the seam of a sphere with integer data
  const Sphere s = make_sphere({1, 2, 3}, 2, {0, 0, 5}, {3, 0, 0});
  const Object o = make_object("s", s);
  const struct {
    Ray r;
    double u, v;
  } cases[] = {{{{1, 2, 10}, {0, 0, -1}}, 0, 1},    // the north pole (N = P): v = 1
               {{{1, 2, -10}, {0, 0, 1}}, 0, 0},    // the south pole: v = 0
               {{{10, 2, 3}, {-1, 0, 0}}, 0, 0.5},  // on the seam, on the equator (N = E)
               {{{-10, 2, 3}, {1, 0, 0}}, 0.5, 0.5}};
  for (const auto& c : cases)
    for (Tier t : all_tiers) {
      const auto h = intersect(o, c.r, uvq, t);
      ASSERT_TRUE(h) << tier_name(t);
      EXPECT_EQ(h->u, c.u) << tier_name(t) << " " << test::describe(c.r);
      EXPECT_NEAR(h->v, c.v, t == Tier::exact ? 0 : 1e-15) << tier_name(t);
    }
}

}  // namespace
}  // namespace raycert

// Quadric: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
namespace raycert {
namespace {

template <class T>
class QuadricTiers : public ::testing::Test {};
TYPED_TEST_SUITE(QuadricTiers, test::FourTiers);

TYPED_TEST(QuadricTiers, KnownHitsAndMisses) {
  // the quadric x² + y² + z² − 49 = 0 (a sphere as a general quadric, a surface):
  // the points (±2, 3, ±6) and their cyclic permutations, outward normals
  const Quadric s = make_quadric({1, 0, 0, 0, 1, 0, 0, 1, 0, -49});
  std::vector<test::SurfacePoint> pts;
  for (const auto& v : {Vec3d{2, 3, 6}, Vec3d{6, 2, 3}, Vec3d{3, 6, 2}})
    for (const double sx : {1.0, -1.0})
      for (const double sz : {1.0, -1.0}) {
        const Vec3d w{sx * v.x, v.y, sz * v.z};
        pts.push_back({w, w});
      }
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::cross}, 12017);
}

}  // namespace
}  // namespace raycert

#include <sstream>

#include "raycert/core/error.h"
#include "raycert/scene/scene_io.h"

namespace raycert {
namespace {

// "method": "geometric" in a scene file: fast solves the sphere by the seed's chord
// construction on the direction made unit, so t means the same as for the given ray; the
// answers agree with the algebraic method's and exact's within a few ulp, the field reads
// back, and a bad value names the field.
TEST(SphereMethod, GeometricFromTheSceneFile) {
  const auto read = [](const std::string& method) {
    std::istringstream in(R"({"raycert_scene": 1, "objects": [{"id": "s", "type": "sphere", "center": [0.5, -0.25, 2], "radius": 1.25)" +
                          method + "}]}");
    return read_scene(in, "s.json");
  };
  const Scene geo = read(R"(, "method": "geometric")"), alg = read("");
  ASSERT_EQ(std::get<Sphere>(geo.objects[0].shape).method, SphereMethod::geometric);
  EXPECT_NE(object_json(geo.objects[0]).find("\"method\": \"geometric\""), std::string::npos);
  EXPECT_EQ(object_json(alg.objects[0]).find("method"), std::string::npos);
  test::Rng rng(41);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3d o = rng.in_box(-6, 6), target = rng.in_box(-1, 2.5);
    const Ray r{o, rng.uniform(0.01, 100) * (target - o), 0, INFINITY};  // not unit
    const Query q{Mode::first, out::t | out::normal};
    const auto g = trace_first(geo, r, q, Tier::fast), a = trace_first(alg, r, q, Tier::fast),
               e = trace_first(geo, r, q, Tier::exact);
    ASSERT_EQ(g.has_value(), e.has_value()) << i;
    ASSERT_EQ(a.has_value(), e.has_value()) << i;
    if (!e) continue;
    ++hits;
    EXPECT_NEAR(g->hit.t, e->hit.t, 1e-12 * std::abs(e->hit.t)) << i;
    EXPECT_NEAR(g->hit.normal.z, e->hit.normal.z, 1e-9) << i;
  }
  EXPECT_GT(hits, 500);
  try {
    (void)read(R"(, "method": "chord")");
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("objects[0].method"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace raycert

namespace raycert {
namespace {

// atan2(|a × b|, a·b): accurate for small angles (acos of the cosine is not: its
// resolution near 0 is about 1.5e-8)
double angle(const Vec3d& a, const Vec3d& b) {
  const Vec3d c = cross(a, b);
  return std::atan2(std::sqrt(dot(c, c)), dot(a, b));
}

// SEED-NOTES §20: a normal back to world space by (M⁻¹)ᵀ or by M·nu × M·nv. Under a
// non-uniform scale with shear, and with a reflection, the two maps of one object-space
// normal agree within 1e-13 rad in every tier; certified's (whose object-space normal is
// accurate) agree with exact's ((M⁻¹)ᵀ in rationals) within 1e-12; and the reflection keeps
// the outward normal outward (det M < 0 flips the cross product back).
TEST(NormalMap, SurfaceVectorsEqualTheNormalMatrixUnderScaleAndShear) {
  const auto scene_with = [](const std::string& m) {
    std::istringstream in(
        R"({"raycert_scene": 1, "objects": [{"id": "s", "type": "sphere", "center": [0.5, 0, 0], "radius": 1, "transform": )" +
        m + R"(}, {"id": "b", "type": "box", "min": [2, -1, -1], "max": [3, 1, 1], "transform": )" + m + "}]}");
    return read_scene(in, "n.json");
  };
  for (const std::string m : {"[3, 0.7, 0, 1, 0, 0.25, 0.4, -2, 0.1, 0, 2, 0.5, 0, 0, 0, 1]",
                              "[-3, 0.7, 0, 1, 0, 0.25, 0.4, -2, 0.1, 0, 2, 0.5, 0, 0, 0, 1]"}) {
    const Scene s = scene_with(m);
    test::Rng rng(m.size());
    int hits = 0;
    double worst_maps = 0, worst_certified = 0;
    for (int i = 0; i < 1500; ++i) {
      const Vec3d o = rng.in_box(-20, 20), target = rng.in_box(-6, 6);
      const Ray r{o, target - o, 0, INFINITY};
      Query a{Mode::first, out::t | out::normal}, b = a;
      b.normal_map = NormalMap::surface_vectors;
      const auto e = trace_first(s, r, a, Tier::exact);
      if (!e) continue;
      ++hits;
      for (Tier tier : {Tier::fast, Tier::robust, Tier::certified}) {
        const auto ha = trace_first(s, r, a, tier), hb = trace_first(s, r, b, tier);
        ASSERT_TRUE(ha && hb);
        ASSERT_EQ(ha->hit.t, hb->hit.t);  // only the normal's map differs
        worst_maps = std::max(worst_maps, angle(ha->hit.normal, hb->hit.normal));
        if (ha->object != e->object || ha->prim != e->prim) continue;
        if (tier == Tier::certified)
          worst_certified = std::max({worst_certified, angle(ha->hit.normal, e->hit.normal), angle(hb->hit.normal, e->hit.normal)});
        EXPECT_GT(dot(hb->hit.normal, e->hit.normal), 0) << "outward stays outward: " << m;
      }
    }
    EXPECT_GT(hits, 100) << m;
    EXPECT_LT(worst_maps, 1e-13) << m;
    EXPECT_LT(worst_certified, 1e-12) << m;
  }
}

}  // namespace
}  // namespace raycert
