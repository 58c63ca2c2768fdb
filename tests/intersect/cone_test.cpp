// Cone: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// One nappe of the unit cone, 0 ≤ z ≤ 2 (x² + y² ≤ z², convex): side points (3k, 4k, 5k)
// with the signs of x and y varied, and (±z, 0, z), outward normals (x, y, −z); points of
// the cap z = 2.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class ConeTiers : public ::testing::Test {};
TYPED_TEST_SUITE(ConeTiers, test::FourTiers);

TYPED_TEST(ConeTiers, KnownHitsAndMisses) {
  const Cone s = make_cone(0, 2);
  std::vector<test::SurfacePoint> pts;
  for (const double sx : {1.0, -1.0})
    for (const double sy : {1.0, -1.0}) {
      const Vec3d p{sx * 0.75, sy * 1.0, 1.25};
      pts.push_back({p, {p.x, p.y, -p.z}});
      const Vec3d q{sx * 1.5, 0, 1.5};
      pts.push_back({q, {q.x, 0, -q.z}});
    }
  for (const auto& xy : {Vec3d{1, 1, 0}, Vec3d{0.5, -1, 0}, Vec3d{-1.5, 0.25, 0}}) pts.push_back({{xy.x, xy.y, 2}, {0, 0, 1}});
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::enter}, 9017);
}

}  // namespace
}  // namespace raycert
