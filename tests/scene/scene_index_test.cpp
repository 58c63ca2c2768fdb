// The scene's BVH (scene/scene_index.h, scene/bounds.h): every object's world box holds the
// object (checked on exact hits), and tracing with the index gives what tracing every object
// gives, in every tier and mode, on scenes of spheres, boxes, transformed and unbounded
// objects and CSG.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "../support/random.h"
#include "raycert/exact/trace.h"
#include "raycert/scene/bounds.h"
#include "raycert/scene/scene_io.h"
#include "raycert/scene/scene_index.h"
#include "raycert/sets/csg_sets.h"

namespace raycert {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
std::string vec(const Vec3d& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

// n objects in [−50, 50]³: spheres, boxes, transformed cylinders and tori, a plane and a
// CSG object among them.
Scene mixed_scene(int n, std::uint64_t seed) {
  test::Rng rng(seed);
  std::string o;
  for (int i = 0; i < n; ++i) {
    const std::string id = "\"id\": \"o" + std::to_string(i) + "\"";
    const Vec3d c = rng.in_box(-50, 50);
    std::string obj;
    switch (i % 5) {
      case 0: obj = "{" + id + ", \"type\": \"sphere\", \"center\": " + vec(c) + ", \"radius\": " + num(rng.uniform(0.5, 3)) + "}"; break;
      case 1: {
        const Vec3d h = rng.in_box(0.2, 3);
        obj = "{" + id + ", \"type\": \"box\", \"min\": " + vec(c - h) + ", \"max\": " + vec(c + h) + "}";
        break;
      }
      case 2:
        obj = "{" + id + ", \"type\": \"cylinder\", \"zmin\": -2, \"zmax\": 2, \"transform\": [" + num(rng.uniform(0.5, 2)) +
              ", 0.3, 0, " + num(c.x) + ", 0, 1, 0.2, " + num(c.y) + ", 0.1, 0, 1, " + num(c.z) + ", 0, 0, 0, 1]}";
        break;
      case 3:
        obj = "{" + id + ", \"type\": \"torus\", \"major\": 2, \"minor\": 0.5, \"transform\": [1, 0, 0, " + num(c.x) +
              ", 0, 0, 1, " + num(c.y) + ", 0, -1, 0, " + num(c.z) + ", 0, 0, 0, 1]}";
        break;
      default:
        obj = "{" + id + ", \"type\": \"csg\", \"op\": \"difference\", \"children\": [{\"id\": \"o" + std::to_string(i) +
              "a\", \"type\": \"box\", \"min\": " + vec(c - Vec3d{2, 2, 2}) + ", \"max\": " + vec(c + Vec3d{2, 2, 2}) +
              "}, {\"id\": \"o" + std::to_string(i) + "b\", \"type\": \"sphere\", \"center\": " + vec(c + Vec3d{2, 2, 2}) +
              ", \"radius\": 2}]}";
    }
    o += (i ? ", " : "") + obj;
  }
  o += R"(, {"id": "floor", "type": "plane", "normal": [0, 0, 1], "d": 60})";
  std::istringstream in("{\"raycert_scene\": 1, \"objects\": [" + o + "]}");
  return read_scene(in, "mixed.json");
}

Ray random_ray(test::Rng& rng) {
  const Vec3d a = rng.in_box(-80, 80), b = rng.in_box(-50, 50);
  return Ray{a, b - a, 0, INFINITY};
}

TEST(SceneIndex, EveryExactHitLiesInItsObjectsBox) {
  Scene s = mixed_scene(100, 5);
  s.index = nullptr;  // every object asked, so a box too small would show
  test::Rng rng(6);
  int checked = 0;
  for (int k = 0; k < 1200; ++k) {
    const Ray r = random_ray(rng);
    const auto ev = trace_all(s, r, Query{Mode::all, out::t | out::point}, Tier::exact);
    for (const auto& e : ev.events) {
      const auto b = world_bounds(s.objects[e.object]);
      if (!b) continue;
      ++checked;
      for (int i = 0; i < 3; ++i) {
        // the rounded point may sit half an ulp outside a box face it lies on
        EXPECT_GE(std::nextafter(e.hit.point[i], INFINITY), b->lo[i]) << s.objects[e.object].id;
        EXPECT_LE(std::nextafter(e.hit.point[i], -INFINITY), b->hi[i]) << s.objects[e.object].id;
      }
    }
  }
  EXPECT_GT(checked, 250);
}

TEST(SceneIndex, IndexedTracingEqualsTracingEveryObject) {
  const Scene indexed = mixed_scene(150, 7);
  ASSERT_TRUE(indexed.index);
  EXPECT_EQ(indexed.index->unbounded.size(), 1u);  // the plane
  Scene linear = indexed;
  linear.index = nullptr;
  test::Rng rng(8);
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    const Ray r = random_ray(rng);
    for (Tier tier : all_tiers) {
      if (tier == Tier::exact && k % 4 != 0) continue;
      const Query q{Mode::first, out::t | out::point | out::normal};
      const auto a = trace_first(indexed, r, q, tier), b = trace_first(linear, r, q, tier);
      ASSERT_EQ(a.has_value(), b.has_value()) << tier_name(tier) << " ray " << k;
      if (a) {
        ++hits;
        EXPECT_EQ(a->object, b->object) << tier_name(tier) << " ray " << k;
        EXPECT_EQ(a->hit.t, b->hit.t) << tier_name(tier) << " ray " << k;
        EXPECT_EQ(a->hit.normal, b->hit.normal) << tier_name(tier) << " ray " << k;
      }
      EXPECT_EQ(trace_first(indexed, r, Query{Mode::any, 0}, tier).has_value(), b.has_value()) << tier_name(tier);
      if (k % 3 == 0) {
        const auto ea = trace_all(indexed, r, Query{Mode::all, out::t}, tier);
        const auto eb = trace_all(linear, r, Query{Mode::all, out::t}, tier);
        EXPECT_EQ(ea.inside_at_tmin, eb.inside_at_tmin) << tier_name(tier) << " ray " << k;
        ASSERT_EQ(ea.events.size(), eb.events.size()) << tier_name(tier) << " ray " << k;
        for (std::size_t e = 0; e < ea.events.size(); ++e) {
          EXPECT_EQ(ea.events[e].object, eb.events[e].object);
          EXPECT_EQ(ea.events[e].hit.t, eb.events[e].hit.t);
        }
      }
    }
  }
  EXPECT_GT(hits, 300);
}

// Bounds hold the object and are tight for the simple solids.
TEST(SceneIndex, BoundsOfPrimitives) {
  const Scene s = mixed_scene(10, 9);
  const auto sphere = world_bounds(s.objects[0]);
  ASSERT_TRUE(sphere);
  EXPECT_FALSE(world_bounds(s.objects.back()));  // the plane
  const Object drilled = sets::csg_object(sets::CsgKind::drilled);
  const auto d = world_bounds(drilled);  // the union of the block and the sphere at (4, 4, 4)
  ASSERT_TRUE(d);
  EXPECT_EQ(d->lo.x, -4);
  EXPECT_GE(d->hi.x, 5.5);
  EXPECT_LT(d->hi.x, 5.5 + 1e-12);
}

}  // namespace
}  // namespace raycert
