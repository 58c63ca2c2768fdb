// ConvexPolyhedron: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The octahedron |x| + |y| + |z| ≤ 2 as eight half-spaces (±1, ±1, ±1)·X − 2 ≤ 0:
// points inside each face, the face's normal outward.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class ConvexPolyhedronTiers : public ::testing::Test {};
TYPED_TEST_SUITE(ConvexPolyhedronTiers, test::FourTiers);

TYPED_TEST(ConvexPolyhedronTiers, KnownHitsAndMisses) {
  std::vector<HalfSpace> hs;
  std::vector<test::SurfacePoint> pts;
  for (const double sx : {1.0, -1.0})
    for (const double sy : {1.0, -1.0})
      for (const double sz : {1.0, -1.0}) {
        const Vec3d n{sx, sy, sz};
        hs.push_back({n, -2});
        for (const auto& w : {Vec3d{0.5, 0.5, 1}, Vec3d{1, 0.5, 0.5}, Vec3d{0.25, 0.75, 1}})
          pts.push_back({{sx * w.x, sy * w.y, sz * w.z}, n});
      }
  const ConvexPolyhedron s = make_convex_polyhedron(hs);
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::enter}, 5017);
}

}  // namespace
}  // namespace raycert
