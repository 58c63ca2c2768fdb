// ns per ray for the sphere and the general quadric in every tier (through
// raycert::intersect(Object, …)), on uniform rays aimed at the shape and on rays a few
// ulp from tangency; the geometric sphere (unit directions) in fast. Run:
//   build/release/bench/bench_quadric --benchmark_min_time=0.2
// Ratios between tiers are meaningful within one run; absolute figures vary by machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "raycert/sets/rng.h"
#include "raycert/exact/trace.h"

namespace raycert {
namespace {

struct Set {
  std::vector<Object> objects;
  std::vector<std::pair<std::size_t, Ray>> rays;
};

Set make_set(bool quadric, bool tangent) {
  sets::Rng rng(quadric ? 11 : 12);
  const auto u = [&rng] { return rng.uniform(-1, 1); };
  Set s;
  std::vector<Vec3d> centres;
  std::vector<double> radii;
  for (int k = 0; k < 64; ++k) {
    const Vec3d c{4 * u(), 4 * u(), 4 * u()};
    const double R = tangent ? std::round(2 + 2 * std::abs(u())) : 0.25 + 2 * std::abs(u());
    centres.push_back(c);
    radii.push_back(quadric ? std::max(std::sqrt(R) * R, R) : R);
    if (quadric)  // an ellipsoid x²/a + y²/b + z²/c = 1 around c
      s.objects.push_back(make_object("q", make_quadric({1 / R, 0, 0, -c.x / R, 1.0, 0, -c.y, 2.0, -2 * c.z,
                                                         c.x * c.x / R + c.y * c.y + 2 * c.z * c.z - R * R})));
    else
      s.objects.push_back(make_object("s", make_sphere(tangent ? Vec3d{std::round(c.x), std::round(c.y), std::round(c.z)} : c, R)));
  }
  for (int i = 0; i < 4096; ++i) {
    const std::size_t k = std::size_t(i) % s.objects.size();
    if (tangent) {
      const Sphere& sp = std::get<Sphere>(s.objects[k].shape);
      Ray r{{sp.center.x - 50, sp.center.y + sp.radius, sp.center.z}, {1, 0, 0}};
      for (int j = 0; j < i % 4; ++j) r.origin.y = std::nextafter(r.origin.y, -INFINITY);
      s.rays.push_back({k, r});
    } else {
      // aimed at the shape's bounding box, enlarged by 20% (about half hit)
      const Vec3d o{8 * u(), 8 * u(), 8 * u()};
      const Vec3d c = centres[k];
      const double e = 1.2 * radii[k];
      s.rays.push_back({k, Ray{o, c + Vec3d{e * u(), e * u(), e * u()} - o}});
    }
  }
  return s;
}

void run(benchmark::State& st, bool quadric, bool tangent, Tier tier) {
  static const Set sets[2][2] = {{make_set(false, false), make_set(false, true)}, {make_set(true, false), make_set(true, false)}};  // no tangent ellipsoid set
  const Set& s = sets[quadric][tangent];
  const std::size_t n = tier == Tier::exact ? 512 : s.rays.size();
  certified::Stats cs;
  long hits = 0, rays = 0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto& [k, r] = s.rays[i];
      const auto h = intersect(s.objects[k], r, Query{}, tier, &cs);
      hits += h.has_value();
      benchmark::DoNotOptimize(h);
    }
    rays += long(n);
  }
  st.SetItemsProcessed(rays);
  st.counters["hit_rate"] = double(hits) / double(rays);
  if (tier == Tier::certified) st.counters["fallback_rate"] = double(cs.fallbacks) / double(cs.rays);
}

void geometric(benchmark::State& st) {
  static const Set s = make_set(false, false);
  std::vector<fast::SphereT<double>> prepared;
  for (const auto& o : s.objects) prepared.push_back(fast::prepare<double>(std::get<Sphere>(o.shape)));
  std::vector<Ray> unit;
  for (const auto& [k, r] : s.rays) {
    Ray q = r;
    q.dir = (1 / std::sqrt(dot(r.dir, r.dir))) * r.dir;
    unit.push_back(q);
  }
  long rays = 0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < unit.size(); ++i)
      benchmark::DoNotOptimize(fast::intersect_geometric(prepared[s.rays[i].first], unit[i], Query{}));
    rays += long(unit.size());
  }
  st.SetItemsProcessed(rays);
}

const int registered = [] {
  for (bool quadric : {false, true})
    for (bool tangent : {false, true}) {
      if (quadric && tangent) continue;
      for (Tier t : all_tiers) {
        const std::string name = std::string(quadric ? "ellipsoid" : "sphere") + (tangent ? "/near-tangent/" : "/uniform/") + tier_name(t);
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { run(st, quadric, tangent, t); })
            ->Unit(benchmark::kNanosecond);
      }
    }
  benchmark::RegisterBenchmark("sphere/uniform/fast-geometric", geometric);
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
