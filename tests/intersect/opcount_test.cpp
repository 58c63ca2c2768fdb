// The fast tier stays within the seed's operation counts (SEED-NOTES §1–4).
// Per-shape data that may be precomputed (fast::PatchT / fast::PlaneT): the normal
// n = U × V (for the plane: given), D = −n·V0, the unit normal, the projection axes and
// which projected coordinate yields v. Comparisons against tmin/tmax (in_range) are
// counted apart; the parallel test `n·p1 = 0` is one comparison of its own.
#include <gtest/gtest.h>

#include "raycert/core/counting.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/quadric.h"
#include "raycert/intersect/sphere.h"
#include "raycert/intersect/box.h"
#include "raycert/intersect/convex_polyhedron.h"
#include "raycert/intersect/cylinder.h"
#include "raycert/intersect/cone.h"
#include "raycert/intersect/parallel_planes.h"
#include "raycert/intersect/triangle.h"
#include "raycert/scene/transform.h"

namespace raycert {
namespace {

using C = Counted<double>;

struct Expect {
  long add, mul, div, cmp, range_cmp;
};

void expect_counts(const Expect& e, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(op_counts.add, e.add);
  EXPECT_EQ(op_counts.mul, e.mul);
  EXPECT_EQ(op_counts.div, e.div);
  EXPECT_EQ(op_counts.cmp, e.cmp);
  EXPECT_EQ(op_counts.range_cmp, e.range_cmp);
  EXPECT_EQ(op_counts.sqrt, 0);
}

TEST(OperationCounts, Plane) {
  const auto pl = fast::prepare<C>(make_plane({0.3, 0.5, 0.7}, -1.1, PlaneFrame{{0, 0, 1.1 / 0.7}, {1, 0, -0.3 / 0.7}, {0, 1, -0.5 / 0.7}}));
  const auto hit_ray = fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, -1}});
  const auto par_ray = fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.5, -0.3, 0}});

  op_counts = {};
  EXPECT_FALSE(fast::intersect(pl, par_ray, Query{}));
  expect_counts({2, 3, 0, 1, 0}, "parallel ray rejected: 2± 3*");

  op_counts = {};
  EXPECT_TRUE(fast::intersect(pl, hit_ray, Query{}));
  expect_counts({5, 6, 1, 1, 2}, "hit, t only: 5± 6* 1/");

  // §1's deferred division: on the usual ray [0, ∞) the signs of the numerator and of
  // n·p1 decide t ≥ 0 (2 range comparisons), so a plane behind the origin costs 5± 6* and
  // no division; a ray with another tmin divides first and compares t
  op_counts = {};
  EXPECT_FALSE(fast::intersect(pl, fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({5, 6, 0, 1, 2}, "plane behind the origin: no division");
  op_counts = {};
  EXPECT_FALSE(fast::intersect(pl, fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, -1}, 4.5, INFINITY}), Query{}));
  expect_counts({5, 6, 1, 1, 1}, "tmin beyond the plane: divided, then t < tmin");

  op_counts = {};
  EXPECT_TRUE(fast::intersect(pl, hit_ray, Query{Mode::first, out::t | out::point}));
  expect_counts({5 + 3, 6 + 3, 1, 1, 2}, "hit and point: + 3± 3*");

  op_counts = {};
  EXPECT_TRUE(fast::intersect(pl, hit_ray, Query{Mode::first, out::t | out::uv}));
  expect_counts({5 + 3 + 5, 6 + 3 + 5, 1 + 2, 1, 2}, "hit, point and [u,v]: + 5± 5* 2/");

  op_counts = {};
  EXPECT_TRUE(fast::intersect(pl, hit_ray, Query{Mode::first, out::t | out::normal}));
  expect_counts({5, 6, 1, 1, 2}, "a normal costs nothing: precomputed");
}

