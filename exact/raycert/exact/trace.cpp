#include "raycert/exact/trace.h"

#include <algorithm>

#include "raycert/exact/exact.h"
#include "raycert/intersect/parallelogram.h"
#include "raycert/intersect/triangle.h"

namespace raycert {
namespace {

template <class S>
std::optional<Hit> fast_hit(const S& s, const FastData& fd, const Ray& r, Query q, long* prim) {
  if constexpr (std::is_same_v<S, Triangle>) return fast::intersect_triangle(std::get<fast::PatchT<double>>(fd), r, q);
  else if constexpr (std::is_same_v<S, Parallelogram>)
    return fast::intersect_parallelogram(std::get<fast::PatchT<double>>(fd), r, q);
  else if constexpr (std::is_same_v<S, Plane>) return fast::intersect(std::get<fast::PlaneT<double>>(fd), r, q);
  else return fast::intersect(std::get<decltype(fast::prepare<double>(s))>(fd), r, q, prim);
}

template <class S>
std::optional<Hit> tier_hit(const S& s, const FastData& fd, const Ray& r, Query q, Tier tier, certified::Stats* st,
                            long* prim) {
  constexpr bool with_prim = !std::is_base_of_v<PlanarPatch, S> && !std::is_same_v<S, Plane>;
  switch (tier) {
    case Tier::fast: return fast_hit(s, fd, r, q, prim);
    case Tier::robust:
      if constexpr (with_prim) return robust::intersect(s, r, q, prim);
      else return robust::intersect(s, r, q);
    case Tier::certified:
      if constexpr (with_prim) return certified::intersect(s, r, q, st, prim);
      else return certified::intersect(s, r, q, st);
    case Tier::exact: {
      std::optional<exact::ExactHit> e;
      if constexpr (with_prim) e = exact::intersect_exact(s, r, q, prim);
      else e = exact::intersect_exact(s, r, q);
      if (!e) return std::nullopt;
      return e->hit;
    }
  }
  return std::nullopt;
}

template <class S>
Crossings tier_crossings(const S& s, const FastData& fd, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  if constexpr (std::is_same_v<S, ParallelPlanes> || std::is_same_v<S, ConvexPolyhedron> || std::is_same_v<S, Box>) {
    switch (tier) {
      case Tier::fast:
        if constexpr (std::is_same_v<S, ParallelPlanes>) {
          // every plane's crossing, in order
          const auto& p = std::get<fast::ParallelPlanesT<double>>(fd);
          Crossings x;
          ParallelPlanes one = s;
          for (std::size_t i = 0; i < s.d.size(); ++i) {
            fast::ParallelPlanesT<double> single{p.n, p.unit_normal, {p.d[i]}};
            if (auto h = fast::intersect(single, r, q)) x.events.push_back({*h, EventKind::cross, long(i)});
          }
          std::stable_sort(x.events.begin(), x.events.end(), [](const Event& a, const Event& b) { return a.hit.t < b.hit.t; });
          return x;
        } else {
          const auto& f = std::get<decltype(fast::prepare<double>(s))>(fd);
          return fast::solid_crossings(fast::clip(f, r), f.unit_normal, r, q);
        }
      case Tier::robust: return robust::crossings(s, r, q);
      case Tier::certified: return certified::crossings(s, r, q, st);
      case Tier::exact: return exact::crossings(s, r, q);
    }
    return {};
  } else {
    // a surface with one crossing at most
    Crossings x;
    if (auto h = tier_hit(s, fd, r, Query{Mode::first, q.outputs | out::t}, tier, st, nullptr))
      x.events.push_back({*h, h->degenerate ? EventKind::touch : EventKind::cross, -1});
    return x;
  }
}

// The exact t of object o's hit (o is known to be hit).
mpq_class exact_t(const Object& o, const Ray& r) {
  return std::visit(
      [&](const auto& s) {
        if constexpr (std::is_base_of_v<PlanarPatch, std::decay_t<decltype(s)>> ||
                      std::is_same_v<std::decay_t<decltype(s)>, Plane>)
          return exact::intersect_exact(s, r, Query{Mode::first, out::t})->t;
        else
          return exact::intersect_exact(s, r, Query{Mode::first, out::t}, nullptr)->t;
      },
      o.shape);
}

}  // namespace

std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st, long* prim) {
  if (prim) *prim = -1;
  return std::visit([&](const auto& s) { return tier_hit(s, o.fast, r, q, tier, st, prim); }, o.shape);
}

Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  return std::visit([&](const auto& s) { return tier_crossings(s, o.fast, r, q, tier, st); }, o.shape);
}

std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  std::optional<SceneHit> best;
  const bool exact_ties = tier == Tier::certified || tier == Tier::exact;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    long prim = -1;
    auto h = intersect(s.objects[i], r, q, tier, st, &prim);
    if (!h) continue;
    if (q.mode == Mode::any) return SceneHit{i, prim, *h};
    bool better = !best || h->t < best->hit.t;
    if (best && h->t == best->hit.t && exact_ties)
      better = exact_t(s.objects[i], r) < exact_t(s.objects[best->object], r);
    if (better) best = SceneHit{i, prim, *h};
  }
  return best;
}

SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier, certified::Stats* st) {
  SceneEvents out;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Crossings x = crossings(s.objects[i], r, q, tier, st);
    if (x.solid) out.inside_at_tmin.emplace_back(i, x.inside_at_tmin);
    for (const Event& e : x.events) out.events.push_back({i, e.prim, e.hit, event_kind_name(e.kind)});
  }
  std::stable_sort(out.events.begin(), out.events.end(),
                   [](const SceneEvent& a, const SceneEvent& b) { return a.hit.t < b.hit.t; });
  return out;
}

}  // namespace raycert
