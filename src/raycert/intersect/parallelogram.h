// Parallelogram R(u,v) = origin + u·U + v·V, 0 ≤ u, v ≤ 1 (SEED-NOTES §3). A surface.
// fast: the seed's method, 13± 14* 3/ and 4 comparisons for a hit (plus the parallel
//   test and the two comparisons against tmin/tmax).
// robust: the ray's sheared frame (as Woop et al. for triangles) with exact signs of the
//   four edge functions near zero; t from the plane with a running error bound and a
//   conservative check against tmin. A ray lying in the plane is a miss in robust.
// certified: double-double with derived bounds; exact fallback.
#pragma once

#include <optional>

#include "raycert/intersect/fast_planar.h"
#include "raycert/intersect/verdict.h"
#include "raycert/shapes/parallelogram.h"

namespace raycert {

namespace fast {
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect_parallelogram(const PatchT<T>& s, const RayT<T>& r, Query q) {
  return intersect_patch<false>(s, r, q);
}
// The prepared parallelogram: the patch data, typed so that fast::intersect is the parallelogram's test.
template <class T>
struct ParallelogramT : PatchT<T> {};
template <class T>
[[nodiscard]] ParallelogramT<T> prepare(const Parallelogram& s) {
  return {prepare<T>(static_cast<const PlanarPatch&>(s))};
}
template <class T>
[[nodiscard]] std::optional<HitT<T>> intersect(const ParallelogramT<T>& s, const RayT<T>& r, Query q, long* = nullptr) {
  return intersect_patch<false>(s, r, q);
}
}  // namespace fast

namespace robust {
[[nodiscard]] std::optional<Hit> intersect(const Parallelogram& s, const Ray& r, Query q, long* prim = nullptr);
// mode all: the one crossing, if any
[[nodiscard]] inline Crossings crossings(const Parallelogram& s, const Ray& r, Query q) {
  return single_crossing(intersect(s, r, Query{Mode::first, q.outputs | out::t}));
}
}

namespace certified {
[[nodiscard]] Filtered filter(const Parallelogram& s, const Ray& r, Query q, long* prim = nullptr);
[[nodiscard]] Filtered filter(const Parallelogram& s, const BRay& r, Query q, long* prim = nullptr);  // a transformed object
}

}  // namespace raycert
