// Peers in the same run as our tiers (docs/pictures.md, "what accuracy costs"): ns per ray
// on one core for
//   triangle  ours (fast in float, double, long double, __float128 and QD's dd_real;
//             robust; certified with t, and with t, point, normal, [u,v]), CGAL's Epick and
//             Epeck do_intersect and intersection (t from the intersection point), Embree
//             3's rtcIntersect1 on a one-triangle scene (default and robust modes);
//   plane     ours, CGAL Epick and Epeck intersection with Plane_3;
//   mesh      a closed 97,200-triangle mesh (bumpy_mesh(45)), rays from inside: ours in every
//             tier, Embree 3 default and robust.
// Rays: the uniform sets of bench_planar and, "hits", the part of them exact hits. Run:
//   build/release/bench/bench_peers --benchmark_min_time=0.2
// Ratios are meaningful within one run.
#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <embree3/rtcore.h>
#include <qd/dd_real.h>

#include "embree_scene.h"  // peers/

#include <cmath>
#include <string>
#include <vector>

#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/intersect/mesh.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/sets/planar_sets.h"
#include "raycert/sets/rng.h"

namespace raycert {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

std::vector<sets::Case> cases_of(sets::Kind k, bool hits_only) {
  std::vector<sets::Case> out;
  for (auto& c : sets::uniform(k, 7, 8192)) {
    const bool hit = std::visit([&](const auto& s) { return exact::intersect(s, c.ray, Query{}).has_value(); }, c.shape);
    if (!hits_only || hit) out.push_back(std::move(c));
  }
  return out;
}

template <class F>
void loop(benchmark::State& state, std::size_t n, F&& f) {
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += f(i) ? 1 : 0;
    if (++i == n) i = 0;
  }
  state.counters["hit_rate"] = benchmark::Counter(double(hits) / double(state.iterations()));
  state.SetItemsProcessed(state.iterations());
}

// --- ours -----------------------------------------------------------------------------------

// The fast tier in the scalar T, on data prepared (converted to T) before timing.
template <class T, class S>
void fast_in(benchmark::State& state, const std::vector<sets::Case>* cs) {
  std::vector<decltype(fast::prepare<T>(std::declval<const S&>()))> shapes;
  std::vector<RayT<T>> rays;
  for (const auto& c : *cs) {
    shapes.push_back(fast::prepare<T>(std::get<S>(c.shape)));
    rays.push_back(fast::convert<T>(c.ray));
  }
  loop(state, cs->size(), [&](std::size_t i) { return fast::intersect(shapes[i], rays[i], Query{}).has_value(); });
}

void tier_shape(benchmark::State& state, const std::vector<sets::Case>* cs, Tier t, Query q) {
  certified::Stats st;
  loop(state, cs->size(), [&](std::size_t i) {
    const sets::Case& c = (*cs)[i];
    return std::visit(
        [&](const auto& s) {
          switch (t) {
            case Tier::fast: break;  // fast_in
            case Tier::robust: return robust::intersect(s, c.ray, q).has_value();
            case Tier::certified: return certified::intersect(s, c.ray, q, &st).has_value();
            case Tier::exact: return exact::intersect(s, c.ray, q).has_value();
          }
          return false;
        },
        c.shape);
  });
  if (t == Tier::certified) state.counters["fallback_rate"] = benchmark::Counter(double(st.fallbacks) / double(st.rays));
}

// --- CGAL -----------------------------------------------------------------------------------

template <class K>
typename K::Point_3 pt(const Vec3d& v) {
  return typename K::Point_3(v.x, v.y, v.z);
}

// t of a point on the ray, as a CGAL user gets it: (P − O)·d / (d·d), in the kernel's field
// and then to double.
template <class K>
double t_of(const typename K::Point_3& p, const typename K::Ray_3& r) {
  const typename K::Vector_3 d = r.to_vector(), w = p - r.source();
  return CGAL::to_double((w * d) / (d * d));
}

