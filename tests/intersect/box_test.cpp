// Box: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The box [−1, 2] × [0, 1] × [−2, −1]: points inside each face, the face's normal outward.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class BoxTiers : public ::testing::Test {};
TYPED_TEST_SUITE(BoxTiers, test::FourTiers);

TYPED_TEST(BoxTiers, KnownHitsAndMisses) {
  const Box s = make_box({-1, 0, -2}, {2, 1, -1});
  std::vector<test::SurfacePoint> pts;
  for (const double a : {0.25, 0.5, 0.75})
    for (const double b : {0.125, 0.625}) {
      pts.push_back({{-1, a, -2 + b}, {-1, 0, 0}});
      pts.push_back({{2, a, -2 + b}, {1, 0, 0}});
      pts.push_back({{-1 + 3 * b, 0, -2 + a}, {0, -1, 0}});
      pts.push_back({{-1 + 3 * b, 1, -2 + a}, {0, 1, 0}});
      pts.push_back({{-1 + 3 * a, b, -2}, {0, 0, -1}});
      pts.push_back({{-1 + 3 * a, b, -1}, {0, 0, 1}});
    }
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{2, EventKind::enter}, 6017);
}

}  // namespace
}  // namespace raycert
