// The timed loop every object-set benchmark shares: the first n items of an object set
// through the scene-level raycert::intersect(Object, …) in one tier, ns per ray, with the
// counters hit_rate and, for certified, fallback_rate.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>

#include "raycert/exact/trace.h"
#include "raycert/sets/polyhedral_sets.h"

namespace raycert::bench {

inline void run_object_set(benchmark::State& st, const sets::ObjectSet& s, std::size_t n, Tier tier, Query q) {
  certified::Stats cs;
  long hits = 0, rays = 0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto& item = s.items[i];
      const auto h = intersect(s.objects[item.object], item.ray, q, tier, &cs);
      hits += h.has_value();
      benchmark::DoNotOptimize(h);
    }
    rays += long(n);
  }
  st.SetItemsProcessed(rays);
  st.counters["hit_rate"] = double(hits) / double(std::max(1L, rays));
  if (tier == Tier::certified) st.counters["fallback_rate"] = double(cs.fallbacks) / double(std::max<long long>(1, cs.rays));
}

}  // namespace raycert::bench
