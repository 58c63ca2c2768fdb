// Triangle mesh (src/raycert/shapes/mesh.h) through its BVH, in the fast and robust tiers.
// first: the hit of least t, ties to the lower prim (the triangle index); any: the first
// triangle found that is hit; all (crossings): in fast and robust one `cross` event per
// triangle hit, sorted by t then prim (a surface: no inside) — so a ray through a shared
// edge or vertex may give several crossings where it crosses once or grazes (certified
// and exact give one event per contact, decided exactly: mesh_certified.cpp,
// docs/guarantees.md). Traversal is near first and shrinks the interval to the best hit
// so far.
// fast: the plain slab test and fast::intersect_triangle on prepared patches, generic in
//   the scalar T; no promise (a ray through a shared edge may slip between the two
//   triangles, or between two boxes).
// robust: the conservative slab test (bvh.h) and robust::intersect(Triangle): the
//   watertight test decides every shared edge and vertex with the same exact signs from
//   both sides, and no box that holds a hit is culled, so a ray through a closed mesh never
//   escapes — except a ray lying in the plane of a triangle it meets: robust takes that
//   triangle as a miss (triangle.h), and the neighbour across the edge the ray crosses may
//   see the ray on the in-plane triangle's side (1 ray in 10^5 in the tests' bumpy mesh;
//   the certified tier gets it right). Culling after a hit uses best.t + best.t_err: no triangle whose exact t is at
//   most the best one's is skipped. The ordering between two hits is that of their rounded
//   t; where two t's lie within their error bounds the certified tier decides.
// certified and exact: exact/raycert/exact/certified.h and exact.h; a transformed mesh's
// certified filter on the bounded ray: certified::filter below (mesh.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/intersect/bvh.h"
#include "raycert/intersect/triangle.h"
#include "raycert/shapes/mesh.h"

namespace raycert {

namespace fast {

template <class T>
struct MeshNodeT {
  Vec3<T> lo, hi;
  std::uint32_t index = 0, count = 0;  // as BvhNode
};

// The fast tier's copy of the mesh: boxes in T and the triangles' patches in BVH leaf
// order (patches[k] is triangle prim[k]), so a leaf's triangles are contiguous.
template <class T>
struct MeshT {
  std::vector<MeshNodeT<T>> nodes;
  std::vector<PatchT<T>> patches;
  std::vector<std::uint32_t> prim;
};

template <class T>
[[nodiscard]] MeshT<T> prepare(const Mesh& m) {
  MeshT<T> s;
  s.nodes.reserve(m.bvh.nodes.size());
  for (const BvhNode& n : m.bvh.nodes) s.nodes.push_back({Vec3<T>(n.box.lo), Vec3<T>(n.box.hi), n.index, n.count});
  s.prim = m.bvh.prims;
  s.patches.reserve(s.prim.size());
  for (std::uint32_t p : s.prim) s.patches.push_back(prepare<T>(m.triangles[p]));
  return s;
}

// Visits every triangle whose box the plain slab test passes, near first;
// `on_hit(k, h, stop)` receives patch k's hit, returns the new tmax and sets `stop` to
// end the walk.
template <class T, class OnHit>
void walk(const MeshT<T>& s, const RayT<T>& r, Query q, OnHit&& on_hit) {
  Vec3<T> inv;
  for (int i = 0; i < 3; ++i) inv[i] = T(1) / r.dir[i];
  RayT<T> cur = r;
  bool stop = false;
  traverse_near_first<MeshNodeT<T>, T>(
      s.nodes,
      [&](const MeshNodeT<T>& n, T& tn) { return slab_plain(n.lo, n.hi, r.origin, inv, r.tmin, cur.tmax, tn); },
      [&](const T& tn) { return !(cur.tmax < tn); },
      [&](const MeshNodeT<T>& n) {
        for (std::uint32_t k = n.index; k < n.index + n.count; ++k)
          if (auto h = intersect_triangle(s.patches[k], cur, q)) {
            cur.tmax = on_hit(k, *h, stop);
            if (stop) return true;
          }
        return false;
      });
}

template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const MeshT<T>& s, const RayT<T>& r, Query q, long* prim = nullptr) {
  std::optional<HitT<T>> best;
  std::uint32_t best_prim = 0;
  walk(s, r, q, [&](std::uint32_t k, const HitT<T>& h, bool& stop) {
    if (!best || h.t < best->t || (!(best->t < h.t) && s.prim[k] < best_prim)) {
      best = h;
      best_prim = s.prim[k];
    }
    stop = q.mode == Mode::any;
    return best->t;  // closed interval: a later tie at the same t is still seen
  });
  if (best && prim) *prim = long(best_prim);
  return best;
}

template <class T>
[[nodiscard]] Crossings crossings(const MeshT<T>& s, const RayT<T>& r, Query q) {
  Crossings x;
  walk(s, r, q, [&](std::uint32_t k, const HitT<T>& h, bool&) {
    Event e;
    e.hit.t = double(h.t);
    e.hit.has = h.has;
    e.hit.point = Vec3d(h.point);
    e.hit.normal = Vec3d(h.normal);
    e.hit.u = double(h.u);
    e.hit.v = double(h.v);
    e.prim = long(s.prim[k]);
    x.events.push_back(e);
    return r.tmax;
  });
  std::sort(x.events.begin(), x.events.end(), [](const Event& a, const Event& b) {
    return a.hit.t < b.hit.t || (!(b.hit.t < a.hit.t) && a.prim < b.prim);
  });
  return x;
}

}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Mesh& m, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Crossings crossings(const Mesh& m, const Ray& r, Query q);
}  // namespace robust

