// The floating-point tiers (fast, robust) on objects and scenes, without CGAL: a user of
// raycert::raycert alone traces a scene here. raycert/exact/trace.h gives the same queries
// in every tier (it calls these for fast and robust).
// first: the nearest hit at or after tmin, ties at the same t to the lower object index,
// then the lower prim; any: the first object found that is hit; all: every crossing of
// every object, sorted by t, and for each solid whether P(tmin) lies inside it.
// Transformed objects: the ray is mapped by the rounded M⁻¹, the point taken on the world
// ray at t, the normal mapped by (M⁻¹)ᵀ; robust's t_err covers the object-space solve.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "raycert/scene/shape.h"

namespace raycert {

struct SceneHit {
  std::size_t object = 0;
  long prim = -1;
  Hit hit;
};

struct SceneEvent {
  std::size_t object = 0;
  long prim = -1;
  Hit hit;
  const char* kind = "cross";  // enter, leave, touch, cross
};

struct SceneEvents {
  std::vector<SceneEvent> events;
  std::vector<std::pair<std::size_t, bool>> inside_at_tmin;  // (object, inside) for each solid
};

namespace floating {

// `tier` is Tier::fast or Tier::robust (an InputError otherwise). `prim`: the triangle of a
// mesh, the plane of a family, the face of a solid (else −1).
[[nodiscard]] std::optional<Hit> intersect(const Object& o, const Ray& r, Query q, Tier tier, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Object& o, const Ray& r, Query q, Tier tier);
[[nodiscard]] std::optional<SceneHit> trace_first(const Scene& s, const Ray& r, Query q, Tier tier);
[[nodiscard]] SceneEvents trace_all(const Scene& s, const Ray& r, Query q, Tier tier);

}  // namespace floating

// The scene loops, shared by every tier. `hit(i, prim)` answers object i; `tie(i, j)`
// says whether object i's hit comes before object j's when their rounded t's are equal
// (certified and exact compare the exact t's; the floating-point tiers keep the lower i).
template <class HitFn, class TieFn>
[[nodiscard]] std::optional<SceneHit> first_of(const Scene& s, Query q, HitFn&& hit, TieFn&& tie) {
  std::optional<SceneHit> best;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    long prim = -1;
    auto h = hit(i, &prim);
    if (!h) continue;
    if (q.mode == Mode::any) return SceneHit{i, prim, *h};
    bool better = !best || h->t < best->hit.t;
    if (best && h->t == best->hit.t) better = tie(i, best->object);
    if (better) best = SceneHit{i, prim, *h};
  }
  return best;
}

template <class CrossingsFn>
[[nodiscard]] SceneEvents events_of(const Scene& s, CrossingsFn&& crossings_of) {
  SceneEvents out;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Crossings x = crossings_of(i);
    if (x.solid) out.inside_at_tmin.emplace_back(i, x.inside_at_tmin);
    for (const Event& e : x.events) out.events.push_back({i, e.prim, e.hit, e.hit.undecided ? "undecided" : event_kind_name(e.kind)});
  }
  std::stable_sort(out.events.begin(), out.events.end(),
                   [](const SceneEvent& a, const SceneEvent& b) { return a.hit.t < b.hit.t; });
  return out;
}

}  // namespace raycert
