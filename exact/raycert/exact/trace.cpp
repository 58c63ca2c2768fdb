#include "raycert/exact/trace.h"

#include <algorithm>

#include "raycert/exact/exact.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/triangle.h"

namespace raycert {
namespace {

std::optional<Hit> fast_hit(const Object& o, const Ray& r, Query q) {
  if (std::holds_alternative<Plane>(o.shape)) return fast::intersect(std::get<fast::PlaneT<double>>(o.fast), r, q);
  const auto& p = std::get<fast::PatchT<double>>(o.fast);
  if (std::holds_alternative<Triangle>(o.shape)) return fast::intersect_triangle(p, r, q);
  return fast::intersect_parallelogram(p, r, q);
}

// The exact t of object o's hit (o is known to be hit).
mpq_class exact_t(const Object& o, const Ray& r) {
  return std::visit([&](const auto& s) { return exact::intersect_exact(s, r, Query{Mode::first, out::t})->t; },
                    o.shape);
}

}  // namespace

std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  switch (tier) {
    case Tier::fast: return fast_hit(o, r, q);
    case Tier::robust: return std::visit([&](const auto& s) { return robust::intersect(s, r, q); }, o.shape);
    case Tier::certified:
      return std::visit([&](const auto& s) { return certified::intersect(s, r, q, st); }, o.shape);
    case Tier::exact: return std::visit([&](const auto& s) { return exact::intersect(s, r, q); }, o.shape);
  }
  return std::nullopt;
}

std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  std::optional<SceneHit> best;
  const bool exact_ties = tier == Tier::certified || tier == Tier::exact;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    auto h = intersect(s.objects[i], r, q, tier, st);
    if (!h) continue;
    if (q.mode == Mode::any) return SceneHit{i, *h};
    bool better = !best || h->t < best->hit.t;
    if (best && h->t == best->hit.t && exact_ties)
      better = exact_t(s.objects[i], r) < exact_t(s.objects[best->object], r);
    if (better) best = SceneHit{i, *h};
  }
  return best;
}

std::vector<SceneEvent> trace_all(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  std::vector<SceneEvent> ev;
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    if (auto h = intersect(s.objects[i], r, Query{Mode::first, q.outputs | out::t}, tier, st))
      ev.push_back({i, *h, h->degenerate ? "touch" : "cross"});
  std::stable_sort(ev.begin(), ev.end(), [](const SceneEvent& a, const SceneEvent& b) { return a.hit.t < b.hit.t; });
  return ev;
}

}  // namespace raycert
