// ns per ray for parallel planes, the convex polyhedron, the box, the polygon and
// transformed objects (a triangle and a box under a shear + non-uniform scale) in every
// tier, on uniform rays and the hard sets (fuzz/raycert/sets/polyhedral_sets.h); and what
// a miss costs against a hit for the box and the polyhedron. Every call goes through
// raycert::intersect(Object, …), as the command does, so a transform costs what it costs
// there. The exact tier runs on the first 512 rays of each set. Run:
//   build/release/bench/bench_polyhedral --benchmark_min_time=0.2
// Ratios between tiers are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <deque>
#include <string>

#include "raycert/exact/trace.h"
#include "raycert/sets/polyhedral_sets.h"

namespace raycert {
namespace {

constexpr long rays_per_set = 4096;
constexpr std::size_t exact_rays = 512;

void tier_bench(benchmark::State& state, const sets::ObjectSet* s, Tier tier) {
  const Query q{};  // first hit, t only
  certified::Stats st;
  const std::size_t n = tier == Tier::exact ? std::min(exact_rays, s->items.size()) : s->items.size();
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& item = s->items[i];
    const bool h = intersect(s->objects[item.object], item.ray, q, tier, &st).has_value();
    benchmark::DoNotOptimize(h);
    hits += h;
    if (++i == n) i = 0;
  }
  state.counters["hit_rate"] = benchmark::Counter(double(hits) / double(state.iterations()));
  if (tier == Tier::certified)
    state.counters["fallback_rate"] = benchmark::Counter(double(st.fallbacks) / double(st.rays));
  state.SetItemsProcessed(state.iterations());
}

// The items of s that the exact tier says hit (or miss).
sets::ObjectSet only(const sets::ObjectSet& s, bool want_hits) {
  sets::ObjectSet keep;
  keep.objects = s.objects;
  for (const auto& item : s.items)
    if (intersect(s.objects[item.object], item.ray, Query{}, Tier::exact).has_value() == want_hits)
      keep.items.push_back(item);
  return keep;
}

const int registered = [] {
  static std::deque<sets::ObjectSet> store;  // stable addresses
  for (sets::Solid k : sets::all_solids) {
    const std::string base = std::string(sets::solid_name(k)) + "/";
    auto add = [&](const std::string& name, sets::ObjectSet s) {
      if (s.items.empty()) return;
      store.push_back(std::move(s));
      for (Tier t : all_tiers)
        benchmark::RegisterBenchmark((base + name + "/" + tier_name(t)).c_str(), tier_bench, &store.back(), t);
    };
    add("uniform", sets::uniform(k, 1, rays_per_set));
    for (const auto& h : sets::hard_object_sets()) add(h.name, h.make(k, 1, rays_per_set));
    // a miss costs less than a hit
    if (k == sets::Solid::box || k == sets::Solid::convex_polyhedron) {
      const sets::ObjectSet mixed = sets::uniform(k, 7, 2 * rays_per_set);
      add("hits-only", only(mixed, true));
      add("misses-only", only(mixed, false));
    }
  }
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
