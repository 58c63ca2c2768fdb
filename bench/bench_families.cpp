// ns per ray for every family of the fuzzer's ray sets (sets/raycert/sets/families.h) in
// every tier, mode first, t only, through the scene-level raycert::intersect(Object, …):
// one row per family × generator × tier (and with the normal, rows …/normal, for the CSG
// drilled block). A primitive added to the families is measured
// here without an edit. Rays that the validator rejects (the raw-bits generator's NaN and
// infinities) are left out, as the fuzzer leaves them out of its verdicts. Run:
//   build/release/bench/bench_families --benchmark_filter='cylinder/uniform' --benchmark_min_time=0.1
// Ratios between tiers are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>

#include "object_set_run.h"
#include "raycert/core/error.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/families.h"

namespace raycert {
namespace {

constexpr long rays_per_set = 2048;
constexpr std::size_t exact_rays = 128;  // the exact tier is slow: fewer rays per iteration

sets::ObjectSet valid_rays(const sets::Generator& g) {
  sets::ObjectSet s = g.make(7, rays_per_set);
  std::erase_if(s.items, [](const sets::ObjectSet::Item& item) {
    try {
      validate(item.ray);
      return false;
    } catch (const InputError&) {
      return true;
    }
  });
  return s;
}

// Each generator's rays, made on first use (a filtered run makes only its own).
const sets::ObjectSet& rays_of(const sets::Generator& g) {
  static std::map<const sets::Generator*, sets::ObjectSet> cache;
  auto it = cache.find(&g);
  if (it == cache.end()) it = cache.emplace(&g, valid_rays(g)).first;
  return it->second;
}

void run(benchmark::State& st, const sets::ObjectSet& s, Tier tier, unsigned outputs = out::t) {
  const std::size_t n = tier == Tier::exact ? std::min(exact_rays, s.items.size()) : s.items.size();
  bench::run_object_set(st, s, n, tier, Query{Mode::first, outputs});
}

// Families measured also with the normal asked for (rows …/normal): the 20-primitive CSG,
// where a normal is built per child event.
bool with_normal_rows(const std::string& family) { return family == "drilled block"; }

std::string row_name(std::string s) {
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

const int registered = [] {
  for (const sets::Family& f : sets::families())
    for (const sets::Generator& g : f.generators)
      for (Tier tier : {Tier::fast, Tier::robust, Tier::certified, Tier::exact})
        benchmark::RegisterBenchmark(row_name(f.name + "/" + g.name + "/" + tier_name(tier)).c_str(),
                                     [&g, tier](benchmark::State& st) { run(st, rays_of(g), tier); });
  for (const sets::Family& f : sets::families())
    if (with_normal_rows(f.name))
      for (const sets::Generator& g : f.generators)
        for (Tier tier : {Tier::fast, Tier::robust, Tier::certified, Tier::exact})
          benchmark::RegisterBenchmark(row_name(f.name + "/" + g.name + "/" + tier_name(tier) + "/normal").c_str(),
                                       [&g, tier](benchmark::State& st) { run(st, rays_of(g), tier, out::t | out::normal); });
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