TEST(OperationCounts, Parallelogram) {
  const auto pg = fast::prepare<C>(make_parallelogram({-1, -1, 0.25}, {2, 0.5, 0}, {0.25, 2, 0.125}));
  op_counts = {};
  EXPECT_TRUE(fast::intersect_parallelogram(pg, fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, -1}}), Query{}));
  // t: n·p1 2± 3*, n·P0 + D 3± 3*, 1/; the point 3± 3*; dx, dy 2±; then Cramer's rule on the
  // projection (fast_planar.h): det 1± 2*, u·det 1± 2*, v·det 1± 2*, and the bounds tested
  // on the numerators: 13± 15* 1/ (the seed's 13± 14* 3/ divides for u and v before testing
  // them; deferring costs v's numerator, one product more, and saves two divisions).
  // Comparisons: the parallel test, det's sign, the seed's 4 on u and v.
  expect_counts({13, 15, 1, 1 + 1 + 4, 2}, "parallelogram hit");
  op_counts = {};
  EXPECT_TRUE(fast::intersect_parallelogram(pg, fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, -1}}),
                                            Query{Mode::first, out::t | out::uv}));
  expect_counts({13, 15, 3, 6, 2}, "[u,v] asked for: the two divisions");
  op_counts = {};
  EXPECT_FALSE(fast::intersect_parallelogram(pg, fast::convert<C>(Ray{{-5, 0.2, 5}, {0.01, -0.02, -1}}), Query{}));
  EXPECT_LT(op_counts.add + op_counts.mul + op_counts.div, 13 + 14 + 3) << "a miss costs less than a hit";
}

TEST(OperationCounts, Triangle) {
  const auto tri = fast::prepare<C>(make_triangle({-1, -1, 0.25}, {2, -0.5, 0}, {-0.5, 2, 0.125}));
  const auto ray = fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, -1}});
  op_counts = {};
  EXPECT_TRUE(fast::intersect_triangle(tri, ray, Query{}));
  // as the parallelogram, and u·det + v·det (1±): 14± 15* 1/ (the seed's 14± 14* 3/);
  // comparisons: the parallel test, det's sign, the seed's 3 (u ≥ 0, v ≥ 0, u + v ≤ 1)
  expect_counts({14, 15, 1, 1 + 1 + 3, 2}, "triangle hit");
  op_counts = {};
  EXPECT_TRUE(fast::intersect_triangle(tri, ray, Query{Mode::first, out::t | out::point | out::uv | out::normal}));
  expect_counts({14, 15, 3, 5, 2}, "the point is a by-product, [u,v] two divisions");
  // a miss, beside the triangle or behind the origin, does what a hit does (one branch for
  // the range and the bounds together, fast_planar.h) and divides only for t
  op_counts = {};
  EXPECT_FALSE(fast::intersect_triangle(tri, fast::convert<C>(Ray{{-3, 0.2, 5}, {0.01, -0.02, -1}}), Query{}));
  expect_counts({14, 15, 1, 5, 2}, "miss beside the triangle");
  op_counts = {};
  EXPECT_FALSE(fast::intersect_triangle(tri, fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({14, 15, 1, 5, 2}, "miss behind the origin");
  op_counts = {};
  const auto flat = fast::prepare<C>(make_triangle({0, 0, 1}, {1, 0, 1}, {0, 1, 1}));
  op_counts = {};
  EXPECT_FALSE(fast::intersect_triangle(flat, fast::convert<C>(Ray{{0.1, 0.2, 5}, {1, 1, 0}}), Query{}));
  expect_counts({2, 3, 0, 1, 0}, "parallel ray rejected: 2± 3*");
}

// Parallel planes (SEED-NOTES §6): the first plane 5± 6* 1/, each further plane 1± 1/.
// Precomputed: nothing beyond the given n and d_i. Comparisons: the parallel test, and
// one per further plane to keep the least t.
TEST(OperationCounts, ParallelPlanes) {
  const auto pp = fast::prepare<C>(make_parallel_planes({0.3, 0.5, 0.7}, {-1.1, -2.5, -3.25}));
  const auto ray = fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}});
  op_counts = {};
  EXPECT_TRUE(fast::intersect(pp, ray, Query{}));
  expect_counts({5 + 1 + 1, 6, 1 + 1 + 1, 1 + 2, 3 * 2}, "three planes: 5± 6* 1/ + 2 × (1± 1/)");
  op_counts = {};
  EXPECT_FALSE(fast::intersect(pp, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.7, 0, -0.3}}), Query{}));
  expect_counts({2, 3, 0, 1, 0}, "parallel ray rejected: 2± 3*");
}

