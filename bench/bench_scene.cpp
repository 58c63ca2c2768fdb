// Scenes of many objects through the scene's BVH (scene/scene_index.h): ns per ray for 10^2,
// 10^3 and 10^4 spheres and boxes in the cube [−50, 50]³ (sizes shrinking as n^(−1/3), so the
// scene looks alike at every n), mode first with t, in every tier; and the same scenes
// without the index (every object asked) for fast, where n allows. Rows
// scene/<n>/<tier>[/linear]. Run:
//   build/release/bench/bench_scene --benchmark_min_time=0.2
// Ratios between rows are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "raycert/exact/trace.h"
#include "raycert/scene/scene_index.h"
#include "raycert/sets/rng.h"
#include "raycert/shapes/box.h"
#include "raycert/shapes/sphere.h"

namespace raycert {
namespace {

constexpr int rays_per_iteration = 512;

struct Setup {
  Scene scene;
  std::vector<Ray> rays;
};

const Setup& setup(long n) {
  static std::map<long, Setup> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Setup s;
  sets::Rng rng{static_cast<std::uint64_t>(n)};
  const double size = 25.0 / std::cbrt(double(n));  // about 1/8 of the volume filled
  for (long i = 0; i < n; ++i) {
    const Vec3d c = rng.in_box(-50, 50);
    const double r = size * rng.uniform(0.3, 1);
    if (i % 2 == 0) s.scene.objects.push_back(make_object("s" + std::to_string(i), make_sphere(c, r)));
    else s.scene.objects.push_back(make_object("b" + std::to_string(i), make_box(c - Vec3d{r, r, r}, c + Vec3d{r, r, r})));
  }
  index_scene(s.scene);
  for (int k = 0; k < rays_per_iteration; ++k) {
    const Vec3d a = rng.in_box(-80, 80), b = rng.in_box(-50, 50);
    s.rays.push_back(Ray{a, b - a, 0, INFINITY});
  }
  return cache.emplace(n, std::move(s)).first->second;
}

void run(benchmark::State& st, long n, Tier tier, bool linear) {
  const Setup& s = setup(n);
  Scene plain;
  const Scene* scene = &s.scene;
  if (linear) {
    plain = s.scene;
    plain.index = nullptr;
    scene = &plain;
  }
  const std::size_t m = tier == Tier::exact ? 64 : s.rays.size();
  long hits = 0, rays = 0;
  certified::Stats cs;
  for (auto _ : st) {
    for (std::size_t k = 0; k < m; ++k) {
      const auto h = trace_first(*scene, s.rays[k], Query{Mode::first, out::t}, tier, &cs);
      hits += h.has_value();
      benchmark::DoNotOptimize(h);
    }
    rays += long(m);
  }
  st.SetItemsProcessed(rays);
  st.counters["hit_rate"] = double(hits) / double(std::max(1L, rays));
  if (tier == Tier::certified) st.counters["fallback_rate"] = double(cs.fallbacks) / double(std::max<long long>(1, cs.rays));
}

const int registered = [] {
  for (long n : {100L, 1000L, 10000L}) {
    for (Tier tier : all_tiers)
      benchmark::RegisterBenchmark(("scene/" + std::to_string(n) + "/" + tier_name(tier)).c_str(),
                                   [n, tier](benchmark::State& st) { run(st, n, tier, false); });
    if (n <= 1000)
      benchmark::RegisterBenchmark(("scene/" + std::to_string(n) + "/fast/linear").c_str(),
                                   [n](benchmark::State& st) { run(st, n, Tier::fast, true); });
  }
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
