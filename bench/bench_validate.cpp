// raycert validate's throughput: rays judged per second on one core, on a closed
// 97200-triangle mesh (bumpy_mesh(45)), against the certified first hit alone in the same
// run. The claims are a tracer's answers made before timing: the fast tier's first hits (t,
// object, prim; with the normal in the *_normal rows). Two ray sets: uniform directions
// from inside, and rays aimed exactly at vertices, edge points and triangle points
// (rays_to_mesh: about a third of them degenerate, which validate judges from exact's
// events). Run:
//   build/release/bench/bench_validate --benchmark_min_time=0.5
// rays per second = items_per_second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "raycert/exact/trace.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/sets/rng.h"
#include "raycert/validate/validate.h"

namespace raycert {
namespace {

struct Set {
  std::vector<Ray> rays;
  std::vector<validation::Claim> claims;
};

Scene mesh_scene() {
  Scene s;
  s.objects.push_back(make_object("mesh", Shape(sets::bumpy_mesh(45))));
  return s;
}

Set make_set(const Scene& s, std::vector<Ray> rays, bool normal) {
  Set out;
  out.rays = std::move(rays);
  const Query q{Mode::first, normal ? out::t | out::normal : out::t};
  for (const Ray& r : out.rays) {
    validation::Claim c;
    if (const auto h = trace_first(s, r, q, Tier::fast)) {
      c.hit = true;
      c.t = h->hit.t;
      c.object = h->object;
      c.prim = h->prim;
      if (normal) c.normal = h->hit.normal;
    }
    out.claims.push_back(c);
  }
  return out;
}

void judge_bench(benchmark::State& state, const Scene* s, const Set* set) {
  const validation::Judge judge(*s, validation::Options{});
  std::size_t i = 0;
  long agree = 0, fell = 0;
  for (auto _ : state) {
    const validation::Judgement j = judge.judge(set->rays[i], set->claims[i]);
    agree += validation::is_agreement(j.verdict);
    fell += j.fell_back;
    if (++i == set->rays.size()) i = 0;
  }
  state.counters["agree_rate"] = benchmark::Counter(double(agree) / double(state.iterations()));
  state.counters["fallbacks_per_ray"] = benchmark::Counter(double(fell) / double(state.iterations()));
  state.SetItemsProcessed(state.iterations());
}

void certified_bench(benchmark::State& state, const Scene* s, const Set* set) {
  std::size_t i = 0;
  long hits = 0;
  for (auto _ : state) {
    hits += trace_first(*s, set->rays[i], Query{}, Tier::certified).has_value();
    if (++i == set->rays.size()) i = 0;
  }
  state.counters["hit_rate"] = benchmark::Counter(double(hits) / double(state.iterations()));
  state.SetItemsProcessed(state.iterations());
}

const int registered = [] {
  static const Scene scene = mesh_scene();
  static std::vector<Set> sets;
  sets.reserve(4);
  const Mesh& m = std::get<Mesh>(scene.objects[0].shape);
  std::vector<Ray> uniform;
  sets::Rng rng(17);
  for (int i = 0; i < 20000; ++i) uniform.push_back(Ray{rng.in_box(-20, 20), rng.direction(), 0, INFINITY});
  const std::vector<Ray> hard = sets::rays_to_mesh(m, 20, 18, 20000);
  for (bool normal : {false, true}) {
    sets.push_back(make_set(scene, uniform, normal));
    const Set* u = &sets.back();
    sets.push_back(make_set(scene, hard, normal));
    const Set* h = &sets.back();
    const std::string sfx = normal ? "_normal" : "";
    benchmark::RegisterBenchmark(("validate/uniform_from_inside" + sfx).c_str(), judge_bench, &scene, u);
    benchmark::RegisterBenchmark(("validate/vertices_edges_faces" + sfx).c_str(), judge_bench, &scene, h);
    if (!normal) {
      benchmark::RegisterBenchmark("certified_first_hit/uniform_from_inside", certified_bench, &scene, u);
      benchmark::RegisterBenchmark("certified_first_hit/vertices_edges_faces", certified_bench, &scene, h);
    }
  }
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
