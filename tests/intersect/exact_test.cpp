// The exact tier's conventions, and agreement with CGAL's own ray–triangle predicate.
#include <gtest/gtest.h>

#include "../support/random.h"
#include "raycert/exact/exact.h"
#include "raycert/sets/planar_sets.h"

namespace raycert {
namespace {

const Query all_outputs{Mode::first, out::t | out::point | out::normal | out::uv};

TEST(Exact, RayLyingInTriangleHitsAtFirstPointOfOverlap) {
  const Triangle tri = make_triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0});
  // along y = 1 in the plane z = 0, from x = −3: enters at x = 0, t = 3/2
  auto h = exact::intersect_exact(tri, Ray{{-3, 1, 0}, {2, 0, 0}}, all_outputs);
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->hit.degenerate);
  EXPECT_EQ(h->t, mpq_class(3, 2));
  EXPECT_EQ(h->hit.point.x, 0.0);
  // starting inside: the overlap begins at tmin
  auto inside = exact::intersect_exact(tri, Ray{{1, 1, 0}, {1, 1, 0}, 0.25, 10}, all_outputs);
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->t, mpq_class(1, 4));
  // in the plane but passing beside the triangle
  EXPECT_FALSE(exact::intersect_exact(tri, Ray{{-3, 5, 0}, {2, 0, 0}}, all_outputs));
  // parallel to the plane, above it
  EXPECT_FALSE(exact::intersect_exact(tri, Ray{{-3, 1, 1}, {2, 0, 0}}, all_outputs));
}

TEST(Exact, EdgesAndVerticesHitAndAreFlagged) {
  const Triangle tri = make_triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0});
  auto edge = exact::intersect_exact(tri, Ray{{2, 2, 3}, {0, 0, -1}}, all_outputs);  // on the hypotenuse
  ASSERT_TRUE(edge);
  EXPECT_TRUE(edge->hit.boundary);
  EXPECT_FALSE(edge->hit.degenerate);
  auto vertex = exact::intersect_exact(tri, Ray{{4, 0, 3}, {0, 0, -1}}, all_outputs);
  ASSERT_TRUE(vertex);
  EXPECT_TRUE(vertex->hit.boundary);
  EXPECT_EQ(vertex->hit.u, 1.0);
  auto inner = exact::intersect_exact(tri, Ray{{1, 1, 3}, {0, 0, -1}}, all_outputs);
  ASSERT_TRUE(inner);
  EXPECT_FALSE(inner->hit.boundary);
  EXPECT_FALSE(exact::intersect_exact(tri, Ray{{2.0000000001, 2, 3}, {0, 0, -1}}, all_outputs));
}

TEST(Exact, PlaneTIsTheRoundedRational) {
  // t = 1/3 exactly: the nearest double, not the truncated one
  const Plane p = make_plane({3, 0, 0}, -1);
  auto h = exact::intersect_exact(p, Ray{{0, 0, 0}, {1, 0, 0}}, all_outputs);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->t, mpq_class(1, 3));
  EXPECT_EQ(h->hit.t, 0x1.5555555555555p-2);
  EXPECT_EQ(h->hit.normal.x, 1.0);
  // the double 1.0/3 is not 1/3: a ray along y at x = 1.0/3 is parallel to the plane 3x = 1
  // and off it, so it misses; the same ray lies in the plane through the double 1.0/3
  // itself (x − 1.0/3 = 0) and hits there at tmin, flagged
  EXPECT_FALSE(exact::intersect_exact(p, Ray{{1.0 / 3, 0, 0}, {0, 1, 0}, 0.5, 2}, all_outputs));
  auto through = exact::intersect_exact(make_plane({1, 0, 0}, -(1.0 / 3)), Ray{{1.0 / 3, 0, 0}, {0, 1, 0}, 0.5, 2},
                                        all_outputs);
  ASSERT_TRUE(through);
  EXPECT_TRUE(through->hit.degenerate);
  EXPECT_EQ(through->hit.t, 0.5);
  auto in2 = exact::intersect_exact(make_plane({1, 0, 0}, -2), Ray{{2, 0, 0}, {0, 1, 0}, 0.5, 2}, all_outputs);
  ASSERT_TRUE(in2);
  EXPECT_TRUE(in2->hit.degenerate);
  EXPECT_EQ(in2->hit.t, 0.5);
}

// CGAL's do_intersect(Ray_3, Triangle_3) is an independent implementation of the same
// predicate; on uniform rays and on rays through the edges of a surface it must agree.
TEST(Exact, AgreesWithCgalRayTrianglePredicate) {
  int hits = 0;
  for (const auto& c : sets::uniform(sets::Kind::triangle, 5, 3000)) {
    const auto& tri = std::get<Triangle>(c.shape);
    const bool ours = exact::intersect_exact(tri, c.ray, Query{}).has_value();
    ASSERT_EQ(ours, exact::cgal_ray_meets_triangle(tri, c.ray));
    hits += ours;
  }
  EXPECT_GT(hits, 500);
  const auto tris = sets::cube_surface(2);
  for (const Ray& r : sets::rays_from_inside(2, 6, 300))
    for (const Triangle& t : tris) ASSERT_EQ(exact::intersect_exact(t, r, Query{}).has_value(), exact::cgal_ray_meets_triangle(t, r));
}

}  // namespace
}  // namespace raycert
