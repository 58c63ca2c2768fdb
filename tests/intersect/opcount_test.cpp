// The fast tier stays within the seed's operation counts (SEED-NOTES §1–4).
// Per-shape data that may be precomputed (fast::PatchT / fast::PlaneT): the normal
// n = U × V (for the plane: given), D = −n·V0, the unit normal, the projection axes and
// which projected coordinate yields v. Comparisons against tmin/tmax (in_range) are
// counted apart; the parallel test `n·p1 = 0` is one comparison of its own.
#include <gtest/gtest.h>

#include "raycert/core/counting.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/box.h"
#include "raycert/intersect/convex_polyhedron.h"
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
  // 13± 14* 3/, the seed's 4 comparisons on u and v, plus the parallel test
  expect_counts({13, 14, 3, 4 + 1, 2}, "parallelogram hit");
  op_counts = {};
  EXPECT_FALSE(fast::intersect_parallelogram(pg, fast::convert<C>(Ray{{-5, 0.2, 5}, {0.01, -0.02, -1}}), Query{}));
  EXPECT_LT(op_counts.add + op_counts.mul + op_counts.div, 13 + 14 + 3) << "a miss costs less than a hit";
}

TEST(OperationCounts, Triangle) {
  const auto tri = fast::prepare<C>(make_triangle({-1, -1, 0.25}, {2, -0.5, 0}, {-0.5, 2, 0.125}));
  const auto ray = fast::convert<C>(Ray{{0.1, 0.2, 5}, {0.01, -0.02, -1}});
  op_counts = {};
  EXPECT_TRUE(fast::intersect_triangle(tri, ray, Query{}));
  // 14± 14* 3/, the seed's 3 comparisons (u ≥ 0, v ≥ 0, u + v ≤ 1), plus the parallel test
  expect_counts({14, 14, 3, 3 + 1, 2}, "triangle hit");
  op_counts = {};
  EXPECT_TRUE(fast::intersect_triangle(tri, ray, Query{Mode::first, out::t | out::point | out::uv | out::normal}));
  expect_counts({14, 14, 3, 3 + 1, 2}, "point and [u,v] are by-products of the test");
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
  op_counts = {};
  EXPECT_TRUE(fast::intersect(poly, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({5 * 14, 6 * 14, 14, 4 * 14, 0}, "a hit visits all 14 half-spaces");
  op_counts = {};
  // misses: x ≤ 1 clips the interval to [tmin, 0.5) and −x ≤ 1 entering... the second
  // half-space already leaves tin > tout
  EXPECT_FALSE(fast::intersect(poly, fast::convert<C>(Ray{{5, 0, 0}, {1, 0.01, 0}}), Query{}));
  EXPECT_LT(op_counts.div, 14) << "early exit as soon as tin > tout";
  EXPECT_EQ(op_counts.add, 5 * op_counts.div);
}

// Box: three slab pairs sharing 1/p1_i: 2± 2* 1/ per axis.
TEST(OperationCounts, Box) {
  const auto box = fast::prepare<C>(make_box({-1, -1, -1}, {1, 2, 3}));
  op_counts = {};
  EXPECT_TRUE(fast::intersect(box, fast::convert<C>(Ray{{0.1, 0.2, -5}, {0.01, -0.02, 1}}), Query{}));
  expect_counts({6, 6, 3, 15, 0}, "6± 6* 3/ and 5 comparisons per axis");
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
