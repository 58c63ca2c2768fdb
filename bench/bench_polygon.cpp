// ns per ray for the general planar polygon in every tier: an 8-vertex non-convex polygon
// (a four-pointed star) in a tilted plane, uniform rays, and the hits-only / misses-only
// subsets (as the exact tier classifies them). Run:
//   build/release/bench/bench_polygon --benchmark_min_time=0.2
// Ratios between tiers are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "raycert/sets/rng.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/polygon.h"

namespace raycert {
namespace {

const Vec3d v0{-1.25, 0.5, 0.125}, eu{1, -2, 3}, ev{3, 1, -1};
Vec3d at(double a, double b) { return v0 + a * eu + b * ev; }

Polygon star() {
  std::vector<Vec3d> v;
  for (auto [a, b] : std::vector<std::pair<double, double>>{
           {4, 0}, {0.75, 0.75}, {0, 4}, {-0.75, 0.75}, {-4, 0}, {-0.75, -0.75}, {0, -4}, {0.75, -0.75}})
    v.push_back(at(a, b));
  return make_polygon(v);
}

const Polygon& shape() {
  static const Polygon p = star();
  return p;
}
const fast::PolygonT<double>& fast_shape() {
  static const auto f = fast::prepare<double>(shape());
  return f;
}

// Origins around the plane, aimed at points of the polygon's bounding square enlarged.
std::vector<Ray> uniform(std::uint64_t seed, long n) {
  sets::Rng g(seed);
  const Vec3d nrm = cross(eu, ev);
  std::vector<Ray> rays;
  for (long i = 0; i < n; ++i) {
    const double a = g.uniform(-5, 5), b = g.uniform(-5, 5), c = g.uniform(-4, 4);
    const Vec3d o = at(a, b) + c * nrm + g.in_box(-3, 3);
    const double e = g.uniform(-5, 5), f = g.uniform(-5, 5);
    rays.push_back({o, at(e, f) - o});
  }
  return rays;
}

std::vector<Ray> subset(bool hits) {
  std::vector<Ray> keep;
  for (const Ray& r : uniform(7, 20000))
    if (exact::intersect(shape(), r, Query{}).has_value() == hits) keep.push_back(r);
  return keep;
}

enum class T { fast, robust, certified, exact };
const char* name(T t) {
  switch (t) {
    case T::fast: return "fast";
    case T::robust: return "robust";
    case T::certified: return "certified";
    default: return "exact";
  }
}

void bench(benchmark::State& state, const std::vector<Ray>* rays, T tier) {
  const Query q{};
  certified::Stats st;
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const Ray& r = (*rays)[i];
    bool h = false;
    switch (tier) {
      case T::fast: h = fast::intersect(fast_shape(), r, q).has_value(); break;
      case T::robust: h = robust::intersect(shape(), r, q).has_value(); break;
      case T::certified: h = certified::intersect(shape(), r, q, &st).has_value(); break;
      case T::exact: h = exact::intersect(shape(), r, q).has_value(); break;
    }
    hits += h;
    benchmark::DoNotOptimize(h);
    if (++i == rays->size()) i = 0;
  }
  state.counters["hit_rate"] = benchmark::Counter(double(hits) / double(state.iterations()));
  if (tier == T::certified) state.counters["fallback_rate"] = benchmark::Counter(double(st.fallbacks) / double(st.rays));
  state.counters["ns_per_ray"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const int registered = [] {
  static const std::vector<Ray> all = uniform(1, 4096), hits = subset(true), misses = subset(false);
  for (auto [set, label] : {std::pair{&all, "uniform"}, std::pair{&hits, "hits-only"}, std::pair{&misses, "misses-only"}})
    for (T t : {T::fast, T::robust, T::certified, T::exact})
      benchmark::RegisterBenchmark((std::string("polygon8/") + label + "/" + name(t)).c_str(), bench, set, t);
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
