// raycert demo: the built-in scene is every planar primitive, the families of planes and
// solids, the polygon, the quadrics (sphere, ellipsoid, hyperboloid, cylinder, cone),
// transformed objects and a 10^4-triangle mesh under every ray set
// (uniform and hard); each tier is judged against exact (computed once per set) and the
// table says how often it agrees, how far its t is, and what it costs. Every tier goes
// through raycert::intersect(Object, …).
#include "demo.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "raycert/core/ulp.h"
#include "raycert/exact/certified.h"
#include "raycert/exact/exact.h"
#include "raycert/exact/trace.h"
#include "raycert/sets/mesh_sets.h"
#include "raycert/sets/planar_sets.h"
#include "raycert/sets/polyhedral_sets.h"
#include "raycert/sets/quadric_sets.h"

namespace raycert::cli {
namespace {

struct Row {
  long rays = 0, agree = 0, false_hit = 0, false_miss = 0, fallbacks = 0;
  std::uint64_t max_ulp = 0;
  std::vector<std::uint64_t> ulps;
  double ns_per_ray = 0;
};

std::optional<Hit> run_tier(Tier tier, const Object& o, const Ray& r, Query q, certified::Stats* st) {
  return intersect(o, r, q, tier, st);
}

std::uint64_t percentile(std::vector<std::uint64_t> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

// The planar cases as objects: one object per case.
sets::ObjectSet as_objects(const std::vector<sets::Case>& cases) {
  sets::ObjectSet s;
  s.objects.reserve(cases.size());
  for (const auto& c : cases) {
    s.items.push_back({s.objects.size(), c.ray});
    s.objects.push_back(make_object("o", c.shape));
  }
  return s;
}

constexpr Query demo_query{Mode::first, out::t};

// What exact says for every ray of the set: the reference of every tier's row.
std::vector<std::optional<Hit>> reference(const sets::ObjectSet& s) {
  std::vector<std::optional<Hit>> want(s.items.size());
  for (std::size_t i = 0; i < s.items.size(); ++i)
    want[i] = run_tier(Tier::exact, s.objects[s.items[i].object], s.items[i].ray, demo_query, nullptr);
  return want;
}

Row judge(const sets::ObjectSet& s, Tier tier, const std::vector<std::optional<Hit>>& want) {
  std::vector<std::optional<Hit>> got(s.items.size());
  certified::Stats st;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < s.items.size(); ++i)
    got[i] = run_tier(tier, s.objects[s.items[i].object], s.items[i].ray, demo_query, &st);
  const auto t1 = std::chrono::steady_clock::now();
  Row row;
  row.rays = long(s.items.size());
  row.fallbacks = st.fallbacks;
  row.ns_per_ray = std::chrono::duration<double, std::nano>(t1 - t0).count() / double(std::max<std::size_t>(1, s.items.size()));
  for (std::size_t i = 0; i < s.items.size(); ++i) {
    if (got[i].has_value() != want[i].has_value()) {
      (got[i] ? row.false_hit : row.false_miss)++;
      continue;
    }
    if (!got[i]) {
      ++row.agree;
      continue;
    }
    const std::uint64_t d = std::isnan(got[i]->t) ? ~0ull : ulp_distance(got[i]->t, want[i]->t);
    row.agree += d == 0;
    row.max_ulp = std::max(row.max_ulp, d);
    row.ulps.push_back(d);
  }
  return row;
}

// One table row per tier of a shape and set; certified's disagreements are counted.
void report(const char* shape, const std::string& set, const sets::ObjectSet& s, long* certified_disagreements) {
  if (s.items.empty()) return;
  const auto want = reference(s);
  for (Tier tier : all_tiers) {
    const Row r = judge(s, tier, want);
    if (tier == Tier::certified) *certified_disagreements += r.rays - r.agree;
    std::printf("| %s | %s | %s | %.4f%% | %ld | %ld | %llu | %llu | %s | %.0f |\n", shape, set.c_str(), tier_name(tier),
                100.0 * double(r.agree) / double(r.rays), r.false_hit, r.false_miss,
                static_cast<unsigned long long>(percentile(r.ulps, 0.99)), static_cast<unsigned long long>(r.max_ulp),
                tier == Tier::certified ? std::to_string(r.fallbacks).c_str() : "", r.ns_per_ray);
  }
}

// Rays from inside a closed cube surface through its edges and vertices: how many escape.
long escaped(Tier tier, const std::vector<Object>& tris, const std::vector<Ray>& rays, certified::Stats* st) {
  long lost = 0;
  for (const Ray& r : rays) {
    bool hit = false;
    for (const Object& o : tris)
      if (run_tier(tier, o, r, Query{Mode::any, out::t}, st)) {
        hit = true;
        break;
      }
    lost += !hit;
  }
  return lost;
}

}  // namespace

int run_demo(const DemoOptions& opt) {
  std::printf("# raycert demo — every tier against exact\n\n");
  std::printf("%ld rays per set, seed %llu. `agree`: same hit/miss and, for hits, the same double t as exact.\n"
              "ulp columns: distance of t from exact's correctly rounded t, over rays both hit.\n\n",
              opt.rays_per_set, static_cast<unsigned long long>(opt.seed));
  std::printf("| shape | rays | tier | agree | false hit | false miss | p99 ulp | max ulp | fallbacks | ns/ray |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  long certified_disagreements = 0;
  for (sets::Kind k : sets::all_kinds) {
    report(sets::kind_name(k), "uniform", as_objects(sets::uniform(k, opt.seed, opt.rays_per_set)),
           &certified_disagreements);
    for (const auto& h : sets::hard_sets())
      report(sets::kind_name(k), h.name, as_objects(h.make(k, opt.seed, opt.rays_per_set)), &certified_disagreements);
  }
  for (sets::Solid k : sets::all_solids) {
    report(sets::solid_name(k), "uniform", sets::uniform(k, opt.seed, opt.rays_per_set), &certified_disagreements);
    for (const auto& h : sets::hard_object_sets())
      report(sets::solid_name(k), h.name, h.make(k, opt.seed, opt.rays_per_set), &certified_disagreements);
  }
  for (sets::QuadricKind k : sets::all_quadric_kinds)
    for (const auto& qs : sets::quadric_sets())
      report(sets::quadric_kind_name(k), qs.name, qs.make(k, opt.seed, opt.rays_per_set), &certified_disagreements);
  {
    // a closed 10092-triangle cube mesh, rays from inside exactly through its vertices,
    // edges and faces (every ray leaves at t = 1)
    constexpr int mesh_cells = 29;
    sets::ObjectSet m;
    m.objects.push_back(make_object("mesh", sets::cube_mesh(mesh_cells)));
    for (const Ray& r : sets::rays_from_inside(mesh_cells, opt.seed, opt.rays_per_set)) m.items.push_back({0, r});
    const std::string name = "mesh" + std::to_string(std::get<Mesh>(m.objects[0].shape).triangle_count());
    report(name.c_str(), "from-inside", m, &certified_disagreements);
  }
  // watertightness on a closed surface
  const int cells = 2;
  std::vector<Object> tris;
  for (const Triangle& t : sets::cube_surface(cells)) tris.push_back(make_object("t", t));
  const auto rays = sets::rays_from_inside(cells, opt.seed, std::max(1L, opt.rays_per_set / 4));
  std::printf("\n## Rays from inside a closed cube of %zu triangles, aimed exactly at its vertices and edges\n\n",
              tris.size());
  std::printf("| tier | rays | escaped |\n|---|---:|---:|\n");
  for (Tier tier : all_tiers) {
    certified::Stats st;
    const long lost = escaped(tier, tris, rays, &st);
    if (tier == Tier::certified) certified_disagreements += lost;
    std::printf("| %s | %zu | %ld |\n", tier_name(tier), rays.size(), lost);
  }
  std::printf("\ncertified disagreements with exact: %ld\n", certified_disagreements);
  return certified_disagreements == 0 ? 0 : 1;
}

}  // namespace raycert::cli
