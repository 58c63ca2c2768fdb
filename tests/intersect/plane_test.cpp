// Plane: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The plane x + 2y + 2z = 3 (a surface: either side is "outward").
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class PlaneTiers : public ::testing::Test {};
TYPED_TEST_SUITE(PlaneTiers, test::FourTiers);

TYPED_TEST(PlaneTiers, KnownHitsAndMisses) {
  const Plane s = make_plane({1, 2, 2}, -3);
  std::vector<test::SurfacePoint> pts;
  for (const Vec3d p : {Vec3d{1, 0.5, 0.5}, Vec3d{3, 0, 0}, Vec3d{1, 1, 0}, Vec3d{-1, 2, 0}})
    for (const double side : {1.0, -1.0}) pts.push_back({p, side * Vec3d{1, 2, 2}});
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{1, EventKind::cross}, 1017);
}

}  // namespace
}  // namespace raycert
