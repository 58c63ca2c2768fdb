#include <gtest/gtest.h>

#include <limits>

#include "raycert/core/error.h"
#include "raycert/core/ray.h"
#include "raycert/exact/trace.h"
#include "raycert/shapes/parallelogram.h"
#include "raycert/shapes/plane.h"
#include "raycert/shapes/triangle.h"
#include "raycert/shapes/polygon.h"
#include "raycert/shapes/box.h"
#include "raycert/shapes/convex_polyhedron.h"
#include "raycert/shapes/parallel_planes.h"
#include "raycert/scene/transform.h"

namespace raycert {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// The error is an InputError whose message contains `needle`.
template <class F>
void expect_error(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(BadInput, Rays) {
  expect_error([] { validate(Ray{{nan, 0, 0}, {1, 0, 0}}); }, "ray.origin");
  expect_error([] { validate(Ray{{0, 0, 0}, {1, inf, 0}}); }, "ray.dir");
  expect_error([] { validate(Ray{{0, 0, 0}, {0, 0, 0}}); }, "zero direction");
  expect_error([] { validate(Ray{{0, 0, 0}, {1, 0, 0}, 2, 1}); }, "ray.tmin");
  expect_error([] { validate(Ray{{0, 0, 0}, {1, 0, 0}, nan, 1}); }, "ray.tmin");
  expect_error([] { validate(Ray{{0, 0, 0}, {1, 0, 0}, 0, nan}); }, "ray.tmax");
  EXPECT_NO_THROW(validate(Ray{{0, 0, 0}, {0x1p-1074, 0, 0}, -5, inf}));
}

TEST(BadInput, Shapes) {
  expect_error([] { (void)make_triangle({0, 0, 0}, {1, nan, 0}, {0, 1, 0}); }, "triangle.vertices[1]");
  expect_error([] { (void)make_triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2}); }, "collinear");
  expect_error([] { (void)make_triangle({1, 1, 1}, {1, 1, 1}, {0, 1, 0}); }, "collinear");
  // collinear only in exact arithmetic: (1 + 2^-52)·3 rounds, the vertices do not
  expect_error([] { (void)make_triangle({0, 0, 0}, {0x1p-30, 1 + 0x1p-52, 3}, {0x1p-29, 2 + 0x1p-51, 6}); },
               "collinear");
  EXPECT_NO_THROW((void)make_triangle({0, 0, 0}, {0x1p-30, 1 + 0x1p-52, 3}, {0x1p-29, 2 + 0x1p-51, 6 + 0x1p-50}));
  expect_error([] { (void)make_parallelogram({0, 0, 0}, {1, 2, 3}, {-2, -4, -6}); }, "parallel");
  expect_error([] { (void)make_parallelogram({0, inf, 0}, {1, 2, 3}, {1, 0, 0}); }, "parallelogram.origin");
  expect_error([] { (void)make_plane({0, 0, 0}, 1); }, "zero normal");
  expect_error([] { (void)make_plane({0, 0, 1}, nan); }, "plane.d");
  expect_error([] { (void)make_plane({0, 0, 1}, 0, PlaneFrame{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}); }, "parallel");
}

// Found by the libFuzzer targets (fuzz/targets): products of coordinates that overflow or
// underflow made the exact degeneracy tests wrong (collinear vertices and singular matrices
// accepted, then a division by zero in the exact tier); a polyhedron with subnormal planes
// was called a miss by certified's stage 1.
TEST(BadInput, ProductsOutsideTheExactRangeAreRefused) {
  expect_error([] { (void)make_triangle({0, 0, 0}, {0x1p600, 0x1p600, 0x1p600}, {0x1p601, 0x1p601, 0x1p601}); },
               "triangle.vertices: products of the edge coordinates overflow");
  expect_error([] { (void)make_parallelogram({0, 0, 0}, {0x1p600, 0x1p600, 0}, {0x1p601, 0x1p601, 0}); },
               "parallelogram.u: products");
  expect_error([] { (void)make_triangle({0, 0, 0}, {0x1p-600, 0, 0}, {0, 0x1p-600, 0}); }, "underflow");
  expect_error([] {
    (void)make_transform({0x1p600, 0x1p600, 0x1p600, 0, 0x1p600, 0x1p600, 0x1p600, 0, 0, 0x1p-200, 0x1p-100, 0, 0, 0, 0, 1});
  }, "transform: products of the matrix entries");
  expect_error([] { (void)make_polygon({{0, 0, 0}, {0x1p-600, 0, 0}, {0, 0x1p-600, 0}}); }, "polygon.vertices: products");
  // in range, the same shapes scaled are fine
  EXPECT_NO_THROW((void)make_triangle({0, 0, 0}, {0x1p400, 0, 0}, {0, 0x1p400, 0}));
  EXPECT_NO_THROW((void)make_transform({0x1p300, 0, 0, 0, 0, 0x1p300, 0, 0, 0, 0, 0x1p-300, 0, 0, 0, 0, 1}));
}

// Found by the libFuzzer planar target: a bounded quotient's error term divided by
// |b|·(|b| − eb), which overflows to ∞ for |b| ≥ 2^512 and made the bound 0; certified then
// called a hit at t = 2^-426 where exact misses (t is −2^-426).
TEST(BadInput, CertifiedTriangleWithHugeEdges) {
  const Object o = make_object("t", make_triangle({0, 0, 0}, {0x1p+2, 0, 0x1.d4d4d4d4dp+213},
                                                  {0x1.d4d4d4d4d4d4dp+213, 0x1.d4d4d4d4d4d4dp+213, 0x1.d4d4d4d4d4d4dp+213}));
  const Ray r{{1, 1, 4}, {0, 0x1.d4dp+213, -0x1.800000000004dp+1}};
  EXPECT_FALSE(intersect(o, r, Query{}, Tier::exact));
  EXPECT_FALSE(intersect(o, r, Query{}, Tier::certified));
  // (2^300 ± 2^200)/(2^600 ± 2^500) is 2^-300 within about 2^-399
  const Bounded q = Bounded{{0x1p300, 0}, 0x1p200} / Bounded{{0x1p600, 0}, 0x1p500};
  EXPECT_GE(q.err, 0x1p-400);
  EXPECT_TRUE(std::isfinite(q.err));
}

TEST(BadInput, SubnormalPlanesGoToExact) {
  const Object o = make_object("p", make_convex_polyhedron({{{0x1p-1040, 0, 0}, 0x1p-1060}}));
  const Ray r{{0, 0, 0}, {-0x1p-100, 0, 0}};
  const auto e = intersect(o, r, Query{}, Tier::exact);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->t, 0x1p80);
  const auto c = intersect(o, r, Query{}, Tier::certified);
  ASSERT_TRUE(c) << "certified must not call this a miss";
  EXPECT_EQ(c->t, e->t);
}

}  // namespace
}  // namespace raycert