template <class K>
void cgal_triangle(benchmark::State& state, const std::vector<sets::Case>* cs, bool construct) {
  std::vector<typename K::Triangle_3> tri;
  std::vector<typename K::Ray_3> rays;
  for (const auto& c : *cs) {
    const Triangle& t = std::get<Triangle>(c.shape);
    tri.emplace_back(pt<K>(t.v0), pt<K>(t.v1), pt<K>(t.v2));
    rays.emplace_back(pt<K>(c.ray.origin), typename K::Vector_3(c.ray.dir.x, c.ray.dir.y, c.ray.dir.z));
  }
  double sink = 0;
  loop(state, cs->size(), [&](std::size_t i) {
    if (!construct) return CGAL::do_intersect(rays[i], tri[i]);
    const auto x = CGAL::intersection(rays[i], tri[i]);
    if (!x) return false;
    if (const auto* p = boost::get<typename K::Point_3>(&*x)) sink += t_of<K>(*p, rays[i]);
    else if (const auto* s = boost::get<typename K::Segment_3>(&*x)) sink += t_of<K>(s->source(), rays[i]);
    return true;
  });
  benchmark::DoNotOptimize(sink);
}

template <class K>
void cgal_plane(benchmark::State& state, const std::vector<sets::Case>* cs) {
  std::vector<typename K::Plane_3> pl;
  std::vector<typename K::Ray_3> rays;
  for (const auto& c : *cs) {
    const Plane& p = std::get<Plane>(c.shape);
    pl.emplace_back(p.normal.x, p.normal.y, p.normal.z, p.d);
    rays.emplace_back(pt<K>(c.ray.origin), typename K::Vector_3(c.ray.dir.x, c.ray.dir.y, c.ray.dir.z));
  }
  double sink = 0;
  loop(state, cs->size(), [&](std::size_t i) {
    const auto x = CGAL::intersection(rays[i], pl[i]);
    if (!x) return false;
    if (const auto* p = boost::get<typename K::Point_3>(&*x)) sink += t_of<K>(*p, rays[i]);
    return true;
  });
  benchmark::DoNotOptimize(sink);
}

// --- Embree ---------------------------------------------------------------------------------

RTCDevice device() {
  static RTCDevice d = rtcNewDevice(nullptr);
  return d;
}

RTCScene embree_scene(const std::vector<Vec3d>& v, const std::vector<std::array<std::uint32_t, 3>>& t, bool robust) {
  return peers::embree_scene(device(), v, t, robust);
}
using peers::embree_hit;

void embree_triangle(benchmark::State& state, const std::vector<sets::Case>* cs, bool robust) {
  std::vector<RTCScene> scenes;
  for (const auto& c : *cs) {
    const Triangle& t = std::get<Triangle>(c.shape);
    scenes.push_back(embree_scene({t.v0, t.v1, t.v2}, {{0, 1, 2}}, robust));
  }
  loop(state, cs->size(), [&](std::size_t i) { return embree_hit(scenes[i], (*cs)[i].ray); });
  for (RTCScene s : scenes) rtcReleaseScene(s);
}

struct MeshSet {
  Mesh mesh;
  fast::MeshT<double> fast;
  std::vector<Ray> rays;
};

void mesh_tier(benchmark::State& state, const MeshSet* m, Tier t) {
  certified::Stats st;
  loop(state, m->rays.size(), [&](std::size_t i) {
    const Ray& r = m->rays[i];
    switch (t) {
      case Tier::fast: return fast::intersect(m->fast, r, Query{}).has_value();
      case Tier::robust: return robust::intersect(m->mesh, r, Query{}).has_value();
      case Tier::certified: return certified::intersect(m->mesh, r, Query{}, &st).has_value();
      case Tier::exact: return exact::intersect_exact(m->mesh, r, Query{}).has_value();
    }
    return false;
  });
}

void embree_mesh(benchmark::State& state, const MeshSet* m, bool robust) {
  RTCScene s = embree_scene(m->mesh.vertices, m->mesh.indices, robust);
  loop(state, m->rays.size(), [&](std::size_t i) { return embree_hit(s, m->rays[i]); });
  rtcReleaseScene(s);
}