// Convex polyhedron (§7): one ray–plane intersection per half-space, 5± 6* 1/ each, and
// four comparisons (parallel?, entering?, against tin or tout, tin > tout?).
TEST(OperationCounts, ConvexPolyhedronAndEarlyExit) {
  std::vector<HalfSpace> planes;
  for (int i = 0; i < 3; ++i)
    for (int s : {1, -1}) {
      Vec3d n{0, 0, 0};
      n[i] = s;
      planes.push_back({n, -1});
    }
  for (int k = 0; k < 8; ++k) planes.push_back({{k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0}, -2.5});
  const auto poly = fast::prepare<C>(make_convex_polyhedron(planes));
  // the 14 faces are 7 pairs of exact opposites (±x, ±y, ±z, and (±1, ±1, ±1) with its
  // negation): per pair n·p1 2± 3*, n·P0 2± 3*, the two numerators 2±, one 1/ and two
  // products: 6± 8* 1/, and five comparisons (parallel?, which face enters, one against
  // tin, one against tout, tin > tout?); the seed's one face alone is 5± 6* 1/
  op_counts = {};
  EXPECT_TRUE(fast::intersect(poly, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({6 * 7, 8 * 7, 7, 5 * 7, 0}, "a hit visits all 7 pairs");
  op_counts = {};
  // a miss: the pair ±x already leaves tin > tout
  EXPECT_FALSE(fast::intersect(poly, fast::convert<C>(Ray{{5, 0, 0}, {1, 0.01, 0}}), Query{}));
  EXPECT_LT(op_counts.div, 7) << "early exit as soon as tin > tout";
  EXPECT_EQ(op_counts.add, 6 * op_counts.div);
  // faces without an opposite (a tetrahedron): the seed's 5± 6* 1/ each, four comparisons
  const auto tet = fast::prepare<C>(make_convex_polyhedron(
      {{{-1, 0, 0}, 0}, {{0, -1, 0}, 0}, {{0, 0, -1}, 0}, {{1, 1, 1}, -1}}));
  op_counts = {};
  EXPECT_TRUE(fast::intersect(tet, fast::convert<C>(Ray{{0.2, 0.25, -5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({5 * 4, 6 * 4, 4, 4 * 4, 0}, "a tetrahedron hit visits its 4 faces");
}

// Box: three slab pairs sharing 1/p1_i: 2± 2* 1/ per axis.
TEST(OperationCounts, Box) {
  const auto box = fast::prepare<C>(make_box({-1, -1, -1}, {1, 2, 3}));
  op_counts = {};
  EXPECT_TRUE(fast::intersect(box, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({6, 6, 3, 15, 0}, "6± 6* 3/ and 5 comparisons per axis");
}

void expect_sqrt(long n, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(op_counts.sqrt, n);
  op_counts.sqrt = 0;  // expect_counts wants none left
}

// The sphere, algebraic solution (§11, the unit sphere's form with the centre moved):
// f = P0 − C 3±; A = p1·p1 3* 2±; B = f·p1 3* 2±; C = f·f − R² 3* 3±; disc = B² − A·C 2* 1±:
// a miss 11± 11* and one comparison; a hit adds √disc and (−B ∓ √disc)/A, 2± 2/, and
// in_range on the first root (2 range comparisons).
// The geometric solution (§12, unit p1): v = C − P0 3±; t0 = v·p1 2± 3*; D² = v·v − t0²
// 3± 4*; tD² = R² − D² 1±: a miss 9± 7* and one comparison; a hit adds √tD² and t0 ∓ tD, 2±.
// The seed writes 6* for that miss: its own steps (v, t0, D², tD²) need the three
// products of v·p1, the three of v·v and t0², seven; 6* is what Haines's variant spends
// when it stops early at t0 < 0 with P0 outside (before t0²), a test the slide does not make.
TEST(OperationCounts, Sphere) {
  const auto sp = fast::prepare<C>(make_sphere({0.5, -0.25, 0.125}, 1.5));
  op_counts = {};
  EXPECT_FALSE(fast::intersect(sp, fast::convert<C>(Ray{{5, 5, 5}, {1, 0.5, 0.25}}), Query{}));
  expect_counts({11, 11, 0, 1, 0}, "algebraic miss");
  op_counts = {};
  EXPECT_TRUE(fast::intersect(sp, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}}), Query{}));
  expect_sqrt(1, "algebraic hit");
  expect_counts({13, 11, 2, 1, 2}, "algebraic hit");
  op_counts = {};
  EXPECT_FALSE(fast::intersect_geometric(sp, fast::convert<C>(Ray{{5, 5, 5}, {1, 0, 0}}), Query{}));
  expect_counts({9, 7, 0, 1, 0}, "geometric miss");
  op_counts = {};
  EXPECT_TRUE(fast::intersect_geometric(sp, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0, 0, 1}}), Query{}));
  expect_sqrt(1, "geometric hit");
  expect_counts({11, 7, 0, 1, 2}, "geometric hit");
}

// The sphere's [u,v] (§13) on a hit, after the hit's own count: the point 3± 3*, the unit
// normal N = (P − C)·(1/R) 3± 3* 1/; then c = −N·P 2± 3*, clamped to [−1, 1] (2
// comparisons), v = arccos(c)/π (arccos, 1/), sin(πv) (sin), the pole test (3
// comparisons), (E·N)/sin(πv) 2± 3* 1/ clamped (2), θ = arccos(…)/(2π) (arccos, 1* 1/),
// and the side (P × E)·N > 0 2± 3* and 1 comparison (here true: u = θ, no 1 − θ).
// So [u,v] costs 12± 16* 4/, 8 comparisons and three trigonometric calls beyond the hit.
TEST(OperationCounts, SphereUv) {
  const auto sp = fast::prepare<C>(make_sphere({0.5, -0.25, 0.125}, 1.5));
  op_counts = {};
  const auto h = fast::intersect(sp, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}}),
                                 Query{Mode::first, out::t | out::uv});
  ASSERT_TRUE(h);
  EXPECT_EQ(op_counts.trig, 3);
  op_counts.trig = 0;
  expect_sqrt(1, "hit");
  expect_counts({13 + 12, 11 + 16, 2 + 4, 1 + 8, 2}, "hit with [u,v]");
}

