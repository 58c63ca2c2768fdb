// Box: one typed test over the four tiers (four_tiers.h) on rays whose first hit, or
// miss, is known exactly beforehand.
// The box [−1, 2] × [0, 1] × [−2, −1]: points inside each face, the face's normal outward.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/compare.h"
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

// robust's box clip (robust_clip_box) is the general polyhedron clip of the box's six
// planes, face by face: the same hit, t, bound, prim and normal on random rays, rays
// parallel to faces (inside, outside, lying in a face) and rays through edges and corners.
TEST(RobustBox, IsThePolyhedronOfItsPlanesBitForBit) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pos(-4, 4), dir(-1, 1);
  std::uniform_int_distribution<int> pick(0, 5), grid(-4, 4);
  long hits = 0, parallel = 0, on_face = 0;
  const Query q{Mode::first, out::t | out::point | out::normal};
  for (int n = 0; n < 20000; ++n) {
    const Box b = make_box({-1 + 0.25 * grid(rng) / 4, -0.5, -2}, {2, 1 + 0.125 * grid(rng), -1});
    Ray r{{pos(rng), pos(rng), pos(rng)}, {dir(rng), dir(rng), dir(rng)}};
    const int kind = pick(rng);
    if (kind == 1) r.dir[n % 3] = 0;                                  // parallel to two faces
    if (kind == 2) r.dir[n % 3] = 0, r.origin[n % 3] = b.max[n % 3];  // lying in a face's plane
    if (kind == 3) r.origin = b.max + Vec3d{0, 0, 0}, r.origin[n % 3] += 1, r.dir = b.min - r.origin;  // at a corner
    if (kind == 4) r.tmin = dir(rng), r.tmax = 2 + pos(rng);
    long pb = -7, pp = -7;
    const auto hb = robust::intersect(b, r, q, &pb);
    const auto hp = robust::intersect(b.planes, r, q, &pp);
    ASSERT_TRUE(test::same_hit(hb, hp, q.outputs)) << test::describe(r);
    if (!hb) continue;
    ++hits;
    parallel += r.dir.x == 0 || r.dir.y == 0 || r.dir.z == 0;
    on_face += hb->degenerate;
    EXPECT_EQ(pb, pp);
    EXPECT_EQ(hb->t_err, hp->t_err);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(hb->normal[i], hp->normal[i]);
  }
  EXPECT_GT(hits, 2000);
  EXPECT_GT(parallel, 100);
  EXPECT_GT(on_face, 10);
}

}  // namespace
}  // namespace raycert
