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
#include <cmath>
#include <span>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "raycert/scene/scene_index.h"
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

// intersect(o, rays[i], q, tier, &prims[i]) into out[i] for every i, with the object's
// shape, transform and tier resolved once for the span (raycert/exact/trace.h's
// intersect_batch documents the batch entry points). `prims` is empty or one per ray.
void intersect_batch(const Object& o, std::span<const Ray> rays, Query q, Tier tier,
                     std::span<std::optional<Hit>> out, std::span<long> prims = {});

}  // namespace floating

// What the scene queries built, on this thread (tests read differences): object queries
// (mode first or any), event lists (mode all, CSG children included), and primitive
// queries or lists that asked for more than t (a point, a normal, [u,v]).
struct WorkCounts {
  long queries = 0;
  long lists = 0;
  long with_outputs = 0;
};
[[nodiscard]] WorkCounts& work_counts();
inline void count_work(bool list, bool csg, Query q, long n = 1) {
  WorkCounts& w = work_counts();
  (list ? w.lists : w.queries) += n;
  if (!csg && (q.outputs & ~out::t) != 0) w.with_outputs += n;
}

// The scene loops, shared by every tier. `hit(i, q, prim)` answers object i; `tie(i, j)`
// says whether object i's hit comes before object j's when their rounded t's are equal
// (certified and exact compare the exact t's, then the indices; the floating-point tiers
// the indices: the lower wins).
// Mode first in a scene of several objects asks each for t only and the winner again for
// the outputs: a point, a normal or [u,v] is built once per ray, not per object hit.
// With s.index (scene_index.h) only the objects whose box the ray may meet are asked,
// nearest box first, and a box whose entry lies beyond the best hit's t (and its next
// double: a later object cannot round to a smaller t) is not opened.
template <class HitFn, class TieFn>
[[nodiscard]] std::optional<SceneHit> first_of(const Scene& s, const Ray& r, Query q, HitFn&& hit, TieFn&& tie) {
  const bool deferred = q.mode == Mode::first && s.objects.size() > 1 && (q.outputs & ~out::t) != 0;
  const Query qi = deferred ? Query{q.mode, out::t} : q;
  std::optional<SceneHit> best;
  // true: stop (mode any found a hit)
  const auto consider = [&](std::size_t i) {
    long prim = -1;
    auto h = hit(i, qi, &prim);
    if (!h) return false;
    if (q.mode == Mode::any) {
      best = SceneHit{i, prim, *h};
      return true;
    }
    bool better = !best || h->t < best->hit.t;
    if (best && h->t == best->hit.t) better = tie(i, best->object);
    if (better) best = SceneHit{i, prim, *h};
    return false;
  };
  if (!s.index) {
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      if (consider(i)) break;
  } else {
    bool stop = false;
    for (std::uint32_t i : s.index->unbounded)
      if ((stop = consider(i))) break;
    if (!stop) {
      const Bvh& bvh = s.index->bvh;
      const SlabRay sr = slab_ray(r, bvh.boxes_in_slab_range);
      const auto limit = [&] { return best ? std::nextafter(best->hit.t, INFINITY) : r.tmax; };
      traverse_near_first<BvhNode, double>(
          std::span<const BvhNode>(bvh.nodes),
          [&](const BvhNode& n, double& tn) { return slab_conservative(n.box, sr, r.tmin, limit(), tn); },
          [&](double tn) { return tn <= limit(); },
          [&](const BvhNode& n) {
            for (std::uint32_t k = 0; k < n.count; ++k)
              if (consider(s.index->bounded[bvh.prims[n.index + k]])) return true;
            return false;
          });
    }
  }
  if (deferred && best) {
    long prim = -1;
    if (auto h = hit(best->object, q, &prim)) best = SceneHit{best->object, prim, *h};
  }
  return best;
}

// Mode all: every object's events, sorted by t. With s.index, an object whose box the ray
// cannot meet within [tmin, tmax] has no event and, a solid, does not hold P(tmin).
template <class CrossingsFn>
[[nodiscard]] SceneEvents events_of(const Scene& s, const Ray& r, CrossingsFn&& crossings_of) {
  SceneEvents out;
  std::vector<char> ask(s.objects.size(), s.index ? 0 : 1);
  if (s.index) {
    for (std::uint32_t i : s.index->unbounded) ask[i] = 1;
    const Bvh& bvh = s.index->bvh;
    const SlabRay sr = slab_ray(r, bvh.boxes_in_slab_range);
    traverse_near_first<BvhNode, double>(
        std::span<const BvhNode>(bvh.nodes),
        [&](const BvhNode& n, double& tn) { return slab_conservative(n.box, sr, r.tmin, r.tmax, tn); },
        [](double) { return true; },
        [&](const BvhNode& n) {
          for (std::uint32_t k = 0; k < n.count; ++k) ask[s.index->bounded[bvh.prims[n.index + k]]] = 1;
          return false;
        });
  }
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    if (!ask[i]) {
      if (csg_operand(s.objects[i])) out.inside_at_tmin.emplace_back(i, false);
      continue;
    }
    const Crossings x = crossings_of(i);
    if (x.solid) out.inside_at_tmin.emplace_back(i, x.inside_at_tmin);
    for (const Event& e : x.events) out.events.push_back({i, e.prim, e.hit, e.hit.undecided ? "undecided" : event_kind_name(e.kind)});
  }
  std::stable_sort(out.events.begin(), out.events.end(),
                   [](const SceneEvent& a, const SceneEvent& b) { return a.hit.t < b.hit.t; });
  return out;
}

}  // namespace raycert
