// Surface of revolution: the typed test over the four tiers on a capsule (the convex profile
// (0, −1), (3/2, −1), (3/2, 1), (0, 1): dyadic points at s = 1/4, 1/2, 3/4 and the poles, with
// their normals), hard cases known by hand (the axis through both poles, a silhouette, a
// horizontal ray, a vase's cusp joint and rim, a ray lying in a cylinder piece), and every ray
// of its fuzz sets (certified against exact).
#include <gtest/gtest.h>

#include <vector>

#include "../support/compare.h"
#include "four_tiers.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/polynomial_sets.h"

namespace raycert {
namespace {

SurfaceOfRevolution capsule() { return make_surface_of_revolution({{0, -1}, {1.5, -1}, {1.5, 1}, {0, 1}}); }

template <class T>
class RevolutionTiers : public ::testing::Test {};
TYPED_TEST_SUITE(RevolutionTiers, test::FourTiers);

TYPED_TEST(RevolutionTiers, KnownHitsAndMissesOnACapsule) {
  // (r, z) and the profile's outward normal (z', −r') at s = 1/4, 1/2, 3/4 (revolution.h)
  const double prof[][4] = {{0.84375, -0.6875, 2.25, -2.25}, {1.125, 0, 3, 0}, {0.84375, 0.6875, 2.25, 2.25}};
  std::vector<test::SurfacePoint> pts;
  for (const auto& q : prof)
    for (const Vec3d& e : {Vec3d{1, 0, 0}, Vec3d{-1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, -1, 0}})
      pts.push_back({{q[0] * e.x, q[0] * e.y, q[1]}, {q[2] * e.x, q[2] * e.y, q[3]}});
  pts.push_back({{0, 0, 1}, {0, 0, 1}});
  pts.push_back({{0, 0, -1}, {0, 0, -1}});
  test::expect_known_rays<TypeParam>(capsule(), pts, test::AllEvents{2, EventKind::cross}, 9301, 120);
}

const Query first_tp{Mode::first, out::t | out::point}, all_t{Mode::all, out::t};

// exact and certified: exactly these events (t and kind) and this first hit
void expect_events(const Object& o, const Ray& r, const std::vector<double>& t, const std::vector<EventKind>& kind,
                   bool degenerate = false) {
  for (const Tier tier : {Tier::exact, Tier::certified}) {
    SCOPED_TRACE(tier_name(tier));
    const Crossings x = crossings(o, r, all_t, tier);
    ASSERT_EQ(x.events.size(), t.size()) << test::describe(r);
    for (std::size_t k = 0; k < t.size(); ++k) {
      EXPECT_EQ(x.events[k].hit.t, t[k]) << k << " " << test::describe(r);
      EXPECT_EQ(int(x.events[k].kind), int(kind[k])) << k << " " << test::describe(r);
    }
    const auto h = intersect(o, r, first_tp, tier);
    ASSERT_EQ(bool(h), !t.empty());
    if (h) {
      EXPECT_EQ(h->t, t[0]);
      EXPECT_EQ(h->degenerate, degenerate);
    }
  }
}

TEST(RevolutionHardCases, AxisSilhouetteHorizontal) {
  const Object o = make_object("c", capsule());
  const EventKind X = EventKind::cross, T = EventKind::touch;
  // down the axis through both poles (K* has a double root at each: one crossing each)
  expect_events(o, Ray{{0, 0, 5}, {0, 0, -1}}, {4, 6}, {X, X});
  // along x at the height of the widest circle r = 9/8, through the centre (a horizontal ray)
  expect_events(o, Ray{{-5, 0, 0}, {1, 0, 0}}, {3.875, 6.125}, {X, X});
  // tangent to that circle (the silhouette, horizontally)
  expect_events(o, Ray{{-5, 1.125, 0}, {1, 0, 0}}, {5}, {T});
  // along the meridian at s = 1/4 tangentially: (r, z) = (27/32, −11/16), tangent (9/4, 9/4)
  expect_events(o, Ray{{0.84375 - 4.5, 0, -0.6875 - 4.5}, {2.25, 0, 2.25}}, {2}, {T});
}

TEST(RevolutionHardCases, CuspJointRimAndARayInTheSurface) {
  // a vase: a flat bottom (0, 0) → (1, 0), then a wall (1, 0), (1/2, 1), (1/2, 2), (1, 3) meeting it
  // at a cusp; and a cylinder piece r = 1, z ∈ [0, 3]
  const Object vase = make_object("v", make_surface_of_revolution({{0, 0}, {0.5, 0}, {1, 0}, {1, 0}, {0.5, 1}, {0.5, 2}, {1, 3}}));
  const EventKind X = EventKind::cross;
  // down at r = 1: the rim (1, 3) at t = 2 (the profile's end) and the cusp joint (1, 0) at t = 5,
  // met once though both pieces hold it — a touch: above it the wall lies inside r = 1, below
  // it the bottom, so the ray grazes the cusp's edge (the joint rule, not K*'s multiplicities)
  expect_events(vase, Ray{{1, 0, 5}, {0, 0, -1}}, {2, 5}, {X, EventKind::touch});
  // through the cusp edge from below and outside, diagonally: it crosses there (and leaves
  // through the far wall later)
  for (const Tier tier : {Tier::exact, Tier::certified}) {
    const Crossings x = crossings(vase, Ray{{2, 0, -1}, {-0.5, 0, 0.5}}, all_t, tier);
    ASSERT_EQ(x.events.size(), 2u) << tier_name(tier);
    EXPECT_EQ(x.events[0].hit.t, 2) << tier_name(tier);
    EXPECT_EQ(int(x.events[0].kind), int(X)) << tier_name(tier);
  }
  // down the axis: the flat bottom's centre (a pole of the first piece)
  expect_events(vase, Ray{{0, 0, 5}, {0, 0, -1}}, {5}, {X});
  const Object can = make_object("c", make_surface_of_revolution({{1, 0}, {1, 1}, {1, 2}, {1, 3}}));
  // a ray lying in the cylinder piece: degenerate, at the first t of the overlap (z = 3 → t = 2)
  expect_events(can, Ray{{1, 0, 5}, {0, 0, -1}}, {2}, {EventKind::touch}, true);
}

TEST(RevolutionSets, CertifiedEqualsExactOnEveryGenerator) {
  long compared = 0, robust_checked = 0;
  for (const sets::PolyKind k : {sets::PolyKind::capsule, sets::PolyKind::vase}) {
    SCOPED_TRACE(sets::poly_kind_name(k));
    for (const auto& g : sets::poly_sets()) {
      if (!g.applies(k)) continue;
      SCOPED_TRACE(g.name);
      const sets::ObjectSet s = g.make(k, 79, 100);
      for (const auto& item : s.items) {
        const Object& o = s.objects[item.object];
        const auto e = intersect(o, item.ray, first_tp, Tier::exact);
        const auto c = intersect(o, item.ray, first_tp, Tier::certified);
        ASSERT_TRUE(test::same_hit(c, e, first_tp.outputs)) << test::describe(item.ray);
        const Crossings xe = crossings(o, item.ray, all_t, Tier::exact), xc = crossings(o, item.ray, all_t, Tier::certified);
        ASSERT_EQ(xe.events.size(), xc.events.size()) << test::describe(item.ray);
        for (std::size_t j = 0; j < xe.events.size(); ++j) {
          EXPECT_EQ(xe.events[j].hit.t, xc.events[j].hit.t) << test::describe(item.ray);
          EXPECT_EQ(int(xe.events[j].kind), int(xc.events[j].kind)) << test::describe(item.ray);
        }
        ++compared;
        const auto rb = intersect(o, item.ray, first_tp, Tier::robust);
        if (rb && e && !e->tangent && !e->degenerate && std::abs(rb->t - e->t) < 0.5 * std::abs(e->t) + 1) {
          EXPECT_LE(std::abs(rb->t - e->t), rb->t_err + 0.5 * (std::nextafter(std::abs(e->t), INFINITY) - std::abs(e->t)))
              << test::describe(item.ray);
          ++robust_checked;
        }
      }
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(robust_checked, 100);
}

}  // namespace
}  // namespace raycert
