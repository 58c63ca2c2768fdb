// The CGAL peers of raycert costs (exact/raycert/exact/peers.h): what a CGAL user gets,
// against answers worked out by hand.
#include "raycert/exact/peers.h"
#include "raycert/scene/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace raycert {
namespace {

using peers::Cgal;

class Peers : public ::testing::TestWithParam<Cgal> {};

TEST_P(Peers, TrianglePlaneAndBoxHitsAndMisses) {
  const Cgal k = GetParam();
  const Object tri = make_object("t", Shape(make_triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0})));
  const Object pl = make_object("p", Shape(make_plane({0, 0, 1}, -3)));
  const Object box = make_object("b", Shape(make_box({-1, -1, -1}, {1, 1, 1})));
  const Ray down{{1, 1, 4}, {0, 0, -2}, 0, INFINITY};
  ASSERT_TRUE(peers::first_hit(k, tri, down));
  EXPECT_EQ(peers::first_hit(k, tri, down)->t, 2);
  EXPECT_FALSE(peers::first_hit(k, tri, Ray{{5, 5, 4}, {0, 0, -2}, 0, INFINITY}));
  EXPECT_EQ(peers::first_hit(k, pl, down)->t, 0.5);
  // a box from outside: the entry; from inside: the exit
  EXPECT_EQ(peers::first_hit(k, box, Ray{{-3, 0, 0}, {1, 0, 0}, 0, INFINITY})->t, 2);
  EXPECT_EQ(peers::first_hit(k, box, Ray{{0, 0, 0}, {1, 0, 0}, 0, INFINITY})->t, 1);
  // from inside with tmax before the exit: no boundary point in range, a miss
  EXPECT_FALSE(peers::first_hit(k, box, Ray{{0, 0, 0}, {1, 0, 0}, 0, 0.5}));
  // tmin: the hit after it, t measured from the origin
  EXPECT_EQ(peers::first_hit(k, box, Ray{{-3, 0, 0}, {1, 0, 0}, 1, INFINITY})->t, 2);
  EXPECT_FALSE(peers::first_hit(k, box, Ray{{-3, 0, 0}, {1, 0, 0}, 0, 1.5}));
  // transformed objects are not the peers'
  Object moved = tri;
  moved.transform = make_transform(std::array<double, 16>{1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  EXPECT_FALSE(peers::supports(moved));
  EXPECT_TRUE(peers::supports(box));
}

TEST_P(Peers, AStartBeyondTheDoublesIsAnErrorNotACrash) {
  const Object tri = make_object("t", Shape(make_triangle({0, 0, 0}, {4, 0, 0}, {0, 4, 0})));
  // O + tmin·d is beyond the doubles (−1e600): GMP would abort on Epick's infinity, and
  // no double can hold Epeck's exact start either
  const Ray far{{1, 1, 4}, {0, 0, -1e300}, 1e300, INFINITY};
  EXPECT_THROW((void)peers::first_hit(GetParam(), tri, far), std::domain_error);
}

INSTANTIATE_TEST_SUITE_P(Cgal, Peers, ::testing::Values(Cgal::epick, Cgal::epeck));

}  // namespace
}  // namespace raycert
