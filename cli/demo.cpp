// raycert demo: the built-in scene is every planar primitive under every ray set
// (uniform and hard); each tier is judged against exact and the table says how often it
// agrees, how far its t is, and what it costs.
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
#include "raycert/fuzz/planar_sets.h"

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

Row judge(const std::vector<sets::Case>& cases, Tier tier) {
  const Query q{Mode::first, out::t};
  std::vector<Object> objects;
  objects.reserve(cases.size());
  for (const auto& c : cases) objects.push_back(make_object("o", c.shape));
  std::vector<std::optional<Hit>> got(cases.size()), want(cases.size());
  certified::Stats st;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < cases.size(); ++i) got[i] = run_tier(tier, objects[i], cases[i].ray, q, &st);
  const auto t1 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < cases.size(); ++i) want[i] = run_tier(Tier::exact, objects[i], cases[i].ray, q, nullptr);
  Row row;
  row.rays = long(cases.size());
  row.fallbacks = st.fallbacks;
  row.ns_per_ray = std::chrono::duration<double, std::nano>(t1 - t0).count() / double(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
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
    std::vector<std::pair<std::string, std::vector<sets::Case>>> groups;
    groups.emplace_back("uniform", sets::uniform(k, opt.seed, opt.rays_per_set));
    for (const auto& s : sets::hard_sets()) groups.emplace_back(s.name, s.make(k, opt.seed, opt.rays_per_set));
    for (const auto& [name, cases] : groups)
      for (Tier tier : all_tiers) {
        const Row r = judge(cases, tier);
        if (tier == Tier::certified) certified_disagreements += r.rays - r.agree;
        std::printf("| %s | %s | %s | %.4f%% | %ld | %ld | %llu | %llu | %s | %.0f |\n", sets::kind_name(k), name.c_str(),
                    tier_name(tier), 100.0 * double(r.agree) / double(r.rays), r.false_hit, r.false_miss,
                    static_cast<unsigned long long>(percentile(r.ulps, 0.99)),
                    static_cast<unsigned long long>(r.max_ulp),
                    tier == Tier::certified ? std::to_string(r.fallbacks).c_str() : "",
                    r.ns_per_ray);
      }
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
