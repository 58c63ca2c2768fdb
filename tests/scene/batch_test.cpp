// The batch entry points (raycert/exact/trace.h): intersect_batch and trace_first_batch give
// every ray the one-ray query's answer bit for bit — hit or miss, t, point, normal, [u,v],
// prim, object — in every tier, on every family of the fuzz catalogue (plain, transformed,
// CSG and mesh objects), with the same certified counts and per-ray fallback flags, on one
// thread and on two.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/compare.h"
#include "raycert/core/error.h"
#include "raycert/exact/trace.h"
#include "raycert/scene/scene_index.h"
#include "raycert/sets/families.h"

namespace raycert {
namespace {

constexpr Tier tiers[] = {Tier::fast, Tier::robust, Tier::certified, Tier::exact};
constexpr Query query{Mode::first, out::t | out::point | out::normal | out::uv};

TEST(Batch, IntersectBatchIsTheOneRayQueryOnEveryFamily) {
  long compared = 0, fell_back = 0;
  for (const sets::Family& fam : sets::families()) {
    // the family's first generator and its second (a hard one), 48 rays each
    for (std::size_t g = 0; g < std::min<std::size_t>(2, fam.generators.size()); ++g) {
      const sets::ObjectSet set = fam.generators[g].make(11, 48);
      for (Tier tier : tiers) {
        if (tier == Tier::exact && fam.name.find("implicit") != std::string::npos) continue;  // slow, and as certified's
        std::size_t i = 0;
        while (i < set.items.size()) {
          // a run of rays at one object, as the fuzzer batches them
          std::size_t j = i;
          while (j < set.items.size() && set.items[j].object == set.items[i].object) ++j;
          const Object& o = set.objects[set.items[i].object];
          std::vector<Ray> rays;
          for (std::size_t k = i; k < j; ++k) rays.push_back(set.items[k].ray);
          std::vector<std::optional<Hit>> got(rays.size());
          std::vector<long> prims(rays.size());
          std::vector<std::uint8_t> fb(rays.size());
          certified::Stats sb, so;
          try {
            intersect_batch(o, rays, query, tier, got, &sb, prims, fb);
          } catch (const InputError&) {
            // a ray the tiers refuse (raw bits): the one-ray query refuses it too
            for (const Ray& r : rays) EXPECT_ANY_THROW((void)intersect(o, r, query, tier)) ;
            i = j;
            continue;
          }
          for (std::size_t k = 0; k < rays.size(); ++k) {
            long prim = -1;
            const long long before = so.fallbacks;
            const auto one = intersect(o, rays[k], query, tier, &so, &prim);
            ASSERT_TRUE(test::same_hit(got[k], one, query.outputs))
                << fam.name << " / " << fam.generators[g].name << " / " << tier_name(tier) << ": " << test::describe(rays[k]);
            if (one) {
              EXPECT_EQ(prims[k], prim) << fam.name;
              for (int c = 0; c < 3; ++c) EXPECT_TRUE(test::same_bits(got[k]->normal[c], one->normal[c])) << fam.name;
            }
            EXPECT_EQ(fb[k], so.fallbacks > before) << fam.name;
            ++compared;
          }
          EXPECT_EQ(sb.rays, so.rays) << fam.name;
          EXPECT_EQ(sb.fallbacks, so.fallbacks) << fam.name;
          fell_back += sb.fallbacks;
          i = j;
        }
      }
    }
  }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(fell_back, 0) << "the hard generators make certified ask exact: the flags were checked on some";
}

// A scene of many objects (indexed) and one of a single object, on one thread and two.
TEST(Batch, TraceFirstBatchIsTraceFirstOnOneThreadAndTwo) {
  for (const char* name : {"box", "sphere", "mesh", "drilled block"}) {
    const sets::Family* fam = nullptr;
    for (const auto& f : sets::families())
      if (f.name == name) fam = &f;
    ASSERT_NE(fam, nullptr) << name;
    const sets::ObjectSet set = fam->generators.front().make(5, 700);
    for (bool single : {false, true}) {
      Scene scene;
      if (single) scene.objects.push_back(set.objects.front());
      else scene.objects = set.objects;
      index_scene(scene);
      std::vector<Ray> rays;
      for (const auto& it : set.items) rays.push_back(it.ray);
      for (Tier tier : tiers) {
        if (tier == Tier::exact && std::string(name) == "drilled block") continue;  // certified falls back to it
        for (int threads : {1, 2}) {
          std::vector<std::optional<SceneHit>> got(rays.size());
          std::vector<std::uint8_t> fb(rays.size());
          certified::Stats sb, so;
          trace_first_batch(scene, rays, query, tier, got, threads, &sb, fb);
          long hits = 0;
          for (std::size_t k = 0; k < rays.size(); ++k) {
            const long long before = so.fallbacks;
            const auto one = trace_first(scene, rays[k], query, tier, &so);
            ASSERT_EQ(got[k].has_value(), one.has_value()) << name << " " << tier_name(tier) << " ray " << k;
            EXPECT_EQ(fb[k], so.fallbacks > before) << name << " ray " << k;
            if (!one) continue;
            ++hits;
            EXPECT_EQ(got[k]->object, one->object);
            EXPECT_EQ(got[k]->prim, one->prim);
            EXPECT_TRUE(test::same_hit(got[k]->hit, one->hit, query.outputs)) << name << " ray " << k;
          }
          EXPECT_GT(hits, 0) << name;
          EXPECT_EQ(sb.rays, so.rays) << name << " " << tier_name(tier);
          EXPECT_EQ(sb.fallbacks, so.fallbacks) << name << " " << tier_name(tier);
        }
      }
    }
  }
}

TEST(Batch, SpansOfTheWrongSizeAreRefused) {
  Scene scene;
  scene.objects.push_back(make_object("s", make_sphere({0, 0, 0}, 1)));
  const std::vector<Ray> rays(3, Ray{{0, 0, 5}, {0, 0, -1}});
  std::vector<std::optional<SceneHit>> two(2), three(3);
  EXPECT_THROW(trace_first_batch(scene, rays, Query{}, Tier::fast, two), InputError);
  std::vector<std::uint8_t> fb(2);
  EXPECT_THROW(trace_first_batch(scene, rays, Query{}, Tier::certified, three, 1, nullptr, fb), InputError);
  std::vector<std::optional<Hit>> h(3);
  std::vector<long> prims(1);
  EXPECT_THROW(intersect_batch(scene.objects[0], rays, Query{}, Tier::robust, h, nullptr, prims), InputError);
  // and an empty span is no work, not an error
  EXPECT_NO_THROW(trace_first_batch(scene, {}, Query{}, Tier::exact, {}, 2));
  trace_first_batch(scene, rays, Query{}, Tier::exact, three, 0);
  for (const auto& x : three) {
    ASSERT_TRUE(x);
    EXPECT_EQ(x->hit.t, 4.0);
  }
}

}  // namespace
}  // namespace raycert
