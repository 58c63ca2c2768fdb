// Parallelogram: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The parallelogram at (1,1,0) spanned by (2,0,1) and (0,3,0): interior points at dyadic
// (a, b), both sides.
#include <gtest/gtest.h>

#include <vector>

#include "four_tiers.h"

namespace raycert {
namespace {

template <class T>
class ParallelogramTiers : public ::testing::Test {};
TYPED_TEST_SUITE(ParallelogramTiers, test::FourTiers);

TYPED_TEST(ParallelogramTiers, KnownHitsAndMisses) {
  const Vec3d o{1, 1, 0}, u{2, 0, 1}, v{0, 3, 0};
  const Parallelogram s = make_parallelogram(o, u, v);
  std::vector<test::SurfacePoint> pts;
  for (const double a : {0.25, 0.5, 0.75})
    for (const double b : {0.125, 0.5, 0.875})
      for (const double side : {1.0, -1.0}) pts.push_back({o + a * u + b * v, side * cross(u, v)});
  test::expect_known_rays<TypeParam>(s, pts, test::AllEvents{1, EventKind::cross}, 3017);
}

}  // namespace
}  // namespace raycert
