// Triangle: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The triangle (0,0,0), (4,0,0), (0,4,1): points of its interior by dyadic barycentric
// weights, both sides.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class TriangleTiers : public ::testing::Test {};
TYPED_TEST_SUITE(TriangleTiers, test::FourTiers);

TYPED_TEST(TriangleTiers, KnownHitsAndMisses) {
  const Vec3d v0{0, 0, 0}, v1{4, 0, 0}, v2{0, 4, 1};
  const Triangle s = make_triangle(v0, v1, v2);
  const Vec3d n = cross(v1 - v0, v2 - v0);
  std::vector<test::SurfacePoint> pts;
  for (const auto& w : {Vec3d{0.25, 0.25, 0.5}, Vec3d{0.5, 0.25, 0.25}, Vec3d{0.125, 0.5, 0.375}})
    for (const double side : {1.0, -1.0}) pts.push_back({w.y * v1 + w.z * v2, side * n});
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{1, EventKind::cross}, 2017);
}

}  // namespace
}  // namespace raycert