// The unit cylinder and cone (§14), the side's A, B, C: cylinder A = x1² + y1² 2* 1±,
// B = x0x1 + y0y1 2* 1±, C = x0² + y0² − 1 2* 2±; the cone subtracts z1², z0z1, z0² instead
// of 1: 3* 2± each. Then A = 0? (1 comparison), D = B² − A·C 2* 1±, D < 0? and A > 0? (2): a
// ray missing the side costs the cylinder 5± 8*, the cone 7± 11*, three comparisons.
// A hit on the infinite cylinder's side: after A = 0? and D < 0? (2), √D, (−B ∓ √D)/A
// 2± 2/, the order of the roots and A's sign (2), the slab z: z1 = 0? and z1 > 0? (2) with
// its ends ±∞·z1 (2*), and the clipped interval: 4 comparisons for its ends and their
// surfaces, a > b?, a ≥ tmin?, t ≤ tmax? (3).
TEST(OperationCounts, CylinderAndCone) {
  const auto cyl = fast::prepare<C>(make_cylinder(-INFINITY, INFINITY));
  const auto cone = fast::prepare<C>(make_cone(-INFINITY, INFINITY));
  const auto miss = fast::convert<C>(Ray{{0, 5, 0}, {1, 0, 0}});
  op_counts = {};
  EXPECT_FALSE(fast::intersect(cyl, miss, Query{}));
  expect_counts({5, 8, 0, 3, 0}, "cylinder miss");
  op_counts = {};
  EXPECT_FALSE(fast::intersect(cone, miss, Query{}));
  expect_counts({7, 11, 0, 3, 0}, "cone miss");
  op_counts = {};
  EXPECT_TRUE(fast::intersect(cyl, fast::convert<C>(Ray{{-5, 0.2, 0.1}, {1, 0.01, -0.02}}), Query{}));
  expect_sqrt(1, "cylinder hit");
  expect_counts({5 + 2, 8 + 2, 2, 2 + 2 + 2 + 4 + 3, 0}, "cylinder hit");
}

