// ns per ray for plane, parallelogram and triangle in every tier, on uniform rays and on
// the hard sets; and what a miss costs against a hit. Run:
//   build/release/bench/bench_planar --benchmark_min_time=0.2
// Ratios between tiers are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "raycert/exact/certified.h"
#include "raycert/scene/shape.h"
#include "raycert/exact/exact.h"
#include "raycert/sets/planar_sets.h"

namespace raycert {
namespace {

struct Prepared {
  std::vector<sets::Case> cases;
  std::vector<Object> objects;  // fast-tier data prepared once per shape
};

Prepared prepare(std::vector<sets::Case> cases) {
  Prepared p;
  for (const auto& c : cases) p.objects.push_back(make_object("o", c.shape));
  p.cases = std::move(cases);
  return p;
}

template <class F>
void run(benchmark::State& state, const Prepared& p, F&& f) {
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += f(i) ? 1 : 0;
    if (++i == p.cases.size()) i = 0;
  }
  state.counters["hit_rate"] = benchmark::Counter(double(hits) / double(state.iterations()));
  state.SetItemsProcessed(state.iterations());
}

void tier_bench(benchmark::State& state, const Prepared* p, Tier tier, Query q) {
  certified::Stats st;
  switch (tier) {
    case Tier::fast:
      run(state, *p, [&](std::size_t i) {
        const Object& o = p->objects[i];
        const Ray& r = p->cases[i].ray;
        if (std::holds_alternative<Plane>(o.shape))
          return fast::intersect(std::get<shape_index<Plane>>(o.fast), r, q).has_value();
        if (std::holds_alternative<Triangle>(o.shape))
          return fast::intersect_triangle(std::get<shape_index<Triangle>>(o.fast), r, q).has_value();
        return fast::intersect_parallelogram(std::get<shape_index<Parallelogram>>(o.fast), r, q).has_value();
      });
      break;
    case Tier::robust:
      run(state, *p, [&](std::size_t i) {
        return std::visit([&](const auto& s) { return robust::intersect(s, p->cases[i].ray, q).has_value(); }, p->cases[i].shape);
      });
      break;
    case Tier::certified:
      run(state, *p, [&](std::size_t i) {
        return std::visit([&](const auto& s) { return certified::intersect(s, p->cases[i].ray, q, &st).has_value(); },
                          p->cases[i].shape);
      });
      state.counters["fallback_rate"] = benchmark::Counter(double(st.fallbacks) / double(st.rays));
      break;
    case Tier::exact:
      run(state, *p, [&](std::size_t i) {
        return std::visit([&](const auto& s) { return exact::intersect(s, p->cases[i].ray, q).has_value(); }, p->cases[i].shape);
      });
      break;
  }
}

// Only the hits, or only the misses, of a uniform set (as the exact tier says).
Prepared filtered(sets::Kind k, bool want_hits) {
  std::vector<sets::Case> keep;
  for (auto& c : sets::uniform(k, 7, 8192)) {
    const bool hit = std::visit([&](const auto& s) { return exact::intersect(s, c.ray, Query{}).has_value(); }, c.shape);
    if (hit == want_hits) keep.push_back(std::move(c));
  }
  return prepare(std::move(keep));
}

const int registered = [] {
  static std::vector<Prepared> store;
  store.reserve(64);
  for (sets::Kind k : sets::all_kinds) {
    std::vector<std::pair<std::string, std::vector<sets::Case>>> groups;
    groups.emplace_back("uniform", sets::uniform(k, 1, 4096));
    for (const auto& s : sets::hard_sets()) groups.emplace_back(s.name, s.make(k, 1, 4096));
    for (auto& [name, cases] : groups) {
      store.push_back(prepare(std::move(cases)));
      const Prepared* p = &store.back();
      for (Tier t : all_tiers)
        benchmark::RegisterBenchmark((std::string(sets::kind_name(k)) + "/" + name + "/" + tier_name(t)).c_str(),
                                     tier_bench, p, t, Query{});
    }
    // a miss costs less than a hit; a normal is built only when asked for. The two sets are
    // cut to the same size, so that they touch the same amount of memory (each ray has its
    // own shape: a set twice the other's size is slower per ray from the caches alone).
    Prepared h = filtered(k, true), m = filtered(k, false);
    const std::size_t n = std::min(h.cases.size(), m.cases.size());
    for (Prepared* p : {&h, &m}) {
      p->cases.resize(n);
      p->objects.resize(n, p->objects.front());
    }
    store.push_back(std::move(h));
    const Prepared* hits = &store.back();
    store.push_back(std::move(m));
    const Prepared* misses = &store.back();
    for (Tier t : {Tier::fast, Tier::robust, Tier::certified}) {
      const std::string base = std::string(sets::kind_name(k)) + "/";
      benchmark::RegisterBenchmark((base + "hits-only/" + tier_name(t)).c_str(), tier_bench, hits, t, Query{});
      benchmark::RegisterBenchmark((base + "misses-only/" + tier_name(t)).c_str(), tier_bench, misses, t, Query{});
      benchmark::RegisterBenchmark((base + "hits-only+point+normal+uv/" + tier_name(t)).c_str(), tier_bench, hits, t,
                                   Query{Mode::first, out::t | out::point | out::normal | out::uv});
    }
  }
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