namespace certified {
// A transformed mesh: the ray mapped into object space within bounds. The BVH with the
// interval slab test (bvh.h) on the bounded ray, certified::filter(Triangle, BRay) per
// triangle. Decided only when the answer is the exact one: first — the hit of least
// exact t, which needs every triangle that could come first decided and the winner's
// rounded t strictly below every other hit's (rounding is monotone; equal rounded t's
// — a ray through a shared edge, or a tie that would go to the lower prim — cannot be
// ordered from bounds, so they are undecided); any — some decided hit; a miss — every
// triangle in a box the ray may meet decided as a miss. `prim` is set on a decided hit;
// Filtered::t is the winner's bounded t. Undecided: the exact tier on the rational ray.
[[nodiscard]] Filtered filter(const Mesh& m, const BRay& r, Query q, long* prim = nullptr);
}  // namespace certified

namespace detail {
// Near-first walk of the mesh's BVH with the conservative slab test (the robust,
// certified and exact tiers). `on_triangle(k)` is called for each triangle k of a passed
// leaf and returns false to stop; the caller may lower `tmax` between calls.
template <class OnTriangle>
void walk_conservative(const Mesh& m, const Ray& r, const double& tmax, OnTriangle&& on_triangle) {
  const SlabRay sr = slab_ray(r, m.bvh.boxes_in_slab_range);
  traverse_near_first<BvhNode, double>(
      m.bvh.nodes, [&](const BvhNode& n, double& tn) { return slab_conservative(n.box, sr, r.tmin, tmax, tn); },
      [&](double tn) { return tn <= tmax; },
      [&](const BvhNode& n) {
        for (std::uint32_t k = n.index; k < n.index + n.count; ++k)
          if (!on_triangle(m.bvh.prims[k])) return true;
        return false;
      });
}

// The same walk for a ray known within bounds (a transformed mesh): the interval slab
// test (bvh.h); `tmin` a lower bound of the exact tmin, `tmax` an upper bound of the
// exact one, which the caller may lower between calls.
template <class OnTriangle>
void walk_interval(const Mesh& m, const IntervalSlabRay& sr, double tmin, const double& tmax,
                   OnTriangle&& on_triangle) {
  traverse_near_first<BvhNode, double>(
      m.bvh.nodes, [&](const BvhNode& n, double& tn) { return slab_interval(n.box, sr, tmin, tmax, tn); },
      [&](double tn) { return tn <= tmax; },
      [&](const BvhNode& n) {
        for (std::uint32_t k = n.index; k < n.index + n.count; ++k)
          if (!on_triangle(m.bvh.prims[k])) return true;
        return false;
      });
}
}  // namespace detail

}  // namespace raycert
