// ns per ray for every quadric kind of the demo's ray sets (fuzz/raycert/sets/quadric_sets.h)
// in every tier, through raycert::intersect(Object, …): uniform and tangent rays, the
// uniform rays split into exact hits and exact misses (a miss should cost less), and the
// uniform rays asking for t only or for t, point, normal and [u,v]. Run:
//   build/release/bench/bench_quadric_sets --benchmark_min_time=0.1
// Ratios between tiers are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "object_set_run.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/quadric_sets.h"

namespace raycert {
namespace {

enum class Part { all, hits, misses };

const sets::ObjectSet& get(sets::QuadricKind k, const std::string& set, Part part) {
  static std::map<std::tuple<int, std::string, int>, sets::ObjectSet> cache;
  const auto key = std::make_tuple(int(k), set, int(part));
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  sets::ObjectSet s;
  for (const auto& q : sets::quadric_sets())
    if (q.name == set) s = q.make(k, 7, 4096);
  if (part != Part::all) {
    sets::ObjectSet kept;
    kept.objects = s.objects;
    for (const auto& item : s.items) {
      const bool hit = intersect(s.objects[item.object], item.ray, Query{}, Tier::exact).has_value();
      if (hit == (part == Part::hits)) kept.items.push_back(item);
    }
    s = kept;
  }
  return cache.emplace(key, std::move(s)).first->second;
}

void run(benchmark::State& st, sets::QuadricKind k, std::string set, Part part, Tier tier, unsigned outputs) {
  const sets::ObjectSet& s = get(k, set, part);
  const std::size_t n = tier == Tier::exact ? std::min<std::size_t>(256, s.items.size()) : s.items.size();
  bench::run_object_set(st, s, n, tier, Query{Mode::first, outputs});
}

const int registered = [] {
  const unsigned everything = out::t | out::point | out::normal | out::uv;
  for (sets::QuadricKind k : sets::all_quadric_kinds) {
    std::string kn = sets::quadric_kind_name(k);
    for (char& c : kn)
      if (c == ' ') c = '_';
    struct V {
      std::string name, set;
      Part part;
      unsigned outputs;
    };
    const V variants[] = {{"uniform", "uniform", Part::all, out::t},
                          {"hits", "uniform", Part::hits, out::t},
                          {"misses", "uniform", Part::misses, out::t},
                          {"uniform+point+normal+uv", "uniform", Part::all, everything},
                          {"tangent", "tangent", Part::all, out::t}};
    for (const V& v : variants)
      for (Tier t : all_tiers)
        benchmark::RegisterBenchmark((kn + "/" + v.name + "/" + tier_name(t)).c_str(),
                                     [=](benchmark::State& st) { run(st, k, v.set, v.part, t, v.outputs); })
            ->Unit(benchmark::kNanosecond);
  }
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
