// The ray sets of fuzz/raycert/sets/polyhedral_sets.h hold what their names promise:
// seeded (the same seed gives the same rays), the polyhedra have 8–14 faces, uniform rays
// hit about half the time, near-parallel rays are nearly parallel to some face, and in
// through-features every ray meets the shape exactly at its target, t = 1 (exact tier),
// the rays from inside a solid leaving there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "raycert/exact/trace.h"
#include "raycert/sets/polyhedral_sets.h"

namespace raycert {
namespace {

using sets::Solid;

bool same_bits(const Ray& a, const Ray& b) {
  for (int i = 0; i < 3; ++i)
    if (std::signbit(a.origin[i]) != std::signbit(b.origin[i]) || a.origin[i] != b.origin[i] ||
        a.dir[i] != b.dir[i])
      return false;
  return a.tmin == b.tmin && a.tmax == b.tmax;
}

TEST(PolyhedralSets, SeededAndSized) {
  for (Solid k : sets::all_solids)
    for (const auto& named : sets::hard_object_sets()) {
      const sets::ObjectSet a = named.make(k, 5, 100), b = named.make(k, 5, 100);
      if (named.name == "through-features" && !sets::has_features(k)) {
        EXPECT_TRUE(a.items.empty());
        continue;
      }
      ASSERT_EQ(a.items.size(), 100u) << sets::solid_name(k) << " " << named.name;
      ASSERT_EQ(a.objects.size(), b.objects.size());
      for (std::size_t i = 0; i < a.items.size(); ++i) {
        EXPECT_EQ(a.items[i].object, b.items[i].object);
        EXPECT_TRUE(same_bits(a.items[i].ray, b.items[i].ray)) << sets::solid_name(k) << " " << named.name << " " << i;
        EXPECT_LT(a.items[i].object, a.objects.size());
      }
    }
}

TEST(PolyhedralSets, PolyhedraHaveEightToFourteenFaces) {
  const sets::ObjectSet s = sets::uniform(Solid::convex_polyhedron, 3, 64 * sets::rays_per_shape);
  for (const Object& o : s.objects) {
    const auto& p = std::get<ConvexPolyhedron>(o.shape);
    EXPECT_GE(p.planes.size(), 8u);
    EXPECT_LE(p.planes.size(), 14u);
  }
}

TEST(PolyhedralSets, UniformHitsSometimesAndMissesSometimes) {
  for (Solid k : sets::all_solids) {
    const sets::ObjectSet s = sets::uniform(k, 4, 2000);
    long hits = 0;
    for (const auto& it : s.items) hits += intersect(s.objects[it.object], it.ray, Query{}, Tier::exact).has_value();
    EXPECT_GT(hits, 2000 / 10) << sets::solid_name(k);
    EXPECT_LT(hits, 2000 * 9 / 10) << sets::solid_name(k);
    RecordProperty(sets::solid_name(k), std::to_string(hits));
    std::printf("uniform %s: %ld of 2000 hit\n", sets::solid_name(k), hits);
  }
}

TEST(PolyhedralSets, ThroughFeaturesMeetTheirTargetAtTOne) {
  for (Solid k : sets::all_solids) {
    if (!sets::has_features(k)) continue;
    const sets::ObjectSet s = sets::through_features(k, 6, 800);
    long from_inside = 0;
    for (std::size_t i = 0; i < s.items.size(); ++i) {
      const auto& it = s.items[i];
      const Object& o = s.objects[it.object];
      // the target, origin + dir, is on the shape: a ray stopping there hits, at t ≤ 1
      Ray upto = it.ray;
      upto.tmax = 1;
      const auto h = intersect(o, upto, Query{}, Tier::exact);
      ASSERT_TRUE(h) << sets::solid_name(k) << " ray " << i;
      EXPECT_LE(h->t, 1.0);
      // from inside a solid (the origin strictly inside): the first hit is the exit at 1
      if (k != Solid::polygon) {
        Ray from_origin = it.ray;
        from_origin.tmin = from_origin.tmax = 0;
        Crossings x = crossings(o, from_origin, Query{Mode::all, out::t}, Tier::exact);
        if (x.inside_at_tmin && x.events.empty()) {
          ++from_inside;
          EXPECT_EQ(h->t, 1.0) << sets::solid_name(k) << " ray " << i;
        }
      } else if (!h->degenerate) {
        EXPECT_EQ(h->t, 1.0) << "a plane is met once unless the ray lies in it; ray " << i;
      }
    }
    if (k != Solid::polygon) {
      EXPECT_GE(from_inside, 800 / 4) << sets::solid_name(k);
    }
  }
}

TEST(PolyhedralSets, NearParallelIsNearlyParallelToAFace) {
  // the ray is within 10^-3 rad of some plane of the shape: for a family of planes,
  // |n·p1| / (|n| |p1|) ≤ sin(10^-3)
  const sets::ObjectSet s = sets::near_parallel(Solid::parallel_planes, 8, 500);
  for (const auto& it : s.items) {
    const auto& p = std::get<ParallelPlanes>(s.objects[it.object].shape);
    const double c = std::abs(dot(p.normal, it.ray.dir)) /
                     std::sqrt(dot(p.normal, p.normal) * dot(it.ray.dir, it.ray.dir));
    EXPECT_LE(c, 1.0001e-3);
  }
}

}  // namespace
}  // namespace raycert