const int registered = [] {
  static const std::vector<sets::Case> tri_uniform = cases_of(sets::Kind::triangle, false);
  static const std::vector<sets::Case> tri_hits = cases_of(sets::Kind::triangle, true);
  static const std::vector<sets::Case> plane_uniform = cases_of(sets::Kind::plane, false);
  static MeshSet mesh{sets::bumpy_mesh(45), {}, {}};
  mesh.fast = fast::prepare<double>(mesh.mesh);
  sets::Rng rng(5);
  for (int i = 0; i < 20000; ++i) mesh.rays.push_back(Ray{rng.in_box(-20, 20), rng.direction(), 0, INFINITY});
  using B = benchmark::internal::Benchmark;
  const auto reg = [](const std::string& name, auto&& fn) -> B* { return benchmark::RegisterBenchmark(name.c_str(), fn); };
  const Query all_out{Mode::first, out::t | out::point | out::normal | out::uv};
  for (const auto& [set, cs] : {std::pair{"uniform", &tri_uniform}, std::pair{"hits", &tri_hits}}) {
    const std::string p = std::string("triangle/") + set + "/";
    reg(p + "fast_float", [cs](benchmark::State& s) { fast_in<float, Triangle>(s, cs); });
    reg(p + "fast_double", [cs](benchmark::State& s) { fast_in<double, Triangle>(s, cs); });
    reg(p + "fast_long_double", [cs](benchmark::State& s) { fast_in<long double, Triangle>(s, cs); });
    reg(p + "fast_float128", [cs](benchmark::State& s) { fast_in<__float128, Triangle>(s, cs); });
    reg(p + "fast_dd_real", [cs](benchmark::State& s) { fast_in<dd_real, Triangle>(s, cs); });
    reg(p + "robust", [cs](benchmark::State& s) { tier_shape(s, cs, Tier::robust, Query{}); });
    reg(p + "certified", [cs](benchmark::State& s) { tier_shape(s, cs, Tier::certified, Query{}); });
    reg(p + "certified_all_outputs", [cs, all_out](benchmark::State& s) { tier_shape(s, cs, Tier::certified, all_out); });
    reg(p + "exact", [cs](benchmark::State& s) { tier_shape(s, cs, Tier::exact, Query{}); });
    reg(p + "cgal_epick_do_intersect", [cs](benchmark::State& s) { cgal_triangle<Epick>(s, cs, false); });
    reg(p + "cgal_epick_intersection", [cs](benchmark::State& s) { cgal_triangle<Epick>(s, cs, true); });
    reg(p + "cgal_epeck_do_intersect", [cs](benchmark::State& s) { cgal_triangle<Epeck>(s, cs, false); });
    reg(p + "cgal_epeck_intersection", [cs](benchmark::State& s) { cgal_triangle<Epeck>(s, cs, true); });
    reg(p + "embree_default", [cs](benchmark::State& s) { embree_triangle(s, cs, false); });
    reg(p + "embree_robust", [cs](benchmark::State& s) { embree_triangle(s, cs, true); });
  }
  const auto* pu = &plane_uniform;
  reg("plane/uniform/fast", [pu](benchmark::State& s) { fast_in<double, Plane>(s, pu); });
  reg("plane/uniform/robust", [pu](benchmark::State& s) { tier_shape(s, pu, Tier::robust, Query{}); });
  reg("plane/uniform/certified", [pu](benchmark::State& s) { tier_shape(s, pu, Tier::certified, Query{}); });
  reg("plane/uniform/exact", [pu](benchmark::State& s) { tier_shape(s, pu, Tier::exact, Query{}); });
  reg("plane/uniform/cgal_epick_intersection", [pu](benchmark::State& s) { cgal_plane<Epick>(s, pu); });
  reg("plane/uniform/cgal_epeck_intersection", [pu](benchmark::State& s) { cgal_plane<Epeck>(s, pu); });
  const MeshSet* m = &mesh;
  for (Tier t : all_tiers)
    reg(std::string("mesh97200/from_inside/") + tier_name(t), [m, t](benchmark::State& s) { mesh_tier(s, m, t); });
  reg("mesh97200/from_inside/embree_default", [m](benchmark::State& s) { embree_mesh(s, m, false); });
  reg("mesh97200/from_inside/embree_robust", [m](benchmark::State& s) { embree_mesh(s, m, true); });
  return 0;
}();

}  // namespace
}  // namespace raycert

BENCHMARK_MAIN();
