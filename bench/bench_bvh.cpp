// The mesh BVH against Embree 3 (issue "Meshes at Embree's speed"): on closed bumpy
// spheres of 97,200 and 995,328 triangles (sets::bumpy_mesh(45), bumpy_mesh(144)), one
// core, first hit with t only,
//   build/<m>            make_mesh (the BVH build) and Embree's scene commit, per mesh;
//                        counter bytes_per_triangle: vertices, index triples (file and
//                        leaf order), four-child nodes and prims
//   <m>/<rays>/<tier>    ns per ray for fast, robust, certified (counter fallbacks per
//                        ray), exact (a subset; counter exact_tests_per_ray: its exact
//                        triangle tests) and Embree's default and robust modes;
//                        rays from_inside (origins in the inner cube, random directions:
//                        every ray hits) and from_outside (origins on a sphere around the
//                        mesh, aimed at points of its box)
// The ratios of the targets are read off one run of this program.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "embree_scene.h"  // peers/

#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/mesh.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/sets/rng.h"

namespace raycert {
namespace {

RTCDevice device() {
  static const RTCDevice d = rtcNewDevice("threads=1");
  return d;
}

RTCScene embree_scene(const Mesh& m, bool robust) { return peers::embree_scene(device(), m.vertices, m.indices, robust); }
using peers::embree_hit;

struct Setup {
  Mesh mesh;
  fast::MeshT<double> fast;
  std::map<std::string, std::vector<Ray>> rays;
};

Setup* setup(int m) {
  static std::map<int, Setup> cache;
  auto [it, fresh] = cache.try_emplace(m);
  Setup& s = it->second;
  if (!fresh) return &s;
  s.mesh = sets::bumpy_mesh(m);
  s.fast = fast::prepare<double>(s.mesh);
  sets::Rng rng(16);
  const double inner = m - 1, outer = 3.0 * m;
  auto& in = s.rays["from_inside"];
  auto& out = s.rays["from_outside"];
  for (int i = 0; i < 20000; ++i) {
    in.push_back(Ray{rng.in_box(-inner, inner), rng.direction(), 0, INFINITY});
    const Vec3d o = outer * rng.direction();
    out.push_back(Ray{o, rng.in_box(-1.2 * m, 1.2 * m) - o, 0, INFINITY});
  }
  return &s;
}

template <class F>
void loop(benchmark::State& state, const std::vector<Ray>& rays, std::size_t n, F&& hit) {
  std::size_t i = 0;
  long hits = 0, calls = 0;
  for (auto _ : state) {
    hits += hit(rays[i]);
    ++calls;
    if (++i == n) i = 0;
  }
  state.SetItemsProcessed(calls);
  state.counters["hit_rate"] = double(hits) / double(calls);
}

void tier(benchmark::State& state, int m, const std::string& set, Tier t) {
  Setup* s = setup(m);
  const fast::MeshView<double> view = fast::view(s->fast);
  const auto& rays = s->rays.at(set);
  certified::Stats st;
  const std::size_t n = t == Tier::exact ? 500 : rays.size();
  const long tests0 = exact::mesh_triangle_tests();
  loop(state, rays, n, [&](const Ray& r) {
    switch (t) {
      case Tier::fast: return fast::intersect(view, r, Query{}).has_value();
      case Tier::robust: return robust::intersect(s->mesh, r, Query{}).has_value();
      case Tier::certified: return certified::intersect(s->mesh, r, Query{}, &st).has_value();
      case Tier::exact: return exact::intersect_exact(s->mesh, r, Query{}).has_value();
    }
    return false;
  });
  if (t == Tier::certified) state.counters["fallbacks_per_ray"] = st.rays ? double(st.fallbacks) / double(st.rays) : 0;
  if (t == Tier::exact)
    state.counters["exact_tests_per_ray"] =
        benchmark::Counter(double(exact::mesh_triangle_tests() - tests0), benchmark::Counter::kAvgIterations);
}

void embree(benchmark::State& state, int m, const std::string& set, bool robust) {
  Setup* s = setup(m);
  RTCScene sc = embree_scene(s->mesh, robust);
  const auto& rays = s->rays.at(set);
  loop(state, rays, rays.size(), [&](const Ray& r) { return embree_hit(sc, r); });
  rtcReleaseScene(sc);
}

void build(benchmark::State& state, int m) {
  const Mesh src = sets::bumpy_mesh(m);
  double bytes = 0;
  for (auto _ : state) {
    Mesh copy = make_mesh(src.vertices, src.indices);
    benchmark::DoNotOptimize(copy.bvh.quads.data());
    bytes = double(copy.vertices.size() * sizeof(Vec3d) + 2 * copy.indices.size() * sizeof(copy.indices[0]) +
                   copy.bvh.prims.size() * sizeof(std::uint32_t) + copy.bvh.quads.size() * sizeof(Bvh4Node));
  }
  state.counters["triangles"] = double(src.indices.size());
  state.counters["bytes_per_triangle"] = bytes / double(src.indices.size());
}

void embree_build(benchmark::State& state, int m, bool robust) {
  const Mesh src = sets::bumpy_mesh(m);
  for (auto _ : state) {
    RTCScene sc = embree_scene(src, robust);
    rtcReleaseScene(sc);
  }
  state.counters["triangles"] = double(src.indices.size());
}

// With --benchmark_repetitions=N (and --benchmark_enable_random_interleaving=true, so that
// a slow minute of the machine does not fall on one tier) the minimum over the N runs is
// reported too: on a shared machine the least disturbed run is the one to compare.
benchmark::internal::Benchmark* with_min(benchmark::internal::Benchmark* b) {
  return b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

const int registered = [] {
  for (int m : {45, 144}) {
    const std::string mesh = "mesh" + std::to_string(48 * m * m);
    with_min(benchmark::RegisterBenchmark(("build/" + mesh + "/raycert").c_str(), [m](benchmark::State& s) { build(s, m); }))
        ->Unit(benchmark::kMillisecond);
    for (bool robust : {false, true})
      with_min(benchmark::RegisterBenchmark(("build/" + mesh + (robust ? "/embree_robust" : "/embree_default")).c_str(),
                                            [m, robust](benchmark::State& s) { embree_build(s, m, robust); }))
          ->Unit(benchmark::kMillisecond);
    for (const std::string set : {"from_inside", "from_outside"}) {
      for (Tier t : {Tier::fast, Tier::robust, Tier::certified, Tier::exact})
        with_min(benchmark::RegisterBenchmark((mesh + "/" + set + "/" + tier_name(t)).c_str(),
                                              [m, set, t](benchmark::State& s) { tier(s, m, set, t); }));
      for (bool robust : {false, true})
        with_min(benchmark::RegisterBenchmark((mesh + "/" + set + (robust ? "/embree_robust" : "/embree_default")).c_str(),
                                              [m, set, robust](benchmark::State& s) { embree(s, m, set, robust); }));
    }
  }
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