// The general quadric (§10) in the half-b form a2·t² + 2B·t + a0: QP0 (4 rows, 3* 3±
// each) 12* 12±, Q₃p1 (3 rows, 3* 2±) 9* 6±, a2 = p1·Q₃p1 3* 2±, B = p1·(QP0)₀₋₂ 3* 2±,
// a0 = P0·(QP0)₀₋₂ + (QP0)₃ 3* 3±: 30* 25±; a2 = 0? (1 comparison); disc = B² − a2·a0 2* 1±;
// disc < 0? (1). A hit: √disc, (−B ∓ √disc)/a2 2± 2/, the order of the roots and the
// tangency test (2 comparisons), in_range on the first (2).
// The quadric of revolution in base position (§11), x² + y² + a·z² + b·z + c = 0, recognised
// from Q: a2 = x1² + y1² + a·z1² 4* 2±; B = x0x1 + y0y1 + (a·z0 + b/2)·z1 with a·z0 1* shared,
// 4* 3±; a0 = x0² + y0² + (a·z0 + b)·z0 + c, b = b/2 + b/2, 3* 5±: 11* 10± for the
// coefficients, against the general form's 30* 25±.
TEST(OperationCounts, QuadricGeneralAndOfRevolution) {
  // an ellipsoid turned off the axes: x²/4 + y² + z²/2 + 0.25·xy + 0.5·yz − 1 (q = a … j)
  const auto general = fast::prepare<C>(make_quadric({0.25, 0.125, 0, 0, 1, 0.25, 0, 0.5, 0, -1}));
  const auto hit = fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}});
  op_counts = {};
  EXPECT_TRUE(fast::intersect(general, hit, Query{}));
  expect_sqrt(1, "general hit");
  expect_counts({25 + 1 + 2, 30 + 2, 2, 4, 2}, "general quadric hit");
  op_counts = {};
  EXPECT_FALSE(fast::intersect(general, fast::convert<C>(Ray{{5, 5, 5}, {1, 0.5, 0.25}}), Query{}));
  expect_counts({25 + 1, 30 + 2, 0, 2, 0}, "general quadric miss");
  // x² + y² − z² + 0.5·z − 1 = 0 (a hyperboloid), a = −1, b = 0.5, c = −1
  const auto rev = fast::prepare<C>(make_revolution_quadric(-1, 0.5, -1));
  ASSERT_TRUE(rev.revolution);
  op_counts = {};
  EXPECT_TRUE(fast::intersect(rev, fast::convert<C>(Ray{{-5, 0.2, 0.1}, {1, 0.01, -0.02}}), Query{}));
  expect_sqrt(1, "revolution hit");
  expect_counts({10 + 1 + 2, 11 + 2, 2, 4, 2}, "quadric of revolution hit");
  // and the same roots as the general form on the same data
  auto as_general = rev;
  as_general.revolution = false;
  const auto a = fast::intersect(rev, fast::convert<C>(Ray{{-5, 0.2, 0.1}, {1, 0.01, -0.02}}), Query{});
  const auto b = fast::intersect(as_general, fast::convert<C>(Ray{{-5, 0.2, 0.1}, {1, 0.01, -0.02}}), Query{});
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(double(a->t), double(b->t), 1e-14);
}

// An affine transform of a ray (§18): 15± 18* (the origin 9± 9*, the direction 6± 9*).
TEST(OperationCounts, TransformOfARay) {
  const Transform t = make_transform({2, 0.5, 0, 1, 0, 1, 0.25, -2, 0.125, 0, 3, 4, 0, 0, 0, 1});
  std::array<C, 12> inv;
  for (std::size_t k = 0; k < 12; ++k) inv[k] = t.inv[k];
  const auto ray = fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, 1}});
  op_counts = {};
  const auto mapped = map_ray(inv, ray);
  expect_counts({15, 18, 0, 0, 0}, "one ray mapped by M⁻¹");
  // and it is the world ray in object space: M maps it back (origin as a point, the
  // direction as a vector) to the world ray within a few rounding errors
  const Ray world{{0.1, 0.2, 5}, {0.01, -0.02, 1}};
  for (int i = 0; i < 3; ++i) {
    double o = t.m[std::size_t(4 * i + 3)], d = 0;
    for (int j = 0; j < 3; ++j) {
      o += t.m[std::size_t(4 * i + j)] * double(mapped.origin[j]);
      d += t.m[std::size_t(4 * i + j)] * double(mapped.dir[j]);
    }
    EXPECT_NEAR(o, world.origin[i], 1e-14 * 8) << i;
    EXPECT_NEAR(d, world.dir[i], 1e-15 * 8) << i;
  }
}

}  // namespace
}  // namespace raycert
