// The fast tier over float, double and long double on cases whose answers are exact in
// every one of them (dyadic coordinates).
#include <gtest/gtest.h>

#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/plane.h"
#include "raycert/intersect/triangle.h"

namespace raycert {
namespace {

template <class T>
class FastTier : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(FastTier, Scalars);

constexpr Query all_outputs{Mode::first, out::t | out::point | out::normal | out::uv};

TYPED_TEST(FastTier, TriangleHitsAndMisses) {
  using T = TypeParam;
  const auto tri = fast::prepare<T>(make_triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0}));
  const auto down = [](double x, double y) { return fast::convert<T>(Ray{{x, y, 2}, {0, 0, -0.5}}); };
  auto h = fast::intersect_triangle(tri, down(1, 1), all_outputs);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, T(4));
  EXPECT_EQ(h->point.x, T(1));
  EXPECT_EQ(h->point.z, T(0));
  EXPECT_EQ(h->u, T(0.25));
  EXPECT_EQ(h->v, T(0.25));
  EXPECT_EQ(h->normal.z, T(1));
  EXPECT_EQ(h->has, all_outputs.outputs);
  EXPECT_FALSE(fast::intersect_triangle(tri, down(3, 3), all_outputs));   // u + v > 1
  EXPECT_FALSE(fast::intersect_triangle(tri, down(-1, 1), all_outputs));  // u < 0
  EXPECT_FALSE(fast::intersect_triangle(tri, down(1, -1), all_outputs));  // v < 0
  EXPECT_TRUE(fast::intersect_triangle(tri, down(2, 2), all_outputs));    // on the hypotenuse
  auto r = down(1, 1);
  r.tmax = T(3.5);
  EXPECT_FALSE(fast::intersect_triangle(tri, r, all_outputs));  // beyond tmax
  r.tmax = T(4);
  EXPECT_TRUE(fast::intersect_triangle(tri, r, all_outputs));  // closed interval
  r.tmin = T(4.5);
  r.tmax = T(10);
  EXPECT_FALSE(fast::intersect_triangle(tri, r, all_outputs));  // before tmin
  EXPECT_FALSE(fast::intersect_triangle(tri, fast::convert<T>(Ray{{1, 1, 2}, {1, 0, 0}}), all_outputs));  // parallel
}

TYPED_TEST(FastTier, ParallelogramBoundsOnBothParameters) {
  using T = TypeParam;
  const auto pg = fast::prepare<T>(make_parallelogram({1, 1, 1}, {2, 0, 0}, {0, 0, 4}));
  const auto side = [](double x, double z) { return fast::convert<T>(Ray{{x, -3, z}, {0, 2, 0}}); };
  auto h = fast::intersect_parallelogram(pg, side(2.5, 4), all_outputs);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, T(2));
  EXPECT_EQ(h->u, T(0.75));
  EXPECT_EQ(h->v, T(0.75));
  EXPECT_FALSE(fast::intersect_parallelogram(pg, side(3.5, 2), all_outputs));  // u > 1
  EXPECT_FALSE(fast::intersect_parallelogram(pg, side(2, 5.5), all_outputs));  // v > 1
  EXPECT_FALSE(fast::intersect_parallelogram(pg, side(0.5, 2), all_outputs));  // u < 0
  EXPECT_TRUE(fast::intersect_parallelogram(pg, side(3, 5), all_outputs));     // the far corner
}

TYPED_TEST(FastTier, PlaneIsTwoSidedWithFrameUV) {
  using T = TypeParam;
  const auto pl = fast::prepare<T>(make_plane({0, 0, 2}, -4, PlaneFrame{{1, 1, 2}, {2, 0, 0}, {0, 4, 0}}));
  auto h = fast::intersect(pl, fast::convert<T>(Ray{{3, 5, 6}, {0, 0, -1}}), all_outputs);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, T(4));
  EXPECT_EQ(h->u, T(1));
  EXPECT_EQ(h->v, T(1));
  auto back = fast::intersect(pl, fast::convert<T>(Ray{{0, 0, -2}, {0, 0, 2}}), Query{});
  ASSERT_TRUE(back);  // from the other side
  EXPECT_EQ(back->t, T(2));
  EXPECT_EQ(back->has, out::t);  // only what was asked
  EXPECT_FALSE(fast::intersect(pl, fast::convert<T>(Ray{{0, 0, 6}, {0, 0, 1}}), Query{}));  // behind
}

}  // namespace
}  // namespace raycert
