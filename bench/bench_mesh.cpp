// ns per ray through a triangle mesh with its BVH, per tier: a convex 20172-triangle cube
// (cube_surface(41)) and a non-convex 97200-triangle bumpy surface (bumpy_mesh(45)), rays
// from inside (every ray hits), and a miss-only set (rays from inside the cube stopping
// at t = 15/16, before the surface). The exact tier runs on fewer rays. Run:
//   build/release/bench/bench_mesh --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/intersect/mesh.h"

namespace raycert {
namespace {

struct Scene {
  Mesh mesh;
  fast::MeshT<double> fast;
};

void tier_bench(benchmark::State& state, const Scene* s, const std::vector<Ray>* rays, Tier tier) {
  const Query q{Mode::first, out::t};
  certified::Stats st;
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const Ray& r = (*rays)[i];
    bool hit = false;
    switch (tier) {
      case Tier::fast: hit = fast::intersect(s->fast, r, q).has_value(); break;
      case Tier::robust: hit = robust::intersect(s->mesh, r, q).has_value(); break;
      case Tier::certified: hit = certified::intersect(s->mesh, r, q, &st).has_value(); break;
      case Tier::exact: hit = exact::intersect_exact(s->mesh, r, q).has_value(); break;
    }
    hits += hit ? 1 : 0;
    if (++i == rays->size()) i = 0;
  }
  state.counters["hit_rate"] = benchmark::Counter(double(hits) / double(state.iterations()));
  if (tier == Tier::certified)
    state.counters["fallbacks_per_ray"] = benchmark::Counter(double(st.fallbacks) / double(state.iterations()));
  state.SetItemsProcessed(state.iterations());
}

const int registered = [] {
  static std::vector<Scene> scenes;
  static std::vector<std::vector<Ray>> sets_of_rays;
  scenes.reserve(2);
  sets_of_rays.reserve(8);
  auto add = [](Mesh m) {
    scenes.push_back({std::move(m), {}});
    scenes.back().fast = fast::prepare<double>(scenes.back().mesh);
    return &scenes.back();
  };
  const Scene* cube = add(sets::cube_mesh(41));
  const Scene* bumpy = add(sets::bumpy_mesh(45));
  auto rays = [](std::vector<Ray> r) {
    sets_of_rays.push_back(std::move(r));
    return &sets_of_rays.back();
  };
  std::vector<Ray> miss = sets::rays_from_inside(41, 3, 4096);
  for (Ray& r : miss) r.tmax = 15.0 / 16;  // convex, the exit is at t ≈ 1: no hit
  struct Group {
    std::string name;
    const Scene* scene;
    const std::vector<Ray>* many;
    const std::vector<Ray>* few;  // for exact
  };
  const std::vector<Ray>* cube_in = rays(sets::rays_from_inside(41, 1, 4096));
  const std::vector<Ray>* bumpy_in = rays(sets::rays_to_mesh(bumpy->mesh, 43, 2, 4096));
  const std::vector<Ray>* cube_miss = rays(std::move(miss));
  auto first = [&](const std::vector<Ray>* v) { return rays(std::vector<Ray>(v->begin(), v->begin() + 256)); };
  const Group groups[] = {
      {"cube20172/from-inside", cube, cube_in, first(cube_in)},
      {"bumpy97200/from-inside", bumpy, bumpy_in, first(bumpy_in)},
      {"cube20172/miss-only", cube, cube_miss, first(cube_miss)},
  };
  for (const Group& g : groups)
    for (Tier t : all_tiers)
      benchmark::RegisterBenchmark((g.name + "/" + tier_name(t)).c_str(), tier_bench, g.scene,
                                   t == Tier::exact ? g.few : g.many, t);
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
