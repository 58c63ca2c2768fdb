// ParallelPlanes: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The planes z = 1, −1/2, −2 (normal (0,0,1), offsets −1, 1/2, 2): a ray from above
// meets z = 1 first, a ray from below z = −2 first.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class ParallelPlanesTiers : public ::testing::Test {};
TYPED_TEST_SUITE(ParallelPlanesTiers, test::FourTiers);

TYPED_TEST(ParallelPlanesTiers, KnownHitsAndMisses) {
  const ParallelPlanes s = make_parallel_planes({0, 0, 1}, {-1, 0.5, 2});
  std::vector<test::SurfacePoint> pts;
  for (const double x : {-1.5, 0.0, 0.25, 3.0})
    for (const double y : {-2.0, 0.5, 1.75}) {
      pts.push_back({{x, y, 1}, {0, 0, 1}});
      pts.push_back({{x, y, -2}, {0, 0, -1}});
    }
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{3, EventKind::cross}, 4017);
}

}  // namespace
}  // namespace raycert
