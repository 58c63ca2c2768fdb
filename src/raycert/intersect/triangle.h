// Triangle V0 V1 V2 as R(u,v) = V0 + u·(V1 − V0) + v·(V2 − V0), 0 ≤ u, v, u + v ≤ 1
// (SEED-NOTES §4). A surface; a ray through an edge or a vertex hits.
// fast: the seed's method, 14± 14* 3/ and 3 comparisons for a hit (plus the parallel
//   test and the two comparisons against tmin/tmax).
// robust: watertight classification (Woop, Benthin, Wald, JCGT 2(1), 2013) with exact
//   signs where the 2D edge functions are too close to zero to trust; t from the plane
//   through V0 with a running error bound, and a conservative check against tmin
//   (a hit needs t − bound ≥ tmin). A ray lying in the plane is a miss in robust.
// certified: double-double barycentric numerators with derived bounds; exact fallback.
#pragma once

#include <optional>

#include "raycert/intersect/fast_planar.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/triangle.h"

namespace raycert {

namespace fast {
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect_triangle(const PatchT<T>& s, const RayT<T>& r, Query q) {
  return intersect_patch<true>(s, r, q);
}
// The prepared triangle: the patch data, typed so that fast::intersect is the triangle's test.
template <class T>
struct TriangleT : PatchT<T> {};
template <class T>
[[nodiscard]] TriangleT<T> prepare(const Triangle& s) {
  return {prepare<T>(static_cast<const PlanarPatch&>(s))};
}
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const TriangleT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  return intersect_patch<true>(s, r, q);
}
}  // namespace fast

namespace detail {
struct Shear;  // robust_detail.h
}

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Triangle& s, const Ray& r, Query q, long* prim = nullptr);
// mode all: the one crossing, if any
[[nodiscard]] inline Crossings crossings(const Triangle& s, const Ray& r, Query q) {
  return single_crossing(intersect(s, r, Query{Mode::first, q.outputs | out::t}));
}
// The two halves of intersect(Triangle), for a mesh that keeps its triangles as corners:
// the watertight classification reads the corners only; t and the outputs need the
// triangle's precomputed normal, built (trusted_triangle) only for a triangle that passes.
// intersect(s, r, q) is classify(s.v0, s.v1, s.v2, r) then finish(s, r, q). `sh`: the
// ray's sheared frame, computed once per ray (it depends on the direction only).
[[nodiscard]] bool classify(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r);
[[nodiscard]] bool classify(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r, const detail::Shear& sh);
[[nodiscard]] std::optional<Hit> finish(const Triangle& s, const Ray& r, Query q);
// finish for outputs t and point only, from V0 and the double-double normal.
[[nodiscard]] std::optional<Hit> finish(const Vec3d& v0, const PatchNormal& pn, const Ray& r, Query q);
}  // namespace robust

namespace certified {
[[nodiscard]] Filtered filter(const Triangle& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Triangle& s, const BRay& r, Query q, long* prim = nullptr);  // a transformed object
// The same on a triangle given by its corners (a mesh's): the same answer, the unit
// normal (when asked for) from the triangle's normal derived then (trusted_normal).
[[nodiscard]] Filtered filter_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const Ray& r, Query q);
[[nodiscard]] Filtered filter_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2, const BRay& r, Query q);
// filter_triangle's answer for a ray whose line is known to cross the triangle's interior
// (line_filter.h said `inside`): t from the triangle's double-double normal, six products;
// empty where that path cannot decide (then filter_triangle does).
[[nodiscard]] std::optional<Filtered> filter_inside_triangle(const Vec3d& v0, const Vec3d& v1, const Vec3d& v2,
                                                             const Ray& r, Query q);
}  // namespace certified

}  // namespace raycert
