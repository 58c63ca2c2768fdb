// Cylinder: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The unit cylinder cut to −1 ≤ z ≤ 2: side points (±1, 0, z), (0, ±1, z) and cap
// points, outward normals.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class CylinderTiers : public ::testing::Test {};
TYPED_TEST_SUITE(CylinderTiers, test::FourTiers);

TYPED_TEST(CylinderTiers, KnownHitsAndMisses) {
  const Cylinder s = make_cylinder(-1, 2);
  std::vector<test::SurfacePoint> pts;
  for (const double z : {-0.75, 0.0, 0.5, 1.875}) {
    pts.push_back({{1, 0, z}, {1, 0, 0}});
    pts.push_back({{-1, 0, z}, {-1, 0, 0}});
    pts.push_back({{0, 1, z}, {0, 1, 0}});
    pts.push_back({{0, -1, z}, {0, -1, 0}});
  }
  for (const auto& xy : {Vec3d{0.25, 0.5, 0}, Vec3d{-0.5, -0.5, 0}, Vec3d{0, 0, 0}}) {
    pts.push_back({{xy.x, xy.y, 2}, {0, 0, 1}});
    pts.push_back({{xy.x, xy.y, -1}, {0, 0, -1}});
  }
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::enter}, 8017);
}

}  // namespace
}  // namespace raycert
