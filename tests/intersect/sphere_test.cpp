// Sphere: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The sphere about (1, −2, 1/2) of radius 7: the points centre + (±2, 3, ±6) and their cyclic
// permutations (2² + 3² + 6² = 7²), outward radial normals.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class SphereTiers : public ::testing::Test {};
TYPED_TEST_SUITE(SphereTiers, test::FourTiers);

TYPED_TEST(SphereTiers, KnownHitsAndMisses) {
  const Vec3d c{1, -2, 0.5};
  const Sphere s = make_sphere(c, 7);
  std::vector<test::SurfacePoint> pts;
  for (const auto& v : {Vec3d{2, 3, 6}, Vec3d{6, 2, 3}, Vec3d{3, 6, 2}})
    for (const double sx : {1.0, -1.0})
      for (const double sz : {1.0, -1.0}) {
        const Vec3d w{sx * v.x, v.y, sz * v.z};
        pts.push_back({c + w, w});
      }
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::enter}, 7017);
}

}  // namespace
}  // namespace raycert
